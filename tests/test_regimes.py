"""The demand-regime study and the collapse study, declared on the engine; the shipped ones."""

import json

import numpy as np
import pandas as pd
import pytest

import tsc_kit
import tsc_kit.studies.study
from tsc_kit.__main__ import main
from tsc_kit.reporting import methods, tables
from tsc_kit.studies import regimes, report
from tsc_kit.studies.regimes import SWEEP_PRESETS, collapse_study, load_regimes, sweep

SHIPPED = tsc_kit.sim.paths.SHIPPED_REGIMES
COLLAPSE = tsc_kit.sim.paths.SHIPPED_COLLAPSE


def test_the_full_preset_is_the_issues_study():
    full = SWEEP_PRESETS["full"]
    assert full.total_timesteps >= 20_000 and len(full.train_seeds) >= 5 and len(full.eval_seeds) >= 10
    assert [s.demand_scale for s in full.scenarios] == [1.0, 1.3, 1.6]
    assert {s.traffic for s in full.scenarios} == {"heterogeneous"}
    assert {m.name for m in full.methods if m.trained} == {"dqn-momentum", "dqn-speed", "dqn-queue", "dqn-co2",
                                                          "ppo-momentum", "ppo-co2"}
    assert dict(full.train_options) == {"normalize_reward": True}
    assert sum(c.method.trained for c in full.cells()) == 6 * 5 * 3


def test_the_collapse_study_compares_table_i_with_normalized_rewards():
    study = collapse_study(explore=True)
    by_name = {m.name: dict(m.options) for m in study.methods}
    assert by_name["dqn-co2"] == {} and by_name["dqn-co2+norm"] == {"normalize_reward": True}
    assert by_name["dqn-waiting+explore"]["exploration_initial_eps"] == 1.0
    assert ("dqn-co2+norm", "dqn-co2") in study.pairs


def test_bad_names_and_the_shipped_folder_are_refused(tmp_path, capsys):
    with pytest.raises(FileExistsError, match="shipped results.*--force"):
        sweep("smoke", SHIPPED)
    with pytest.raises(ValueError, match="unknown preset 'huge'.*smoke"):
        sweep("huge", tmp_path)
    with pytest.raises(SystemExit):
        main(["sweep", "--preset", "huge"])
    assert "invalid choice" in capsys.readouterr().err
    with pytest.raises(FileNotFoundError, match="sweep --preset smoke"):
        load_regimes(tmp_path)


# ----------------------------------------------------------------------------- the shipped studies
def test_the_shipped_regime_study_ran_whole_and_says_who_learned():
    run = json.loads((SHIPPED / "run.json").read_text())
    assert run["cells_missing"] == [] and run["study"]["total_timesteps"] >= 20_000
    rows = load_regimes()
    agents = rows[rows["train_seed"].notna()]
    assert agents["learned"].notna().all() and rows.loc[rows["train_seed"].isna(), "learned"].isna().all()
    per_agent = agents.groupby(["demand_scale", "method", "train_seed"])["eval_seed"].nunique()
    assert (per_agent >= 10).all() and len(per_agent) == 90


def test_the_regime_map_uses_learned_agents_only():
    rows = load_regimes()
    table = regimes.regime_map(rows)
    assert len(table) == 3 * len(regimes.MAP_METRICS)
    never = rows.groupby("method")["learned"].apply(lambda s: s.notna().any() and not s.fillna(False).any())
    assert not set(table["best"]) & set(never[never].index)  # a method none of whose agents learned never wins
    fig = regimes.plot_regime_map(table)
    assert len(fig.axes) == len(regimes.MAP_METRICS)


def test_every_text_of_the_regime_map_fits_in_its_cell():
    """The shipped map, and a cell naming the kit's longest row names with methods passed over."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    table = regimes.regime_map(load_regimes())
    longest = sorted(methods.LABELS, key=lambda m: len(methods.label(m)))[-2:]
    table.loc[0, ["best", "runner_up", "passed_over", "separated"]] = [*longest, "lqf, dqn-speed", True]
    fig = regimes.plot_regime_map(table)
    FigureCanvasAgg(fig).draw()  # the layout, as savefig makes it
    renderer = fig.canvas.get_renderer()
    for ax in fig.axes:
        assert len(ax.texts) == len(ax.patches) == 3
        for text, cell in zip(ax.texts, ax.patches):
            inner = text.get_window_extent(renderer)
            outer = cell.get_window_extent(renderer)
            assert outer.x0 < inner.x0 and inner.x1 < outer.x1 and outer.y0 < inner.y0 and inner.y1 < outer.y1, \
                text.get_text()


def test_the_regime_map_names_no_winner_that_kept_more_vehicles_out():
    """The report's backlog rule: at x1.6 PPO-CO2 has the lowest CO2 per trip by leaving the most vehicles
    outside; the map passes it over, and names the best like for like."""
    rows = load_regimes()
    table = regimes.regime_map(rows).set_index(["demand_scale", "metric"])
    backlog = report.usable(rows).groupby(["demand_scale", "method"])["backlog"].mean()
    cell = table.loc[(1.6, "co2_per_trip_g")]
    assert "ppo-co2" in cell["passed_over"].split(", ") and cell["best"] != "ppo-co2"
    for (level, _), r in table.iterrows():
        if r["passed_over"]:
            assert all(backlog[level, m] > backlog[level, r["best"]] for m in r["passed_over"].split(", "))
    ranked = pd.DataFrame({"method": ["a", "b", "c"]})
    assert regimes.like_for_like(ranked, pd.Series({"a": 9.0, "b": 3.0, "c": 5.0})) == 1
    assert regimes.like_for_like(ranked, pd.Series({"a": 0.5, "b": 0.0, "c": 0.0})) == 0  # under 1 vehicle: alike


@pytest.mark.parametrize("folder, episodes", [  # the inner loop: one episode of the collapse study; CI: two of each
    pytest.param(COLLAPSE, 1, id="collapse-1"),
    pytest.param(COLLAPSE, 2, id="collapse-2", marks=pytest.mark.slow),
    pytest.param(SHIPPED, 2, id="regimes-2", marks=pytest.mark.slow),  # 1000 s at 1.6 times the demand: seconds
])
def test_a_shipped_checkpoint_re_evaluates_to_its_rows_exactly(folder, episodes):
    """Evaluating a saved agent is deterministic on any CPU: exact regeneration is promised for it."""
    study = tsc_kit.studies.study.load_study(folder)
    rows = pd.read_csv(folder / f"{study.name}.csv").astype({"train_seed": "Int64"})
    agent = rows[rows["train_seed"].notna()].iloc[-1]
    scenario = next(s for s in study.scenarios if np.isclose(s.demand_scale, agent["demand_scale"]))
    path = tsc_kit.studies.study.checkpoint_path(folder, scenario, agent["method"], int(agent["train_seed"]))
    mine = rows[(rows["method"] == agent["method"]) & (rows["train_seed"] == agent["train_seed"])
                & np.isclose(rows["demand_scale"], agent["demand_scale"])].iloc[:episodes]
    again = tsc_kit.evaluate(path, scenario.traffic, seeds=list(mine["eval_seed"]), **scenario.env_options).rows
    assert len(again) == len(mine) == episodes
    for metric in tsc_kit.METRICS:
        assert np.array_equal(again[metric].to_numpy(float), mine[metric].to_numpy(float)), metric


def test_the_intervals_of_a_table_include_the_training_seeds():
    rows = load_regimes()
    one = rows[(rows["demand_scale"] == 1.0) & rows["learned"].fillna(True).astype(bool)]
    table = tables.interval_table(one.drop(columns=["net", "traffic", "demand_scale"]))
    cell = table.loc[methods.MBRF, "Delay (s)"]
    mean, low, high = (float(v) for v in cell.replace("[", "").replace("]", "").replace(",", "").split())
    assert low <= mean <= high


def test_the_recipe_preset_is_the_regime_study_with_rescos_recipe():
    recipe, full = SWEEP_PRESETS["recipe"], SWEEP_PRESETS["full"]
    assert [m.name for m in recipe.methods] == [m.name for m in full.methods]  # the same methods, retrained
    assert sum(c.method.trained for c in recipe.cells()) == 6 * 5 * 3 and len(recipe.eval_seeds) == 10
    for m in (m for m in recipe.methods if m.trained):
        options = recipe.training_options(m)
        assert options["normalize_reward"] is True
        assert (options.get("settings") == "resco") == (m.algo == "dqn")  # RESCO's DQN; PPO keeps its own
    assert all(dict(sc.options)["observation"] == "resco" for sc in recipe.scenarios)
    assert recipe.validation_seeds and not set(recipe.validation_seeds) & set(recipe.eval_seeds)
    assert recipe.checkpoint_every == 5 and recipe.episodes == 100


def test_the_recipe_beside_table_i_is_regenerated_from_the_shipped_rows(tmp_path):
    """results/regimes_recipe/settings.csv and README.md come from the two studies' rows, by code."""
    shipped = SHIPPED.parent / "regimes_recipe"
    for name in ("regimes.csv", "run.json"):
        (tmp_path / name).write_bytes((shipped / name).read_bytes())
    lines = regimes.write_settings(tmp_path, SHIPPED)
    assert (tmp_path / "README.md").read_text() == (shipped / "README.md").read_text()
    pd.testing.assert_frame_equal(pd.read_csv(tmp_path / "settings.csv"), pd.read_csv(shipped / "settings.csv"))
    assert any(line.startswith("- So") for line in lines)


def test_which_settings_stay_is_counted_from_the_comparisons():
    row = {"demand_scale": 1.6, "method": "dqn-momentum", "difference": -9.0, "separated": True,
           "table-i_learned": "5 of 5", "recipe_learned": "5 of 5", "table-i_beat_fixed-time": "1 of 5",
           "recipe_beat_fixed-time": "4 of 5", "table-i_beat_actuated": "0 of 5", "recipe_beat_actuated": "2 of 5"}
    wins = pd.DataFrame([row, {**row, "method": "ppo-co2", "difference": 3.0, "separated": False}])
    said = regimes.settings_sentences(wins)
    assert said[0].startswith("Over 2 (method, demand level) pairs the recipe lowers the mean delay, separated, in 1 "
                              "and raises it in 0")
    assert "8 of 10 under the recipe, 2 of 10 under Table I; SUMO actuated: 4 and 0" in said[1]
    assert said[2] == "So the recipe replaces Table I in the regime study."
    loses = wins.assign(difference=[9.0, 3.0])
    assert regimes.settings_sentences(loses)[2] == "So Table I with normalization stays in the regime study."
    assert regimes.settings_sentences(loses, complete=False)[2].startswith("So far (cells are missing)")
