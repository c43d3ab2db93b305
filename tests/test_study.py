"""The study engine: declarations, cells, resuming, the results layout, the "did it learn?" check."""

import json

import numpy as np
import pandas as pd
import pytest

import tsc_kit
from tsc_kit.sim.metrics import METRICS
from tsc_kit.studies import engine
from tsc_kit.studies import study as declared
from tsc_kit.studies.engine import learned, run_study
from tsc_kit.studies.study import ConstantAction, Method, Scenario, Study, grid

SEEDS = tsc_kit.EVAL_SEEDS[:2]


def tiny(**changes) -> Study:
    """A study small enough for a test: 40 s episodes, PPO on 48 steps, one controller."""
    given = dict(name="tiny", scenarios=grid(("heterogeneous",), (1.0, 1.5), episode_s=40),
                 methods=("ppo-queue", "max-pressure"), train_seeds=(0,), eval_seeds=SEEDS, total_timesteps=48,
                 checkpoint_every=1, curve_seeds=SEEDS[:1], pairs=(("ppo-queue", "max-pressure"),))
    return Study(**{**given, **changes})


@pytest.fixture(scope="module")
def ran(tmp_path_factory):
    out = tmp_path_factory.mktemp("study")
    return out, run_study(tiny(), out, jobs=2, progress=False)


def test_a_declaration_turns_into_cells_agents_first():
    s = tiny(methods=("dqn-speed", "dqn-momentum", "lqf"), scenarios=grid(("homogeneous", "heterogeneous")), pairs=())
    keys = [c.key for c in s.cells()]
    assert keys == ["homogeneous__dqn-momentum_seed0", "heterogeneous__dqn-speed_seed0",
                    "heterogeneous__dqn-momentum_seed0", "homogeneous__lqf", "heterogeneous__lqf",
                    "homogeneous__constant", "heterogeneous__constant"]  # speed only where masses differ
    assert declared.from_declaration(json.loads(json.dumps(declared.declaration(s)))) == s


def test_bad_declarations_name_the_problem():
    with pytest.raises(ValueError, match="names a method twice"):
        tiny(methods=("lqf", "lqf"), pairs=())
    with pytest.raises(ValueError, match="does not run"):
        tiny(pairs=(("ppo-queue", "lqf"),))
    with pytest.raises(ValueError, match=r"unknown method 'qdn-momentum'.*dqn"):
        tiny(methods=("qdn-momentum",), pairs=())
    with pytest.raises(ValueError, match="jobs=0"):
        run_study(tiny(), "unused", jobs=0)


@pytest.mark.slow
def test_the_study_writes_one_layout(ran):
    out, rows = ran
    for name in ("tiny.csv", "heterogeneous.csv", "heterogeneous_x1.5.csv", "agents.csv", "checks.csv",
                 "learning_curves.csv", "training_episodes.csv", "tasks.csv", "run.json", "report.md", "pairs.csv"):
        assert (out / name).is_file(), name
    assert (out / "checkpoints" / "heterogeneous" / "ppo-queue_seed0.zip").is_file()
    assert list(rows.columns[:7]) == ["net", "traffic", "demand_scale", "method", "train_seed", "eval_seed",
                                      "waiting_time_s"]
    assert len(rows) == 2 * 2 * len(SEEDS) and rows["learned"].dtype == "boolean"
    assert rows.loc[rows["method"] == "max-pressure", "learned"].isna().all()  # controllers are not trained
    agents = pd.read_csv(out / "agents.csv")
    assert len(agents) == 2 and set(agents["learned"]) <= {True, False}
    checks = pd.read_csv(out / "checks.csv")
    assert set(checks["method"]) == {"constant-0", "constant-1", "untrained ppo-queue"}
    run = json.loads((out / "run.json").read_text())
    assert run["cells_missing"] == [] and run["preset"]["total_timesteps"] == 48 and "torch" in run["versions"]


@pytest.mark.slow
def test_parallel_cells_give_the_serial_rows(ran):
    out, rows = ran
    cell = next(c for c in tiny().cells() if c.key == "heterogeneous_x1.5__max-pressure")
    serial = engine.run_cell(cell, tiny())["rows"]
    mine = rows[(rows["method"] == "max-pressure") & (rows["demand_scale"] == 1.5)]
    assert np.array_equal(serial[list(METRICS)].to_numpy(float), mine[list(METRICS)].to_numpy(float))


@pytest.mark.slow
def test_a_rerun_runs_only_the_missing_cells(ran, tmp_path):
    import shutil

    out, rows = ran
    shutil.copytree(out, tmp_path / "again")
    shutil.rmtree(tmp_path / "again" / "cells" / "heterogeneous__max-pressure")
    before = {p.name: p.stat().st_mtime for p in (tmp_path / "again" / "cells").iterdir()}
    again = run_study(tiny(), tmp_path / "again", progress=False)
    after = {p.name: p.stat().st_mtime for p in (tmp_path / "again" / "cells").iterdir()}
    assert set(after) - set(before) == {"heterogeneous__max-pressure"}
    assert all(after[k] == before[k] for k in before)  # nothing else ran again
    pd.testing.assert_frame_equal(again, rows)
    first, resumed = (json.loads((folder / "run.json").read_text()) for folder in (out, tmp_path / "again"))
    assert resumed["wall_s"] == pytest.approx(first["wall_s"] + resumed["wall_s_this_run"], abs=0.11)  # both runs
    assert resumed["cells_timed"] == len(after) and 0 < resumed["wall_s_while_cells_ran"] <= resumed["wall_s"]
    assert resumed["cpu_hours"] == pytest.approx(resumed["wall_s_cells"] / 3600, abs=0.01)


def test_the_wall_time_while_cells_ran_joins_overlapping_cells_and_skips_the_gaps_between_runs():
    """A campaign resumed across sessions: two cells side by side, a gap, one more; an untimed old cell."""
    tasks = [{"wall_s": 100, "finished": 1100}, {"wall_s": 50, "finished": 1120},  # 1000-1120 (together)
             {"wall_s": 30, "finished": 5030}, {"wall_s": 70}]  # 5000-5030 after a gap; no time recorded
    assert engine.while_cells_ran(tasks) == {"wall_s_while_cells_ran": 150.0, "cells_timed": 3}
    assert engine.while_cells_ran([]) == {"wall_s_while_cells_ran": 0.0, "cells_timed": 0}


@pytest.mark.slow
def test_a_folder_of_another_study_is_refused(ran):
    out, _ = ran
    with pytest.raises(FileExistsError, match="another study"):
        run_study(tiny(name="other"), out, progress=False)


def frame(values, seeds=SEEDS, method="x"):
    return pd.DataFrame([{"method": method, "eval_seed": s, **{m: v + k for m in METRICS}}
                         for k, (s, v) in enumerate(zip(seeds, values))])


def test_learned_is_false_for_a_constant_action_or_the_untrained_self():
    constants = pd.concat([frame([1, 2], method="constant-0"), frame([5, 6], method="constant-1")])
    assert learned(frame([5, 6]), constants, frame([9, 9])) == (False, "plays constant-1")
    assert learned(frame([9, 9]), constants, frame([9, 9])) == (False, "plays its untrained self")
    assert learned(frame([5, 7]), constants, frame([9, 9])) == (True, "")  # one demand differs: it acts
    assert learned(frame([5, 6], seeds=SEEDS[:1] + (7,)), constants, frame([9, 9]))[0]  # a demand they lack


@pytest.mark.slow
def test_an_agent_flagged_as_learned_does_not_play_one_action(ran):
    """Independently of the check: replay every agent greedily and record what it asks for."""
    out, rows = ran
    agents = pd.read_csv(out / "agents.csv")
    for a in agents.itertuples():
        scenario = Scenario(a.traffic, a.demand_scale, episode_s=40)
        model = out / "checkpoints" / scenario.key / f"{a.method}_seed{a.train_seed}.zip"
        asked = set()
        for seed in SEEDS:
            env = tsc_kit.make_env(traffic=a.traffic, **scenario.env_options)
            policy = tsc_kit.as_policy(model).load()
            obs, _ = env.reset(seed=seed)
            done = False
            while not done:
                action = policy.act(obs, env.snapshots[-1])
                asked.add(int(action))
                obs, _, term, trunc, _ = env.step(action)
                done = term or trunc
            env.close()
        if len(asked) == 1:
            assert not a.learned and a.why_not == f"plays constant-{asked.pop()}"


def test_a_constant_action_is_a_policy_of_its_own():
    rows = tsc_kit.evaluate(ConstantAction(1), "homogeneous", seeds=SEEDS[:1], episode_s=40).rows
    assert rows["method"].iloc[0] == "constant-1"
    assert Method("constant") == declared.CONSTANT
