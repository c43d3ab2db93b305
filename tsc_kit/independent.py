"""Independent DQN per signal (RESCO's IDQN): one stable-baselines3 DQN per traffic light, one simulation.

:func:`train_independent` trains one DQN per signal of a network (:func:`tsc_kit.make_network_env` with
each signal's own spaces) and returns a :class:`~tsc_kit.checkpoints.TrainingResult` whose model is an
:class:`~tsc_kit.models.IndependentModels` (signal -> model) that :func:`tsc_kit.evaluate` runs; its
``save(folder)`` writes a ``.zip`` per signal and ``signals.json`` (``tsc_kit.load_model(folder)`` reads them).
In a study the method is ``"idqn-<reward>"``, beside ``"dqn-<reward>"``, the policy shared by every signal.

What it is: RESCO's IDQN (Ault and Sharon 2021), independent learners that share neither weights nor
experience, each with the kit's observation (:func:`tsc_kit.observe`), a reward of :data:`tsc_kit.REWARDS`
and Table I's DQN, or RESCO's own with ``settings="resco"`` (:data:`tsc_kit.settings.RESCO_DQN`, which says
what differs). RESCO's ``drq_norm`` state and ``wait_norm`` reward are not reproduced.

**The lockstep loop.** libsumo runs one simulation per process, so the models cannot each run
``learn()``. At every decision each model picks its action epsilon-greedily (SB3's ``_sample_action``),
the network steps once with all of them, and each model stores its own transition
(``_store_transition``, through a facade VecEnv of its signal: the truncated last step bootstraps as
in SB3), advances its schedules (``_update_current_progress_remaining``, ``_on_step``: exploration and
target copy) and trains every ``train_freq`` of its steps (``train``): ``learn()``'s loop, step for
step (tests/test_independent.py checks that on one signal it gives ``learn()``'s weights).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace
from pathlib import Path

import numpy as np

from . import checkpoints as ck
from .env_factory import is_network
from .models import PER_SIGNAL, IndependentModels, torch_threads
from .network import make_network_env
from .options import ENV_OPTIONS, check_keywords
from .sb3_models import forget_last_observation, sb3_model
from .settings import Settings, resolve
from .sim.metrics import METRICS
from .vec_envs import signal_env

IDQN = "idqn"  # the algorithm's name in a study's methods: "idqn-waiting"


class Lockstep:
    """The network env, stepped once every signal has its action; resets itself at the episode's end."""

    def __init__(self, env, seed: int):
        self.env, self.actions, self.episodes, self.done = env, {}, [], False
        self.obs, _ = env.reset(seed=seed)
        self.episode_seed = env.episode_seed

    def step(self) -> None:
        obs, self.rewards, _, _, self.infos = self.env.step(self.actions)
        self.done = not self.env.agents
        if self.done:  # SB3's convention: the next episode's first observation, the last one in the info
            self.terminal = obs
            info = self.infos[self.env.possible_agents[0]]
            self.finished = {"episode_seed": self.episode_seed,
                             "return": float(np.mean([sum(r) for r in self.env.rewards.values()])),
                             **{k: info[k] for k in METRICS if k in info}}
            obs, _ = self.env.reset()
            self.episode_seed = self.env.episode_seed
        self.obs = obs


def run_lockstep(models: Mapping, lockstep: Lockstep, decisions: int, on_decision: Callable | None = None) -> None:
    """Train `models` (agent -> SB3 off-policy model on its :func:`_signal_env`) for `decisions` steps of
    the network, as each model's ``learn(decisions)`` would on its own signal."""
    from stable_baselines3.common.utils import should_collect_more_steps

    collected = {}
    for agent, m in models.items():
        m._setup_learn(decisions, None, reset_num_timesteps=True, tb_log_name=IDQN)
        collected[agent] = [0, 0]  # steps and episodes of the current rollout
    for _ in range(decisions):
        buffer_actions = {}
        for agent, m in models.items():
            m.policy.set_training_mode(False)
            action, buffer_actions[agent] = m._sample_action(m.learning_starts, m.action_noise, 1)
            m.env.step_async(action)
        lockstep.step()
        for agent, m in models.items():
            new_obs, rewards, dones, infos = m.env.step_wait()
            m.num_timesteps += 1
            m._update_info_buffer(infos, dones)
            m._store_transition(m.replay_buffer, buffer_actions[agent], new_obs, rewards, dones, infos)
            m._update_current_progress_remaining(m.num_timesteps, m._total_timesteps)
            m._on_step()  # DQN: the target copy and the exploration rate
            rollout = collected[agent]
            rollout[0] += 1
            if dones[0]:
                rollout[1] += 1
                m._episode_num += 1
            if not should_collect_more_steps(m.train_freq, *rollout):  # the rollout is over: learn()'s update
                if m.num_timesteps > m.learning_starts:
                    steps = m.gradient_steps if m.gradient_steps >= 0 else rollout[0]
                    if steps > 0:
                        m.train(batch_size=m.batch_size, gradient_steps=steps)
                collected[agent] = [0, 0]
        if on_decision is not None:
            on_decision()


# ----------------------------------------------------------------------------- training
def train_independent(reward: str | Callable = "momentum", algo: str = "dqn", net: str | None = None,
                      traffic: str | dict | None = None, seed: int = 0, total_timesteps: int = 100_000, *,
                      settings: Settings | str | None = None, env_options: dict | None = None,
                      checkpoint_every: int = ck.CHECKPOINT_EVERY, curve_seeds: Sequence[int] = ck.CURVE_SEEDS,
                      validation_seeds: Sequence[int] = ck.VALIDATION_SEEDS, validation_metric: str = "delay_s",
                      checkpoint_dir: str | Path | None = None, progress_bar: bool = True,
                      **overrides) -> ck.TrainingResult:
    """Train one DQN per signal of a network in one simulation (RESCO's IDQN); a TrainingResult whose model
    is an :class:`~tsc_kit.models.IndependentModels`, each signal with its own spaces.

    `net` names a shipped network, or `env_options` bring the files (``tsc_kit.resco_scenario("cologne3")``).
    ``total_timesteps`` counts the decisions of all signals, as :func:`tsc_kit.train_network` does: each
    model makes ``total_timesteps / signals`` (rounded up), its schedules on its own steps. The other keywords
    as in :func:`tsc_kit.train_agent` (the curve: the network's metrics). Each signal's model is seeded from
    (`seed`, its index): the same seed gives the same weights.
    """
    from tqdm.auto import tqdm

    algo = str(algo).lower()
    if algo != "dqn":
        raise ValueError(f"unknown algo {algo!r} for independent learners; choose 'dqn' (one DQN per "
                         "signal, RESCO's IDQN). For PPO or A2C, train one policy shared by every signal with "
                         "tsc_kit.train_network(algo=...).")
    settings = resolve(algo, settings, "train_independent()", **overrides)
    if int(total_timesteps) < 1:
        raise ValueError(f"total_timesteps={total_timesteps} must be positive.")
    env_options = dict(env_options or {})
    if net is not None:
        env_options["net"] = net
    check_keywords("train_independent(env_options=...)", env_options, ENV_OPTIONS)
    ck.check_pipeline(checkpoint_every, curve_seeds, validation_seeds, validation_metric)
    if not {"net", "net_file", "sumocfg"} & set(env_options):
        raise ValueError("which network? Pass net= (a shipped network: 'arterial3', 'grid2x2') or env_options with "
                         "net_file=/sumocfg= (a RESCO map: env_options=tsc_kit.resco_scenario('cologne3')).")
    if not is_network(env_options):
        raise ValueError("train_independent() trains one DQN per signal of a network, and this scenario has one "
                         "signal: there it is plain DQN, tsc_kit.train_agent('dqn', ...).")
    env_options.update(PER_SIGNAL)

    env = make_network_env(reward=reward, traffic=traffic, **env_options)  # bad names fail here, before SUMO
    agents, n = list(env.possible_agents), len(env.possible_agents)
    decisions = -(-int(total_timesteps) // n)
    method = f"{IDQN}-{env.reward_name}"
    # the same buffer, never allocated past the steps
    settings = replace(settings, buffer_size=min(settings.buffer_size, decisions + 1))

    with torch_threads(1):
        lockstep = Lockstep(env, seed)
        models = IndependentModels({agent: sb3_model(settings, signal_env(lockstep, agent),
                                                     int(np.random.SeedSequence([int(seed), k]).generate_state(1)[0]))
                                    for k, agent in enumerate(agents)}, method)
        checkpoints = ck.Checkpoints(models, checkpoint_every, checkpoint_dir, f"{method}_seed{seed}")
        bar = tqdm(total=decisions * n, desc=f"{method}: {n} signals", unit="decision", disable=not progress_bar)
        done = [0]

        def on_decision() -> None:
            done[0] += 1
            bar.update(n)
            if lockstep.done:
                lockstep.episodes.append({"timesteps": done[0] * n, **lockstep.finished})
                checkpoints.episode_finished(done[0] * n, len(lockstep.episodes))

        checkpoints.keep(0, 0)
        start = time.perf_counter()
        run_lockstep(models, lockstep, decisions, on_decision)
        seconds = time.perf_counter() - start
        checkpoints.keep(decisions * n, len(lockstep.episodes))
        bar.close()
        env.close()
        for m in models.values():
            forget_last_observation(m)  # the evaluation below replaces the simulation
        return ck.finish(models, checkpoints, method=method, seed=seed, traffic=traffic, env_options=env_options,
                      train_seconds=seconds, episodes=lockstep.episodes, curve_seeds=curve_seeds,
                      validation_seeds=validation_seeds, validation_metric=validation_metric)
