"""The reproduction grid: the smoke preset on a Dask LocalCluster, joblib gives the same rows, the
output files, the table arithmetic, the CLI, and the shipped paper results re-evaluated exactly."""

import json
from pathlib import Path

import pandas as pd
import pytest

import tsc_kit
from tsc_kit.__main__ import main
from tsc_kit.reporting.tables import seed_table
from tsc_kit.studies.experiments import (
    CSV_COLUMNS,
    GRID_CONTROLLERS,
    PRESETS,
    checkpoint_path,
    choose,
    grid_methods,
    reproduce,
)

SHIPPED = Path(__file__).resolve().parent.parent / "results" / "paper"


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    """The whole smoke grid, run on the workers of a Dask LocalCluster (2 processes, 1 thread each)."""
    from dask.distributed import LocalCluster

    out = tmp_path_factory.mktemp("smoke")
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        tables = reproduce("smoke", out, scheduler=cluster.scheduler_address, progress=False)
    return out, tables


@pytest.mark.slow
def test_smoke_grid_on_dask_writes_every_output(smoke):
    out, tables = smoke
    preset = PRESETS["smoke"]
    for traffic in ("homogeneous", "heterogeneous"):
        rows = pd.read_csv(out / f"{traffic}.csv")
        assert tuple(rows.columns) == (*CSV_COLUMNS, "learned")
        assert list(dict.fromkeys(rows["method"])) == grid_methods(traffic)
        dqn = rows[rows["method"].str.startswith("dqn-")]
        assert len(dqn) == (len(grid_methods(traffic)) - 4) * len(preset.train_seeds) * len(preset.eval_seeds)
        assert set(dqn["train_seed"]) == set(preset.train_seeds)
        assert rows.loc[rows["method"].isin(GRID_CONTROLLERS), "train_seed"].isna().all()
        assert set(rows["eval_seed"]) == set(preset.eval_seeds)
        pd.testing.assert_frame_equal(rows, tables[traffic].astype({"train_seed": float}), check_dtype=False)
        assert rows.loc[rows["method"].str.startswith("dqn-"), "learned"].notna().all()
        for method in grid_methods(traffic):
            if method.startswith("dqn-"):
                for seed in preset.train_seeds:
                    assert checkpoint_path(out, traffic, method[4:], seed).is_file()
        for name in ("fig3_waiting_time_s", "fig5_throughput", "fig7_co2_g", "figs3-7", "differences",
                     "learning_curves"):
            assert (out / "figures" / f"{traffic}_{name}.png").stat().st_size > 10_000
    assert "dqn-speed" not in grid_methods("homogeneous") and "dqn-speed" in grid_methods("heterogeneous")
    text = (out / "tables.md").read_text()
    assert "## Table I: homogeneous" in text and "## Table II: heterogeneous" in text
    assert "Proposed (MBRF)" in text and "**" in text and "The paper's Table II" in text
    curves = pd.read_csv(out / "learning_curves.csv")
    assert sorted(curves["timesteps"].unique()) == [0, 200, 400, 600]
    assert len(pd.read_csv(out / "tasks.csv")) == len(PRESETS["smoke"].cells())
    assert (out / "report.md").is_file() and (out / "agents.csv").is_file()
    assert json.loads((out / "run.json").read_text())["preset"]["name"] == "smoke"
    series = pd.read_csv(out / "series_homogeneous.csv.gz")
    assert series["time_s"].max() == preset.episode_s and (series["time_s"] % 10 == 0).all()


@pytest.mark.slow
def test_local_processes_give_exactly_the_dask_rows(smoke, tmp_path):
    out, _ = smoke
    methods = ["dqn-momentum", "max-pressure"]
    local = reproduce("smoke", tmp_path, jobs=2, traffics=["heterogeneous"], methods=methods, progress=False)
    dask_rows = pd.read_csv(out / "heterogeneous.csv")  # pandas 3 reads floats back exactly
    dask_rows = dask_rows[dask_rows["method"].isin(methods)].reset_index(drop=True)
    mine = pd.read_csv(tmp_path / "heterogeneous.csv")
    pd.testing.assert_frame_equal(mine, dask_rows)
    assert list(local) == ["heterogeneous"]


def test_seed_table_is_mean_and_std_over_training_seeds_of_per_seed_means():
    rows = pd.DataFrame({
        "method": ["dqn-queue"] * 4 + ["lqf"] * 2,
        "train_seed": pd.array([0, 0, 1, 1, None, None], dtype="Int64"),
        "eval_seed": [1, 2, 1, 2, 1, 2],
        **{m: [1.0, 3.0, 5.0, 7.0, 10.0, 20.0] for m in tsc_kit.METRICS},
    })
    table = seed_table(rows)
    assert table.loc["DQN-Queue", "Queue"] == "**4.0 ± 2.8**"  # seeds' means 2 and 6
    assert table.loc["Longest Queue", "Queue"] == "15.0 ± 7.1"
    assert table.loc["Longest Queue", "Throughput"] == "**15 ± 7**"  # larger is better


def test_unknown_names_list_the_valid_ones(capsys):
    with pytest.raises(ValueError, match="unknown preset 'huge'.*smoke.*class.*paper"):
        reproduce("huge")
    with pytest.raises(ValueError, match="unknown method 'dqn-pressure'.*dqn-momentum"):
        choose(PRESETS["smoke"], methods=["dqn-pressure"])
    with pytest.raises(ValueError, match="unknown traffic"):
        choose(PRESETS["smoke"], traffics=["rush-hour"])
    with pytest.raises(SystemExit) as exit_:
        main(["reproduce", "--preset", "huge"])
    assert exit_.value.code == 2 and "invalid choice" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["reproduce", "--methods", "dqn-pressure"])
    assert "unknown method" in capsys.readouterr().err


def test_a_folder_with_a_reproduction_is_refused_unless_forced(tmp_path, capsys):
    from tsc_kit.sim.paths import SHIPPED_RESULTS

    before = {p: p.stat().st_mtime for p in SHIPPED_RESULTS.iterdir()}
    with pytest.raises(FileExistsError, match="the results the kit ships.*--force"):
        reproduce("smoke", SHIPPED_RESULTS, progress=False)
    with pytest.raises(SystemExit) as exit_:
        main(["reproduce", "--preset", "paper", "--out", str(SHIPPED_RESULTS)])
    assert exit_.value.code == 2 and "--force" in capsys.readouterr().err
    assert {p: p.stat().st_mtime for p in SHIPPED_RESULTS.iterdir()} == before  # nothing written
    (tmp_path / "run.json").write_text('{"cells_missing": []}')
    with pytest.raises(FileExistsError, match="holds a reproduction"):
        reproduce("smoke", tmp_path, progress=False)


def test_grid_has_27_dqn_runs_and_8_controller_runs():
    cells = PRESETS["paper"].cells()
    assert sum(c.train_seed is not None for c in cells) == (4 + 5) * 3
    assert sum(c.train_seed is None and c.method.name in GRID_CONTROLLERS for c in cells) == 4 * 2
    assert cells[0].train_seed is not None  # the long cells start first


@pytest.mark.skipif(not SHIPPED.is_dir(), reason="results/paper/ is not shipped yet")
def test_a_shipped_checkpoint_gives_its_committed_row_exactly():
    preset = json.loads((SHIPPED / "run.json").read_text())["preset"]
    rows = pd.read_csv(SHIPPED / "homogeneous.csv")  # pandas 3 reads floats back exactly
    row = rows[(rows["method"] == "dqn-momentum") & (rows["train_seed"] == 0)].iloc[0]
    again = tsc_kit.evaluate(checkpoint_path(SHIPPED, "homogeneous", "momentum", 0), "homogeneous",
                             seeds=[int(row["eval_seed"])], episode_s=preset["episode_s"]).rows.iloc[0]
    for metric in (m for m in tsc_kit.METRICS if m in row):  # delay_s came after the shipped run
        assert again[metric] == row[metric], metric
