"""Evaluate any policy over seeds, and summarise policies in the layout of the paper's Table I.

:func:`evaluate` runs one episode per seed and returns a tidy DataFrame, one row per episode. The
policy can be a controller name (``"max-pressure"``, ``"lqf"``, ``"fixed-time"``, ``"actuated"``),
a :class:`~tsc_kit.controllers.Controller`, a plain function of the observation vector, a
stable-baselines3 model or the path of a saved model (both act greedily). Every episode starts a
fresh environment with the episode's seed, so results depend on the seed only: ``jobs=N`` runs the
episodes in N processes (libsumo runs one simulation per process) and gives exactly the serial
results. Introduced in notebook 03.

:func:`summary_table` turns the rows of several policies into Table I (mean +- std over episodes,
best value per metric in bold); :func:`markdown_table` writes it as markdown and
:func:`paper_table` gives the paper's own numbers in the same layout, to compare.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
import zipfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from .controllers import CONTROLLERS, Controller, make_controller
from .env import EVAL_SEEDS, make_env
from .metrics import METRICS

SERIES_COLUMNS = ("time_s", "queue_length", "waiting_time_s", "throughput", "travel_time_s", "co2_g")

# Table I: (column of evaluate, header in the paper, decimals, True if larger is better)
TABLE_COLUMNS = (
    ("waiting_time_s", "Waiting (s)", 1, False),
    ("queue_length", "Queue", 1, False),
    ("throughput", "Throughput", 0, True),
    ("travel_time_s", "Travel (s)", 1, False),
    ("co2_g", "CO2 (g)", 1, False),
)
METHOD_LABELS = {  # row names of the summary table for the kit's controllers
    "max-pressure": "Max Pressure",
    "lqf": "Longest Queue",
    "fixed-time": "Fixed time (Webster)",
    "actuated": "SUMO actuated",
}


# ----------------------------------------------------------------------------- policies
@dataclass
class Policy:
    """Anything evaluate() accepts, turned into one thing: ``act(obs, snapshot) -> green phase``.

    `source` is what workers rebuild the policy from: a controller name, a saved model's path, a
    controller object or a function (these last two are pickled to the worker processes).
    """

    name: str
    source: object
    kind: str  # "controller", "function" or "model"
    env_options: dict = field(default_factory=dict)
    _impl: object = None
    model_class: object = None  # the stable-baselines3 class that loads a saved model (DQN if None)

    def load(self) -> Policy:
        """Build the controller or load the model (done in the process that runs the episodes)."""
        if self._impl is None:
            if self.kind == "controller" and isinstance(self.source, str):
                self._impl = make_controller(self.source)
            elif self.kind == "model" and isinstance(self.source, (str, Path)):
                self._impl = _load_model(self.source, self.model_class)
            else:
                self._impl = self.source
        return self

    def reset(self, env) -> None:
        impl = self.load()._impl
        if self.kind == "controller":
            impl.reset(env)
        elif self.kind == "model":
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
            action = impl(obs)
        return int(np.asarray(action).reshape(-1)[0])


def _load_model(path: str | Path, model_class=None):
    if model_class is None:
        from stable_baselines3 import DQN

        model_class = DQN
    try:
        return model_class.load(str(path), device="cpu")
    except (OSError, ValueError, KeyError, RuntimeError, zipfile.BadZipFile) as error:
        raise ValueError(f"could not load {path} as a stable-baselines3 {model_class.__name__} model: "
                         f"{error}") from None


def as_policy(policy, name: str | None = None) -> Policy:
    """A controller name, Controller, function of the observation, SB3 model or model path -> Policy.

    Raises a ValueError listing the controller names for an unknown name, before SUMO starts.
    """
    if isinstance(policy, Policy):
        return policy
    if isinstance(policy, str) and policy in CONTROLLERS:
        return Policy(name or policy, policy, "controller", dict(CONTROLLERS[policy].env_options))
    if isinstance(policy, (str, Path)):
        path = Path(policy)
        if not path.is_file() and path.with_suffix(".zip").is_file():
            path = path.with_suffix(".zip")
        if path.is_file():
            return Policy(name or path.stem, str(path.resolve()), "model")
        raise ValueError(f"unknown policy {str(policy)!r}: not a controller name (choose one of "
                         f"{sorted(CONTROLLERS)}) nor the path of a saved model.")
    if isinstance(policy, Controller):
        return Policy(name or policy.name, policy, "controller", dict(policy.env_options))
    if hasattr(policy, "predict") and hasattr(policy, "observation_space"):
        return Policy(name or type(policy).__name__, policy, "model", _impl=policy)
    if callable(policy):
        return Policy(name or getattr(policy, "__name__", "custom"), policy, "function")
    raise TypeError(f"cannot evaluate a {type(policy).__name__}: pass a controller name "
                    f"{sorted(CONTROLLERS)}, a Controller, a function obs -> action, a "
                    "stable-baselines3 model or the path of a saved model.")


@contextlib.contextmanager
def _one_torch_thread(policy: Policy):
    """Run models with one torch thread, in workers and serially alike, so results are identical."""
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


# ----------------------------------------------------------------------------- episodes
def run_episode(policy: Policy, seed: int, traffic="homogeneous", series: bool = False, **env_options):
    """One evaluation episode: (metrics dict, per-second DataFrame or None). SUMO runs in this process."""
    env = make_env(reward="queue", traffic=traffic, seed=seed, **{**env_options, **policy.env_options})
    try:
        obs, _ = env.reset(seed=seed)
        policy.reset(env)
        done = False
        while not done:
            obs, _, terminated, truncated, info = env.step(policy.act(obs, env.snapshots[-1]))
            done = terminated or truncated
        row = {"seed": int(seed), **{k: info[k] for k in METRICS}}
        curves = env.series()[list(SERIES_COLUMNS)].assign(seed=int(seed)) if series else None
    finally:
        env.close()
    return row, curves


def _run_chunk(policy: Policy, seeds, traffic, series, env_options):
    """Episodes of several seeds in one process (a joblib task)."""
    policy = policy.load()
    with _one_torch_thread(policy):
        return [run_episode(policy, s, traffic, series, **env_options) for s in seeds]


def evaluate(policy, traffic: str | dict = "homogeneous", seeds: Sequence[int] | None = None,
             jobs: int = 1, *, series: bool = False, name: str | None = None, **env_options):
    """Evaluate `policy` on one episode per seed; a DataFrame with one row per episode.

    Columns: ``policy``, ``traffic``, ``seed`` and the metrics of :data:`tsc_kit.METRICS`
    (``waiting_time_s``, ``queue_length``, ``throughput``, ``travel_time_s``, ``co2_g``,
    ``phase_switches``, ``backlog``). `seeds` default to :data:`tsc_kit.EVAL_SEEDS`, disjoint from
    the training seeds. ``jobs=N`` runs the episodes in N processes with the same results as
    ``jobs=1`` (which runs SUMO in this process, replacing any simulation you have open here).
    Other keywords (``episode_s=200``, ``net_file=...``) go to :func:`tsc_kit.make_env`.

    With ``series=True`` returns ``(results, curves)``: `curves` holds the per-second curves of
    every episode (``policy``, ``traffic``, ``seed``, ``time_s``, ``queue_length``, running mean
    ``waiting_time_s`` and ``travel_time_s``, cumulative ``throughput`` and ``co2_g``), for
    :func:`tsc_kit.plot_series`. A policy must not carry memory from one episode to the next.
    """
    pol = as_policy(policy, name)
    seeds = [int(s) for s in (EVAL_SEEDS if seeds is None else seeds)]
    if not seeds:
        raise ValueError("seeds is empty; give at least one evaluation seed.")
    if len(set(seeds)) != len(seeds):
        raise ValueError(f"seeds {seeds} repeat a seed: each seed is one (deterministic) episode.")
    jobs = (os.cpu_count() or 1) if jobs == -1 else int(jobs)
    if jobs < 1:
        raise ValueError(f"jobs={jobs}: use a positive number of processes (or -1 for every core).")
    traffic_name = traffic if isinstance(traffic, str) else "custom"
    make_env(traffic=traffic, **{**env_options, **pol.env_options}).close()  # bad options fail here

    jobs = min(jobs, len(seeds))
    if jobs == 1:
        episodes = _run_chunk(pol, seeds, traffic, series, env_options)
    else:
        episodes = _run_parallel(pol, seeds, traffic, series, env_options, jobs)

    label = {"policy": pol.name, "traffic": traffic_name}
    results = pd.DataFrame([{**label, **row} for row, _ in episodes])
    if not series:
        return results
    curves = pd.concat([c for _, c in episodes], ignore_index=True)
    curves.insert(0, "policy", pol.name)
    curves.insert(1, "traffic", traffic_name)
    curves = curves[["policy", "traffic", "seed", *SERIES_COLUMNS]]
    return results, curves


def _run_parallel(pol: Policy, seeds, traffic, series, env_options, jobs):
    from joblib import Parallel, delayed

    chunks = [seeds[k::jobs] for k in range(jobs)]
    with tempfile.TemporaryDirectory(prefix="tsc_kit_eval_") as tmp:
        if pol.kind == "model" and not isinstance(pol.source, (str, Path)):
            path = Path(tmp) / "model.zip"  # workers load the weights, not the live model
            pol.source.save(path)
            pol = Policy(pol.name, str(path), "model", model_class=type(pol.source))
        else:
            pol = Policy(pol.name, pol.source, pol.kind, pol.env_options, model_class=pol.model_class)
        done = Parallel(n_jobs=jobs, backend="loky")(
            delayed(_run_chunk)(pol, chunk, traffic, series, env_options) for chunk in chunks)
    by_seed = {row["seed"]: (row, curves) for part in done for row, curves in part}
    return [by_seed[s] for s in seeds]


# ----------------------------------------------------------------------------- Table I
def _as_results(results) -> pd.DataFrame:
    if isinstance(results, Mapping):
        return pd.concat([df.assign(policy=label) for label, df in results.items()], ignore_index=True)
    if isinstance(results, pd.DataFrame):
        return results
    return pd.concat(list(results), ignore_index=True)


def summary_stats(results, labels: Mapping[str, str] | None = None) -> pd.DataFrame:
    """Mean and std (over episodes, ddof=1) of each Table I metric, one row per policy.

    `results`: evaluate() rows of one or more policies (a DataFrame with a ``policy`` column, a
    list of them, or a dict label -> DataFrame). Columns are (metric, "mean" | "std") plus
    ("episodes", ""). Rows keep the order in which policies first appear.
    """
    df = _as_results(results)
    names = {**METHOD_LABELS, **(labels or {})}
    order = list(dict.fromkeys(df["policy"]))
    metrics = [c for c, *_ in TABLE_COLUMNS]
    grouped = df.groupby("policy", sort=False)[metrics]
    stats = pd.concat({"mean": grouped.mean(), "std": grouped.std(ddof=1)}, axis=1)
    stats = stats.swaplevel(axis=1)[[(m, s) for m in metrics for s in ("mean", "std")]]
    stats[("episodes", "")] = df.groupby("policy", sort=False).size()
    stats = stats.loc[order]
    stats.index = pd.Index([names.get(p, p) for p in order], name="Method")
    return stats


def _format(stats: pd.DataFrame) -> pd.DataFrame:
    table = pd.DataFrame(index=stats.index)
    for column, header, decimals, larger_better in TABLE_COLUMNS:
        mean, std = stats[(column, "mean")], stats[(column, "std")]
        shown = mean.round(decimals)
        best = shown.max() if larger_better else shown.min()
        cells = []
        for m, s, r in zip(mean, std, shown):
            text = f"{m:.{decimals}f}" if pd.isna(s) else f"{m:.{decimals}f} ± {s:.{decimals}f}"
            cells.append(f"**{text}**" if r == best and len(mean) > 1 else text)
        table[header] = cells
    return table


def summary_table(results, labels: Mapping[str, str] | None = None) -> pd.DataFrame:
    """The paper's Table I layout: Method | Waiting (s) | Queue | Throughput | Travel (s) | CO2 (g).

    Each cell is "mean ± std" over episodes (the mean alone for a single episode); the best value
    of each column (largest throughput, smallest of the others) is wrapped in ``**``, markdown's
    bold, as the paper prints it. `labels` renames policies, e.g. ``{"dqn-momentum": "MBRF"}``.
    """
    return _format(summary_stats(results, labels))


def markdown_table(table: pd.DataFrame) -> str:
    """A summary_table() (or any DataFrame of strings) as a markdown table."""
    header = [table.index.name or "", *map(str, table.columns)]
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(["---"] + [":---:"] * len(table.columns)) + "|"]
    for label, row in table.iterrows():
        lines.append("| " + " | ".join([str(label), *map(str, row)]) + " |")
    return "\n".join(lines)


# The paper's Tables I (homogeneous) and II (heterogeneous): method -> (mean, std) per column.
_PAPER = {
    "homogeneous": {
        "DQN-Wait": [(320.1, 0.2), (79.8, 0.0), (381, 1), (22.6, 0.2), (28362.1, 78.7)],
        "DQN-Queue": [(9.3, 3.6), (13.6, 2.1), (654, 5), (49.5, 3.7), (16818.4, 1040.4)],
        "DQN-Diff": [(4.4, 0.5), (13.6, 2.5), (656, 9), (47.8, 5.1), (16219.6, 1776.7)],
        "Proposed (MBRF)": [(16.7, 11.0), (13.0, 2.6), (664, 4), (41.9, 1.2), (14337.1, 673.5)],
        "Max Pressure": [(323.6, 77.5), (58.1, 10.9), (348, 201), (26.5, 2.0), (22437.0, 406.5)],
        "Longest Queue": [(314.1, 95.5), (64.4, 5.7), (323, 196), (35.7, 7.8), (24486.5, 1611.7)],
    },
    "heterogeneous": {
        "DQN-Wait": [(296.2, 4.4), (57.8, 2.3), (231, 3), (62.3, 3.3), (20571.3, 722.9)],
        "DQN-Queue": [(16.1, 11.7), (22.1, 13.8), (429, 60), (65.0, 15.4), (15257.9, 6722.6)],
        "DQN-Diff": [(10.5, 13.1), (15.1, 12.7), (455, 61), (53.9, 13.8), (12808.6, 6742.3)],
        "Proposed (MBRF)": [(11.8, 7.0), (15.2, 10.1), (519, 108), (49.6, 8.6), (12545.0, 5310.9)],
        "Max Pressure": [(298.4, 100.1), (52.3, 6.7), (348, 193), (36.6, 9.0), (22052.7, 2345.2)],
        "Longest Queue": [(275.7, 102.7), (57.2, 5.1), (356, 188), (44.3, 6.9), (23632.1, 2767.4)],
    },
}


def paper_stats(traffic: str = "homogeneous") -> pd.DataFrame:
    """The paper's numbers (Table I homogeneous, Table II heterogeneous) as summary_stats() does."""
    if traffic not in _PAPER:
        raise ValueError(f"the paper reports traffic {sorted(_PAPER)}, not {traffic!r}.")
    rows = {}
    for method, values in _PAPER[traffic].items():
        row = {("episodes", ""): 3}
        for (column, *_), (mean, std) in zip(TABLE_COLUMNS, values):
            row[(column, "mean")], row[(column, "std")] = mean, std
        rows[method] = row
    stats = pd.DataFrame.from_dict(rows, orient="index")
    stats.columns = pd.MultiIndex.from_tuples(stats.columns)
    stats.index.name = "Method"
    return stats


def paper_table(traffic: str = "homogeneous") -> pd.DataFrame:
    """The paper's Table I (or II for ``"heterogeneous"``) in the layout of summary_table()."""
    return _format(paper_stats(traffic))

