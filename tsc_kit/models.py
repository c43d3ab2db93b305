"""Saved models: one stable-baselines3 model (:func:`load_model`), or one per signal (:class:`IndependentModels`).

A model trained by :func:`tsc_kit.train_agent` is one ``.zip``; the independent DQNs of
:func:`tsc_kit.train_independent` (RESCO's IDQN) are a mapping signal -> model, saved as a folder of one
``.zip`` per signal and ``signals.json``. Both load with :func:`load_model`; :mod:`tsc_kit.episode`
runs both as policies.
"""

from __future__ import annotations

import contextlib
import json
import re
import zipfile
from collections.abc import Mapping
from pathlib import Path

import numpy as np

PER_SIGNAL = {"shared_spaces": False}  # what these models need of the network env: each signal's own spaces
MANIFEST = "signals.json"


class IndependentModels(Mapping):
    """One stable-baselines3 model per signal: ``models[agent]``; a policy of :func:`tsc_kit.evaluate`."""

    def __init__(self, models: Mapping, name: str = "idqn"):
        if not models:
            raise ValueError("IndependentModels needs one model per signal; got none.")
        bad = [a for a, m in models.items() if not hasattr(m, "predict")]
        if bad:
            raise TypeError(f"the models of signals {bad} are not stable-baselines3 models (no predict()).")
        self.models, self.name = dict(models), name

    def __getitem__(self, agent):
        return self.models[agent]

    def __iter__(self):
        return iter(self.models)

    def __len__(self):
        return len(self.models)

    def __repr__(self):
        return f"IndependentModels({self.name!r}, {len(self)} signals: {list(self)})"

    @property
    def num_timesteps(self) -> int:
        """Decisions of all signals, as :func:`tsc_kit.train_network` counts them."""
        return sum(int(m.num_timesteps) for m in self.models.values())

    def act(self, observations: Mapping) -> dict:
        """Every signal's greedy green for a network env's observations (a dict by agent)."""
        return {a: int(np.asarray(self.models[a].predict(o, deterministic=True)[0]).reshape(-1)[0])
                for a, o in observations.items()}

    def weights(self) -> dict:
        """A copy of every signal's policy weights, by agent."""
        return {a: {k: v.detach().clone() for k, v in m.policy.state_dict().items()} for a, m in self.models.items()}

    def set_weights(self, weights: Mapping) -> None:
        for a, state in weights.items():
            self.models[a].policy.load_state_dict(state)

    def save(self, folder: str | Path) -> Path:
        """Write one SB3 ``.zip`` per signal and ``signals.json`` (agent -> file) into `folder`."""
        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        files = {}
        for agent, model in self.models.items():
            stem = re.sub(r"[^A-Za-z0-9_.-]", "_", str(agent)) or "signal"
            while f"{stem}.zip" in files.values():  # two ids that differ only in unsafe characters
                stem += "_"
            files[agent] = f"{stem}.zip"
            model.save(folder / files[agent])
        algo = type(next(iter(self.models.values()))).__name__
        (folder / MANIFEST).write_text(json.dumps({"name": self.name, "algo": algo, "signals": files}, indent=1))
        return folder

    @classmethod
    def load(cls, folder: str | Path, device: str = "cpu") -> IndependentModels:
        """The models that :meth:`save` wrote into `folder` (on the CPU)."""
        import stable_baselines3  # lazy: SB3 and torch add ~1.4 s to import tsc_kit

        folder = Path(folder)
        if not is_models_folder(folder):
            raise ValueError(f"{folder} holds no per-signal models: {MANIFEST} is missing (write it with "
                             "IndependentModels.save).")
        manifest = json.loads((folder / MANIFEST).read_text())
        algo = getattr(stable_baselines3, manifest.get("algo", "DQN"))
        models = {a: load_model(folder / f, algo) for a, f in manifest["signals"].items()}
        return cls(models, manifest.get("name", "idqn"))


def is_models_folder(path: str | Path) -> bool:
    """True if `path` is a folder written by :meth:`IndependentModels.save`."""
    return Path(path).is_dir() and (Path(path) / MANIFEST).is_file()


@contextlib.contextmanager
def torch_threads(n: int | None):
    """Run the block with `n` torch threads (None: leave torch alone), then restore the number."""
    import torch

    before = torch.get_num_threads()
    if n is not None:
        torch.set_num_threads(int(n))
    try:
        yield
    finally:
        torch.set_num_threads(before)


def load_model(path: str | Path, model_class=None):
    """A saved stable-baselines3 model, on the CPU; its algorithm (DQN, PPO, A2C...) is read from the file.

    A folder written by :meth:`IndependentModels.save` (one model per signal) loads
    as those models.
    """
    import stable_baselines3

    if is_models_folder(path):
        return IndependentModels.load(path)
    if model_class is None:  # the algorithm's own settings in the file's "data" tell which one it is
        try:
            with zipfile.ZipFile(path) as archive:
                data = json.loads(archive.read("data"))
        except (KeyError, ValueError, zipfile.BadZipFile, OSError):
            data = {}
        name = "DQN" if "target_update_interval" in data or not data else "PPO" if "n_epochs" in data else "A2C"
        model_class = getattr(stable_baselines3, name)
    try:
        return model_class.load(str(path), device="cpu")
    except (OSError, ValueError, KeyError, RuntimeError, zipfile.BadZipFile) as error:
        raise ValueError(f"could not load {path} as a stable-baselines3 {model_class.__name__} model: "
                         f"{error}") from None
