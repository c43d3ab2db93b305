"""Every trainer's pipeline after ``learn()``: checkpoints, the learning curve, the checkpoint chosen on validation.

Trainers keep the weights (:class:`Checkpoints`) at the start, every `checkpoint_every` training episodes
and at the end. :func:`finish` evaluates each greedily on the curve's held-out `curve_seeds` and on
`validation_seeds` (:data:`VALIDATION_SEEDS`, apart from the evaluation seeds and the training seeds
< 1,000,000) and returns a :class:`TrainingResult` holding the checkpoint with the best mean
`validation_metric`, as a practitioner picks a policy without the test demands (``validation_seeds=()``:
the final weights). libsumo runs one simulation per process, so the copies are evaluated after training:
the numbers an evaluation during training would give, without a second process.
"""

from __future__ import annotations

import json
from collections import namedtuple
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from .env import EVAL_SEEDS
from .evaluate import evaluate
from .models import IndependentModels, load_model
from .sim.metrics import METRIC_INFO, METRICS
from .sim.simulation import TRAIN_SEEDS_BELOW

CHECKPOINT_EVERY = 5  # training episodes between checkpoints
CURVE_SEEDS = EVAL_SEEDS[:3]  # held-out demands of the learning curve
VALIDATION_SEEDS = tuple(range(2 * TRAIN_SEEDS_BELOW, 2 * TRAIN_SEEDS_BELOW + 3))  # 2,000,000-2,000,002


def weights(model) -> dict:
    """A copy of the policy's weights (per-signal models: by signal)."""
    if isinstance(model, IndependentModels):
        return model.weights()
    return {k: v.detach().clone() for k, v in model.policy.state_dict().items()}


def set_weights(model, state: dict) -> None:
    if isinstance(model, IndependentModels):
        model.set_weights(state)
    else:
        model.policy.load_state_dict(state)


def check_pipeline(checkpoint_every: int, curve_seeds: Sequence[int], validation_seeds: Sequence[int],
                   validation_metric: str) -> None:
    """The pipeline's keywords, checked before SUMO starts."""
    if int(checkpoint_every) < 1:
        raise ValueError(f"checkpoint_every={checkpoint_every}: give a positive number of training episodes.")
    if validation_metric not in METRICS:
        raise ValueError(f"unknown validation_metric {validation_metric!r}; choose one of {list(METRICS)}.")
    # the curve may be drawn on the validation demands themselves (the same episodes, once); never on test ones
    curve_only = set(map(int, curve_seeds)) - set(map(int, validation_seeds))
    bad = sorted(set(map(int, validation_seeds)) & {*EVAL_SEEDS, *curve_only})
    if bad or any(int(s) < TRAIN_SEEDS_BELOW for s in validation_seeds):
        raise ValueError(f"validation_seeds {list(validation_seeds)} must be demands held apart from the training "
                         f"seeds (< {TRAIN_SEEDS_BELOW:,}) and from the evaluation seeds {bad or ''}; use "
                         "tsc_kit.checkpoints.VALIDATION_SEEDS, or () to keep the final weights.")


Checkpoint = namedtuple("Checkpoint", "timesteps episodes weights")


class Checkpoints:
    """The weights kept at the start, every `every` training episodes and at the end (with `folder`, saved
    there too: ``<name>_<timesteps>_steps.zip``, or a folder of one .zip per signal)."""

    def __init__(self, model, every: int = CHECKPOINT_EVERY, folder: str | Path | None = None, name: str = "model"):
        self.model, self.every, self.name, self.kept = model, int(every), name, []
        self.folder = None if folder is None else Path(folder)
        if self.folder is not None:
            self.folder.mkdir(parents=True, exist_ok=True)

    def keep(self, timesteps: int, episodes: int) -> None:
        if self.kept and self.kept[-1].timesteps == timesteps:
            return
        self.kept.append(Checkpoint(int(timesteps), int(episodes), weights(self.model)))
        if self.folder is not None:
            per_signal = isinstance(self.model, IndependentModels)  # a folder of one .zip per signal
            self.model.save(self.folder / f"{self.name}_{timesteps}_steps{'' if per_signal else '.zip'}")

    def episode_finished(self, timesteps: int, episodes: int) -> None:
        if episodes % self.every == 0:
            self.keep(timesteps, episodes)


@dataclass(eq=False)
class TrainingResult:
    """What every trainer returns. ``model`` (an SB3 model, or :class:`~tsc_kit.models.IndependentModels`)
    holds the chosen checkpoint's weights; ``learning_curve`` one row per (checkpoint, curve seed) with the
    metric columns; ``training_episodes`` one row per training episode (its demand seed, return and metrics);
    ``validation`` one row per checkpoint (``timesteps``, ``episodes``, ``score``: the mean
    `validation_metric` on `validation_seeds`); ``chosen``: the chosen checkpoint's timesteps;
    ``untrained_weights``: the policy before the first step (its untrained self)."""

    model: object
    method: str
    learning_curve: pd.DataFrame
    training_episodes: pd.DataFrame
    train_seconds: float
    timesteps: int
    untrained_weights: dict
    chosen: int
    validation: pd.DataFrame = field(default_factory=lambda: pd.DataFrame(columns=["timesteps", "episodes", "score"]))
    validation_seeds: tuple[int, ...] = ()
    validation_metric: str = "delay_s"

    steps_per_second = property(lambda self: self.timesteps / self.train_seconds if self.train_seconds else np.nan)

    def __repr__(self) -> str:
        return (f"TrainingResult({self.method!r}, {self.timesteps:,} steps in {self.train_seconds:.1f} s, "
                f"{len(self.validation)} checkpoints, chosen at {self.chosen:,} steps)")

    def save(self, folder: str | Path) -> Path:
        """Write the model (``model.zip``, or ``models/`` one per signal) and what a study needs beside it."""
        import torch

        folder = Path(folder)
        folder.mkdir(parents=True, exist_ok=True)
        self.model.save(self.model_path(folder, isinstance(self.model, IndependentModels)))
        for table in _TABLES:
            getattr(self, table).to_csv(folder / f"{table}.csv", index=False)
        torch.save(self.untrained_weights, folder / "untrained.pt")
        about = {k: getattr(self, k) for k in _ABOUT}
        (folder / "training.json").write_text(json.dumps({**about, "steps_per_second": self.steps_per_second}))
        return folder

    @staticmethod
    def model_path(folder: str | Path, per_signal: bool) -> Path:
        return Path(folder) / ("models" if per_signal else "model.zip")

    @classmethod
    def load(cls, folder: str | Path) -> TrainingResult:
        """The result :meth:`save` wrote into `folder`."""
        import torch

        folder = Path(folder)
        if not (folder / "training.json").is_file():
            raise FileNotFoundError(f"{folder} holds no training result (training.json is missing); write one with "
                                    "TrainingResult.save(folder).")
        about = {k: v for k, v in json.loads((folder / "training.json").read_text()).items() if k in _ABOUT}
        return cls(load_model(cls.model_path(folder, (folder / "models").is_dir())),
                   untrained_weights=torch.load(folder / "untrained.pt"),
                   **{t: pd.read_csv(folder / f"{t}.csv") for t in _TABLES},
                   **{**about, "validation_seeds": tuple(about["validation_seeds"])})


_TABLES = ("learning_curve", "training_episodes", "validation")
_ABOUT = ("method", "train_seconds", "timesteps", "chosen", "validation_seeds", "validation_metric")


def episodes_frame(episodes: list[dict], seed: int) -> pd.DataFrame:
    """The training episodes as a table, with its columns even when no episode finished (a brief run)."""
    return pd.DataFrame(episodes, columns=["timesteps", "episode_seed", "return", *METRICS]).assign(train_seed=seed)


def finish(model, checkpoints: Checkpoints, *, method: str, seed: int, traffic, env_options: dict,
           train_seconds: float, episodes: list[dict], curve_seeds: Sequence[int] = CURVE_SEEDS,
           validation_seeds: Sequence[int] = VALIDATION_SEEDS, validation_metric: str = "delay_s") -> TrainingResult:
    """Evaluate every checkpoint on `curve_seeds` and `validation_seeds`, load the best on validation (or,
    without validation seeds, the last) into `model`; the :class:`TrainingResult`."""
    curve_seeds, validation_seeds = tuple(map(int, curve_seeds)), tuple(map(int, validation_seeds))
    seeds = [*curve_seeds, *(s for s in validation_seeds if s not in curve_seeds)]
    curves, scores = [], []
    for c in checkpoints.kept if seeds else ():
        set_weights(model, c.weights)
        rows = evaluate(model, traffic, seeds=seeds, name=method, **env_options).rows
        curves.append(rows[rows["eval_seed"].isin(curve_seeds)].assign(timesteps=c.timesteps))
        if validation_seeds:
            score = rows.loc[rows["eval_seed"].isin(validation_seeds), validation_metric].mean()
            scores.append({"timesteps": c.timesteps, "episodes": c.episodes, "score": float(score)})
    validation = pd.DataFrame(scores, columns=["timesteps", "episodes", "score"])
    chosen = checkpoints.kept[-1]
    if len(validation):  # the best; of equals, the later
        sign = -1 if METRIC_INFO[validation_metric].larger_better else 1
        best = min(range(len(validation)), key=lambda k: (sign * validation["score"][k], -k))
        chosen = checkpoints.kept[best]
    set_weights(model, chosen.weights)
    columns = ["method", "traffic", "train_seed", "timesteps", "eval_seed", *METRICS]
    curve = pd.concat(curves, ignore_index=True).assign(train_seed=seed)[columns] if curves \
        else pd.DataFrame(columns=columns)
    return TrainingResult(model, method, curve, episodes_frame(episodes, seed), train_seconds,
                          checkpoints.kept[-1].timesteps, checkpoints.kept[0].weights, chosen.timesteps,
                          validation, validation_seeds, validation_metric)
