"""Every exercise check says "not yet" on the lesson's untouched TODO value and "correct" on a right answer."""

from collections import Counter

import numpy as np
import pandas as pd
import pytest

import tsc_kit
from tsc_kit import exercises as ex
from tsc_kit import render, rewards, shipped
from tsc_kit.tables import seed_stats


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


def test_every_check_is_tested():
    tested = {name for name in dir(TestLessons) if name.startswith("test_lesson")}
    assert {f"test_{name}" for name in ex.CHECKS} == tested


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
        low = pd.DataFrame({"method": ["max-pressure"], "waiting_time_s": [9.0]})
        says(capsys, ex.lesson06_low_penetration(0.2, low), False)
        says(capsys, ex.lesson06_low_penetration(0.05, low), True)

    def test_lesson06_heavier_demand(self, capsys):
        from tsc_kit.scenario import DEMAND_RANGES

        table = pd.DataFrame({"sensing": ["whole lane", 50], "waiting_time_s": [9.0, 11.0]})
        says(capsys, ex.lesson06_heavier_demand(dict(DEMAND_RANGES), table, None), False)
        heavy = {"s": (500, 700), "l": (100, 200), "r": (100, 200)}
        says(capsys, ex.lesson06_heavier_demand(heavy, table, True), True)

    def test_lesson06_own_config(self, capsys, tmp_path):
        from tsc_kit.scenario import PROTECTED_LEFT

        cfg = PROTECTED_LEFT / "protected_left.sumocfg"
        env = tsc_kit.make_env(sumocfg=cfg)
        says(capsys, ex.lesson06_own_config(cfg, env), False)
        mine = tmp_path / "mine.sumocfg"
        mine.write_text(cfg.read_text().replace('value="protected_left.', f'value="{PROTECTED_LEFT}/protected_left.'))
        says(capsys, ex.lesson06_own_config(mine, tsc_kit.make_env(sumocfg=mine)), True)

    def test_lesson07_homogeneous_backlog(self, capsys):
        mine = pd.DataFrame({"demand_scale": [1.0, 1.6], "backlog": [0, 40]})
        says(capsys, ex.lesson07_homogeneous_backlog("heterogeneous", mine), False)
        says(capsys, ex.lesson07_homogeneous_backlog("homogeneous", mine), True)

    def test_lesson07_pair(self, capsys):
        table = pd.DataFrame({"demand_scale": [1.0, 1.3, 1.6], "difference": [0, 1, 5], "low": [-1, -1, 2],
                              "high": [1, 3, 8]})
        says(capsys, ex.lesson07_pair("dqn-queue", "max-pressure", table), False)
        capsys.readouterr()
        assert ex.lesson07_pair("dqn-momentum", "dqn-co2", table) is True
        assert "separated at demand [1.6]" in capsys.readouterr().out

    def test_lesson07_own_sweep(self, capsys, tmp_path):
        rows = pd.DataFrame({"demand_scale": [1.0]})
        says(capsys, ex.lesson07_own_sweep(None, rows), False)
        says(capsys, ex.lesson07_own_sweep(tmp_path, rows), False)  # no regimes.csv there
        rows.to_csv(tmp_path / "regimes.csv", index=False)
        says(capsys, ex.lesson07_own_sweep(tmp_path, rows), True)

    def test_lesson08_offset(self, capsys):
        env = tsc_kit.make_network_env("arterial3")
        says(capsys, ex.lesson08_offset(None, env), False)
        says(capsys, ex.lesson08_offset(40, env), False)  # two rounded legs
        says(capsys, ex.lesson08_offset(43.2, env), False)  # not rounded to the decisions
        says(capsys, ex.lesson08_offset(45, env), True)

    def test_lesson08_busiest(self, capsys):
        by_signal = pd.DataFrame({"method": "lqf", "eval_seed": [1, 1, 1, 2, 2, 2],
                                  "intersection": ["A1", "A2", "A3"] * 2, "queue_length": [3, 2, 1, 3, 5, 1]})
        says(capsys, ex.lesson08_busiest("max-pressure", by_signal.assign(method="max-pressure"), "A2"), False)
        says(capsys, ex.lesson08_busiest("actuated", by_signal, "A2"), False)  # the table is another controller's
        says(capsys, ex.lesson08_busiest("lqf", by_signal, "A1"), False)
        says(capsys, ex.lesson08_busiest("lqf", by_signal, "A2"), True)

    def test_lesson08_grid_agent(self, capsys):
        results = pd.DataFrame({"method": ["dqn-momentum", "max-pressure"], "waiting_time_s": [20.0, 13.6]})
        grid = pd.DataFrame({"intersection": ["G11", "G12", "G21", "G22"]})
        arterial = pd.DataFrame({"intersection": ["A1", "A2", "A3"]})
        says(capsys, ex.lesson08_grid_agent("arterial3", results, arterial, None), False)
        says(capsys, ex.lesson08_grid_agent("grid2x2", results, arterial, False), False)
        says(capsys, ex.lesson08_grid_agent("grid2x2", results, grid, None), False)
        says(capsys, ex.lesson08_grid_agent("grid2x2", results, grid, False), True)
