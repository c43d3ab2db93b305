"""Running an episode: every kind of policy under one convention, with recorders hooked in. Notebook 00.

A *policy* picks the green phase at every decision step. The kit takes five kinds, and gives each
what it is made for:

* a controller name (``"max-pressure"``, ``"lqf"``, ``"fixed-time"``, ``"actuated"``) or a
  :class:`~tsc_kit.controllers.Controller`: ``act(snapshot)``;
* a plain function: ``f(snapshot) -> green phase``, like the controllers (it sees the
  :class:`~tsc_kit.state.Snapshot`; ``tsc_kit.observe(snapshot)`` is what an agent sees);
* a stable-baselines3 model, or the path of a saved one: ``predict(observation)``, greedily;
* on a network, one model per signal (a dict signal -> model, :class:`tsc_kit.models.IndependentModels`
  or the folder it saves): each signal's own ``predict``, on its own observation.

:func:`run_episode` is the kit's one episode runner: evaluation, CO2 per vehicle, recorded frames
and the learning curves all go through it. `hooks` are :class:`tsc_kit.sumo.StepHook` recorders
(frames, per-vehicle emissions) that see every simulated second while it runs. On a network env
(:mod:`tsc_kit.network`) it runs every signal: a controller of its own per signal, one function or
model shared by all (notebook 08).
"""

from __future__ import annotations

import contextlib
import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .controllers import CONTROLLERS, Controller, make_controller
from .env import make_env
from .models import PER_SIGNAL, IndependentModels, is_models_folder, load_model  # noqa: F401  (load_model: here too)


@dataclass
class Policy:
    """Anything a policy can be, turned into one thing: ``act(obs, snapshot) -> green phase``.

    `source` is what worker processes rebuild it from: a controller name, a saved model's path, a
    controller object or a function (these two are pickled to the workers).
    """

    name: str
    source: object
    kind: str  # "controller", "function" or "model"
    env_options: dict = field(default_factory=dict)  # keywords the policy needs from make_env
    _impl: object = None
    model_class: object = None  # the stable-baselines3 class that loads a saved model (DQN if None)

    def load(self) -> Policy:
        """Build the controller or load the model (done in the process that runs the episodes)."""
        if self._impl is None:
            if self.kind == "controller" and isinstance(self.source, str):
                self._impl = make_controller(self.source)
            elif self.kind == "model" and isinstance(self.source, (str, Path)):
                self._impl = load_model(self.source, self.model_class)
            else:
                self._impl = self.source
        return self

    def reset(self, env) -> None:
        """Called at the start of every episode: controllers read the env, models are checked."""
        impl = self.load()._impl
        if isinstance(impl, IndependentModels):  # per_signal() splits them on a network
            raise ValueError(f"{self.name!r} holds one model per signal of a network; this environment has one "
                             "signal. Run it on its network (net=... or the network's files), or one of its models "
                             "here: models[agent].")
        if self.kind == "controller":
            impl.reset(env)
        elif self.kind == "model" and hasattr(impl, "observation_space"):
            expected, got = env.observation_space.shape, impl.observation_space.shape
            if expected != got or env.action_space.n != impl.action_space.n:
                raise ValueError(f"model {self.name!r} takes observations of shape {got} and "
                                 f"{impl.action_space.n} actions; this environment has {expected} and "
                                 f"{env.action_space.n}: was it trained on another intersection?")

    def act(self, obs: np.ndarray, snapshot) -> int:
        impl = self._impl
        if self.kind == "controller":
            action = impl.act(snapshot)
        elif self.kind == "model":
            action, _ = impl.predict(obs, deterministic=True)
        else:
            action = impl(snapshot)
        return int(np.asarray(action).reshape(-1)[0])


def as_policy(policy, name: str | None = None) -> Policy:
    """A controller name, Controller, function of the Snapshot, SB3 model or model path -> Policy.

    An unknown name is a ValueError that lists the controller names, before SUMO starts.
    """
    if isinstance(policy, Policy):
        return policy
    if isinstance(policy, Mapping) and policy and all(hasattr(m, "predict") for m in policy.values()):
        models = policy if isinstance(policy, IndependentModels) else IndependentModels(policy)
        return Policy(name or models.name, models, "model", dict(PER_SIGNAL), _impl=models)
    if isinstance(policy, (str, Path)) and is_models_folder(policy):  # one saved model per signal
        return Policy(name or Path(policy).name, str(Path(policy).resolve()), "model", dict(PER_SIGNAL))
    if isinstance(policy, str) and policy in CONTROLLERS:
        return Policy(name or policy, policy, "controller", dict(CONTROLLERS[policy].env_options))
    if isinstance(policy, (str, Path)):
        path = Path(policy)
        if not path.is_file() and path.with_suffix(".zip").is_file():
            path = path.with_suffix(".zip")
        if path.is_file():
            return Policy(name or path.stem, str(path.resolve()), "model")
        raise ValueError(f"unknown policy {str(policy)!r}: not a controller name (choose one of "
                         f"{sorted(CONTROLLERS)}) nor the path of a saved model (or of a folder of per-signal "
                         "models).")
    if isinstance(policy, Controller):
        return Policy(name or policy.name, policy, "controller", dict(policy.env_options))
    if hasattr(policy, "predict"):
        return Policy(name or type(policy).__name__, policy, "model", _impl=policy)
    if callable(policy):
        return Policy(name or getattr(policy, "__name__", "custom"), policy, "function")
    raise TypeError(f"cannot run a {type(policy).__name__} as a policy: pass a controller name "
                    f"{sorted(CONTROLLERS)}, a Controller, a function snapshot -> green phase, a "
                    "stable-baselines3 model, a dict signal -> model, or the path of a saved model.")


def per_signal(policy: Policy, agents) -> dict[str, Policy]:
    """The policy of every signal of a network: a controller of its own for each (they keep state),
    its own model for each of per-signal models (:class:`tsc_kit.models.IndependentModels`), one
    shared function or model for all (parameter sharing)."""
    import copy

    models = policy.load()._impl
    if isinstance(models, IndependentModels):
        if set(agents) != set(models):
            missing, extra = [a for a in agents if a not in models], [a for a in models if a not in agents]
            raise ValueError(f"{models.name!r} has one model per signal of another network: no model for {missing}, "
                             f"models for signals not here {extra}. Evaluate it on the network it was trained on.")
        return {a: Policy(models.name, models[a], "model", dict(PER_SIGNAL), _impl=models[a]) for a in agents}
    if policy.kind != "controller":
        return dict.fromkeys(agents, policy)
    return {a: Policy(policy.name, policy.source if isinstance(policy.source, str) else copy.deepcopy(policy.source),
                      "controller", policy.env_options).load() for a in agents}


@contextlib.contextmanager
def one_torch_thread(policy: Policy):
    """Run models with one torch thread, in workers and in this process alike: identical results."""
    if policy.kind != "model":
        yield
        return
    import torch

    before = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(before)


def run_episode(env, policy, *, seed: int | None = None, steps: int | None = None,
                hooks: Sequence = ()) -> dict:
    """Reset `env` (with `seed`), run `policy` for `steps` decisions (default: to the episode's end).

    `hooks` (:class:`tsc_kit.sumo.StepHook` recorders such as :class:`tsc_kit.render.FrameRecorder`)
    record from the reset on. Returns the last step's ``info``: the episode's metrics once it is
    over. Afterwards `env` still holds its ``snapshots``, ``actions``, ``rewards``, ``series()`` and
    ``metrics()``. SUMO runs in this process (replacing any simulation open here).
    """
    pol = as_policy(policy).load()
    # one loop: a network's signals each act on their own Snapshot (see per_signal); a single env is the
    # case of one signal, its results taken by agent
    if env.is_network:
        agents, reset, step = env.possible_agents, env.reset, env.step
        views, policies = {a: env.agent_view(a) for a in agents}, per_signal(pol, agents)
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


def is_network(env_options: dict) -> bool:
    """True if the scenario of `env_options` has several signals (``net=``, or a net file or .sumocfg
    with more than one traffic light): it runs as a network env."""
    from .network import count_signals
    from .routes import read_sumocfg

    if env_options.get("net") is not None:
        return True
    net_file = env_options.get("net_file")
    if net_file is None and env_options.get("sumocfg") is not None:
        net_file = read_sumocfg(env_options["sumocfg"])["net_file"]
    return net_file is not None and Path(net_file).is_file() and count_signals(net_file) > 1


def scenario_env(reward="queue", traffic=None, seed: int | None = None, **env_options):
    """make_env, or make_network_env when the scenario has several signals (see is_network)."""
    if is_network(env_options):
        from .network import make_network_env

        return make_network_env(reward=reward, traffic=traffic, seed=seed, **env_options)
    return make_env(reward=reward, traffic=traffic, seed=seed, **env_options)


@contextlib.contextmanager
def policy_env(policy: Policy, traffic=None, seed: int | None = None, **env_options):
    """A fresh environment for `policy` (with the keywords it needs), closed afterwards."""
    env = scenario_env(reward="queue", traffic=traffic, seed=seed, **{**env_options, **policy.env_options})
    try:
        yield env
    finally:
        env.close()
