"""Verdicts come from code: the sentences of the reports, their rules, and the shipped reports and
READMEs regenerated from the shipped CSVs."""

import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from tsc_kit.reporting import stats
from tsc_kit.sim.metrics import METRICS
from tsc_kit.studies import report

ROOT = Path(__file__).resolve().parent.parent
STUDIES = {  # every shipped study folder, written by the engine
    "paper": ROOT / "results" / "paper",
    "regimes": ROOT / "results" / "regimes",
    "collapse": ROOT / "results" / "collapse",
    "arterial3": ROOT / "results" / "networks" / "arterial3",
    "grid2x2": ROOT / "results" / "networks" / "grid2x2",
    "resco": ROOT / "results" / "resco",
    "resco_recipe": ROOT / "results" / "resco_recipe",
}
SHIPPED = {k: v for k, v in STUDIES.items() if (v / "agents.csv").is_file()}
# seconds of intervals and bootstraps each: CI regenerates them, the inner loop not
LARGE = ("paper", "regimes", "resco", "resco_recipe")
INNER_LOOP = ("collapse", "arterial3")  # a crossing, a network: the regenerated reports of the inner loop


def studies(names, fast=INNER_LOOP):
    """`names` as parameters, those not in `fast` marked slow."""
    return [n if n in fast else pytest.param(n, marks=pytest.mark.slow) for n in sorted(names)]


def rows_of(values: dict, backlog: dict | None = None) -> pd.DataFrame:
    """Rows of methods -> {train_seed: [value per demand]} (train_seed None: a controller)."""
    out = []
    for method, seeds in values.items():
        for seed, per_demand in seeds.items():
            for demand, v in enumerate(per_demand):
                out.append({"method": method, "train_seed": seed, "eval_seed": demand, "learned": True,
                            "delay_s": v, "co2_g": v, "throughput": 100.0,
                            "backlog": (backlog or {}).get(method, 0.0)})
    frame = pd.DataFrame(out).astype({"train_seed": "Int64", "learned": "boolean"})
    frame.loc[frame["train_seed"].isna(), "learned"] = pd.NA
    return frame


def test_a_separated_difference_names_the_winner_in_the_metrics_direction():
    rows = rows_of({"a": {0: [10, 11, 12], 1: [10.5, 11.5, 12.5], 2: [10.2, 11.1, 12.3]},
                    "b": {None: [20, 21, 22]}})
    p = report.compare(rows, "a", "b", "delay_s")
    assert p["separated"] and p["difference"] < 0
    assert report.verdict(p).startswith("a has lower delay than b, separated: a - b = -")
    p = report.compare(rows.assign(throughput=rows["delay_s"]), "a", "b", "throughput")
    assert report.verdict(p).startswith("b has higher throughput than a, separated")


def test_no_winner_on_co2_under_a_backlog_and_none_within_noise():
    rows = rows_of({"a": {0: [10, 11, 12], 1: [10.5, 11.5, 12.5]}, "b": {None: [20, 21, 22]}}, {"a": 30.0})
    p = report.compare(rows, "a", "b", "co2_g")
    assert p["separated"] and "no like-for-like comparison, no winner" in report.verdict(p)
    assert "a left more vehicles outside (a 30.0, b 0.0" in report.verdict(p)
    fair = report.compare(rows_of({"a": {0: [10, 11, 12], 1: [10.5, 11.5, 12.5]}, "b": {None: [20, 21, 22]}},
                                  {"b": 30.0}), "a", "b", "co2_g")
    assert report.verdict(fair).startswith("a has lower CO2 than b, separated, and left fewer vehicles outside")
    assert "has lower delay" in report.verdict(report.compare(rows, "a", "b", "delay_s"))  # delay counts them
    noisy = rows_of({"a": {0: [10, 30, 12], 1: [25, 11, 12.5]}, "b": {None: [20, 12, 22]}})
    assert "cannot be told apart" in report.verdict(report.compare(noisy, "a", "b", "delay_s"))


def test_an_agent_beats_a_controller_on_the_same_demands_only():
    # the fixed program also ran on a 4th, hard demand (100 s) that the agents never met: it must not count
    rows = rows_of({"a": {0: [10, 10, 10], 1: [25, 25, 25]}, "fixed-time": {None: [20, 20, 20, 100]},
                    "actuated": {None: [15, 15, 15, 15]}})
    assert report.beats(rows, "a", "fixed-time", "delay_s").tolist() == [True, False]
    assert report.controllers_of(rows) == ("fixed-time", "actuated")  # the own program, the best (15 < 40)
    throughput = rows.assign(throughput=rows["delay_s"])  # larger is better: the order turns round
    assert report.beats(throughput, "a", "fixed-time", "throughput").tolist() == [False, True]


def test_agents_that_did_not_learn_stay_out_of_tables_and_comparisons():
    rows = rows_of({"a": {0: [10, 11, 12], 1: [50, 51, 52]}, "b": {None: [20, 21, 22]}})
    rows.loc[rows["train_seed"] == 1, "learned"] = False
    p = report.compare(rows, "a", "b", "delay_s")
    assert p["seeds_a"] == 1 and p["agents_a"] == 2 and p["difference"] == pytest.approx(-10)
    rows["learned"] = rows["learned"].where(rows["train_seed"].isna(), False)
    assert "no agent of a learned" in report.verdict(report.compare(rows, "a", "b", "delay_s"))


# ----------------------------------------------------------------------------- the shipped studies
@pytest.mark.parametrize("name", studies(SHIPPED))
def test_a_shipped_report_is_regenerated_from_its_csvs(name, tmp_path):
    folder = SHIPPED[name]
    study, _, _ = report.load(folder)
    for file in ("run.json", "agents.csv", f"{study.name}.csv"):
        shutil.copy(folder / file, tmp_path / file)
    assert report.write_report(tmp_path, figures=False).read_text() == (folder / "report.md").read_text()
    for file in ("pairs.csv", "claims.csv"):
        if (folder / file).is_file():
            pd.testing.assert_frame_equal(pd.read_csv(tmp_path / file), pd.read_csv(folder / file))


@pytest.mark.parametrize("name", sorted(SHIPPED))
def test_every_separated_pair_stays_separated_under_a_two_stage_bootstrap(name):
    pairs = pd.read_csv(SHIPPED[name] / "pairs.csv") if (SHIPPED[name] / "pairs.csv").is_file() else None
    if pairs is None:
        pytest.skip("no pairs declared")
    told = pairs[pairs["separated"]]
    excludes = (told["bootstrap_low"] > 0) | (told["bootstrap_high"] < 0)
    assert excludes.all(), told.loc[~excludes, ["a", "b", "metric", "low", "high", "bootstrap_low", "bootstrap_high"]]
    assert ((told["low"] > 0) | (told["high"] < 0)).all()


@pytest.mark.parametrize("name", studies(SHIPPED, fast=[n for n in SHIPPED if n not in LARGE]))
def test_no_agent_that_plays_a_constant_or_its_start_is_marked_learned(name):
    """Independently of tsc_kit.studies.engine.learned: match every agent's rows against the checks by merging."""
    folder = SHIPPED[name]
    study, rows, agents = report.load(folder)
    checks = pd.read_csv(folder / "checks.csv", dtype={"net": str}).astype({"train_seed": "Int64"})
    keys = ["net", "traffic", "demand_scale"]
    metrics = [m for m in METRICS if m in rows]
    for a in agents.itertuples():
        mine = rows[(rows["method"] == a.method) & (rows["train_seed"] == a.train_seed) & (rows["net"] == a.net)
                    & (rows["traffic"] == a.traffic) & np.isclose(rows["demand_scale"], a.demand_scale)]
        where = checks[(checks[keys[0]] == a.net) & (checks["traffic"] == a.traffic)
                       & np.isclose(checks["demand_scale"], a.demand_scale)]
        others = [g for n, g in where.groupby("method") if n.startswith("constant-")]
        others += [where[(where["method"] == f"untrained {a.method}") & (where["train_seed"] == a.train_seed)]]
        same = any(len(g) == len(mine) and np.allclose(
            g.sort_values("eval_seed")[metrics].to_numpy(float), mine.sort_values("eval_seed")[metrics].to_numpy(float))
            for g in others if len(g))
        assert not (same and a.learned), f"{name}: {a.method} seed {a.train_seed} plays a constant but is 'learned'"
        assert rows.loc[mine.index, "learned"].eq(a.learned).all()


@pytest.mark.parametrize("name", [n for n in ("collapse",) if n in SHIPPED])
def test_a_small_study_s_findings_in_the_results_readme_are_regenerated(name):
    """The inner loop's part of the next test: the findings of a small study are in the README's block."""
    readme = (ROOT / "results" / "README.md").read_text()
    block = readme.split(report.BEGIN, 1)[1].split(report.END, 1)[0]
    title = next(t for t, sub in report.SHIPPED_STUDIES.items() if ROOT / "results" / sub == SHIPPED[name])
    assert "\n".join(report.findings(SHIPPED[name], title)) in block


@pytest.mark.slow  # every study's intervals again (the large ones: seconds); the inner loop: the test above
def test_the_results_readme_findings_are_regenerated(tmp_path):
    readme = ROOT / "results" / "README.md"
    if report.BEGIN not in readme.read_text():
        pytest.fail("results/README.md has no findings block")
    copy = tmp_path / "README.md"
    shutil.copy(readme, copy)
    folders = {title: ROOT / "results" / sub for title, sub in report.SHIPPED_STUDIES.items()}
    assert report.update_readme(copy, folders) == readme.read_text()


def test_the_interval_a_report_prints_is_the_stats_module_s():
    rows = rows_of({"a": {0: [10, 11, 12], 1: [10.5, 11.5, 12.5]}, "b": {None: [20, 21, 22]}})
    ci = stats.difference_interval(rows, "a", "b", "delay_s")
    p = report.compare(rows, "a", "b", "delay_s")
    assert (p["low"], p["high"]) == (ci["low"], ci["high"])


def test_an_interval_of_a_metric_that_is_never_negative_stays_at_or_above_0():
    """A backlog of 6.2 [-11.0, 23.4] reads as a negative backlog: the table clips the low end at 0."""
    study, rows, agents = report.load(STUDIES["collapse"])
    table = report.scenario_table(study, rows, agents)
    assert not table.apply(lambda c: c.str.contains(r"\[-")).any().any(), table
