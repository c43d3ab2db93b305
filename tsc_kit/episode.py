"""Running an episode: the kit's one episode runner, with recorders hooked in. Notebook 00.

:func:`run_episode` runs every episode of the kit: evaluation, CO2 per vehicle, recorded frames and the
learning curves all go through it, with any policy :func:`tsc_kit.as_policy` takes
(:mod:`tsc_kit.policies`). `hooks` are :class:`tsc_kit.sim.sumo.StepHook` recorders (frames,
per-vehicle emissions) that see every simulated second while it runs. On a network env
(:mod:`tsc_kit.network`) it runs every signal: a controller of its own per signal, one function or
model shared by all (notebook 08).
"""

from __future__ import annotations

import contextlib
import itertools
from collections.abc import Sequence

from .policies import as_policy, one_torch_thread


def run_episode(env, policy, *, seed: int | None = None, steps: int | None = None,
                hooks: Sequence = ()) -> dict:
    """Reset `env` (with `seed`), run `policy` for `steps` decisions (default: to the episode's end).

    `hooks` (:class:`tsc_kit.sim.sumo.StepHook` recorders such as :class:`tsc_kit.reporting.render.FrameRecorder`)
    record from the reset on. Returns the last step's ``info``: the episode's metrics once it is
    over. Afterwards `env` still holds its ``snapshots``, ``actions``, ``rewards``, ``series()`` and
    ``metrics()``. SUMO runs in this process (replacing any simulation open here).
    """
    pol = as_policy(policy).load()
    # one loop: a network's signals each act on their own Snapshot (Policy.for_signals); a single env is the
    # case of one signal, its results taken by agent
    if env.is_network:
        agents, reset, step = env.possible_agents, env.reset, env.step
        views, policies = {a: env.agent_view(a) for a in agents}, pol.for_signals(agents)
    else:
        agents = [env.intersection.tl_id]
        by_agent = lambda result: tuple({agents[0]: value} for value in result)
        reset = lambda seed: by_agent(env.reset(seed=seed))
        step = lambda actions: by_agent(env.step(actions[agents[0]]))
        views, policies = {agents[0]: env}, {agents[0]: pol}
    with one_torch_thread(pol), contextlib.ExitStack() as recording:
        obs, infos = reset(seed=seed)
        for agent, agent_policy in policies.items():
            agent_policy.reset(views[agent])
        for hook in hooks:
            recording.enter_context(hook)
        for _ in itertools.count() if steps is None else range(steps):
            actions = {a: policies[a].act(obs[a], views[a].snapshots[-1]) for a in agents}
            obs, _, terminations, truncations, infos = step(actions)
            if any(terminations.values()) or any(truncations.values()):
                break
    return infos[agents[0]]
