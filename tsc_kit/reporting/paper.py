"""The paper's own numbers: its Tables I (homogeneous) and II (heterogeneous), to set beside the kit's."""

from __future__ import annotations

import pandas as pd

from ..sim.metrics import PAPER_METRICS
from .methods import DIFF, LQF, MBRF, MP, QUEUE, WAIT
from .tables import format_stats

PAPER = {  # Tables I (homogeneous) and II (heterogeneous): row -> (mean, std) per PAPER_METRICS
    "homogeneous": {
        WAIT: [(320.1, 0.2), (79.8, 0.0), (381, 1), (22.6, 0.2), (28362.1, 78.7)],
        QUEUE: [(9.3, 3.6), (13.6, 2.1), (654, 5), (49.5, 3.7), (16818.4, 1040.4)],
        DIFF: [(4.4, 0.5), (13.6, 2.5), (656, 9), (47.8, 5.1), (16219.6, 1776.7)],
        MBRF: [(16.7, 11.0), (13.0, 2.6), (664, 4), (41.9, 1.2), (14337.1, 673.5)],
        MP: [(323.6, 77.5), (58.1, 10.9), (348, 201), (26.5, 2.0), (22437.0, 406.5)],
        LQF: [(314.1, 95.5), (64.4, 5.7), (323, 196), (35.7, 7.8), (24486.5, 1611.7)],
    },
    "heterogeneous": {
        WAIT: [(296.2, 4.4), (57.8, 2.3), (231, 3), (62.3, 3.3), (20571.3, 722.9)],
        QUEUE: [(16.1, 11.7), (22.1, 13.8), (429, 60), (65.0, 15.4), (15257.9, 6722.6)],
        DIFF: [(10.5, 13.1), (15.1, 12.7), (455, 61), (53.9, 13.8), (12808.6, 6742.3)],
        MBRF: [(11.8, 7.0), (15.2, 10.1), (519, 108), (49.6, 8.6), (12545.0, 5310.9)],
        MP: [(298.4, 100.1), (52.3, 6.7), (348, 193), (36.6, 9.0), (22052.7, 2345.2)],
        LQF: [(275.7, 102.7), (57.2, 5.1), (356, 188), (44.3, 6.9), (23632.1, 2767.4)],
    },
}


def paper_stats(traffic: str = "homogeneous") -> pd.DataFrame:
    """The paper's numbers (Table I homogeneous, Table II heterogeneous) as summary_stats() lays them out."""
    if traffic not in PAPER:
        raise ValueError(f"the paper reports traffic {sorted(PAPER)}, not {traffic!r}.")
    rows = {}
    for method, values in PAPER[traffic].items():
        row = {("episodes", ""): 3}
        for column, (mean, std) in zip(PAPER_METRICS, values):
            row[(column, "mean")], row[(column, "std")] = mean, std
        rows[method] = row
    stats = pd.DataFrame.from_dict(rows, orient="index")
    stats.columns = pd.MultiIndex.from_tuples(stats.columns)
    stats.index.name = "Method"
    return stats


def paper_table(traffic: str = "homogeneous") -> pd.DataFrame:
    """The paper's Table I (or II for ``"heterogeneous"``) in the layout of summary_table()."""
    return format_stats(paper_stats(traffic))
