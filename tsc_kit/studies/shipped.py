"""The shipped reproduction: the results the kit's own pipeline produced, read back for the lessons.

``python -m tsc_kit reproduce --preset paper --out results/paper`` trained and evaluated the grid of
the paper's Tables I and II (see :mod:`tsc_kit.studies.experiments` for every file it writes); the repository
ships that folder. Notebooks 03-05 read it through this module, never through the working directory
(nbmake runs a notebook with ``notebooks/`` as its working directory):

* :func:`results_dir` is ``results/paper`` of the repository, or the folder named by the environment
  variable ``TSC_KIT_RESULTS`` (point it at your own ``reproduce --out`` folder and every lesson reads
  your results instead), or the folder you pass;
* :func:`load_rows`, :func:`load_curves`, :func:`load_series`, :func:`load_training`,
  :func:`run_info` and :func:`checkpoint` read its files;
* :func:`tsc_kit.reporting.tables.seed_stats` and :func:`~tsc_kit.reporting.tables.seed_table` turn its rows into
  Tables I and II.

Introduced in notebook 03.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pandas as pd

from ..sim.paths import SHIPPED_RESULTS
from .study import Scenario, checkpoint_path

ENV_VAR = "TSC_KIT_RESULTS"  # set it to read another reproduction's folder instead


def results_dir(path: str | Path | None = None, *, check: bool = True) -> Path:
    """The folder of a reproduction: `path`, else ``$TSC_KIT_RESULTS``, else the shipped ``results/paper``.

    With `check`, a folder without ``homogeneous.csv`` raises a FileNotFoundError that says how to
    make one.
    """
    chosen = Path(path) if path is not None else Path(os.environ.get(ENV_VAR) or SHIPPED_RESULTS)
    chosen = chosen.expanduser().resolve()
    if check and not any((chosen / f"{t}.csv").is_file() for t in ("homogeneous", "heterogeneous")):
        raise FileNotFoundError(
            f"{chosen} holds no reproduction (no homogeneous.csv). The kit's own ships in its wheel "
            "(tsc_kit/results/paper) and in the repository's results/paper. Make one with "
            f"`python -m tsc_kit reproduce --preset smoke --out {chosen}` (or --preset class / paper), "
            f"or set {ENV_VAR} to the --out folder of a reproduction.")
    return chosen


def load_rows(traffic: str = "homogeneous", results: str | Path | None = None,
              learned_only: bool = True) -> pd.DataFrame:
    """The per-episode rows of one traffic mix: ``method``, ``train_seed`` (empty for controllers),
    ``eval_seed``, the metric columns of :func:`tsc_kit.evaluate` and ``learned`` (False for an agent
    that plays one constant action or its untrained self; empty for controllers). By default only the
    controllers and the agents that learned (``learned_only=False``: every agent, as in the CSV)."""
    path = results_dir(results) / f"{traffic}.csv"
    if not path.is_file():
        raise FileNotFoundError(f"{path} does not exist: the reproduction did not run {traffic!r} traffic.")
    rows = pd.read_csv(path)
    rows["train_seed"] = rows["train_seed"].astype("Int64")
    if "learned" in rows:
        rows["learned"] = rows["learned"].astype("boolean")
        if learned_only:
            rows = rows[rows["learned"].fillna(True).astype(bool)].reset_index(drop=True)
    return rows


def load_curves(traffic: str | None = None, results: str | Path | None = None) -> pd.DataFrame:
    """The learning curves (``learning_curves.csv``), ready for :func:`tsc_kit.plot_learning_curves`;
    only those of `traffic` if given."""
    curves = pd.read_csv(results_dir(results) / "learning_curves.csv")
    if traffic is not None:
        curves = curves[curves["traffic"] == traffic].reset_index(drop=True)
    return curves


def load_series(traffic: str = "homogeneous", results: str | Path | None = None) -> pd.DataFrame:
    """The per-second curves of every evaluation episode (every 10th second), ready for
    :func:`tsc_kit.plot_series` and :func:`tsc_kit.plot_all_series`."""
    return pd.read_csv(results_dir(results) / f"series_{traffic}.csv.gz")


def load_training(results: str | Path | None = None) -> pd.DataFrame:
    """One row per training episode of every DQN run (``training_episodes.csv``)."""
    return pd.read_csv(results_dir(results) / "training_episodes.csv")


def run_info(results: str | Path | None = None) -> dict:
    """``run.json``: the preset (steps, seeds, episode length), the versions and the wall time."""
    return json.loads((results_dir(results) / "run.json").read_text())


def checkpoint(traffic: str, reward: str, seed: int, results: str | Path | None = None) -> Path:
    """The trained model of one DQN run, ``checkpoints/<traffic>/dqn-<reward>_seed<seed>.zip``."""
    path = checkpoint_path(results_dir(results), Scenario(traffic), f"dqn-{reward}", seed)
    if not path.is_file():
        raise FileNotFoundError(f"no checkpoint {path}: the reproduction did not train dqn-{reward} "
                                f"with seed {seed} in {traffic} traffic.")
    return path
