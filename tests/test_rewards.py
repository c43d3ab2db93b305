"""Rewards on hand-built states: no SUMO involved."""

import numpy as np
import pytest

import tsc_kit
from tsc_kit.rewards import combine, get_reward
from tsc_kit.state import empty_snapshot, observe


def state(speed, mass, waiting, lane=None, out=0):
    n = len(speed)
    return empty_snapshot(speed=np.array(speed, float), mass=np.array(mass, float),
                          waiting=np.array(waiting, float),
                          veh_lane=np.array(lane if lane is not None else [0] * n),
                          veh_type=("car",) * n, out_vehicles=np.array([out] + [0] * 7))


def test_momentum_is_mass_weighted_mean_speed():
    s = state([10.0, 0.0, 5.0], [1500, 12000, 200], [0, 30, 2])
    expected = (10.0 * 1.0 + 0.0 * 8.0 + 5.0 * 200 / 1500) / 3
    assert tsc_kit.REWARDS["momentum"](s, s) == pytest.approx(expected)


def test_momentum_of_cars_only_is_mean_speed():
    s = state([3.0, 9.0], [1500, 1500], [0, 0])
    assert tsc_kit.REWARDS["momentum"](s, s) == pytest.approx(6.0)
    assert tsc_kit.REWARDS["speed"](s, s) == pytest.approx(6.0)


def test_empty_intersection_gives_zero_momentum_and_speed():
    s = empty_snapshot()
    assert tsc_kit.REWARDS["momentum"](s, s) == 0.0
    assert tsc_kit.REWARDS["speed"](s, s) == 0.0


def test_speed_reward_is_mass_blind():
    light, heavy = state([4.0, 8.0], [200, 200], [0, 0]), state([4.0, 8.0], [12000, 12000], [0, 0])
    assert tsc_kit.REWARDS["speed"](light, light) == tsc_kit.REWARDS["speed"](heavy, heavy) == 6.0
    assert tsc_kit.REWARDS["momentum"](heavy, heavy) > tsc_kit.REWARDS["momentum"](light, light)


def test_waiting_queue_and_diff_waiting():
    before = state([0.0, 0.0, 7.0], [1500] * 3, [10.0, 4.0, 1.0])
    now = state([0.0, 0.05, 0.2], [1500] * 3, [15.0, 9.0, 1.0])
    assert tsc_kit.REWARDS["waiting"](now, before) == -25.0
    assert tsc_kit.REWARDS["queue"](now, before) == -2.0  # 0.2 m/s is moving, below 0.1 halting
    assert tsc_kit.REWARDS["diff-waiting"](now, before) == 15.0 - 25.0


def test_pressure_is_incoming_minus_outgoing():
    s = state([1.0] * 5, [1500] * 5, [0] * 5, out=2)
    assert tsc_kit.REWARDS["pressure"](s, s) == -3.0


def test_unknown_reward_lists_the_valid_ones():
    with pytest.raises(ValueError, match="diff-waiting.*momentum"):
        get_reward("momentom")
    with pytest.raises(TypeError):
        get_reward(42)


def test_reward_names_ignore_case_and_mbrf_is_the_momentum():
    assert get_reward("MBRF") is get_reward("Momentum") is get_reward("mbrf") is tsc_kit.REWARDS["momentum"]
    assert get_reward("Diff_Waiting") is tsc_kit.REWARDS["diff-waiting"]
    assert tsc_kit.make_env(reward="MBRF").reward_name == "momentum"
    with pytest.raises(ValueError, match="did you mean 'momentum'"):
        get_reward("momentun")


def test_custom_and_weighted_rewards():
    s = state([2.0, 0.0], [1500, 1500], [0.0, 6.0])
    one_arg = get_reward(lambda now: -now.halting)
    assert one_arg(s, s) == -1
    mixed = combine(momentum=1.0, queue=0.5, diff_waiting=2.0)
    assert mixed(s, s) == pytest.approx(1.0 - 0.5 + 0.0)


def test_a_one_argument_reward_with_defaults_gets_now_only():
    """Bug: ``def r(now, scale=2.0)`` was called as r(now, before) and crashed (scale = a Snapshot)."""
    s = state([2.0, 0.0], [1500, 1500], [0.0, 6.0])

    def scaled_queue(now, scale=2.0):
        return -scale * now.halting

    def penalised(now, before, c=5.0):
        return c * float(now.green != before.green)

    assert get_reward(scaled_queue)(s, s) == -2.0
    assert get_reward(lambda now, *, scale=3.0: -scale * now.halting)(s, s) == -3.0
    assert get_reward(penalised)(s, s) == 0.0  # two required arguments: (now, before)
    assert get_reward(lambda *snapshots: len(snapshots))(s, s) == 2
    assert combine(queue=1.0)(s, s) == -1.0


def test_with_masses_rescores_a_recorded_state():
    s = empty_snapshot(speed=np.array([10.0, 10.0]), mass=np.array([1500.0, 8000.0]),
                       waiting=np.zeros(2), veh_lane=np.array([0, 1]), veh_type=("car", "truck"))
    heavier = s.with_masses({"truck": 16000.0})
    assert list(heavier.mass) == [1500.0, 16000.0]
    assert tsc_kit.REWARDS["momentum"](heavier, heavier) > tsc_kit.REWARDS["momentum"](s, s)


def test_observation_layout_and_bounds():
    s = empty_snapshot(speed=np.array([0.0, 0.0, 5.0]), mass=np.full(3, 1500.0), waiting=np.zeros(3),
                       veh_lane=np.array([0, 0, 3]), green=1, min_green_ok=True,
                       lane_capacity=np.full(8, 2.0))
    obs = observe(s)
    assert obs.shape == (2 + 1 + 8 + 8,)
    assert list(obs[:3]) == [0.0, 1.0, 1.0]
    assert obs[3] == 1.0 and obs[6] == 0.5  # density: 2/2 on lane 0, 1/2 on lane 3
    assert obs[11] == 1.0 and obs[14] == 0.0  # queue: 2 halting on lane 0, lane 3 moving
    assert obs.min() >= 0.0 and obs.max() <= 1.0


def test_the_co2_reward_is_minus_the_grams_on_the_incoming_lanes():
    s = empty_snapshot(lane_co2_g=np.array([1.5, 0.0, 2.0, 0, 0, 0, 0, 0.5]))
    assert s.co2_g == 4.0 and tsc_kit.REWARDS["co2"](s, s) == -4.0
    assert tsc_kit.REWARDS["co2"](empty_snapshot(), s) == 0.0


def test_a_snapshot_pickles_compactly_and_comes_back_the_same():
    """Every decision's Snapshots cross the worker's pipe in Snapshot.__reduce__'s one blob of bytes."""
    import dataclasses
    import pickle

    rng = np.random.default_rng(3)
    s = empty_snapshot(n_lanes=3, n_out=2, veh_lane=np.array([0, 2, 2]), speed=rng.random(3),
                       mass=np.array([1500.0, 12000.0, 200.0]), waiting=rng.random(3) * 9,
                       resco_seen=np.array([True, False, True]), resco_wait=np.zeros(3),
                       veh_type=("car", "truck", "motorcycle"), veh_id=("a", "b", "c"))
    odd = dataclasses.replace(s, out_vehicles=np.arange(4, dtype=np.int32).reshape(2, 2)[:, ::-1],  # 2-D, strided
                              out_halting=np.array([None, 1], dtype=object), lane_co2_g=[1.0, 2.0, 3.0])
    for snapshot in (s, odd):
        back = pickle.loads(pickle.dumps(snapshot))
        for f in dataclasses.fields(snapshot):
            a, b = getattr(snapshot, f.name), getattr(back, f.name)
            if isinstance(a, np.ndarray):
                assert (a.dtype, a.shape, a.tolist()) == (b.dtype, b.shape, b.tolist()), f.name
                assert b.flags.writeable
            else:
                assert a == b and type(a) is type(b), f.name
    assert tsc_kit.REWARDS["momentum"](pickle.loads(pickle.dumps(s)), s) == tsc_kit.REWARDS["momentum"](s, s)


def test_a_clock_sends_back_only_its_counters():
    from tsc_kit.timing import SignalClock

    here, there = SignalClock(["GGrr", "rrGG"]), SignalClock(["GGrr", "rrGG"])
    for _ in range(12):
        there.second()
    there.request(1)
    for _ in range(4):
        there.second()
    here.set_counters(there.counters())
    assert vars(here) | {"_shown_yellows": {}} == vars(there) | {"_shown_yellows": {}}
