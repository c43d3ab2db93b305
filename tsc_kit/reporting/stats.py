"""Confidence intervals that count the training seed as the experimental unit.

Results are rows, one per evaluation episode: ``method``, ``train_seed`` (an integer for a trained
agent, <NA> for a classical controller, which is not trained), ``eval_seed`` (the evaluation
demand, the same for every method: comparisons are paired on it) and metric columns.

A trained method's number varies for two reasons: which training seeds it had, and which demands
it was evaluated on. An interval over the demands alone ignores the first and is far too narrow
when there are 3 or 5 seeds. Here:

* :func:`mean_interval`: one method's mean with its 95 % interval;
* :func:`difference_interval`: method a minus method b on the demands both have, its interval and
  whether it excludes 0 ("separated");
* both use a random-effects standard error (a seed and a demand component) with a t quantile,
  which keeps its coverage at these small sample sizes;
* :func:`two_stage_bootstrap`: a cross-check of the difference, resampling training seeds and
  demands.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import stats

CONFIDENCE = 0.95


def _table(rows: pd.DataFrame, method: str, metric: str) -> pd.DataFrame:
    """`method`'s `metric` as a train_seed x eval_seed table (repeated episodes averaged).

    A controller (train_seed <NA>) gives a single row, like a method trained on one seed.
    """
    mine = rows[rows["method"] == method].dropna(subset=[metric])
    if mine.empty:
        present = sorted(rows["method"].dropna().unique())
        raise ValueError(f"no {metric!r} rows for method {method!r}; methods present: {present}")
    seed = mine["train_seed"].astype("Int64").fillna(-1).rename("train_seed")  # -1: not trained
    return mine.groupby([seed, mine["eval_seed"]])[metric].mean().unstack("eval_seed")


def _seeds(table: pd.DataFrame) -> int:
    """Number of training seeds in a _table() (0 for a controller)."""
    return int((table.index >= 0).sum())


def _shared(rows: pd.DataFrame, a: str, b: str, metric: str) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The _table()s of `a` and `b`, restricted to the eval_seeds both have (same order)."""
    table_a, table_b = _table(rows, a, metric), _table(rows, b, metric)
    shared = table_a.columns.intersection(table_b.columns)
    if shared.empty:
        raise ValueError(f"{a!r} and {b!r} share no evaluation demand (eval_seed)")
    # keep the seeds that have at least one of the shared demands
    return table_a[shared].dropna(how="all"), table_b[shared].dropna(how="all")


def _random_effects(tables: list[np.ndarray], signs: list[float]) -> tuple[float, float, float]:
    """Estimate, low, high of sum(sign * mean of table), each table seeds x demands on the same demands.

    Variance components of the estimate:
    * demands: the per-demand values of the estimate (each table averaged over its seeds), var / D;
    * seeds, for each table with 2 or more seeds: its per-seed means over the demands, var / S.
    The seed-by-demand noise enters both components, so the interval errs on the wide side. A
    single training seed cannot show its seed variation: it counts as a controller, demands only,
    which understates the uncertainty. The degrees of freedom are Welch-Satterthwaite's. Missing
    cells (a seed without some demand) are skipped; every demand weighs the same in the estimate.
    """
    per_demand = sum(sign * np.nanmean(table, axis=0) for table, sign in zip(tables, signs))
    estimate = float(np.mean(per_demand))
    components = []  # (variance, degrees of freedom)
    if len(per_demand) > 1:
        components.append((np.var(per_demand, ddof=1) / len(per_demand), len(per_demand) - 1))
    for table in tables:
        if len(table) > 1:
            components.append((np.var(np.nanmean(table, axis=1), ddof=1) / len(table), len(table) - 1))
    if not components:  # a single value: no variation to measure
        return estimate, np.nan, np.nan
    variance = sum(c for c, _ in components)
    se = float(np.sqrt(variance))
    tiny = 1e-12 * max(1.0, max(np.nanmax(np.abs(table)) for table in tables))  # rounding error
    if se <= tiny:  # identical values: nothing varies (and an estimate within rounding of 0 is 0)
        estimate = 0.0 if abs(estimate) <= tiny else estimate
        return estimate, estimate, estimate
    df = variance**2 / sum(c**2 / d for c, d in components)
    half = float(stats.t.ppf(0.5 + CONFIDENCE / 2, df)) * se
    return estimate, estimate - half, estimate + half


def mean_interval(rows: pd.DataFrame, method: str, metric: str) -> dict:
    """`method`'s mean `metric` over its training seeds and demands, with its 95 % interval.

    The interval is for the method's mean over all training seeds and demands it could have had
    (both random). Keys: mean, low, high, seeds (0 for a controller), demands.
    """
    table = _table(rows, method, metric)
    mean, low, high = _random_effects([table.to_numpy(float)], [1.0])
    return {"mean": mean, "low": low, "high": high, "seeds": _seeds(table), "demands": table.shape[1]}


def difference_interval(rows: pd.DataFrame, a: str, b: str, metric: str) -> dict:
    """Mean of `a` minus mean of `b` on `metric`, on the demands both have, with its 95 % interval.

    Paired on eval_seed: each demand's difference is a's mean over its seeds minus b's. Keys:
    difference, low, high, seeds_a, seeds_b, demands (shared), separated (the interval excludes 0).
    """
    table_a, table_b = _shared(rows, a, b, metric)
    difference, low, high = _random_effects([table_a.to_numpy(float), table_b.to_numpy(float)], [1.0, -1.0])
    return {"difference": difference, "low": low, "high": high, "seeds_a": _seeds(table_a),
            "seeds_b": _seeds(table_b), "demands": table_a.shape[1], "separated": bool(low > 0 or high < 0)}


def two_stage_bootstrap(rows: pd.DataFrame, a: str, b: str, metric: str, n_resamples: int = 2000,
                        seed: int = 0) -> tuple[float, float]:
    """95 % percentile bootstrap interval of mean(a) - mean(b) on the shared demands.

    Each resample draws the shared demands with replacement, the same draw for a and b (paired),
    and, independently for each method, its training seeds with replacement (a controller's one
    row is always drawn). A cross-check of :func:`difference_interval`; with 3-5 seeds a
    percentile bootstrap is somewhat narrow, so it is not the interval the kit reports.
    """
    rng = np.random.default_rng(seed)
    table_a, table_b = (table.to_numpy(float) for table in _shared(rows, a, b, metric))
    demands = rng.integers(table_a.shape[1], size=(n_resamples, table_a.shape[1]))

    def resampled_means(table: np.ndarray) -> np.ndarray:
        seeds = rng.integers(len(table), size=(n_resamples, len(table)))
        cells = table[seeds[:, :, None], demands[:, None, :]]  # resample x seed x demand
        return np.nanmean(cells, axis=(1, 2))

    differences = resampled_means(table_a) - resampled_means(table_b)
    tail = 100 * (1 - CONFIDENCE) / 2
    low, high = np.percentile(differences, [tail, 100 - tail])
    return float(low), float(high)
