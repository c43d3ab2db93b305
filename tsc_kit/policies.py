"""Every kind of policy under one protocol (:class:`Policy`): :func:`as_policy` makes one of four small classes.

A controller name or :class:`~tsc_kit.controllers.Controller` (:class:`ControllerPolicy`); a function
``f(snapshot) -> green phase`` (:class:`FunctionPolicy`); a stable-baselines3 model or the path of a saved
one, greedy on the observation (:class:`ModelPolicy`); on a network, one model per signal (a dict, an
:class:`~tsc_kit.models.IndependentModels` or the folder it saves: :class:`PerSignalModels`). Notebook 00.
"""

from __future__ import annotations

import contextlib
import copy
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from .controllers import CONTROLLERS, Controller, make_controller
from .models import PER_SIGNAL, IndependentModels, is_models_folder, load_model, torch_threads


# ----------------------------------------------------------------------------- policies
class Policy:
    """What every policy is: ``act(obs, snapshot) -> green phase`` after ``reset(env)`` at each episode's start.

    ``name`` labels its results, ``env_options`` are the keywords it needs from :func:`tsc_kit.make_env`.
    ``load()`` builds what is costly (a saved model) in the process that runs the episodes,
    ``for_signals(agents)`` gives every signal of a network its policy (default: this one, shared) and
    ``portable(folder)`` what a worker process rebuilds it from (a live model is saved into `folder`).
    """

    name = "policy"
    env_options: Mapping = {}
    uses_torch = False  # run with one torch thread: the same results in workers and here
    needs_network = False  # only a network env runs it (one model per signal)

    def load(self) -> Policy:
        return self

    def reset(self, env) -> None:
        """Called at the start of every episode with the env (or a network's view of one signal)."""

    def act(self, obs: np.ndarray, snapshot) -> int:
        raise NotImplementedError

    def for_signals(self, agents) -> dict[str, Policy]:
        return dict.fromkeys(agents, self)

    def portable(self, folder: Path) -> Policy:
        return self

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.name!r})"


def _green(action) -> int:
    """An action as the int of a green phase (a model's predict gives an array)."""
    return int(np.asarray(action).reshape(-1)[0])


class ControllerPolicy(Policy):
    """A :class:`~tsc_kit.controllers.Controller`: it reads the env at reset and acts on the Snapshot."""

    def __init__(self, controller: Controller, name: str | None = None):
        self.controller, self.name = controller, name or controller.name
        self.env_options = dict(controller.env_options)

    def reset(self, env) -> None:
        self.controller.reset(env)

    def act(self, obs, snapshot) -> int:
        return _green(self.controller.act(snapshot))

    def for_signals(self, agents) -> dict[str, Policy]:  # a controller keeps state: one of its own per signal
        return {a: ControllerPolicy(copy.deepcopy(self.controller), self.name) for a in agents}


class FunctionPolicy(Policy):
    """A plain function of the Snapshot; on a network one function for every signal."""

    def __init__(self, function, name: str | None = None):
        self.function, self.name = function, name or getattr(function, "__name__", "custom")

    def act(self, obs, snapshot) -> int:
        return _green(self.function(snapshot))


class ModelPolicy(Policy):
    """A stable-baselines3 model (or the path of a saved one), greedy on the observation; shared on a network."""

    uses_torch = True

    def __init__(self, model, name: str | None = None, model_class=None):
        saved = isinstance(model, (str, Path))
        self.path, self.model = (str(model), None) if saved else (None, model)
        self.name = name or (Path(model).stem if saved else type(model).__name__)
        self.model_class = model_class  # the SB3 class that loads the saved file (None: read from the file)

    def load(self) -> Policy:
        if self.model is None:
            self.model = load_model(self.path, self.model_class)
        return self

    def reset(self, env) -> None:
        model = self.load().model
        if hasattr(model, "observation_space"):
            expected, got = env.observation_space.shape, model.observation_space.shape
            if expected != got or env.action_space.n != model.action_space.n:
                raise ValueError(f"model {self.name!r} takes observations of shape {got} and "
                                 f"{model.action_space.n} actions; this environment has {expected} and "
                                 f"{env.action_space.n}: was it trained on another intersection?")

    def act(self, obs, snapshot) -> int:
        return _green(self.model.predict(obs, deterministic=True)[0])

    def portable(self, folder: Path) -> Policy:  # workers load the weights, not the pickled model
        if self.path is None:
            self.model.save(Path(folder) / "model.zip")
            return ModelPolicy(Path(folder) / "model.zip", self.name, type(self.model))
        return ModelPolicy(self.path, self.name, self.model_class)


class PerSignalModels(Policy):
    """One model per signal of a network (:class:`~tsc_kit.models.IndependentModels` or the folder it saves)."""

    uses_torch = needs_network = True
    env_options = PER_SIGNAL  # each signal's own spaces

    def __init__(self, models: IndependentModels | str | Path, name: str | None = None):
        saved = isinstance(models, (str, Path))
        self.path, self.models = (str(Path(models).resolve()), None) if saved else (None, models)
        self.name = name or (Path(models).name if saved else models.name)

    def load(self) -> Policy:
        if self.models is None:
            self.models = IndependentModels.load(self.path)
        return self

    def reset(self, env) -> None:  # for_signals splits them on a network
        raise ValueError(f"{self.name!r} holds one model per signal of a network; this environment has one "
                         "signal. Run it on its network (net=... or the network's files), or one of its models "
                         "here: models[agent].")

    def for_signals(self, agents) -> dict[str, Policy]:
        models = self.load().models
        if set(agents) != set(models):
            missing, extra = [a for a in agents if a not in models], [a for a in models if a not in agents]
            raise ValueError(f"{models.name!r} has one model per signal of another network: no model for {missing}, "
                             f"models for signals not here {extra}. Evaluate it on the network it was trained on.")
        return {a: ModelPolicy(models[a], models.name) for a in agents}

    def portable(self, folder: Path) -> Policy:
        return PerSignalModels(self.path or self.models.save(Path(folder) / "models"), self.name)


def as_policy(policy, name: str | None = None) -> Policy:
    """A controller name, Controller, function of the Snapshot, SB3 model, dict signal -> model or the
    path of a saved model (or folder of per-signal models) -> the :class:`Policy` that runs it.

    An unknown name is a ValueError that lists the controller names, before SUMO starts.
    """
    if isinstance(policy, Policy):
        return policy
    if isinstance(policy, Mapping) and policy and all(hasattr(m, "predict") for m in policy.values()):
        return PerSignalModels(policy if isinstance(policy, IndependentModels) else IndependentModels(policy), name)
    if isinstance(policy, (str, Path)) and is_models_folder(policy):  # one saved model per signal
        return PerSignalModels(policy, name)
    if isinstance(policy, str) and policy in CONTROLLERS:
        return ControllerPolicy(make_controller(policy), name)
    if isinstance(policy, (str, Path)):
        path = Path(policy)
        if not path.is_file() and path.with_suffix(".zip").is_file():
            path = path.with_suffix(".zip")
        if path.is_file():
            return ModelPolicy(path.resolve(), name)
        raise ValueError(f"unknown policy {str(policy)!r}: not a controller name (choose one of "
                         f"{sorted(CONTROLLERS)}) nor the path of a saved model (or of a folder of per-signal "
                         "models).")
    if isinstance(policy, Controller):
        return ControllerPolicy(policy, name)
    if hasattr(policy, "predict"):
        return ModelPolicy(policy, name)
    if callable(policy):
        return FunctionPolicy(policy, name)
    raise TypeError(f"cannot run a {type(policy).__name__} as a policy: pass a controller name "
                    f"{sorted(CONTROLLERS)}, a Controller, a function snapshot -> green phase, a "
                    "stable-baselines3 model, a dict signal -> model, or the path of a saved model.")


def one_torch_thread(policy: Policy):
    """Run models with one torch thread, in workers and in this process alike: identical results."""
    return torch_threads(1) if policy.uses_torch else contextlib.nullcontext()
