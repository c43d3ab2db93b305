"""Every exercise check says "not yet" on the lesson's untouched TODO value and "correct" on a right answer."""

from collections import Counter

import numpy as np
import pandas as pd
import pytest

import tsc_kit
from tsc_kit import rewards
from tsc_kit.classroom import exercises as ex
from tsc_kit.reporting import render
from tsc_kit.reporting.tables import seed_stats
from tsc_kit.studies import shipped


def says(capsys, result, expected):
    out = capsys.readouterr().out
    assert result is expected, out
    assert out.startswith("correct" if expected else "not yet"), out


@pytest.fixture(scope="module")
def rollouts():
    """Lesson 02's behaviours on 200 s of heterogeneous traffic."""
    env = tsc_kit.make_env(traffic="heterogeneous", episode_s=200)
    x = env.intersection
    lanes = [sorted({m.in_lane for m in x.served(g)}) for g in range(2)]
    policies = {"flicker": lambda s: 1 - s.green, "hold": lambda s: s.green,
                "longest queue": lambda s: int(np.argmax([s.lane_halting[k].sum() for k in lanes]))}
    done = {}
    for name, policy in policies.items():
        tsc_kit.run_episode(env, policy, seed=21)
        done[name] = env.snapshots
    env.close()
    return done


@pytest.fixture(scope="module")
def resco_summary():
    """The shipped RESCO summary (lesson 09): the checks' answers are computed from it, whatever it holds."""
    from tsc_kit.sim.paths import SHIPPED_RESCO

    return pd.read_csv(SHIPPED_RESCO / "summary.csv")


def test_every_check_is_tested():
    tested = {name for name in dir(TestLessons) if name.startswith("test_lesson")}
    assert {f"test_{name}" for name in ex.CHECKS} <= tested


def test_a_check_never_raises(capsys):
    says(capsys, ex.lesson01_queue_entry("not a number", None, 0), False)


class TestLessons:
    def test_lesson00_other_traffic(self, capsys):
        env = tsc_kit.make_env(traffic="homogeneous", seed=2, episode_s=100)
        frames = render.record_episode(env, lambda s: 0, steps=4)
        says(capsys, ex.lesson00_other_traffic("heterogeneous", 100, frames), False)
        says(capsys, ex.lesson00_other_traffic("homogeneous", 40, frames), True)

    def test_lesson00_halting_by_type(self, capsys):
        frames = [render.make_frame([{"x": 0, "y": 0, "angle": 0, "speed": v, "type": t}
                                     for t, v in (("car", 0.0), ("bus", 0.0), ("bus", 5.0))])]
        says(capsys, ex.lesson00_halting_by_type(Counter({"car": 1}), frames), False)
        says(capsys, ex.lesson00_halting_by_type(Counter({"car": 1, "bus": 1}), frames), True)

    def test_lesson00_compare(self, capsys):
        base = {"waiting_time_s": 10, "queue_length": 5, "throughput": 600, "travel_time_s": 50, "co2_g": 9}
        cycle = {**base, "waiting_time_s": 8, "throughput": 610}
        says(capsys, ex.lesson00_compare({}, base, []), False)
        says(capsys, ex.lesson00_compare(cycle, base, ["throughput", "waiting_time_s"]), True)

    def test_lesson01_policy(self, capsys):
        x = tsc_kit.make_env().intersection
        ns = sorted({m.in_lane for m in x.served(0)})
        ew = sorted({m.in_lane for m in x.served(1)})
        says(capsys, ex.lesson01_policy(lambda s: 0, x), False)
        says(capsys, ex.lesson01_policy(lambda s: 0 if s.lane_halting[ns].sum() > s.lane_halting[ew].sum() else 1,
                                        x), True)

    def test_lesson01_shortest_green(self, capsys):
        env = tsc_kit.make_env(seed=3, min_green_s=10, episode_s=200)
        tsc_kit.run_episode(env, lambda s: 1 - s.green)
        says(capsys, ex.lesson01_shortest_green(None, env), False)
        says(capsys, ex.lesson01_shortest_green(13, env), True)  # 3 s of the first step, then two more
        env.close()

    def test_lesson01_queue_entry(self, capsys):
        from tsc_kit.state import empty_snapshot

        s = empty_snapshot(veh_lane=np.array([2, 2, 2]), speed=np.array([0.0, 0.0, 3.0]),
                           mass=np.full(3, 1500.0), waiting=np.zeros(3), veh_type=("car",) * 3)
        says(capsys, ex.lesson01_queue_entry(0.0, s, 2), False)
        says(capsys, ex.lesson01_queue_entry(2 / 25, s, 2), True)

    def test_lesson02_own_reward(self, capsys):
        scores = pd.Series({"flicker": 14.75, "hold": 9.9, "longest queue": 14.72})
        says(capsys, ex.lesson02_own_reward(scores), False)
        says(capsys, ex.lesson02_own_reward(scores - pd.Series({"flicker": 0.5, "hold": 0, "longest queue": 0})),
             True)

    def test_lesson02_truck_mass(self, capsys, rollouts):
        masses = rewards.masses_of(rollouts)
        says(capsys, ex.lesson02_truck_mass("?", rollouts, masses), False)
        kg, _, _ = ex.truck_mass_change(rollouts, masses)
        says(capsys, ex.lesson02_truck_mass("never" if kg is None else kg, rollouts, masses), True)
        says(capsys, ex.lesson02_truck_mass(8000 if kg is None else "never", rollouts, masses), False)

    def test_lesson02_switch_penalty(self, capsys, rollouts):
        says(capsys, ex.lesson02_switch_penalty(0.0, rollouts), False)
        gap = rewards.score(rollouts["flicker"], "momentum").mean() - rewards.score(rollouts["hold"], "momentum").mean()
        rate = [np.mean([a.green != b.green for a, b in zip(s[1:], s[:-1])]) for s in (rollouts["flicker"],
                                                                                       rollouts["hold"])]
        says(capsys, ex.lesson02_switch_penalty(1.01 * gap / (rate[0] - rate[1]), rollouts), True)

    def test_lesson03_another_reward(self, capsys):
        says(capsys, ex.lesson03_another_reward(pd.DataFrame({"method": ["dqn-momentum"]})), False)
        says(capsys, ex.lesson03_another_reward(pd.DataFrame({"method": ["dqn-queue"]})), True)

    def test_lesson03_training_seeds(self, capsys):
        table = pd.DataFrame({"method": ["seed 0", "seed 1", "seed 2"], "throughput": [670, 672, 668]})
        says(capsys, ex.lesson03_training_seeds(table[:1], (0, 1, 2)), False)
        says(capsys, ex.lesson03_training_seeds(table, (0, 1, 2)), True)

    def test_lesson03_generalisation(self, capsys):
        rows = pd.DataFrame({"method": ["agent", "max-pressure"], "traffic": "heterogeneous",
                             "waiting_time_s": [12.0, 9.0], "queue_length": [7.0, 6.0], "throughput": [650, 655],
                             "travel_time_s": [50.0, 55.0], "co2_g": [1.0, 1.0]})
        says(capsys, ex.lesson03_generalisation(rows.assign(traffic="homogeneous"), []), False)
        says(capsys, ex.lesson03_generalisation(rows, ["waiting_time_s", "queue_length", "throughput"]), True)

    def test_lesson04_bus_share(self, capsys):
        index = pd.MultiIndex.from_tuples([("max-pressure", "car"), ("max-pressure", "bus")], names=["method", "type"])
        summary = pd.DataFrame({"co2_share": [0.3, 0.7]}, index=index)
        says(capsys, ex.lesson04_bus_share({"car": 0.5, "truck": 0.2, "bus": 0.15, "motorcycle": 0.15}, None, summary),
             False)
        says(capsys, ex.lesson04_bus_share({"car": 0.6, "bus": 0.4}, 0.7, summary), True)

    def test_lesson04_matched_masses(self, capsys):
        says(capsys, ex.lesson04_matched_masses(pd.DataFrame({"momentum": [0.8, 0.2], "CO2": [0.6, 0.4]})), False)
        says(capsys, ex.lesson04_matched_masses(pd.DataFrame({"momentum": [0.61, 0.39], "CO2": [0.6, 0.4]})), True)

    def test_lesson04_co2_weights(self, capsys, rollouts):
        per_vehicle = pd.Series({"car": 50.0, "truck": 200.0, "bus": 300.0, "motorcycle": 20.0})
        weights = {t: 1500.0 * g / 50.0 for t, g in per_vehicle.items()}
        says(capsys, ex.lesson04_co2_weights({t: 1500.0 for t in per_vehicle.index}, per_vehicle, rollouts, None),
             False)
        best = [max(rollouts, key=lambda n: rewards.score(rollouts[n], "momentum", m).mean()) for m in (None, weights)]
        says(capsys, ex.lesson04_co2_weights(weights, per_vehicle, rollouts, best[0] == best[1]), True)

    def test_lesson05_own_claim(self, capsys):
        result = pd.DataFrame({"claim": ["MBRF beats Max Pressure on travel time"], "here": [False]})
        says(capsys, ex.lesson05_own_claim(None, result), False)
        says(capsys, ex.lesson05_own_claim(False, result), True)

    def test_lesson05_ratio(self, capsys):
        stats = seed_stats(shipped.load_rows("homogeneous"))
        says(capsys, ex.lesson05_ratio(None, stats), False)
        co2 = stats[("co2_g", "mean")]
        says(capsys, ex.lesson05_ratio(co2["Proposed (MBRF)"] / co2["DQN-Wait"], stats), True)

    def test_lesson05_pooled(self, capsys):
        def test(table):
            return table == "a"
        says(capsys, ex.lesson05_pooled(None, test, "a", "b"), False)
        says(capsys, ex.lesson05_pooled(True, test, "a", "b"), True)

    def test_lesson06_low_penetration(self, capsys):
        low = pd.DataFrame({"method": ["dqn-momentum", "max-pressure"], "waiting_time_s": [30.0, 9.0]})
        for wrong in (0.2, 0.0, -0.05, 1.5, "0.05", None, True, float("nan")):  # too many, degenerate, types
            says(capsys, ex.lesson06_low_penetration(wrong, low), False)
        says(capsys, ex.lesson06_low_penetration(0.01, low), False)  # too few
        says(capsys, ex.lesson06_low_penetration(0.05, low[:1]), False)  # one controller only
        says(capsys, ex.lesson06_low_penetration(0.05, low), True)
        assert "np." not in capsys.readouterr().out

    def test_lesson06_low_penetration_hint_does_not_give_the_answer(self, capsys):
        low = pd.DataFrame({"method": ["dqn-momentum", "max-pressure"], "waiting_time_s": [30.0, 9.0]})
        ex.lesson06_low_penetration(0.2, low)
        assert "0.05" not in capsys.readouterr().out

    def test_lesson06_heavier_demand(self, capsys):
        from tsc_kit.sim.demand import DEMAND_RANGES

        differ = pd.DataFrame({"sensing": ["whole lane", 50], "waiting_time_s": [9.0, 11.0]})
        same = differ.assign(waiting_time_s=[9.0, 9.0])
        heavy = {"s": (500, 700), "l": (100, 200), "r": (100, 200)}
        for wrong_demand in (dict(DEMAND_RANGES), {"s": (200, 300), "l": (100, 200), "r": (100, 200)},
                             {"s": (500, 700)}, {"s": (700, 500), "l": (100, 200), "r": (100, 200)},
                             {"s": "heavy", "l": (100, 200), "r": (100, 200)}, "heavy", None):
            says(capsys, ex.lesson06_heavier_demand(wrong_demand, differ, True), False)
        for wrong_answer in (None, "no", "yes", "True", 1, False):  # a non-empty string is not an answer
            says(capsys, ex.lesson06_heavier_demand(heavy, differ, wrong_answer), False)
        says(capsys, ex.lesson06_heavier_demand(heavy, same, True), False)
        says(capsys, ex.lesson06_heavier_demand(heavy, differ.assign(sensing=["whole lane", 100]), True), False)
        says(capsys, ex.lesson06_heavier_demand(heavy, differ, True), True)
        says(capsys, ex.lesson06_heavier_demand(heavy, same, False), True)

    def test_lesson06_heavier_demand_hints_do_not_give_the_answer(self, capsys):
        from tsc_kit.sim.demand import DEMAND_RANGES

        table = pd.DataFrame({"sensing": ["whole lane", 50], "waiting_time_s": [9.0, 11.0]})
        ex.lesson06_heavier_demand(dict(DEMAND_RANGES), table, None)
        ex.lesson06_heavier_demand({"s": (500, 700), "l": (100, 200), "r": (100, 200)}, table, False)
        out = capsys.readouterr().out
        assert "(500, 700)" not in out and "matters = True" not in out

    def test_lesson06_own_config(self, capsys, tmp_path):
        from tsc_kit.sim.scenario import PROTECTED_LEFT

        cfg = PROTECTED_LEFT / "protected_left.sumocfg"
        env = tsc_kit.make_env(sumocfg=cfg)
        says(capsys, ex.lesson06_own_config(cfg, env), False)
        says(capsys, ex.lesson06_own_config(None, env), False)
        says(capsys, ex.lesson06_own_config(PROTECTED_LEFT / "protected_left.net.xml", env), False)
        mine = tmp_path / "mine.sumocfg"
        mine.write_text(cfg.read_text().replace('value="protected_left.', f'value="{PROTECTED_LEFT}/protected_left.'))
        says(capsys, ex.lesson06_own_config(mine, tsc_kit.make_env(sumocfg=mine)), True)

    def test_lesson07_homogeneous_backlog(self, capsys):
        mine = pd.DataFrame({"demand_scale": [1.0, 1.3, 1.6, 2.0], "backlog": [0, 0.4, 12, 60]})
        says(capsys, ex.lesson07_homogeneous_backlog("heterogeneous", mine, 1.6), False)  # the wrong mix
        says(capsys, ex.lesson07_homogeneous_backlog("homogeneous", mine.iloc[[0, 3]], 2.0), False)  # two levels
        for wrong in (None, "1.6", True, 1.5, 1.3, 2.0):  # no answer, a string, a bool, not run, too early, too late
            says(capsys, ex.lesson07_homogeneous_backlog("homogeneous", mine, wrong), False)
        says(capsys, ex.lesson07_homogeneous_backlog("Homogeneous", mine, 1.6), True)
        says(capsys, ex.lesson07_homogeneous_backlog("homogeneous", mine, np.float64(1.6)), True)
        assert "np." not in capsys.readouterr().out
        quiet = mine.assign(backlog=0.0)
        says(capsys, ex.lesson07_homogeneous_backlog("homogeneous", quiet, 1.6), False)  # no backlog at all
        mixed = mine.assign(traffic="heterogeneous")  # the data of the other mix, the string changed only
        says(capsys, ex.lesson07_homogeneous_backlog("homogeneous", mixed, 1.6), False)
        says(capsys, ex.lesson07_homogeneous_backlog(" Homogeneous ", mine.assign(traffic="homogeneous"), 1.6), True)
        higher = pd.DataFrame({"demand_scale": [1.6, 2.0, 2.5], "backlog": [12, 60, 150]})  # x1 and x1.3 left out
        says(capsys, ex.lesson07_homogeneous_backlog("homogeneous", higher, 1.6), False)  # its start is not seen

    def test_lesson07_pair(self, capsys):
        rows = pd.concat([pd.DataFrame({"method": m, "train_seed": pd.array([s] * 3, dtype="Int64"), "learned": True,
                                        "demand_scale": level, "eval_seed": [1, 2, 3],
                                        "throughput": [base + s + d for d in (0.0, 0.3, 0.1)]})
                          for m, base in (("dqn-momentum", 100.0), ("dqn-co2", 100.0), ("dqn-queue", 90.0))
                          for s in (0, 1) for level in (1.0, 1.6)], ignore_index=True)
        rows.loc[(rows["method"] == "dqn-co2") & (rows["demand_scale"] == 1.6), "throughput"] -= 20
        says(capsys, ex.lesson07_pair("dqn-queue", "max-pressure", rows, []), False)  # not in these rows
        says(capsys, ex.lesson07_pair("dqn-co2", "dqn-co2", rows, []), False)  # the same method twice
        ex.lesson07_pair("MBRF", "dqn-co2", rows, [1.6])  # a label, not an id
        assert "choose from ['dqn-co2', 'dqn-momentum', 'dqn-queue']" in capsys.readouterr().out
        says(capsys, ex.lesson07_pair(3, "dqn-co2", rows, [1.6]), False)  # not a string
        for wrong in (None, "x1.6", True, [1.0], [], [1.0, 1.6]):  # no answer, a string, a bool, wrong levels
            says(capsys, ex.lesson07_pair("dqn-momentum", "dqn-co2", rows, wrong), False)
        capsys.readouterr()
        assert ex.lesson07_pair("DQN-Momentum", "dqn-co2", rows, [1.6]) is True  # ids in any case
        assert "separated at x1.6" in capsys.readouterr().out
        says(capsys, ex.lesson07_pair("dqn-momentum", "dqn-co2", rows, ["x1.6"]), True)  # the form the lesson prints
        for wrong in (["x1.0"], ["high"], [None]):  # a wrong level in the printed form, not a level, nothing
            assert ex.lesson07_pair("dqn-momentum", "dqn-co2", rows, wrong) is False
            out = capsys.readouterr().out
            assert out.startswith("not yet") and "raised" not in out, out

    def test_lesson07_own_sweep(self, capsys, tmp_path, monkeypatch):
        import tsc_kit.sim.paths
        from tsc_kit.sim.paths import SHIPPED_REGIMES

        root, lessons = tmp_path / "kit", tmp_path / "kit" / "notebooks"
        lessons.mkdir(parents=True)
        monkeypatch.setattr(tsc_kit.sim.paths, "PACKAGE", root / "tsc_kit")  # the kit's root: tmp_path/kit
        monkeypatch.chdir(lessons)  # the kernel runs where the lesson is
        says(capsys, ex.lesson07_own_sweep(None), False)
        says(capsys, ex.lesson07_own_sweep(42), False)
        says(capsys, ex.lesson07_own_sweep(SHIPPED_REGIMES), False)  # the shipped sweep is not one's own
        assert ex.lesson07_own_sweep("runs/my_sweep") is False  # not there yet
        assert str(root / "runs" / "my_sweep") in capsys.readouterr().out  # where it looked: the kit's root too
        sweep = root / "runs" / "my_sweep"
        sweep.mkdir(parents=True)
        assert ex.lesson07_own_sweep("runs/my_sweep") is False  # there, but no regimes.csv
        assert "holds no regimes.csv" in capsys.readouterr().out
        pd.DataFrame({"demand_scale": [1.0, 1.6]}).to_csv(sweep / "regimes.csv", index=False)
        says(capsys, ex.lesson07_own_sweep("runs/my_sweep"), True)  # relative to the kit's root, from notebooks/
        says(capsys, ex.lesson07_own_sweep(sweep), True)
        rows = pd.DataFrame({"demand_scale": [1.0]})
        assert ex.lesson07_own_sweep(str(sweep), rows) is True
        assert "np." not in capsys.readouterr().out
        copied = root / "runs" / "copied"  # the shipped sweep copied under another name is not one's own either
        copied.mkdir()
        (copied / "regimes.csv").write_bytes((SHIPPED_REGIMES / "regimes.csv").read_bytes())
        says(capsys, ex.lesson07_own_sweep("runs/copied"), False)

    def test_lesson07_own_sweep_error_says_where_it_looked(self, capsys, tmp_path, monkeypatch):
        monkeypatch.chdir(tmp_path)
        ex.lesson07_own_sweep("runs/nowhere")
        out = capsys.readouterr().out
        assert "does not exist" in out and str(tmp_path / "runs" / "nowhere") in out
        assert "--preset smoke --out runs/my_sweep" not in out  # not the instruction the student just followed

    def test_lesson08_offset(self, capsys):
        env = tsc_kit.make_network_env("arterial3")
        for wrong in (None, 40, 43.2, 0, 20, -45, "45", True, 47):  # legs, unrounded, A1's, A2's, types
            says(capsys, ex.lesson08_offset(wrong, env), False)
        for near, travel in ((44, False), (43.2, True), (43.21, True)):  # the travel time is 43.2 s, not 44
            ex.lesson08_offset(near, env)
            assert ("is the travel time" in capsys.readouterr().out) is travel, near
        says(capsys, ex.lesson08_offset(45, env), True)
        says(capsys, ex.lesson08_offset(np.float64(45.0), env), True)
        assert "np." not in capsys.readouterr().out

    def test_lesson08_busiest(self, capsys):
        by_signal = pd.DataFrame({"method": "lqf", "eval_seed": [1, 1, 1, 2, 2, 2],
                                  "intersection": ["A1", "A2", "A3"] * 2, "queue_length": [3, 2, 1, 3, 5, 1]})
        says(capsys, ex.lesson08_busiest("max-pressure", by_signal.assign(method="max-pressure"), "A2"), False)
        says(capsys, ex.lesson08_busiest("webster", by_signal, "A2"), False)  # no such controller
        says(capsys, ex.lesson08_busiest("actuated", by_signal, "A2"), False)  # the table is another controller's
        says(capsys, ex.lesson08_busiest("lqf", by_signal, "A1"), False)
        says(capsys, ex.lesson08_busiest("lqf", by_signal, "A4"), False)
        says(capsys, ex.lesson08_busiest("lqf", by_signal, None), False)
        says(capsys, ex.lesson08_busiest("lqf", by_signal, 2), False)
        says(capsys, ex.lesson08_busiest("lqf", by_signal, "A2"), True)
        says(capsys, ex.lesson08_busiest("LQF", by_signal, "a2"), True)  # ids in any case

    def test_lesson08_busiest_lists_the_choices(self, capsys):
        by_signal = pd.DataFrame({"method": "lqf", "intersection": ["A1", "A2", "A3"], "queue_length": [3, 2, 1]})
        ex.lesson08_busiest("lqf", by_signal, "north")
        assert "['A1', 'A2', 'A3']" in capsys.readouterr().out
        ex.lesson08_busiest("webster", by_signal, "A1")
        assert "green-wave" in capsys.readouterr().out

    def test_lesson08_grid_agent(self, capsys):
        results = pd.DataFrame({"method": ["dqn-momentum", "max-pressure"], "waiting_time_s": [20.0, 13.6]})
        grid = pd.DataFrame({"intersection": ["G11", "G12", "G21", "G22"]})
        arterial = pd.DataFrame({"intersection": ["A1", "A2", "A3"]})
        says(capsys, ex.lesson08_grid_agent("arterial3", results, arterial, None), False)
        says(capsys, ex.lesson08_grid_agent("grid", results, grid, False), False)
        says(capsys, ex.lesson08_grid_agent("grid2x2", results, arterial, False), False)
        says(capsys, ex.lesson08_grid_agent("grid2x2", results[:1], grid, False), False)
        for wrong in (None, True, "no", "False", 0):
            says(capsys, ex.lesson08_grid_agent("grid2x2", results, grid, wrong), False)
        says(capsys, ex.lesson08_grid_agent("grid2x2", results, grid, False), True)
        says(capsys, ex.lesson08_grid_agent("GRID2x2", results, grid, np.False_), True)

    def test_lesson09_lowest_delay(self, capsys, resco_summary):
        from tsc_kit.studies.resco import CONTROLLERS

        table = resco_summary
        for the_map in table["map"].unique():
            rows = table[(table["map"] == the_map) & table["method"].isin(CONTROLLERS)].set_index("method")
            right = rows["delay_s"].idxmin()
            wrong = [c for c in rows.index if c != right]
            for answer in (None, 3, True, "webster", tsc_kit.LABELS[right], *wrong):  # types, unknown, a label, others
                says(capsys, ex.lesson09_lowest_delay(the_map, answer, table), False)
            says(capsys, ex.lesson09_lowest_delay(the_map, right, table), True)
            says(capsys, ex.lesson09_lowest_delay(the_map.upper(), f" {right.upper()} ", table), True)  # any case
        right = table[table["map"] == "cologne1"].set_index("method")["delay_s"].idxmin()
        says(capsys, ex.lesson09_lowest_delay("cologne", right, table), False)  # not a map
        says(capsys, ex.lesson09_lowest_delay("cologne1", right, table[table["map"] != "cologne1"]), False)
        agents = table[table["method"].str.startswith("dqn")].drop_duplicates("map")
        for r in agents.itertuples():  # an agent is not a controller, even where it has the lowest delay
            says(capsys, ex.lesson09_lowest_delay(r.map, r.method, table), False)

    def test_lesson09_lowest_delay_lists_the_choices(self, capsys, resco_summary):
        ex.lesson09_lowest_delay("cologne1", "maxpressure", resco_summary)
        assert "'max-pressure'" in capsys.readouterr().out
        ex.lesson09_lowest_delay("koeln", "static", resco_summary)
        assert "'ingolstadt21'" in capsys.readouterr().out
        ex.lesson09_lowest_delay("cologne1", "Max Pressure", resco_summary)
        assert "id" in capsys.readouterr().out

    def test_lesson09_lowest_delay_names_waiting_against_delay(self, capsys):
        table = pd.DataFrame({"map": "cologne1", "method": ["static", "max-pressure", "actuated"],
                              "delay_s": [30.0, 200.0, 25.0], "waiting_time_s": [20.0, 10.0, 15.0]})
        says(capsys, ex.lesson09_lowest_delay("cologne1", "max-pressure", table), False)
        ex.lesson09_lowest_delay("cologne1", "max-pressure", table)
        assert "waiting_time_s" in capsys.readouterr().out

    def test_lesson09_co2_per_trip(self, capsys):
        mine = pd.DataFrame({"method": "actuated", "eval_seed": [1000000, 1000001], "co2_g": [250_000.0, 300_000.0],
                             "throughput": [2000, 1500], "backlog": [0, 400]})
        right = float((mine["co2_g"] / mine["throughput"]).mean())
        for wrong in (None, "125", True, -right, 0, float("nan"), right / 1000,  # types, signs, kg
                      float((mine["co2_g"] / (mine["throughput"] + mine["backlog"])).mean()),  # per vehicle due
                      float(mine["co2_g"].mean()),  # the total
                      float(mine["co2_g"].mean() / mine["throughput"].mean())):  # the ratio of the means
            says(capsys, ex.lesson09_co2_per_trip(wrong, mine), False)
        says(capsys, ex.lesson09_co2_per_trip(right, mine), True)
        says(capsys, ex.lesson09_co2_per_trip(np.float64(round(right, 1)), mine), True)
        says(capsys, ex.lesson09_co2_per_trip(right, mine.iloc[:0]), False)  # no run
        says(capsys, ex.lesson09_co2_per_trip(right, mine.assign(throughput=0)), False)  # no trip completed
        assert "np." not in capsys.readouterr().out
        assert ex.lesson09_co2_per_trip(right, tsc_kit.Evaluation(mine)) is False  # the Evaluation, not its rows
        assert "not yet" in (out := capsys.readouterr().out) and "mine.rows" in out

    def test_lesson09_co2_per_trip_refuses_a_small_backlog_in_the_divisor(self, capsys):
        """With a backlog of a vehicle or so, throughput + backlog is within 0.5 % of the answer: still refused."""
        mine = pd.DataFrame({"co2_g": [96_760.0], "throughput": [1000], "backlog": [0.6]})
        due = 96_760.0 / 1000.6  # 96.70
        ex.lesson09_co2_per_trip(round(due, 2), mine)
        assert (out := capsys.readouterr().out).startswith("not yet") and "throughput only" in out
        ex.lesson09_co2_per_trip(96.7, mine)  # nearer the slip than the answer, both within rounding
        assert (out := capsys.readouterr().out).startswith("not yet") and "nearer 96.702" in out, out
        assert "give 2 decimals" in out, out
        says(capsys, ex.lesson09_co2_per_trip(96.76, mine), True)
        says(capsys, ex.lesson09_co2_per_trip(96.8, mine), True)  # rounded, nearer the answer

    def test_lesson09_co2_per_trip_shows_the_slip_apart_from_the_figure_given(self, capsys):
        """Answer 115.2149 and a slip 115.2093 (a backlog in the divisor) both read 115.21: the hint shows the slip
        with the decimals that tell it from the figure given, and asks for as many as tell the answer from it."""
        mine = pd.DataFrame({"co2_g": [115_214.9], "throughput": [1000], "backlog": [115_214.9 / 115.2093 - 1000]})
        for given, shown, ask in ((115.21, "115.209", 3), (115.2, "115.209", 3)):
            ex.lesson09_co2_per_trip(given, mine)
            out = capsys.readouterr().out
            assert out.startswith("not yet") and f"your {given} is nearer {shown} " in out, out
            assert f"give {ask} decimals" in out, out
        says(capsys, ex.lesson09_co2_per_trip(115.215, mine), True)  # three decimals: the answer
        ex.lesson09_co2_per_trip(115.2093, mine)  # the slip itself, to the digit: no rounding hint
        assert "throughput only" in (out := capsys.readouterr().out) and "decimals" not in out, out

    def test_lesson09_co2_per_trip_hints_fit_on_one_line(self, capsys):
        mine = pd.DataFrame({"co2_g": [300_000.0, 310_000.0, 320_000.0], "throughput": [1500, 1510, 1490],
                             "backlog": [0, 1, 2]})
        for answer in (mine["co2_g"] / mine["throughput"], (mine["co2_g"] / mine["throughput"]).to_numpy(),
                       mine[["co2_g"]]):
            assert ex.lesson09_co2_per_trip(answer, mine) is False
            out = capsys.readouterr().out
            assert out.count("\n") == 1 and "give one number" in out, out

    def test_lesson09_co2_per_trip_names_the_mistake(self, capsys):
        mine = pd.DataFrame({"co2_g": [300_000.0], "throughput": [1500], "backlog": [400]})
        for wrong, word in ((0.2, "kilograms"), (300_000 / 1900, "throughput only"), (300_000.0, "total")):
            ex.lesson09_co2_per_trip(wrong, mine)
            assert word in capsys.readouterr().out

    def test_lesson09_co2_rankings(self, capsys, resco_summary):
        table = resco_summary
        maps = list(dict.fromkeys(table["map"]))

        def opposite(m):  # two methods ranked one way by the total, the other way per trip
            rows = table[table["map"] == m].set_index("method")
            return any(rows.loc[a, "co2_g"] < rows.loc[b, "co2_g"]
                       and rows.loc[a, "co2_per_trip_g"] > rows.loc[b, "co2_per_trip_g"]
                       for a in rows.index for b in rows.index)

        right = [m for m in maps if opposite(m)]
        assert right, "on the shipped summary the answer of 09.3 is []: a guessable exercise, ask another question"
        lowest = [m for m in maps if table[table["map"] == m].set_index("method")["co2_g"].idxmin()
                  != table[table["map"] == m].set_index("method")["co2_per_trip_g"].idxmin()]
        others = [m for m in maps if m not in right]
        wrong = [None, "ingolstadt7", 7, ["koeln"], [], maps, right + others[:1], right[1:], right[:-1]]
        wrong += [lowest] if set(lowest) != set(right) else []  # the old question's answer (the lowest of each)
        for answer in wrong:
            says(capsys, ex.lesson09_co2_rankings(answer, table), False)
        says(capsys, ex.lesson09_co2_rankings(right, table), True)
        says(capsys, ex.lesson09_co2_rankings([m.upper() for m in reversed(right)], table), True)  # any case, order
        says(capsys, ex.lesson09_co2_rankings(tuple(right), table), True)

    def test_lesson09_co2_rankings_on_a_made_up_table(self, capsys):
        table = pd.DataFrame({"map": ["cologne1"] * 3 + ["ingolstadt7"] * 2,
                              "method": ["max-pressure", "actuated", "static", "max-pressure", "actuated"],
                              "co2_g": [100.0, 120.0, 130.0, 500.0, 540.0],
                              "co2_per_trip_g": [50.0, 70.0, 60.0, 200.0, 210.0], "backlog": [0, 40, 0, 0, 0]})
        says(capsys, ex.lesson09_co2_rankings([], table), False)  # actuated and static change places on cologne1
        ex.lesson09_co2_rankings([], table)
        assert "at least one" in capsys.readouterr().out
        says(capsys, ex.lesson09_co2_rankings(["ingolstadt7"], table), False)
        says(capsys, ex.lesson09_co2_rankings(["cologne1", "ingolstadt7"], table), False)
        says(capsys, ex.lesson09_co2_rankings(["Cologne1"], table), True)  # the lowest of both is one method there
        ex.lesson09_co2_rankings(["cologne1"], table)
        assert "SUMO actuated has the lower total" in capsys.readouterr().out
        agreed = table.assign(co2_per_trip_g=[50.0, 60.0, 70.0, 200.0, 210.0])
        says(capsys, ex.lesson09_co2_rankings([], agreed), True)  # none: [] is then the answer
        says(capsys, ex.lesson09_co2_rankings(["cologne1"], agreed), False)

    def test_lesson09_same_footing(self, capsys):
        from tsc_kit.sim.paths import SHIPPED_RESCO

        every = pd.read_csv(SHIPPED_RESCO / "beside_resco.csv")
        for r in every[every["kit_best_training_s"].notna()].itertuples():
            table = every[every["settings"] == r.settings]  # one DQN setting at a time, as the lesson passes it
            truth = bool(r.kit_best_training_s < r.resco_best_s)
            says(capsys, ex.lesson09_same_footing(r.map, r.method, r.kit_best_training_s, truth, table), True)
            for column in ("kit_heldout_mean_s", "kit_heldout_median_s", "kit_last10_training_s", "resco_best_s",
                           "resco_last10_s"):
                wrong = getattr(r, column)
                if pd.notna(wrong) and wrong != r.kit_best_training_s:  # (a column equal to it is no wrong answer)
                    says(capsys, ex.lesson09_same_footing(r.map, r.method, wrong, truth, table), False)
            for bad in (None, "16.4", -1.0, float("nan")):
                says(capsys, ex.lesson09_same_footing(r.map, r.method, bad, truth, table), False)
            says(capsys, ex.lesson09_same_footing(r.map, r.method, r.kit_best_training_s, not truth, table), False)
            says(capsys, ex.lesson09_same_footing(r.map, r.method, r.kit_best_training_s, "yes", table), False)
        if every.duplicated(["map", "method"]).any():  # a method under two settings: the check asks which
            twice = every[every.duplicated(["map", "method"], keep=False)].iloc[0]
            says(capsys, ex.lesson09_same_footing(twice["map"], twice["method"], twice["kit_best_training_s"], True,
                                                  every), False)
        table = every[every["settings"] == "table-i"]
        says(capsys, ex.lesson09_same_footing("cologne1", "static", 42.0, True, table), False)  # not trained
        says(capsys, ex.lesson09_same_footing("cologne1", "dqn-momentum", 19.2, True, None), False)
        ex.lesson09_same_footing("cologne1", "dqn-momentum", float(table.query(
            "map == 'cologne1' and method == 'dqn-momentum'")["kit_heldout_mean_s"].iloc[0]), True, table)
        assert "held-out mean" in capsys.readouterr().out

    def test_lesson09_same_footing_refuses_a_column_within_the_tolerance(self, capsys):
        """A held-out mean 0.03 s from the training best (ingolstadt1's Table I momentum agent, 14.06 against
        14.089 s) is the held-out mean, not the answer; the shown one-decimal figure of the right column passes."""
        row = {"map": "ingolstadt1", "method": "dqn-momentum", "settings": "table-i", "resco_best_s": 21.484,
               "resco_last10_s": 22.209, "kit_best_training_s": 14.089, "kit_last10_training_s": 17.402,
               "kit_heldout_mean_s": 14.06, "kit_heldout_median_s": 13.146}
        table = pd.DataFrame([row])
        ex.lesson09_same_footing("ingolstadt1", "dqn-momentum", 14.06, True, table)
        out = capsys.readouterr().out
        assert out.startswith("not yet") and "held-out mean" in out and "two decimals" in out, out
        says(capsys, ex.lesson09_same_footing("ingolstadt1", "dqn-momentum", 14.09, True, table), True)
        says(capsys, ex.lesson09_same_footing("ingolstadt1", "dqn-momentum", 14.1, True, table), True)  # as shown
        says(capsys, ex.lesson09_same_footing("ingolstadt1", "dqn-momentum", 14.089, True, table), True)

    # lesson 10: results built by hand (no SUMO): the checks read what tsc_kit.challenge.score returns
    def test_lesson10_beat_webster(self, capsys):
        from tsc_kit import challenge as ch

        phrase = "practice round"
        mine = challenge_result("ada", "submission", 14.0, phrase)
        says(capsys, ex.lesson10_beat_webster(mine, phrase), True)
        says(capsys, ex.lesson10_beat_webster(None, phrase), False)
        says(capsys, ex.lesson10_beat_webster(mine, "another phrase"), False)
        says(capsys, ex.lesson10_beat_webster(challenge_result("ada", "submission", 17.5, phrase), phrase), False)
        says(capsys, ex.lesson10_beat_webster(challenge_result("ada", "max-pressure", 13.0, phrase), phrase), False)
        says(capsys, ex.lesson10_beat_webster(challenge_result("ada", "dqn-queue", 13.0, phrase, "reward"), phrase),
             False)
        ex.lesson10_beat_webster(challenge_result("ada", "submission", 17.5, phrase), phrase)
        assert "not below Webster's 17.00 s" in capsys.readouterr().out
        assert ch.phrase_digest(phrase) == mine.payload["phrase_digest"]

    def test_lesson10_beat_webster_refuses_other_demands_or_a_shorter_episode(self, capsys, monkeypatch):
        from tsc_kit import challenge as ch

        phrase = "practice round"
        for fast, round_ in (("", (ch.N_SEEDS, 1000)), ("1", ch.FAST_ROUND)):  # a class's round; fast mode's (CI)
            monkeypatch.setenv("TSC_KIT_FAST", fast)
            assert ch.round_settings("intersection") == round_
            says(capsys, ex.lesson10_beat_webster(challenge_result("ada", "submission", 14.0, phrase), phrase), True)
            wrong = (({"n_seeds": 1}, f"seeds={round_[0]}"), ({"episode_s": 100}, f"episode_s={round_[1]}"),
                     ({"seeds_phrase": "another phrase"}, "other demands"))  # one demand, a short episode, others
            for settings, fix in wrong:
                ex.lesson10_beat_webster(challenge_result("ada", "submission", 14.0, phrase, **settings), phrase)
                out = capsys.readouterr().out
                assert out.startswith("not yet") and fix in out, out
            assert ch.off_round(challenge_result("ada", "submission", 14.0, phrase).payload, phrase) is None

    def test_lesson10_beat_every_bar(self, capsys):
        table = pd.DataFrame({"name": ["ada", "max", "carla"], "bars beaten": [3, 2, 0], "bars": [3, 3, 3]})
        says(capsys, ex.lesson10_beat_every_bar(["ada"], table), True)
        says(capsys, ex.lesson10_beat_every_bar({"ada"}, table), True)
        for wrong in (None, "ada", ["ada", "max"], [], ["bob"], [1]):
            says(capsys, ex.lesson10_beat_every_bar(wrong, table), False)
        nobody = table.assign(**{"bars beaten": [2, 2, 0]})
        says(capsys, ex.lesson10_beat_every_bar([], nobody), True)


def challenge_result(name, method, delay_s, phrase, kind="controller", n_seeds=None, episode_s=None,
                     seeds_phrase=None):
    """A ChallengeResult as score() returns it, without SUMO: the submission's delay beside Webster's 17 s,
    scored on the round's settings (or on `n_seeds` demands of `episode_s`, the seeds of `seeds_phrase`)."""
    from tsc_kit import challenge as ch

    round_seeds, round_s = ch.round_settings("intersection")
    n_seeds, episode_s = n_seeds or round_seeds, episode_s or round_s
    seeds = ch.secret_seeds(seeds_phrase or phrase, "intersection", n_seeds)
    rows = pd.DataFrame([{"name": name, "method": method, "kind": kind, "delay_s": delay_s, "backlog": 0.0,
                          "throughput": 160, "episode": 0},
                         {"name": "Fixed time (Webster)", "method": "fixed-time", "kind": "bar", "delay_s": 17.0,
                          "backlog": 0.0, "throughput": 160, "episode": 0}])
    payload = {"phrase_digest": ch.phrase_digest(phrase), "kind": kind, "scenario": "intersection",
               "seeds_digest": ch.seeds_digest(seeds), "settings": {"episode_s": episode_s, "n_seeds": n_seeds}}
    return ch.ChallengeResult(name, "intersection", rows, ch.summarize(rows), payload=payload)
