"""Evaluate any policy over seeds: one row per episode, in the kit's one column vocabulary.

:func:`evaluate` runs one episode per seed with :func:`tsc_kit.run_episode` and returns an
:class:`Evaluation`: its ``rows`` are a tidy DataFrame, ``method``, ``traffic``, ``eval_seed`` and the
metrics (see :mod:`tsc_kit.reporting.tables` for the vocabulary and the Table I summaries); ``series`` and
``by_signal`` hold the per-second curves and each signal's metrics when asked for. The policy is
anything :func:`tsc_kit.as_policy` takes: a controller name or object, a function of the Snapshot, a
stable-baselines3 model or the path of a saved one (both act greedily). Every episode starts a
fresh environment with the episode's seed, so results depend on the seed only: ``jobs=N`` runs the
episodes in N processes (libsumo runs one simulation per process) and gives exactly the serial results.
Introduced in notebook 03.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .env import EVAL_SEEDS, NETWORK_KEYWORDS
from .env_factory import is_network, policy_env
from .episode import run_episode
from .options import OPTION_KEYWORDS, check_keywords
from .policies import Policy, as_policy
from .sim.metrics import METRICS
from .sim.simulation import check_seed

SERIES_COLUMNS = ("time_s", "queue_length", "waiting_time_s", "throughput", "travel_time_s", "co2_g")


@dataclass(frozen=True, eq=False)
class Evaluation:
    """What :func:`evaluate` returns: ``rows`` (one per episode), and when asked for, the per-second
    curves ``series`` (``series=True``) and each signal's metrics ``by_signal`` (``per_intersection=True``)."""

    rows: pd.DataFrame
    series: pd.DataFrame | None = None
    by_signal: pd.DataFrame | None = None

    def __repr__(self) -> str:  # the tables' sizes, not the tables
        tables = {k: getattr(self, k) for k in ("rows", "series", "by_signal")}
        return "Evaluation(" + ", ".join(f"{k}={'None' if t is None else f'<{len(t)} rows>'}"
                                         for k, t in tables.items()) + ")"


# ----------------------------------------------------------------------------- episodes
def _run_chunk(policy: Policy, seeds, traffic, series, env_options, per_intersection=False):
    """Episodes of several seeds in one process (a joblib task): [(metrics row, curves, by signal)]; each
    row holds the env's traffic name."""
    policy, done = policy.load(), []
    for seed in seeds:
        with policy_env(policy, traffic, seed, **env_options) as env:
            info = run_episode(env, policy, seed=seed)
            curves = env.series()[list(SERIES_COLUMNS)].assign(eval_seed=int(seed)) if series else None
            signals = env.intersection_metrics().assign(eval_seed=int(seed)) if per_intersection else None
            row = {"traffic": env.traffic, "eval_seed": int(seed), **{k: info[k] for k in METRICS}}
        done.append((row, curves, signals))
    return done


def evaluate(policy, traffic: str | dict | None = None, seeds: Sequence[int] | None = None,
             jobs: int = 1, *, series: bool = False, name: str | None = None, per_intersection: bool = False,
             **env_options) -> Evaluation:
    """Evaluate `policy` on one episode per seed; an :class:`Evaluation` whose ``rows`` hold one row per episode.

    Columns of ``rows``: ``method`` (`name`, else the policy's own name), ``traffic``, ``eval_seed`` and the
    metrics of :data:`tsc_kit.METRICS`. `seeds` default to :data:`tsc_kit.EVAL_SEEDS`, disjoint
    from the training seeds. ``jobs=N`` runs the episodes in N processes with the same results as
    ``jobs=1`` (which runs SUMO in this process, replacing any simulation you have open here).
    Other keywords (``episode_s=200``, ``net_file=...``) go to :func:`tsc_kit.make_env`.

    With ``series=True`` its ``series`` holds the per-second curves of every episode (``method``,
    ``traffic``, ``eval_seed``, ``time_s``, ``queue_length``, running mean ``waiting_time_s`` and
    ``travel_time_s``, cumulative ``throughput`` and ``co2_g``), for :func:`tsc_kit.plot_series`.
    A policy must not carry memory from one episode to the next.

    A scenario with several signals (``net="arterial3"``, or a net file or .sumocfg with more than
    one traffic light) runs as a network (:func:`tsc_kit.make_network_env`): a controller name runs
    one controller per signal, a function or model is shared by every signal; the metrics are the
    network's. ``per_intersection=True`` fills ``by_signal``, one row per (eval_seed,
    intersection) (:meth:`tsc_kit.NetworkEnv.intersection_metrics`).
    """
    check_keywords("evaluate()", env_options, ("net", *OPTION_KEYWORDS, *NETWORK_KEYWORDS),
                   {"seed": "evaluate() takes seeds=[...], one episode each"})
    pol = as_policy(policy, name)
    network = is_network(env_options)
    if pol.needs_network and not network:
        raise ValueError(f"{pol.name!r} holds one model per signal of a network; this scenario has one signal. "
                         "Pass the network (net=... or its net_file/sumocfg), or evaluate one of its models.")
    if per_intersection and not network:
        raise ValueError("per_intersection=True is for networks of signals (net=... or a net with several "
                         "traffic lights); this scenario has one signal, whose metrics are the table itself.")
    seeds = list(EVAL_SEEDS if seeds is None else seeds)
    bad = [s for s in seeds if s is None or not isinstance(s, (int, np.integer)) or isinstance(s, bool) or s < 0]
    if bad:  # every seed checked before the first episode runs
        raise ValueError(f"seeds={seeds}: {bad[0]!r} is not a seed; a seed is a whole number >= 0, one episode each.")
    seeds = [check_seed(s) for s in seeds]
    if not seeds:
        raise ValueError("seeds is empty; give at least one evaluation seed.")
    if len(set(seeds)) != len(seeds):
        raise ValueError(f"seeds {seeds} repeat a seed: each seed is one (deterministic) episode.")
    jobs = (os.cpu_count() or 1) if jobs == -1 else int(jobs)
    if jobs < 1:
        raise ValueError(f"jobs={jobs}: use a positive number of processes (or -1 for every core).")
    jobs = min(jobs, len(seeds))
    if jobs == 1:
        episodes = _run_chunk(pol, seeds, traffic, series, env_options, per_intersection)
    else:
        episodes = _run_parallel(pol, seeds, traffic, series, env_options, jobs, per_intersection)

    label = {"method": pol.name, "traffic": episodes[0][0]["traffic"]}
    rows = pd.DataFrame([{"method": pol.name, **row} for row, _, _ in episodes])
    curves = signals = None
    if series:
        curves = pd.concat([c for _, c, _ in episodes], ignore_index=True).assign(**label)
        curves = curves[["method", "traffic", "eval_seed", *SERIES_COLUMNS]]
    if per_intersection:
        signals = pd.concat([s for _, _, s in episodes], ignore_index=True).assign(**label)
        signals = signals[["method", "traffic", "eval_seed", *signals.columns[:-3]]]
    return Evaluation(rows, curves, signals)


def _run_parallel(pol: Policy, seeds, traffic, series, env_options, jobs, per_intersection=False):
    from joblib import Parallel, delayed  # lazy: joblib adds ~0.1 s to import tsc_kit

    chunks = [seeds[k::jobs] for k in range(jobs)]
    with tempfile.TemporaryDirectory(prefix="tsc_kit_eval_") as tmp:
        pol = pol.portable(tmp)  # what the workers rebuild it from
        done = Parallel(n_jobs=jobs, backend="loky")(
            delayed(_run_chunk)(pol, chunk, traffic, series, env_options, per_intersection) for chunk in chunks)
    by_seed = {row["eval_seed"]: (row, curves, signals) for part in done for row, curves, signals in part}
    return [by_seed[s] for s in seeds]
