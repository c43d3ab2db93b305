"""Figures of evaluation results: the per-second curves behind the paper's Figs. 3-7.

The input is the `curves` DataFrame of ``tsc_kit.evaluate(policy, series=True)`` (several methods
concatenated with ``pd.concat``). Each figure draws one line per method, the mean over seeds at
every second, and a band of +- one standard deviation over seeds. Functions return the matplotlib
Axes or Figure, so a notebook can restyle or save them. Introduced in notebook 03.
"""

from __future__ import annotations

from collections.abc import Sequence

import pandas as pd

from .tables import label as method_label

FIGURES = {  # column of the curves -> (the paper's figure, y-axis label)
    "waiting_time_s": ("Fig. 3", "average waiting time (s)"),
    "queue_length": ("Fig. 4", "queue length (halting vehicles)"),
    "throughput": ("Fig. 5", "cumulative throughput (vehicles)"),
    "travel_time_s": ("Fig. 6", "average travel time (s)"),
    "co2_g": ("Fig. 7", "cumulative CO2 (g)"),
}


def plot_series(curves: pd.DataFrame, metric: str = "throughput", ax=None, band: bool = True,
                labels: dict | None = None):
    """One line per method of `metric` over the episode (mean over seeds), a +-1 std band; the Axes.

    `metric` is one of :data:`FIGURES`: ``waiting_time_s`` and ``travel_time_s`` are running means
    over the vehicles so far, ``throughput`` and ``co2_g`` running totals, ``queue_length`` the
    halting vehicles on the incoming lanes in each second.
    """
    import matplotlib.pyplot as plt

    if metric not in FIGURES:
        raise ValueError(f"unknown metric {metric!r}; choose one of {list(FIGURES)}.")
    missing = {"method", "eval_seed", "time_s", metric} - set(curves.columns)
    if missing:
        raise ValueError(f"curves lack the columns {sorted(missing)}: pass the second result of "
                         "tsc_kit.evaluate(policy, series=True).")
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 3.5))
    for method, df in curves.groupby("method", sort=False):
        by_time = df.groupby("time_s")[metric]
        mean, std = by_time.mean(), by_time.std(ddof=1).fillna(0.0)
        (line,) = ax.plot(mean.index, mean.to_numpy(), label=method_label(method, labels))
        if band:
            ax.fill_between(mean.index, (mean - std).to_numpy(), (mean + std).to_numpy(),
                            color=line.get_color(), alpha=0.2, linewidth=0)
    figure, label = FIGURES[metric]
    ax.set_xlabel("simulation time (s)")
    ax.set_ylabel(label)
    ax.set_title(f"{label[0].upper()}{label[1:]} ({figure} of the paper)", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return ax


def plot_all_series(curves: pd.DataFrame, metrics: Sequence[str] | None = None, band: bool = True,
                    labels: dict | None = None):
    """The paper's Figs. 3-7 side by side, one panel per metric (default: all five); the Figure."""
    import matplotlib.pyplot as plt

    metrics = list(FIGURES) if metrics is None else list(metrics)

    columns = min(len(metrics), 3)
    rows = -(-len(metrics) // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(5 * columns, 3.5 * rows), squeeze=False)
    for ax, metric in zip(axes.flat, metrics):
        plot_series(curves, metric, ax=ax, band=band, labels=labels)
    for ax in list(axes.flat)[len(metrics):]:
        ax.set_visible(False)
    fig.tight_layout()
    return fig
