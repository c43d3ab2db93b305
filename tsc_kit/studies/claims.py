"""The paper's claims, written as tests of a results table, checked on the paper's numbers and on ours.

Every sentence of the paper's Sec. V that compares methods becomes a :class:`Claim`: a traffic mix,
the paper's wording (shortened), where it is said, and a test of a stats table (the layout of
:func:`tsc_kit.summary_stats`: rows named as in the paper, columns (metric, "mean" | "std")). The
tests are small and readable: :func:`best`, :func:`worst`, :func:`beats`, :func:`less_variable`,
:func:`ratio_between` and :func:`within_spread`. Rankings are taken among the six methods of the
paper's tables (the kit's extra rows, fixed time, actuated and DQN-Speed, are not candidates), so a
claim means here what it means in the paper.

:func:`check_claims` runs every claim on the paper's own numbers (:func:`tsc_kit.reporting.paper.paper_stats`:
every claim must hold there, or it is written down wrongly) and on the rows of a reproduction: once
on the table (mean over training seeds), and once per training seed, to see how robust a verdict is.
Nothing is hard-coded: rerun the grid and the verdicts follow the new CSVs. Introduced in notebook 05.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np
import pandas as pd

from ..reporting.methods import DIFF, LQF, MBRF, MP, PAPER_METHODS, QUEUE, SPEED, WAIT, label
from ..reporting.paper import paper_stats
from ..reporting.tables import paired_difference, seed_stats
from ..sim.metrics import info


class NotRun(KeyError):
    """A claim names a method (or metric) that the results do not have."""


def _mean(stats: pd.DataFrame, method: str, metric: str, what: str = "mean") -> float:
    if method not in stats.index:
        raise NotRun(method)
    return float(stats.loc[method, (metric, what)])


def _shown(stats: pd.DataFrame, method: str, metric: str) -> float:
    """The mean as the table prints it (rankings compare printed values, as the paper's bold does)."""
    return round(_mean(stats, method, metric), info(metric).decimals)


def _fmt(metric: str, value: float) -> str:
    return f"{value:.{info(metric).decimals}f}"


def _header(metric: str) -> str:
    return info(metric).header or metric


def _better(metric: str, a: float, b: float) -> bool:
    """True if value `a` is strictly better than `b` on `metric`."""
    return a > b if info(metric).larger_better else a < b


def _list(x) -> list[str]:
    return [x] if isinstance(x, str) else list(x)


def _candidates(stats: pd.DataFrame) -> list[str]:
    """The methods a ranking is taken among: the paper's, where the stats have them."""
    return [m for m in PAPER_METHODS if m in stats.index]


@dataclass(frozen=True)
class Test:
    """A test of a stats table: ``test(stats) -> bool`` and ``test.evidence(stats) -> str``; one subclass
    per kind of test says, metric by metric, whether it holds (:meth:`holds`) and on what numbers (:meth:`shows`)."""

    metrics: tuple[str, ...]
    methods: tuple[str, ...]
    others: tuple[str, ...] = ()
    kind: ClassVar[str]
    per_seed: ClassVar[bool] = True  # False for claims about the spread over seeds: one seed has none

    def __call__(self, stats: pd.DataFrame) -> bool:
        return bool(all(self.holds(stats, metric) for metric in self.metrics))

    def evidence(self, stats: pd.DataFrame) -> str:
        """The numbers the verdict rests on, e.g. ``Throughput: Proposed (MBRF) 664; best other DQN-Diff 656``."""
        return "; ".join(self.shows(stats, metric) for metric in self.metrics)

    def holds(self, stats: pd.DataFrame, metric: str) -> bool:
        raise NotImplementedError

    def shows(self, stats: pd.DataFrame, metric: str) -> str:
        raise NotImplementedError


class Best(Test):
    """`methods[0]` has the best mean (printed) among the paper's methods; ties count."""

    kind = "best"

    def _ahead(self, metric: str, a: float, b: float) -> bool:
        """True if `a` ranks strictly before `b` (best: better)."""
        return _better(metric, a, b)

    def holds(self, stats: pd.DataFrame, metric: str) -> bool:
        method = self.methods[0]
        _mean(stats, method, metric)
        values = {m: _shown(stats, m, metric) for m in _candidates(stats)}
        mine = values.pop(method)
        return not any(self._ahead(metric, v, mine) for v in values.values())

    def shows(self, stats: pd.DataFrame, metric: str) -> str:
        method = self.methods[0]
        mine = f"{_header(metric)}: {method} {_fmt(metric, _mean(stats, method, metric))}"
        values = {m: _mean(stats, m, metric) for m in _candidates(stats) if m != method}
        if not values:  # e.g. no agent of the other methods learned
            return f"{mine}; no other method"
        pick = max if (self.kind == "best") == info(metric).larger_better else min
        other = pick(values, key=values.get)
        return f"{mine}; {self.kind} other {other} {_fmt(metric, values[other])}"


class Worst(Best):
    """`methods[0]` has the worst mean (printed) among the paper's methods; ties count."""

    kind = "worst"

    def _ahead(self, metric: str, a: float, b: float) -> bool:
        return _better(metric, b, a)


class Beats(Test):
    """Every one of `methods` has a strictly better mean (printed) than every one of `others`."""

    kind = "beats"

    def holds(self, stats: pd.DataFrame, metric: str) -> bool:
        return all(_better(metric, _shown(stats, a, metric), _shown(stats, b, metric))
                   for a in self.methods for b in self.others)

    def shows(self, stats: pd.DataFrame, metric: str) -> str:
        return f"{_header(metric)}: " + ", ".join(f"{m} {_fmt(metric, _mean(stats, m, metric))}"
                                                 for m in [*self.methods, *self.others])

    def intervals(self, rows: pd.DataFrame, labels: dict | None) -> str:
        """Paired 95 % intervals of winner - loser on the rows' evaluation demands."""
        method_of = {label(m, labels): m for m in dict.fromkeys(rows["method"])}
        parts = []
        for metric in self.metrics:
            for a in self.methods:
                for b in self.others:
                    gap = paired_difference(rows, method_of[a], method_of[b], metric)
                    shown = f"{a} - {b} {_header(metric)}: {_fmt(metric, gap['difference'])} " \
                            f"[{_fmt(metric, gap['low'])}, {_fmt(metric, gap['high'])}]"
                    parts.append(shown + (" separated" if gap["low"] > 0 or gap["high"] < 0 else ""))
        return "; ".join(parts)


class LessVariable(Test):
    """Each of `methods` has a smaller standard deviation over seeds than each of `others`."""

    kind = "less_variable"
    per_seed = False

    def holds(self, stats: pd.DataFrame, metric: str) -> bool:
        return all(_mean(stats, a, metric, "std") < _mean(stats, b, metric, "std")
                   for a in self.methods for b in self.others)

    def shows(self, stats: pd.DataFrame, metric: str) -> str:
        return f"{_header(metric)} std: " + ", ".join(f"{m} ± {_fmt(metric, _mean(stats, m, metric, 'std'))}"
                                                     for m in [*self.methods, *self.others])


@dataclass(frozen=True)
class Ratio(Test):
    """low <= mean(methods[0]) / mean(others[0]) <= high."""

    bounds: tuple[float, float] = (np.nan, np.nan)
    kind = "ratio"

    def holds(self, stats: pd.DataFrame, metric: str) -> bool:
        low, high = self.bounds
        return low <= _mean(stats, self.methods[0], metric) / _mean(stats, self.others[0], metric) <= high

    def shows(self, stats: pd.DataFrame, metric: str) -> str:
        a, b = _mean(stats, self.methods[0], metric), _mean(stats, self.others[0], metric)
        return f"{_header(metric)}: {self.methods[0]} / {self.others[0]} = {a / b:.2f}"


class WithinSpread(Test):
    """The two means differ by less than the larger of the two standard deviations."""

    kind = "within_spread"
    per_seed = False

    def holds(self, stats: pd.DataFrame, metric: str) -> bool:
        (a, *_), (b, *_) = self.methods, self.others
        spread = max(_mean(stats, a, metric, "std"), _mean(stats, b, metric, "std"))
        return abs(_mean(stats, a, metric) - _mean(stats, b, metric)) < spread

    def shows(self, stats: pd.DataFrame, metric: str) -> str:
        return f"{_header(metric)}: " + ", ".join(f"{m} {_fmt(metric, _mean(stats, m, metric))} ± "
                                                 f"{_fmt(metric, _mean(stats, m, metric, 'std'))}"
                                                 for m in [*self.methods, *self.others])


def best(metric: str, method: str) -> Test:
    """`method` has the best mean of `metric` (largest throughput, smallest otherwise); ties count."""
    return Best((metric,), (method,))


def worst(metric: str, method: str) -> Test:
    """`method` has the worst mean of `metric` among the paper's methods."""
    return Worst((metric,), (method,))


def beats(metrics: str | Sequence[str], winners: str | Sequence[str], losers: str | Sequence[str]) -> Test:
    """Every one of `winners` has a strictly better mean than every one of `losers`, on every metric."""
    return Beats(tuple(_list(metrics)), tuple(_list(winners)), tuple(_list(losers)))


def less_variable(metrics: str | Sequence[str], method: str, others: str | Sequence[str]) -> Test:
    """`method`'s standard deviation over seeds is smaller than each of `others`' (not per seed)."""
    return LessVariable(tuple(_list(metrics)), (method,), tuple(_list(others)))


def ratio_between(metric: str, method: str, other: str, low: float, high: float) -> Test:
    """low <= mean(method) / mean(other) <= high."""
    return Ratio((metric,), (method,), (other,), (float(low), float(high)))


def within_spread(metric: str, method: str, other: str) -> Test:
    """The two means differ by less than the larger of the two standard deviations (not per seed)."""
    return WithinSpread((metric,), (method,), (other,))


@dataclass(frozen=True)
class Claim:
    """One claim of the paper: its traffic mix, its wording, where it is made, and its test."""

    traffic: str  # "homogeneous" (Table I) or "heterogeneous" (Table II)
    text: str
    where: str
    test: Callable[[pd.DataFrame], bool] = field(repr=False)
    in_paper: bool = True  # False: a hypothesis the kit tests but the paper's tables cannot


CLAIMS: tuple[Claim, ...] = (
    # homogeneous traffic, Table I and Sec. V-A to V-D
    Claim("homogeneous", "DQN-Diff has the lowest waiting time", "V-A", best("waiting_time_s", DIFF)),
    Claim("homogeneous", "MBRF waits far less than DQN-Wait and the classical controllers", "V-A",
          beats("waiting_time_s", MBRF, [WAIT, MP, LQF])),
    Claim("homogeneous", "DQN-Wait builds the longest queues", "V-A", worst("queue_length", WAIT)),
    Claim("homogeneous", "MBRF has the shortest queues", "V-A", best("queue_length", MBRF)),
    Claim("homogeneous", "MBRF has the highest throughput", "V-A", best("throughput", MBRF)),
    Claim("homogeneous", "the classical controllers complete fewer vehicles than DQN-Queue, DQN-Diff and "
          "MBRF", "V-A", beats("throughput", [QUEUE, DIFF, MBRF], [MP, LQF])),
    Claim("homogeneous", "DQN-Wait has the lowest travel time", "V-B", best("travel_time_s", WAIT)),
    Claim("homogeneous", "MBRF's travel time is below DQN-Queue's and DQN-Diff's", "V-B",
          beats("travel_time_s", MBRF, [QUEUE, DIFF])),
    Claim("homogeneous", "MBRF emits the least CO2", "V-C", best("co2_g", MBRF)),
    Claim("homogeneous", "MBRF emits about half of DQN-Wait's CO2 (-49 %)", "V-C",
          ratio_between("co2_g", MBRF, WAIT, 0.4, 0.6)),
    Claim("homogeneous", "the classical controllers emit more CO2 than MBRF", "V-C",
          beats("co2_g", MBRF, [MP, LQF])),
    Claim("homogeneous", "MBRF varies less over seeds than DQN-Queue and DQN-Diff (throughput, CO2)", "V-D",
          less_variable(["throughput", "co2_g"], MBRF, [QUEUE, DIFF])),
    # heterogeneous traffic, Table II and Sec. V-E
    Claim("heterogeneous", "MBRF has the highest throughput", "V-E", best("throughput", MBRF)),
    Claim("heterogeneous", "MBRF emits the least CO2", "V-E", best("co2_g", MBRF)),
    Claim("heterogeneous", "DQN-Diff has the lowest waiting time", "Table II", best("waiting_time_s", DIFF)),
    Claim("heterogeneous", "DQN-Diff's and MBRF's queues differ by less than their spread", "V-E",
          within_spread("queue_length", DIFF, MBRF)),
    Claim("heterogeneous", "Max Pressure has the lowest travel time", "V-E", best("travel_time_s", MP)),
    Claim("heterogeneous", "Max Pressure is worse than MBRF in waiting, queue, throughput and CO2", "V-E",
          beats(["waiting_time_s", "queue_length", "throughput", "co2_g"], MBRF, MP)),
    Claim("heterogeneous", "DQN-Wait has the lowest throughput", "Table II", worst("throughput", WAIT)),
    Claim("heterogeneous", "weighting by mass lowers CO2: MBRF emits less than the mass-blind DQN-Speed",
          "III-C", beats("co2_g", MBRF, SPEED), in_paper=False),
)


def _verdict(test, stats: pd.DataFrame) -> tuple[bool | None, str]:
    try:
        return test(stats), (test.evidence(stats) if hasattr(test, "evidence") else "")
    except NotRun as missing:
        return None, f"not run: {missing.args[0]}"


def _intervals(test, rows: pd.DataFrame, labels: dict | None) -> str:
    """Paired 95 % intervals of winner - loser for a :class:`Beats` test; empty for other tests."""
    return test.intervals(rows, labels) if hasattr(test, "intervals") else ""


def check_claims(rows: Mapping[str, pd.DataFrame], claims: Sequence[Claim] = CLAIMS,
                 labels: dict | None = None) -> pd.DataFrame:
    """Every claim on the paper's numbers and on a reproduction's rows; one row per claim.

    `rows` maps a traffic mix to its per-episode rows (:func:`tsc_kit.studies.shipped.load_rows`). Columns:
    ``traffic``, ``where`` (section of the paper), ``claim``, ``paper`` (True if it holds on the
    paper's own table; None for a hypothesis the paper's tables cannot test), ``here`` (True / False
    on the reproduction's table; None if a method it needs was not run), ``seeds`` (for how many
    training seeds it holds, e.g. "2/3"; empty for claims about the spread over seeds),
    ``evidence`` (the reproduction's numbers behind the verdict) and ``interval`` (for a claim that
    one method beats another: the paired 95 % interval of their difference on the same evaluation
    demands, :func:`tsc_kit.reporting.tables.paired_difference`; "separated" when it excludes 0).
    """
    out = []
    for claim in claims:
        row = {"traffic": claim.traffic, "where": claim.where, "claim": claim.text,
               "paper": None, "here": None, "seeds": "", "evidence": "not run", "interval": ""}
        if claim.in_paper:
            row["paper"] = _verdict(claim.test, paper_stats(claim.traffic))[0]
        if claim.traffic in rows:
            mine = rows[claim.traffic]
            row["here"], row["evidence"] = _verdict(claim.test, seed_stats(mine, labels))
            if row["here"] is not None and getattr(claim.test, "per_seed", True):
                trained, seeds = mine["train_seed"].notna(), sorted(mine["train_seed"].dropna().unique())
                held = [_verdict(claim.test, seed_stats(mine[~trained | (mine["train_seed"] == s)], labels))[0]
                        for s in seeds]
                row["seeds"] = f"{sum(bool(h) for h in held)}/{len(seeds)}"
            if row["here"] is not None:
                row["interval"] = _intervals(claim.test, mine, labels)
        out.append(row)
    table = pd.DataFrame(out, columns=["traffic", "where", "claim", "paper", "here", "seeds", "evidence",
                                       "interval"])
    return table.astype({"paper": object, "here": object})
