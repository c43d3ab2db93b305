"""The demand-regime sweep: cells, resuming, the regime map, intervals; and the statistics behind them."""

import numpy as np
import pandas as pd
import pytest

import tsc_kit
from tsc_kit import regimes, shipped, tables
from tsc_kit.__main__ import main
from tsc_kit.regimes import CSV_COLUMNS, SweepPreset, sweep, sweep_cells, sweep_methods

TINY = SweepPreset("tiny", (1.0, 1.6), 40, (0,), 1, 50, "test")


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep")
    return out, sweep(TINY, out, progress=False)


def test_the_sweep_has_every_cell_of_the_issue():
    full = regimes.SWEEP_PRESETS["full"]
    cells = sweep_cells(full)
    assert {c.demand_scale for c in cells} >= {1.0, 1.3, 1.6} and len(full.train_seeds) >= 5
    methods = {(c.traffic, c.method) for c in cells}
    for reward in ("momentum", "queue", "diff-waiting", "waiting", "co2"):
        assert {("homogeneous", f"dqn-{reward}"), ("heterogeneous", f"dqn-{reward}")} <= methods
    assert ("heterogeneous", "dqn-speed") in methods and ("homogeneous", "dqn-speed") not in methods
    assert {("homogeneous", "ppo-momentum"), ("heterogeneous", "ppo-co2")} <= methods
    assert {m for _, m in methods} >= {"max-pressure", "lqf", "fixed-time", "actuated"}
    assert cells[0].train_seed is not None and cells[-1].train_seed is None  # long cells first


def test_a_tiny_sweep_writes_rows_tables_and_the_map(tiny):
    out, rows = tiny
    assert tuple(rows.columns) == CSV_COLUMNS
    assert sorted(rows["demand_scale"].unique()) == [1.0, 1.6]
    for traffic in ("homogeneous", "heterogeneous"):
        assert list(dict.fromkeys(rows[rows.traffic == traffic]["method"])) == sweep_methods(traffic)
    assert rows.loc[rows["method"] == "max-pressure", "train_seed"].isna().all()
    heavy = rows[rows.demand_scale == 1.6].groupby("method")["throughput"].mean()
    light = rows[rows.demand_scale == 1.0].groupby("method")["throughput"].mean()
    assert heavy["max-pressure"] > light["max-pressure"]  # more demand, more vehicles served
    text = (out / "tables.md").read_text()
    assert "## demand x1.6, heterogeneous traffic" in text and "Delay (s)" in text and "Backlog" in text
    table = pd.read_csv(out / "regime_map.csv")
    assert len(table) == 2 * 2 * len(regimes.MAP_METRICS) and set(table["separated"]) <= {True, False}
    assert (out / "figures" / "regime_map.png").stat().st_size > 10_000
    claims = pd.read_csv(out / "claims.csv")
    assert sorted(claims["demand_scale"].unique()) == [1.0, 1.6] and "MBRF emits the least CO2" in set(claims["claim"])
    pairs = pd.read_csv(out / "pairs.csv")
    assert {("dqn-momentum", "dqn-co2"), ("dqn-co2", "ppo-co2")} <= set(zip(pairs["a"], pairs["b"]))
    assert (pairs["low"] <= pairs["difference"]).all() and (pairs["difference"] <= pairs["high"]).all()
    assert "| x1.6 | heterogeneous | dqn-momentum - dqn-co2 | co2_per_trip_g |" in (out / "claims.md").read_text()


def test_a_rerun_runs_only_what_is_missing(tiny, capsys):
    out, rows = tiny
    missing = next((out / "cells").glob("heterogeneous_x1.6_lqf.csv"))
    missing.unlink()
    again = sweep(TINY, out)
    said = capsys.readouterr().out
    assert f"{len(sweep_cells(TINY)) - 1} done before, 1 to run" in said
    pd.testing.assert_frame_equal(again.sort_values(list(CSV_COLUMNS[:5])).reset_index(drop=True),
                                  rows.sort_values(list(CSV_COLUMNS[:5])).reset_index(drop=True))


def test_the_shipped_results_are_not_overwritten_without_force(tmp_path):
    shipped = tsc_kit.paths.PACKAGE.parent / "results" / "paper"
    with pytest.raises(ValueError, match="shipped results.*--force"):
        sweep(TINY, shipped)
    with pytest.raises(ValueError, match="unknown preset 'huge'"):
        sweep("huge", tmp_path)
    with pytest.raises(SystemExit):
        main(["sweep", "--preset", "huge"])


# ----------------------------------------------------------------------------- statistics
def test_the_interval_of_a_mean_covers_it_and_narrows_with_more_data():
    rng = np.random.default_rng(0)
    few, many = rng.normal(10, 2, 5), rng.normal(10, 2, 200)
    lo, hi = tables.interval(few)
    assert lo < few.mean() < hi
    lo2, hi2 = tables.interval(many)
    assert hi2 - lo2 < hi - lo and lo2 < 10 < hi2
    assert tables.interval([3.0]) == (3.0, 3.0) and np.isnan(tables.interval([])[0])


def test_a_paired_difference_sees_through_the_demand_variation():
    demand = np.random.default_rng(1).normal(100, 30, 10)  # the same demands for both methods
    rows = pd.DataFrame({"method": ["a"] * 10 + ["b"] * 10, "eval_seed": list(range(10)) * 2,
                         "train_seed": pd.array([None] * 20, dtype="Int64"),
                         "co2_g": np.concatenate([demand + 1.0, demand])})
    gap = tables.paired_difference(rows, "a", "b", "co2_g")
    assert gap["difference"] == pytest.approx(1.0) and gap["low"] == gap["high"] == pytest.approx(1.0)
    unpaired = (tables.interval(demand + 1.0), tables.interval(demand))
    assert unpaired[0][0] < unpaired[1][1]  # unpaired, the two intervals overlap by far
    with pytest.raises(ValueError, match="no evaluation demand"):
        tables.paired_difference(rows, "a", "c", "co2_g")


def test_the_interval_table_of_the_shipped_grid():
    table = tables.interval_table(shipped.load_rows("homogeneous"))
    cell = table.loc[tables.MBRF, "Throughput"]
    mean, low, high = (float(v) for v in cell.replace("[", "").replace("]", "").replace(",", "").split())
    assert low <= mean <= high


# ----------------------------------------------------------------------------- the shipped sweep
SHIPPED = tsc_kit.paths.SHIPPED_REGIMES


def test_the_shipped_outputs_are_made_from_the_shipped_cells(tmp_path):
    import shutil

    shutil.copytree(SHIPPED / "cells", tmp_path / "cells")
    regimes.summarize(regimes.SWEEP_PRESETS["full"], tmp_path)
    for name in ("regimes.csv", "tables.md", "claims.md", "regime_map.csv", "pairs.csv"):
        assert (tmp_path / name).read_text() == (SHIPPED / name).read_text(), name
    assert json_of(SHIPPED / "run.json")["cells_missing"] == []


def json_of(path):
    import json

    return json.loads(path.read_text())


@pytest.mark.slow
@pytest.mark.parametrize("key", ["heterogeneous_x1.6_max-pressure", "homogeneous_x1.3_dqn-momentum_seed2"])
def test_a_shipped_cell_is_regenerated_exactly(key):
    cell = next(c for c in sweep_cells(regimes.SWEEP_PRESETS["full"]) if c.key == key)
    _, rows, _ = regimes.run_cell(cell, regimes.SWEEP_PRESETS["full"])
    shipped_rows = pd.read_csv(SHIPPED / "cells" / f"{key}.csv").astype({"train_seed": "Int64"})
    pd.testing.assert_frame_equal(rows.reset_index(drop=True), shipped_rows, check_dtype=False)


def test_the_readme_quotes_the_shipped_tables_verbatim():
    generated = {line for name in ("tables.md", "claims.md") for line in (SHIPPED / name).read_text().splitlines()}
    quoted = [line for line in (SHIPPED / "README.md").read_text().splitlines()
              if line.startswith("| ") and not line.startswith(("| Method |", "| demand |"))]
    assert len(quoted) >= 20 and [line for line in quoted if line not in generated] == []
