"""tsc_kit.studies.shipped: the reproduction folder is found from the package, or from $TSC_KIT_RESULTS."""

import json

import pandas as pd
import pytest

import tsc_kit
from tsc_kit.reporting.tables import format_stats, seed_stats, seed_table
from tsc_kit.sim.paths import PACKAGE
from tsc_kit.studies import shipped
from tsc_kit.studies.experiments import CSV_COLUMNS


@pytest.fixture()
def fake(tmp_path):
    """A tiny reproduction folder with every file the loaders read."""
    metrics = {m: [1.0, 3.0, 5.0, 7.0, 10.0, 20.0] for m in tsc_kit.METRICS}
    rows = pd.DataFrame({"method": ["dqn-queue"] * 4 + ["lqf"] * 2, "train_seed": [0, 0, 1, 1, None, None],
                         "eval_seed": [1, 2, 1, 2, 1, 2], **metrics})[list(CSV_COLUMNS)]
    rows.to_csv(tmp_path / "homogeneous.csv", index=False)
    curves = pd.DataFrame({"traffic": ["homogeneous", "heterogeneous"], "method": ["dqn-queue"] * 2,
                           "train_seed": [0, 0], "timesteps": [0, 0], "eval_seed": [1, 1],
                           **{m: [1.0, 2.0] for m in tsc_kit.METRICS}})
    curves.to_csv(tmp_path / "learning_curves.csv", index=False)
    pd.DataFrame({"method": ["lqf"], "train_seed": [None], "eval_seed": [1], "time_s": [10], "throughput": [3]}
                 ).to_csv(tmp_path / "series_homogeneous.csv.gz", index=False)
    (tmp_path / "run.json").write_text(json.dumps({"preset": {"name": "tiny"}}))
    model = tmp_path / "checkpoints" / "homogeneous" / "dqn-queue_seed0.zip"
    model.parent.mkdir(parents=True)
    model.write_bytes(b"")
    return tmp_path


def test_default_is_the_repository_folder_not_the_working_directory(monkeypatch, tmp_path):
    monkeypatch.delenv(shipped.ENV_VAR, raising=False)
    monkeypatch.chdir(tmp_path)
    assert shipped.results_dir(check=False) == (PACKAGE.parent / "results" / "paper").resolve()
    assert (PACKAGE.parent / "tsc_kit" / "studies" / "shipped.py").is_file()


def test_environment_variable_and_argument_override(monkeypatch, fake, tmp_path):
    monkeypatch.setenv(shipped.ENV_VAR, str(fake))
    assert shipped.results_dir() == fake.resolve()
    assert shipped.run_info()["preset"]["name"] == "tiny"
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(FileNotFoundError, match="reproduce --preset smoke"):
        shipped.results_dir(empty)


def test_loaders(fake):
    rows = shipped.load_rows("homogeneous", fake)
    assert str(rows["train_seed"].dtype) == "Int64" and rows["train_seed"].isna().sum() == 2
    with pytest.raises(FileNotFoundError, match="did not run 'heterogeneous'"):
        shipped.load_rows("heterogeneous", fake)
    curves = shipped.load_curves("heterogeneous", fake)
    assert len(curves) == 1 and {"method", "eval_seed"} <= set(curves.columns)
    assert set(shipped.load_series("homogeneous", fake).columns) >= {"method", "eval_seed", "time_s"}
    assert shipped.checkpoint("homogeneous", "queue", 0, fake).name == "dqn-queue_seed0.zip"
    with pytest.raises(FileNotFoundError, match="did not train dqn-queue with seed 1"):
        shipped.checkpoint("homogeneous", "queue", 1, fake)


def test_seed_stats_is_the_seed_table_unformatted(fake):
    rows = shipped.load_rows("homogeneous", fake)
    stats = seed_stats(rows)
    assert stats.loc["DQN-Queue", ("queue_length", "mean")] == 4.0  # seeds' means 2 and 6
    assert stats.loc["Longest Queue", ("queue_length", "mean")] == 15.0
    pd.testing.assert_frame_equal(format_stats(stats), seed_table(rows))
