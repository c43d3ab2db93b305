"""Figures of evaluation results: the per-second curves behind the paper's Figs. 3-7, and the view
a reader needs to compare methods that end within 1 % of each other.

The input of the curves is the `curves` DataFrame ``tsc_kit.evaluate(policy, series=True).series``
(several methods concatenated with ``pd.concat``). Each figure draws one line per method, the mean
over seeds at every second, and a band of +- one standard deviation over seeds, clipped at 0 (no
metric is negative). Every method has one colour and line style in every figure
(:data:`tsc_kit.reporting.methods.STYLES`); methods whose curves are identical (Max Pressure and LQF on the
kit's intersection) share one line drawn in both their colours and one legend entry that says so.
A figure has one legend. :func:`plot_differences` draws each method's paired difference to a
reference at the end of the episode, with an interval. Functions return the matplotlib Axes or
Figure, so a notebook can restyle or save them. :func:`plot_learning_curves` draws training
results' learning curves. Introduced in notebook 03.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from ..sim.metrics import METRIC_INFO, METRICS, info
from .methods import label as method_label
from .methods import style
from .tables import TABLE_METRICS, paired_difference

FIGURES = {m.name: m.figure for m in METRIC_INFO.values() if m.figure}  # column -> (the paper's figure, y label)
BAND = "line: mean over seeds; band: ±1 std, clipped at 0"


def identical_groups(means: Mapping[str, pd.Series]) -> list[list[str]]:
    """The methods grouped by identical curves (same index, equal values), in their order."""
    groups: list[list[str]] = []
    for method, curve in means.items():
        for group in groups:
            other = means[group[0]]
            if curve.index.equals(other.index) and np.allclose(curve.to_numpy(), other.to_numpy(), equal_nan=True):
                group.append(method)
                break
        else:
            groups.append([method])
    return groups


def draw_lines(ax, means: Mapping[str, pd.Series], stds: Mapping[str, pd.Series] | None = None,
               labels: Mapping[str, str] | None = None, **line_options) -> None:
    """One line per method in its fixed style, a band of +-1 std clipped at 0; identical curves once,
    dashed in the colours of all their methods, labelled "A = B (identical)"."""
    for group in identical_groups(means):
        mean = means[group[0]]
        name = " = ".join(method_label(m, labels) for m in group) + (" (identical)" if len(group) > 1 else "")
        first = {**style(group[0]), **line_options, **({"linestyle": "-"} if len(group) > 1 else {})}
        (line,) = ax.plot(mean.index, mean.to_numpy(), label=name, **first)
        for k, other in enumerate(group[1:]):  # the same line again, dashes in the other colours
            dashes = (4 * k, (4, 4 * (len(group) - 1)))
            ax.plot(mean.index, mean.to_numpy(), **{**line_options, **style(other), "linestyle": dashes})
        if stds is not None:
            std = stds[group[0]]
            ax.fill_between(mean.index, np.maximum(mean - std, 0).to_numpy(), (mean + std).to_numpy(),
                            color=line.get_color(), alpha=0.15, linewidth=0)


def metric_title(metric: str) -> str:
    """A panel's title for a metric column, one style for all: Table I's header ("Delay (s)"), else its
    name capitalized with its unit ("Phase switches", "CO2 per completed trip (g)")."""
    about = METRIC_INFO[metric]
    if about.header:
        return about.header
    name = about.label[0].upper() + about.label[1:]
    return f"{name} ({about.unit})" if about.unit else name


def readable_steps(ax) -> None:
    """Training steps on the x axis as 12,500 with at most five ticks, so that their labels never touch."""
    from matplotlib.ticker import FuncFormatter, MaxNLocator

    ax.xaxis.set_major_locator(MaxNLocator(nbins=4, integer=True, min_n_ticks=2))
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:,.0f}"))


def log_scale(ax, values, axis: str = "y", bars: bool = True) -> None:
    """A log axis for `values` (> 0; arrays of any shape, or a list of them): for bars it starts a decade
    below the smallest, so that its bar shows its height (for lines just below it), and it labels 1-2-5
    ticks in plain numbers (not only the powers of ten)."""
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    parts = values if isinstance(values, (list, tuple)) else [values]
    positive = np.concatenate([np.ravel(np.asarray(v, float)) for v in parts]) if len(parts) else np.array([])
    positive = positive[np.isfinite(positive) & (positive > 0)]
    which = ax.yaxis if axis == "y" else ax.xaxis
    (ax.set_yscale if axis == "y" else ax.set_xscale)("log")
    if len(positive):
        low = 10.0 ** np.floor(np.log10(positive.min()) - 0.5) if bars else positive.min() / 1.3
        (ax.set_ylim if axis == "y" else ax.set_xlim)(low, positive.max() * 1.5)
    which.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    which.set_major_formatter(FuncFormatter(lambda v, _: f"{v:,.0f}" if v >= 1 else f"{v:g}"))
    which.set_minor_formatter(NullFormatter())


def figure_legend(fig, axes, title: str | None = None) -> None:
    """One legend for the whole figure, outside the panels on the right."""
    handles, names = axes[0].get_legend_handles_labels()
    fig.legend(handles, names, loc="outside right upper", fontsize=8, title=title, title_fontsize=8)


def _mean_std(curves: pd.DataFrame, metric: str) -> tuple[dict, dict]:
    means, stds = {}, {}
    for method, df in curves.groupby("method", sort=False):
        by_time = df.groupby("time_s")[metric]
        means[method], stds[method] = by_time.mean(), by_time.std(ddof=1).fillna(0.0)
    return means, stds


def plot_series(curves: pd.DataFrame, metric: str = "throughput", ax=None, band: bool = True,
                labels: dict | None = None, legend: bool = True):
    """One line per method of `metric` over the episode (mean over seeds), a +-1 std band; the Axes.

    `metric` is one of :data:`FIGURES`: ``waiting_time_s`` and ``travel_time_s`` are running means
    over the vehicles so far, ``throughput`` and ``co2_g`` running totals, ``queue_length`` the
    halting vehicles on the incoming lanes in each second.
    """
    import matplotlib.pyplot as plt  # lazy: pyplot adds ~18 ms to import tsc_kit

    if metric not in FIGURES:
        raise ValueError(f"unknown metric {metric!r}; choose one of {list(FIGURES)}.")
    missing = {"method", "eval_seed", "time_s", metric} - set(curves.columns)
    if missing:
        raise ValueError(f"curves lack the columns {sorted(missing)}: pass the per-second curves "
                         "tsc_kit.evaluate(policy, series=True).series.")
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 3.5))
    means, stds = _mean_std(curves, metric)
    draw_lines(ax, means, stds if band else None, labels)
    figure, label = FIGURES[metric]
    ax.set_xlabel("simulation time (s)")
    ax.set_ylabel(label)
    ax.set_title(f"{label[0].upper()}{label[1:]} ({figure} of the paper)", fontsize=10)
    ax.grid(alpha=0.3)
    if legend:
        ax.legend(fontsize=8, title=BAND if band else None, title_fontsize=7)
    return ax


def _panels(n: int):
    """A figure of `n` panels, three a row; the panels past `n` hidden."""
    import matplotlib.pyplot as plt

    columns = min(n, 3)
    rows = -(-n // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(5 * columns + 2, 3.5 * rows), squeeze=False, layout="constrained")
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    return fig, axes


def plot_all_series(curves: pd.DataFrame, metrics: Sequence[str] | None = None, band: bool = True,
                    labels: dict | None = None):
    """The paper's Figs. 3-7 side by side, one panel per metric (default: all five), one legend; the Figure."""
    metrics = list(FIGURES) if metrics is None else list(metrics)
    fig, axes = _panels(len(metrics))
    for ax, metric in zip(axes.flat, metrics):
        plot_series(curves, metric, ax=ax, band=band, labels=labels, legend=False)
    figure_legend(fig, axes.flat, BAND if band else None)
    return fig


def paired_differences(rows: pd.DataFrame, reference: str = "max-pressure",
                       metrics: Sequence[str] | None = None, relative: bool = True) -> pd.DataFrame:
    """Each method's difference to `reference` on the same demand seeds, with its 95 % interval.

    `rows` are per-episode results (``evaluate()`` rows, a reproduction's CSV). The pairing and the
    interval are :func:`tsc_kit.reporting.tables.paired_difference`'s (a trained method averaged over its
    training seeds per demand seed; the interval counts the variation between training seeds and between the
    shared demand seeds, :mod:`tsc_kit.reporting.stats`). ``relative``: in % of
    the reference's mean. One row per (method, metric): ``mean``, ``low``, ``high`` and ``seeds``.
    """
    metrics = [m.name for m in TABLE_METRICS if m.name in rows] if metrics is None else list(metrics)
    methods = list(dict.fromkeys(rows["method"]))
    if reference not in methods:
        raise ValueError(f"reference {reference!r} is not among the methods {methods}.")
    out = []
    for method in (m for m in methods if m != reference):
        for metric in metrics:
            gap = paired_difference(rows, method, reference, metric)
            scale = 100 / rows.loc[rows["method"] == reference, metric].mean() if relative else 1.0
            out.append({"method": method, "metric": metric, "mean": gap["difference"] * scale,
                        "low": gap["low"] * scale, "high": gap["high"] * scale, "seeds": gap["demands"]})
    return pd.DataFrame(out)


def plot_differences(rows: pd.DataFrame, reference: str = "max-pressure", metrics: Sequence[str] | None = None,
                     labels: dict | None = None, relative: bool = True):
    """The view the cumulative Figs. 3-7 cannot give: each method's paired difference to `reference`
    at the end of the episode, mean and 95 % interval (:func:`paired_differences`), one panel per
    metric; an interval that crosses 0 is a difference these seeds cannot tell from none. The Figure.
    """
    import matplotlib.pyplot as plt

    diffs = paired_differences(rows, reference, metrics, relative)
    metrics = list(dict.fromkeys(diffs["metric"]))
    methods = list(dict.fromkeys(diffs["method"]))
    fig, axes = plt.subplots(1, len(metrics), figsize=(2.6 * len(metrics) + 2, 0.45 * len(methods) + 1.4),
                             sharey=True, squeeze=False, layout="constrained")
    y = np.arange(len(methods))[::-1]
    for ax, metric in zip(axes.flat, metrics):
        d = diffs[diffs["metric"] == metric].set_index("method").loc[methods]
        for k, method in enumerate(methods):
            mean, low, high = d.loc[method, ["mean", "low", "high"]]
            ax.errorbar(mean, y[k], xerr=[[mean - low], [high - mean]], fmt="o", capsize=3,
                        color=style(method).get("color"))
        ax.axvline(0, color="black", linewidth=0.8)
        ax.set_title(info(metric).header or info(metric).label, fontsize=10)
        ax.grid(alpha=0.3, axis="x")
    same = diffs.groupby("method", sort=False).apply(lambda d: bool((d[["mean", "low", "high"]] == 0).all().all()))
    names = [method_label(m, labels) + (f"\n(= {method_label(reference, labels)})" if same[m] else "") for m in methods]
    axes.flat[0].set_yticks(y, names)
    unit = f"% of {method_label(reference, labels)}'s mean" if relative else "metric's unit"
    n = int(diffs["seeds"].max())
    fig.supxlabel(f"difference to {method_label(reference, labels)} on the same {n} demand seeds ({unit}); "
                  "dot: mean, bar: 95 % interval over training seeds and demands", fontsize=9)
    return fig


def plot_learning_curves(curves: pd.DataFrame, metrics: Sequence[str] | None = None,
                         labels: dict | None = None, band: bool = True):
    """Learning curves: each metric against training steps, one line per method, one legend; the Figure.

    `curves` is a training result's ``learning_curve`` (several concatenated, or the
    ``learning_curves.csv`` of a study). The line is the mean over evaluation episodes (and training
    seeds); the band +- one standard deviation over training seeds (of each seed's mean), or over
    evaluation episodes for a method with a single training seed, clipped at 0; the legend says which.
    """
    metrics = [m.name for m in TABLE_METRICS if m.name in curves] if metrics is None else list(metrics)
    unknown = [m for m in metrics if m not in METRICS]
    if unknown:
        raise ValueError(f"unknown metrics {unknown}; choose from {list(METRICS)}.")
    fig, axes = _panels(len(metrics))
    over = set()
    for ax, metric in zip(axes.flat, metrics):
        means, stds = {}, {}
        for method, df in curves.groupby("method", sort=False):
            per_seed = df.groupby(["timesteps", "train_seed"])[metric].mean().unstack()
            if per_seed.shape[1] > 1:
                means[method], stds[method] = per_seed.mean(axis=1), per_seed.std(axis=1, ddof=1)
                over.add(f"{per_seed.shape[1]} training seeds")
            else:
                by_step = df.groupby("timesteps")[metric]
                means[method], stds[method] = by_step.mean(), by_step.std(ddof=1).fillna(0.0)
                if df["eval_seed"].nunique() > 1:
                    over.add(f"{df['eval_seed'].nunique()} evaluation episodes")
        draw_lines(ax, means, stds if band else None, labels, marker=".")
        about = METRIC_INFO[metric]
        ax.set_xlabel("training steps")
        ax.set_ylabel(f"{about.label} ({about.unit})" if about.unit else about.label)
        ax.set_title(metric_title(metric), fontsize=10)
        readable_steps(ax)
        ax.grid(alpha=0.3)
    note = "greedy policy on held-out demand; line: mean"
    if band and over:
        note += f"\nband: ±1 std over {' or '.join(sorted(over))}, clipped at 0"
    figure_legend(fig, axes.flat, note)
    return fig
