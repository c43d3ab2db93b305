"""RESCO's eight maps: the scenario keywords, every controller on every map, shared spaces, the shipped study."""

import importlib.util
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import tsc_kit
from tsc_kit.__main__ import main
from tsc_kit.controllers import webster_plan
from tsc_kit.sim.paths import SHIPPED_RESCO
from tsc_kit.sim.scenario import Intersection
from tsc_kit.studies import resco
from tsc_kit.vec_envs import shared_policy_env

SHORT = 120  # seconds: enough for every controller to act on every map


def test_every_map_has_its_files_and_resco_settings():
    for name, (begin, step, yellow, n) in resco.MAPS.items():
        options = tsc_kit.resco_scenario(name)
        assert Path(options["sumocfg"]).is_file() and options["sumocfg"].endswith(f"{name}.sumocfg")
        assert (options["begin_s"], options["delta_t"], options["yellow_s"]) == (begin, step, yellow)
        assert options["episode_s"] == 3600 and options["max_green_s"] == 120
        net = Path(options["sumocfg"]).with_name(f"{name}.net.xml")
        assert tsc_kit.sim.scenario.count_signals(net) == n, name
    assert tsc_kit.resco_scenario("arterial4x4")["delta_t"] == 5  # RESCO's one exception


def test_unknown_map_and_missing_extra_say_what_to_do(monkeypatch):
    with pytest.raises(ValueError, match="did you mean 'cologne3'"):
        tsc_kit.resco_scenario("Cologne3")
    with pytest.raises(ValueError, match="the eight are"):
        tsc_kit.resco_scenario("berlin")
    monkeypatch.setattr(importlib.util, "find_spec", lambda name: None)
    with pytest.raises(ModuleNotFoundError, match=r"pip install 'tsc_kit\[resco\]'"):
        tsc_kit.resco_scenario("cologne1")


def test_webster_without_measured_flow_or_under_oversaturation_gives_a_plan_and_a_note():
    kit = Intersection.from_net()
    empty = webster_plan(kit, rates={})
    assert empty.Y == 0 and "no measured flow" in empty.note and len(set(empty.slots_s)) == 1
    heavy = {"s": (2000, 2000), "l": (500, 500), "r": (500, 500)}
    with pytest.raises(ValueError, match="Y = "):
        webster_plan(kit, heavy)
    plan = webster_plan(kit, heavy, strict=False, max_green_s=50)
    assert plan.Y > 1 and "oversaturated" in plan.note and "oversaturated" in plan.describe()
    assert max(plan.slots_s) == 50


def test_every_controller_runs_on_a_map_with_different_greens_per_signal():
    options = {**tsc_kit.resco_scenario("cologne3"), "episode_s": SHORT}
    rows = pd.concat([tsc_kit.evaluate(c, seeds=[1], **options).rows for c in resco.CONTROLLERS], ignore_index=True)
    assert list(rows["method"]) == list(resco.CONTROLLERS)
    assert (rows["throughput"] > 0).all() and rows["delay_s"].notna().all()
    assert rows["delay_s"].nunique() == len(rows)  # four different policies, four different episodes


@pytest.mark.slow
def test_every_controller_runs_on_every_map():
    for name in resco.MAPS:
        options = {**tsc_kit.resco_scenario(name), "episode_s": SHORT}
        for controller in resco.CONTROLLERS:
            row = tsc_kit.evaluate(controller, seeds=[1], **options).rows.iloc[0]
            assert np.isfinite(row["delay_s"]) and row["delay_s"] > 0, (name, controller)


def test_shared_spaces_pad_observations_and_keep_the_green_past_a_signals_own():
    env = tsc_kit.make_network_env(**{**tsc_kit.resco_scenario("cologne3"), "episode_s": 60}, reward="queue",
                                   shared_spaces=True)
    try:
        spaces = {(env.observation_space(a).shape, env.action_space(a).n) for a in env.possible_agents}
        assert len(spaces) == 1
        obs, _ = env.reset(seed=1)
        few = min(env.possible_agents, key=env.greens.get)  # the signal with the fewest greens
        k = env.possible_agents.index(few)
        assert obs[few].shape == env.observation_space(few).shape
        assert obs[few][-len(env.possible_agents):].tolist() == [float(i == k) for i in range(len(env.possible_agents))]
        green = env.snapshots[few][-1].green
        past = env.action_space(few).n - 1
        assert past >= env.greens[few]  # an action this signal does not have
        env.step({a: past if a == few else 0 for a in env.agents})
        assert env.snapshots[few][-1].green == green and env.actions[-1][few] == green
        vec = shared_policy_env(env)  # one policy for all: now possible
        assert vec.num_envs == 3
    finally:
        env.close()
    plain = tsc_kit.make_network_env(**{**tsc_kit.resco_scenario("cologne3"), "episode_s": 60})
    with pytest.raises(ValueError, match="shared_spaces=True"):
        shared_policy_env(plain)


def test_the_command_line_takes_a_resco_map(capsys):
    from tsc_kit.__main__ import main, scenario_options

    assert scenario_options("cologne1") == tsc_kit.resco_scenario("cologne1")
    with pytest.raises(ValueError, match="RESCO's cologne1 brings its own vehicles"):
        scenario_options("cologne1", "heterogeneous")
    with pytest.raises(ValueError, match="did you mean 'grid4x4'"):
        scenario_options("grid4x")
    assert main(["evaluate", "max-pressure", "--net", "ingolstadt1", "--seeds", "1", "--episode-s", "300"]) == 0
    assert "300 s episodes, network ingolstadt1" in capsys.readouterr().out


# ----------------------------------------------------------------------------- the shipped study
@pytest.fixture(scope="module")
def shipped():
    return pd.read_csv(SHIPPED_RESCO / "summary.csv")


def test_shipped_summary_has_max_pressure_everywhere_and_agents_on_four_maps(shipped):
    assert {"map", "method", "delay_s", "co2_g", "co2_per_trip_g", "backlog"} <= set(shipped.columns)
    assert set(shipped.loc[shipped["method"] == "max-pressure", "map"]) == set(resco.MAPS)
    for controller in resco.CONTROLLERS:
        assert set(shipped.loc[shipped["method"] == controller, "map"]) == set(resco.MAPS), controller
    agents = shipped[shipped["method"].str.startswith("dqn-")]
    assert agents["map"].nunique() >= 4 and set(agents["map"]) >= set(resco.TRAINED_MAPS)
    idqn = shipped[shipped["method"] == "idqn-waiting"]
    assert set(idqn["map"]) == {"cologne3", "grid4x4"}  # RESCO's IDQN on the networks, one DQN per signal
    trained = shipped[shipped["learned"].notna()]
    assert (trained["learned"] == trained["train_seeds"].map(lambda n: f"{n} of {n}")).all()  # every agent learned


def test_shipped_summary_and_readme_regenerate_from_the_csvs(shipped, tmp_path):
    pd.testing.assert_frame_equal(resco.summary(SHIPPED_RESCO).round(3), shipped, check_dtype=False)
    readme = (SHIPPED_RESCO / "README.md").read_text()
    import shutil

    copy = tmp_path / "resco"
    shutil.copytree(SHIPPED_RESCO, copy, ignore=shutil.ignore_patterns("checkpoints", "figures"))
    assert resco.write_readme(copy).read_text() == readme


def test_the_readme_sets_the_kits_delays_beside_rescos(shipped):
    readme = (SHIPPED_RESCO / "README.md").read_text()
    for name, value in resco.PUBLISHED["IDQN"].items():
        assert f"| {name} |" in readme and f"{value:.1f}" in readme
    for r in shipped[shipped["method"] == "max-pressure"].itertuples():
        assert f"{r.delay_s:.1f}" in readme


def test_a_shipped_controller_row_is_regenerated_exactly():
    """cologne1's Max Pressure on seed 1000001, the hour that did not repeat before episodes ran in clean
    processes (it locks up), regenerates whatever ran before it in this process."""
    rows = pd.read_csv(SHIPPED_RESCO / "resco.csv")
    row = rows[(rows["net"] == "cologne1") & (rows["method"] == "max-pressure")
               & (rows["eval_seed"] == 1000001)].iloc[0]
    seeds = [int(row["eval_seed"])]
    again = tsc_kit.evaluate("max-pressure", seeds=seeds, **tsc_kit.resco_scenario("cologne1")).rows.iloc[0]
    for metric in ("delay_s", "throughput", "co2_g", "waiting_time_s"):
        assert again[metric] == pytest.approx(row[metric], rel=1e-9), metric


@pytest.mark.slow
def test_a_shipped_agent_is_regenerated_from_its_checkpoint():
    rows = pd.read_csv(SHIPPED_RESCO / "resco.csv").astype({"train_seed": "Int64"})
    row = rows[(rows["net"] == "ingolstadt1") & (rows["method"] == "dqn-waiting") & (rows["train_seed"] == 0)].iloc[0]
    path = SHIPPED_RESCO / "checkpoints" / "ingolstadt1" / "dqn-waiting_seed0.zip"
    again = tsc_kit.evaluate(path, seeds=[int(row["eval_seed"])], **tsc_kit.resco_scenario("ingolstadt1")).rows.iloc[0]
    for metric in ("delay_s", "throughput", "co2_g"):
        assert again[metric] == pytest.approx(row[metric], rel=1e-9), metric


@pytest.mark.slow
def test_a_shipped_idqn_is_regenerated_from_its_folder_of_per_signal_models():
    """cologne3 repeats exactly in one process (tests/engine_baseline.py), so a shipped IDQN row does too."""
    rows = pd.read_csv(SHIPPED_RESCO / "cologne3.csv").astype({"train_seed": "Int64"})
    row = rows[(rows["method"] == "idqn-waiting") & (rows["train_seed"] == 0)].iloc[0]
    folder = SHIPPED_RESCO / "checkpoints" / "cologne3" / "idqn-waiting_seed0"
    again = tsc_kit.evaluate(folder, seeds=[int(row["eval_seed"])], **tsc_kit.resco_scenario("cologne3")).rows.iloc[0]
    for metric in ("delay_s", "throughput", "co2_g"):
        assert again[metric] == pytest.approx(row[metric], rel=1e-9), metric


@pytest.mark.slow
def test_max_pressure_sees_short_lanes_approaches_and_serves_ingolstadt7():
    x = tsc_kit.make_network_env(**tsc_kit.resco_scenario("ingolstadt7"))
    try:
        assert sum(len(a) for j in x.network.intersections for a in j.approaches) > 100  # lanes of a few metres
    finally:
        x.close()
    row = tsc_kit.evaluate("max-pressure", seeds=[1_000_000], **tsc_kit.resco_scenario("ingolstadt7")).rows.iloc[0]
    assert row["backlog"] == 0 and row["delay_s"] < 60


def test_the_smoke_preset_is_small_and_says_what_it_costs(capsys):
    """resco --preset smoke: two maps, their first 5 minutes (it was every map's hour: 39 cells, 4 minutes)."""
    study = resco.resco_study("smoke")
    assert [sc.net for sc in study.scenarios] == ["cologne1", "cologne3"]
    assert {sc.episode_s for sc in study.scenarios} == {300} and len(study.cells()) == 15
    assert {sc.net for sc in resco.resco_study("smoke", maps=["ingolstadt1"]).scenarios} == {"ingolstadt1"}
    assert len(resco.resco_study("controllers").scenarios) == len(resco.MAPS)
    with pytest.raises(SystemExit):
        main(["resco", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "smoke: every code path in about two minutes" in text and "(default: controllers)" in text


RECIPE = SHIPPED_RESCO.parent / "resco_recipe"


@pytest.mark.skipif(not RECIPE.is_dir(), reason="results/resco_recipe is not shipped yet")
def test_a_shipped_recipe_agent_is_regenerated_from_its_chosen_checkpoint():
    """The campaign's policy chosen on validation demands, with RESCO's state, gives its test row exactly."""
    rows = pd.read_csv(RECIPE / "resco.csv").astype({"train_seed": "Int64"})
    row = rows[(rows["net"] == "cologne1") & (rows["method"] == "dqn-resco-wait") & (rows["train_seed"] == 0)].iloc[0]
    path = RECIPE / "checkpoints" / "cologne1" / "dqn-resco-wait_seed0.zip"
    again = tsc_kit.evaluate(path, seeds=[int(row["eval_seed"])], observation="resco",
                             **tsc_kit.resco_scenario("cologne1")).rows.iloc[0]
    for metric in ("delay_s", "throughput", "co2_g"):
        assert again[metric] == pytest.approx(row[metric], rel=1e-9), metric
