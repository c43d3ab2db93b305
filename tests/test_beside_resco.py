"""The kit beside RESCO on the same footing (tsc_kit.studies.beside_resco): RESCO's own curves, the kit's
training episodes computed RESCO's way, and the shipped fair table regenerated from the CSVs."""

import numpy as np
import pandas as pd
import pytest

from tsc_kit.sim.paths import SHIPPED_RESCO
from tsc_kit.studies import beside_resco
from tsc_kit.studies.resco import PUBLISHED

# RESCO's IDQN, best / mean of the last 10 training episodes (s), read off its curves by hand (issue 32)
IDQN = {"cologne1": (26.05, 28.93), "ingolstadt1": (21.48, 22.21), "cologne3": (23.99, 95.54),
        "grid4x4": (32.95, 34.07), "cologne8": (22.06, 22.31), "ingolstadt7": (31.19, 35.65),
        "ingolstadt21": (59.64, 86.18), "arterial4x4": (1168, 1316)}


def test_rescos_shipped_curves_give_its_idqn_figures_and_its_paper_table():
    figures = beside_resco.resco_figures().set_index(["map", "method"])
    for name, (best, last10) in IDQN.items():
        assert figures.loc[(name, "IDQN"), "best"] == pytest.approx(best, abs=0.006 if best < 100 else 0.5)
        assert figures.loc[(name, "IDQN"), "last10"] == pytest.approx(last10, abs=0.006 if best < 100 else 0.5)
        assert figures.loc[(name, "IDQN"), "episodes"] == 100
    for name, published in PUBLISHED["IDQN"].items():  # RESCO's Table 1 is its curves' minimum
        assert figures.loc[(name, "IDQN"), "best"] == pytest.approx(published, abs=0.006)


def test_rescos_file_is_read_as_data_and_a_wrong_file_is_refused(tmp_path):
    good = tmp_path / "avg_timeLoss.py"
    good.write_text("delays = {\n# a comment\n'IDQN m 0 drq_norm wait_norm': [3.0, 1.0, 2.0],\n"
                    "'IDQN m 0 drq_norm wait_norm_yerr': [0.1, 0.2, 0.3],\n'FIXED m 0 x x': [],\n}\n")
    curves = beside_resco.read_resco_curves(good)
    assert curves["delay_s"].tolist() == [3.0, 1.0, 2.0] and curves["yerr"].tolist() == [0.1, 0.2, 0.3]
    assert set(curves["method"]) == {"IDQN"} and curves["episode"].tolist() == [1, 2, 3]
    figure = beside_resco.resco_figures(curves).iloc[0]
    assert (figure["best"], figure["last10"]) == (1.0, 2.0)
    bad = tmp_path / "bad.py"
    bad.write_text("delays = {'IDQN m 0 s r': __import__('os').getcwd()}\n")  # code, not data: never run
    with pytest.raises(ValueError, match="not RESCO's avg_timeLoss.py"):
        beside_resco.read_resco_curves(bad)


def test_the_kits_training_episodes_are_averaged_over_seeds_before_the_minimum():
    # seed 0 has the single best episode (1 s), but the mean over seeds per episode is what RESCO takes
    episodes = pd.DataFrame({"net": "m", "method": "dqn", "train_seed": [0, 0, 0, 1, 1, 1],
                             "timesteps": [30, 10, 20, 10, 20, 30], "delay_s": [1.0, 9.0, 5.0, 7.0, 5.0, 9.0]})
    row = beside_resco.training_figures(episodes).iloc[0]
    assert row["best"] == 5.0 and row["episodes"] == 3  # per episode: 8, 5, 5
    assert row["last10"] == pytest.approx(np.mean([8.0, 5.0, 5.0]))


def test_the_shipped_fair_table_is_regenerated_from_the_csvs():
    shipped = pd.read_csv(SHIPPED_RESCO / beside_resco.FAIR_TABLE)
    again = beside_resco.fair_table(*beside_resco.shipped_folders()).round(3)
    pd.testing.assert_frame_equal(again.reset_index(drop=True), shipped, check_dtype=False)
    # every learner is set beside RESCO's IDQN, the net's program beside its Fixed
    learners = shipped[shipped["train_seeds"].notna()]
    assert len(learners) and learners["resco_best_s"].notna().all()
    static = shipped[shipped["method"] == "static"].set_index("map")
    assert static.loc["cologne1", "resco_best_s"] == pytest.approx(54.556, abs=0.001)
