"""The paper's tables made from the kit's rows: summaries, intervals, markdown.

Every table of the kit (evaluate(), the reproduction CSVs, learning curves, the lessons) uses the
same columns: ``method`` (``"max-pressure"``, ``"dqn-momentum"``...), ``traffic``, ``train_seed``
(empty for controllers, which are not trained), ``eval_seed`` and the metrics of
:data:`tsc_kit.METRICS` (what the kit knows of each: :data:`tsc_kit.sim.metrics.METRIC_INFO`).
The methods' row names and colours are :mod:`tsc_kit.reporting.methods` (``LABELS``, ``STYLES``);
the paper's own numbers are :mod:`tsc_kit.reporting.paper`.

* :func:`summary_stats` / :func:`summary_table`: Table I's layout, mean +- std over episodes;
* :func:`seed_means`, :func:`seed_stats` / :func:`seed_table`: the paper's averaging, mean +- std
  over training seeds of each seed's mean over its evaluation episodes;
* :func:`paired_difference` and :func:`interval_table`: the seed-aware intervals of :mod:`tsc_kit.reporting.stats`
  (training seeds and demands both vary) of a difference between two methods and of Tables I/II;
* :func:`markdown_table`: any of them as markdown. Introduced in notebook 03.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import pandas as pd

from ..sim.metrics import METRIC_INFO, METRICS
from .methods import label
from .stats import difference_interval, mean_interval

TABLE_METRICS = tuple(m for m in METRIC_INFO.values() if m.header)  # the columns of Tables I/II, in order
TABLE_COLUMNS = tuple((m.name, m.header, m.decimals, m.larger_better) for m in TABLE_METRICS)  # for the lessons
# ----------------------------------------------------------------------------- summaries
def _as_rows(results) -> pd.DataFrame:
    if isinstance(results, Mapping):
        return pd.concat([df.assign(method=name) for name, df in results.items()], ignore_index=True)
    if isinstance(results, pd.DataFrame):
        return results
    return pd.concat(list(results), ignore_index=True)


def summary_stats(results, labels: Mapping[str, str] | None = None, extra: Sequence[str] = ()) -> pd.DataFrame:
    """Mean and std (over rows, ddof=1) of each Table I metric (and of the metrics `extra`, e.g.
    ``("backlog",)``), one row per method.

    `results`: evaluate() rows of one or more methods (a DataFrame with a ``method`` column, a list
    of them, or a dict name -> DataFrame). Columns are (metric, "mean" | "std") plus ("episodes", "").
    Rows keep the order in which methods first appear, named by :func:`label`.
    """
    df = _as_rows(results)
    order = list(dict.fromkeys(df["method"]))
    metrics = [m.name for m in TABLE_METRICS if m.name in df] + [m for m in extra if m in df]
    grouped = df.groupby("method", sort=False)[metrics]
    stats = pd.concat({"mean": grouped.mean(), "std": grouped.std(ddof=1)}, axis=1)
    stats = stats.swaplevel(axis=1)[[(m, s) for m in metrics for s in ("mean", "std")]]
    stats[("episodes", "")] = df.groupby("method", sort=False).size()
    stats = stats.loc[order]
    stats.index = pd.Index([label(m, labels) for m in order], name="Method")
    return stats


def format_stats(stats: pd.DataFrame, bold: bool = True) -> pd.DataFrame:
    """Stats as the paper prints them: "mean ± std" cells, the best of each column in ``**`` bold
    (markdown's; ``bold=False`` for plain text)."""
    table = pd.DataFrame(index=stats.index)
    for metric in METRIC_INFO.values():  # Table I's columns first, then any other metric the stats hold
        if (metric.name, "mean") not in stats:
            continue
        mean, std, decimals = stats[(metric.name, "mean")], stats[(metric.name, "std")], metric.decimals
        shown = mean.round(decimals)
        best = shown.max() if metric.larger_better else shown.min()
        cells = []
        for m, s, r in zip(mean, std, shown):
            text = f"{m:.{decimals}f}" if pd.isna(s) else f"{m:.{decimals}f} ± {s:.{decimals}f}"
            cells.append(f"**{text}**" if bold and r == best and len(mean) > 1 else text)
        table[metric.header or metric.label[0].upper() + metric.label[1:]] = cells
    return table


def summary_table(results, labels: Mapping[str, str] | None = None, bold: bool = True,
                  extra: Sequence[str] = ()) -> pd.DataFrame:
    """The paper's Table I layout: Method | Waiting (s) | Queue | Throughput | Travel (s) | CO2 (g).

    Each cell is "mean ± std" over the rows (the mean alone for a single row); the best value of
    each column (largest throughput, smallest of the others) is wrapped in ``**``, markdown's bold,
    as the paper prints it (``bold=False``: plain text). `labels` renames methods, e.g.
    ``{"dqn-momentum": "MBRF"}``; `extra` adds metrics after Table I's, e.g. ``("backlog",)``.
    """
    return format_stats(summary_stats(results, labels, extra), bold)


def seed_means(rows: pd.DataFrame) -> pd.DataFrame:
    """One row per (DQN method, training seed): its mean over the evaluation episodes.

    Controllers have no training seed: their rows stay one per evaluation episode. The result is
    what Tables I/II average over.
    """
    trained = rows["train_seed"].notna()
    metrics = [m for m in METRICS if m in rows]
    per_seed = rows[trained].groupby(["method", "train_seed"], sort=False)[metrics].mean().reset_index()
    return pd.concat([per_seed, rows[~trained]], ignore_index=True)


def seed_stats(rows: pd.DataFrame, labels: Mapping[str, str] | None = None) -> pd.DataFrame:
    """Tables I/II unformatted: mean and std over training seeds of each seed's mean over its
    evaluation episodes (the paper: "averaged across three random seeds"); controllers, which are
    not trained, over their evaluation episodes. `rows`: one traffic's rows of a reproduction."""
    return summary_stats(seed_means(rows), labels)


def seed_table(rows: pd.DataFrame, labels: Mapping[str, str] | None = None) -> pd.DataFrame:
    """Tables I/II as the paper prints them: :func:`seed_stats`, formatted."""
    return format_stats(seed_stats(rows, labels))


# ----------------------------------------------------------------------------- intervals
def paired_difference(rows: pd.DataFrame, a: str, b: str, metric: str) -> dict:
    """Mean of `a` minus mean of `b` on `metric`, paired on the evaluation demands, with its 95 % interval.

    The interval counts the training seed as the unit: it includes the variation between training
    seeds and between demands (:func:`tsc_kit.reporting.stats.difference_interval`). Keys: difference, low,
    high, demands, seeds_a, seeds_b, separated (the interval excludes 0).
    """
    present = set(rows["method"])
    if a not in present or b not in present:
        raise ValueError(f"no evaluation demand has both {a!r} and {b!r} (methods here: {sorted(present)}).")
    return difference_interval(rows, a, b, metric)


def interval_table(rows: pd.DataFrame, labels: Mapping[str, str] | None = None) -> pd.DataFrame:
    """Tables I/II with 95 % intervals: "mean [low, high]" over training seeds and demands
    (:func:`tsc_kit.reporting.stats.mean_interval`; controllers: over the demands)."""
    methods = list(dict.fromkeys(rows["method"]))
    table = pd.DataFrame(index=pd.Index([label(m, labels) for m in methods], name="Method"))
    for metric in TABLE_METRICS:
        if metric.name not in rows:
            continue
        cells, d = [], metric.decimals
        for m in methods:
            ci = mean_interval(rows, m, metric.name)
            cells.append(f"{ci['mean']:.{d}f} [{ci['low']:.{d}f}, {ci['high']:.{d}f}]")
        table[metric.header or metric.label[0].upper() + metric.label[1:]] = cells
    return table


def markdown_table(table: pd.DataFrame) -> str:
    """A summary_table() (or any DataFrame of strings) as a markdown table."""
    header = [table.index.name or "", *map(str, table.columns)]
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(["---"] + [":---:"] * len(table.columns)) + "|"]
    for name, row in table.iterrows():
        lines.append("| " + " | ".join([str(name), *map(str, row)]) + " |")
    return "\n".join(lines)
