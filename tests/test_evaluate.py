"""evaluate(): columns, determinism, parallel == serial, every kind of policy; Table I; plots; CLI."""

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import pytest

import tsc_kit
from tsc_kit.__main__ import main
from tsc_kit.evaluate import evaluate
from tsc_kit.reporting.paper import paper_table
from tsc_kit.reporting.tables import markdown_table, summary_stats, summary_table
from tsc_kit.sim import sumo
from tsc_kit.sim.metrics import METRICS

SEEDS = tsc_kit.EVAL_SEEDS[:2]
SHORT = {"episode_s": 150}  # short episodes keep the file fast


def test_one_row_per_episode_with_the_metric_columns():
    evaluation = evaluate("max-pressure", seeds=SEEDS, **SHORT)
    assert evaluation.series is None and evaluation.by_signal is None  # not asked for
    assert repr(evaluation) == "Evaluation(rows=<2 rows>, series=None, by_signal=None)"
    results = evaluation.rows
    assert list(results.columns) == ["method", "traffic", "eval_seed", *METRICS]
    assert results["eval_seed"].tolist() == list(SEEDS)
    assert (results["method"] == "max-pressure").all() and (results["traffic"] == "homogeneous").all()
    assert (results["throughput"] > 0).all() and (results["phase_switches"] > 0).all()


def test_default_seeds_are_the_evaluation_seeds_disjoint_from_training():
    results = evaluate("fixed-time", episode_s=20).rows
    assert results["eval_seed"].tolist() == list(tsc_kit.EVAL_SEEDS)
    assert min(tsc_kit.EVAL_SEEDS) >= 1_000_000  # training seeds are below


def test_evaluation_is_deterministic_and_seeds_differ():
    first = evaluate("lqf", traffic="heterogeneous", seeds=SEEDS, **SHORT).rows
    again = evaluate("lqf", traffic="heterogeneous", seeds=SEEDS, **SHORT).rows
    pd.testing.assert_frame_equal(first, again)
    assert first.loc[0, "co2_g"] != first.loc[1, "co2_g"]


@pytest.mark.slow  # worker processes each import torch and SUMO: seconds; CI runs it
def test_parallel_jobs_give_exactly_the_serial_results_and_curves():
    seeds = tsc_kit.EVAL_SEEDS[:3]
    serial = evaluate("max-pressure", seeds=seeds, jobs=1, series=True, **SHORT)
    parallel = evaluate("max-pressure", seeds=seeds, jobs=2, series=True, **SHORT)
    pd.testing.assert_frame_equal(serial.rows, parallel.rows)
    pd.testing.assert_frame_equal(serial.series, parallel.series)


def test_series_hold_per_second_curves_ending_at_the_metrics():
    evaluation = evaluate("fixed-time", seeds=SEEDS[:1], series=True, **SHORT)
    assert isinstance(evaluation, tsc_kit.Evaluation) and evaluation.by_signal is None  # one signal
    assert len(evaluation.series) == SHORT["episode_s"]
    last = evaluation.series.iloc[-1]
    for column in ("waiting_time_s", "throughput", "travel_time_s", "co2_g"):
        assert last[column] == pytest.approx(evaluation.rows.loc[0, column])


def test_every_controller_runs_and_the_actuated_one_is_sumos_program():
    for name in tsc_kit.CONTROLLERS:
        row = evaluate(name, seeds=SEEDS[:1], episode_s=100).rows.iloc[0]
        assert row["throughput"] > 0 and row["phase_switches"] >= 1, name


def test_a_function_of_the_snapshot_and_a_controller_object_are_policies():
    seen = []

    def always_north_south(snapshot):
        seen.append(snapshot)
        return 0

    starved = evaluate(always_north_south, seeds=SEEDS[:1], **SHORT).rows.iloc[0]
    assert starved["method"] == "always_north_south"
    assert all(isinstance(s, tsc_kit.Snapshot) for s in seen) and len(seen) == SHORT["episode_s"] // 5
    assert starved["phase_switches"] > 0  # the env ends a green at max_green_s, whatever is asked
    mp = evaluate(tsc_kit.make_controller("max-pressure"), seeds=SEEDS[:1], name="MP", **SHORT).rows
    assert mp.loc[0, "method"] == "MP"
    assert mp.loc[0, "queue_length"] < starved["queue_length"]


def test_a_model_and_its_saved_file_act_greedily_and_alike(tmp_path):
    from stable_baselines3 import DQN

    env = tsc_kit.make_env(episode_s=50)
    model = DQN("MlpPolicy", env, buffer_size=100, learning_starts=0, seed=0)
    env.close()
    live = evaluate(model, seeds=SEEDS[:1], episode_s=50).rows
    model.save(tmp_path / "agent.zip")
    saved = evaluate(tmp_path / "agent", seeds=SEEDS[:1], episode_s=50).rows  # the .zip is found
    assert live.loc[0, "method"] == "DQN" and saved.loc[0, "method"] == "agent"
    pd.testing.assert_frame_equal(live.drop(columns="method"), saved.drop(columns="method"))


def test_a_bad_policy_name_lists_the_valid_ones_before_sumo_starts(monkeypatch):
    def no_sumo(*args, **kwargs):
        raise AssertionError("SUMO started")

    monkeypatch.setattr(sumo, "start", no_sumo)
    with pytest.raises(ValueError, match=r"actuated.*fixed-time.*lqf.*max-pressure"):
        evaluate("maxpressure", seeds=SEEDS)
    with pytest.raises(TypeError, match="controller name"):
        evaluate(42, seeds=SEEDS)
    with pytest.raises(ValueError, match="jobs"):
        evaluate("lqf", seeds=SEEDS, jobs=0)
    with pytest.raises(ValueError, match="repeat"):
        evaluate("lqf", seeds=[1, 1])


# ----------------------------------------------------------------------------- Table I
def fake_results():
    rows = []
    for method, wait, through in (("max-pressure", [4.0, 6.0], [650, 670]), ("dqn", [9.0, 11.0], [660, 700])):
        for seed, (w, t) in enumerate(zip(wait, through)):
            rows.append({"method": method, "eval_seed": seed, "waiting_time_s": w, "queue_length": w / 2,
                         "throughput": t, "travel_time_s": 40.0 + seed, "co2_g": 1000.0 * t})
    return pd.DataFrame(rows)


def test_summary_table_has_the_papers_layout_and_bolds_the_best():
    table = summary_table(fake_results(), labels={"dqn": "DQN-MBRF"})
    assert table.index.name == "Method" and table.index.tolist() == ["Max Pressure", "DQN-MBRF"]
    assert table.columns.tolist() == ["Waiting (s)", "Queue", "Throughput", "Travel (s)", "CO2 (g)"]
    assert table.loc["Max Pressure", "Waiting (s)"] == f"**5.0 ± {np.std([4, 6], ddof=1):.1f}**"  # lower wins
    assert table.loc["DQN-MBRF", "Throughput"] == "**680 ± 28**"  # higher wins
    assert table.loc["DQN-MBRF", "Waiting (s)"] == "10.0 ± 1.4"
    assert table.loc["Max Pressure", "Travel (s)"].startswith("**")  # a tie: both are bold
    assert table.loc["DQN-MBRF", "Travel (s)"].startswith("**")


def test_summary_stats_and_markdown():
    stats = summary_stats({"A": fake_results().query("method == 'dqn'")})
    assert stats.loc["A", ("throughput", "mean")] == 680 and stats.loc["A", ("episodes", "")] == 2
    markdown = markdown_table(summary_table(fake_results())).splitlines()
    assert markdown[0] == "| Method | Waiting (s) | Queue | Throughput | Travel (s) | CO2 (g) |"
    assert markdown[2].startswith("| Max Pressure | **5.0 ± 1.4** |") and len(markdown) == 4


def test_paper_tables_are_reproduced_in_the_same_layout():
    table = paper_table("homogeneous")
    assert table.loc["Max Pressure", "Throughput"] == "348 ± 201"
    assert table.loc["Proposed (MBRF)", "Throughput"] == "**664 ± 4**"
    assert table.loc["DQN-Diff", "Waiting (s)"] == "**4.4 ± 0.5**"
    assert paper_table("heterogeneous").loc["Max Pressure", "Travel (s)"] == "**36.6 ± 9.0**"
    with pytest.raises(ValueError, match="heterogeneous"):
        paper_table("rush-hour")


# ----------------------------------------------------------------------------- plots
def fake_curves():
    t = np.arange(1, 11)
    frames = [pd.DataFrame({"method": p, "eval_seed": s, "time_s": t, "throughput": (k + 1) * t + s,
                            "queue_length": t % 3, "waiting_time_s": t / 2, "travel_time_s": 30.0 + s,
                            "co2_g": 10.0 * t})
              for k, p in enumerate(["max-pressure", "lqf"]) for s in (0, 1)]
    return pd.concat(frames, ignore_index=True)


def test_plot_series_draws_one_line_per_policy_with_a_band():
    ax = tsc_kit.plot_series(fake_curves(), "throughput")
    assert [line.get_label() for line in ax.get_lines()] == ["Max Pressure", "Longest Queue"]
    assert len(ax.collections) == 2  # one band each
    assert ax.get_lines()[1].get_ydata()[-1] == pytest.approx(2 * 10 + 0.5)  # mean over the two seeds
    with pytest.raises(ValueError, match="throughput"):
        tsc_kit.plot_series(fake_curves(), "speed")
    plt.close("all")


def test_plot_all_series_has_the_papers_five_figures():
    fig = tsc_kit.plot_all_series(fake_curves())
    visible = [ax for ax in fig.axes if ax.get_visible()]
    assert len(visible) == 5 and "Fig. 7" in visible[-1].get_title()
    plt.close(fig)


def test_every_figure_has_one_legend_and_one_colour_per_method():
    from tsc_kit.reporting.methods import STYLES

    fig = tsc_kit.plot_all_series(fake_curves())
    assert len(fig.legends) == 1 and not [ax for ax in fig.axes if ax.get_legend()]
    for ax in fig.axes:
        for line in ax.get_lines():
            if line.get_label() == "Max Pressure":
                assert line.get_color() == STYLES["max-pressure"][0]
    plt.close(fig)


def test_identical_curves_share_one_marked_line_and_bands_stay_above_zero():
    curves = fake_curves()
    lqf = curves[curves["method"] == "max-pressure"].assign(method="lqf")
    same = pd.concat([curves[curves["method"] == "max-pressure"], lqf], ignore_index=True)
    same.loc[same["eval_seed"] == 1, "queue_length"] += 40  # a std far above the mean
    ax = tsc_kit.plot_series(same, "queue_length")
    labelled = [line.get_label() for line in ax.get_lines() if not line.get_label().startswith("_")]
    assert labelled == ["Max Pressure = Longest Queue (identical)"]
    assert len(ax.get_lines()) == 2  # drawn twice: dashes in the second colour over the first
    band = ax.collections[0].get_paths()[0].vertices
    assert band[:, 1].min() >= 0
    plt.close("all")


def test_paired_differences_to_a_reference():
    from tsc_kit.reporting.plots import paired_differences, plot_differences

    rows = pd.DataFrame({"method": ["max-pressure"] * 2 + ["dqn-momentum"] * 4, "eval_seed": [1, 2, 1, 2, 1, 2],
                         "train_seed": [None, None, 0, 0, 1, 1], "co2_g": [100.0, 200.0, 99.0, 198.0, 101.0, 196.0]})
    d = paired_differences(rows, metrics=["co2_g"], relative=False).set_index("method").loc["dqn-momentum"]
    assert d["mean"] == pytest.approx(-1.5) and d["seeds"] == 2  # per seed: 100 - 100, 197 - 200
    # the seed-aware interval: the seeds agree (148.5 each), the 2 demands' differences 0 and -3 give
    # a standard error of 1.5 with 1 degree of freedom, so the t quantile is 12.706
    assert (d["low"], d["high"]) == pytest.approx((-1.5 - 12.7062 * 1.5, -1.5 + 12.7062 * 1.5), rel=1e-4)
    relative = paired_differences(rows, metrics=["co2_g"]).set_index("method").loc["dqn-momentum", "mean"]
    assert relative == pytest.approx(-1.5 / 150 * 100)
    fig = plot_differences(rows, metrics=["co2_g"])
    assert "Max Pressure" in fig.get_supxlabel()
    with pytest.raises(ValueError, match="reference 'lqf'"):
        paired_differences(rows, reference="lqf")
    plt.close("all")


# ----------------------------------------------------------------------------- command line
def test_cli_evaluate_prints_the_table(capsys):
    assert main(["evaluate", "max-pressure", "lqf", "--traffic", "heterogeneous", "--seeds", "0", "1",
                 "--episode-s", "100", "--markdown"]) == 0
    out = capsys.readouterr().out
    assert "| Method | Waiting (s) |" in out and "| Max Pressure |" in out and "| Longest Queue |" in out
    assert "heterogeneous traffic, 2 seed(s)" in out
    assert main(["evaluate", "max-pressure", "lqf", "--seeds", "0", "--episode-s", "100"]) == 0
    plain = capsys.readouterr().out
    assert "Max Pressure" in plain and "**" not in plain and "|" not in plain  # markdown only with --markdown


def test_cli_help_explains_every_option(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["evaluate", "--help"])
    assert stop.value.code == 0
    text = capsys.readouterr().out
    for option in ("--traffic", "--seeds", "--jobs", "--episode-s", "--markdown", "--csv", "max-pressure"):
        assert option in text


def test_cli_rejects_an_unknown_policy_with_the_valid_names(capsys):
    with pytest.raises(SystemExit) as stop:
        main(["evaluate", "webster"])
    assert stop.value.code == 2
    assert "actuated" in capsys.readouterr().err
