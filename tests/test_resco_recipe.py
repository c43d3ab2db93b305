"""RESCO's recipe (issue 32): its reward wait_norm ("resco-wait") and its state drq_norm (observation="resco").

Hand-built snapshots check the formulas with values worked out by hand from RESCO's
resco_benchmark/rewards.py and states.py; a fake SUMO checks the per-signal wait count of its
traffic_signal.py (Signal.observe); short episodes on cologne1 and cologne3 check both envs, and one
compares the kit's count with RESCO's own loop run beside it on the live simulation.
"""

import numpy as np
import pytest

import tsc_kit
from tsc_kit.env import NET_FILE
from tsc_kit.rewards import REWARDS, get_reward
from tsc_kit.sim import sumo
from tsc_kit.sim.junction import Junction
from tsc_kit.sim.scenario import Intersection
from tsc_kit.state import empty_snapshot, observation_space, observe_resco

SHORT = 100  # seconds of a RESCO map: ten decisions


def with_vehicles(lanes, speeds, waits=(), seen=(), n_lanes=2, n_green=2, green=0):
    return empty_snapshot(n_lanes=n_lanes, n_green=n_green, green=green, veh_lane=np.array(lanes, int),
                          speed=np.array(speeds, float), mass=np.full(len(speeds), 1500.0),
                          waiting=np.zeros(len(speeds)), resco_wait=np.array(waits, float),
                          resco_seen=np.array(seen, bool))


# ----------------------------------------------------------------------------- the reward, by hand
def test_resco_wait_is_minus_the_total_wait_over_224_as_float32():
    s = with_vehicles([0, 1], [0.0, 3.0], waits=[100.0, 124.0], seen=[True, True])
    assert REWARDS["resco-wait"](s, s) == -1.0  # -(100 + 124) / 224
    one = with_vehicles([0], [0.0], waits=[10.0], seen=[True])
    assert REWARDS["resco-wait"](one, one) == float(np.float32(-10 / 224)) != -10 / 224  # RESCO's float32


def test_resco_wait_clips_at_minus_4_and_is_0_with_no_wait():
    jam = with_vehicles([0, 0, 1], [0.0, 0.0, 0.0], waits=[400.0, 300.0, 200.0], seen=[True] * 3)
    assert REWARDS["resco-wait"](jam, jam) == -4.0  # -900 / 224 = -4.02, clipped
    edge = with_vehicles([0, 1], [0.0, 0.0], waits=[448.0, 448.0], seen=[True, True])
    assert REWARDS["resco-wait"](edge, edge) == -4.0  # exactly 896 s: -4
    moving = with_vehicles([0, 1], [5.0, 8.0], waits=[0.0, 0.0], seen=[True, True])
    assert REWARDS["resco-wait"](moving, moving) == 0.0
    assert REWARDS["resco-wait"](empty_snapshot(), empty_snapshot()) == 0.0


def test_resco_wait_ignores_the_accumulated_waiting_and_is_named_by_rescos_name_too():
    s = with_vehicles([0], [0.0], waits=[56.0], seen=[True])
    carried = empty_snapshot(**{**s.__dict__, "waiting": np.array([900.0])})  # waited upstream
    assert REWARDS["resco-wait"](carried, carried) == -0.25 and REWARDS["waiting"](carried, carried) == -900.0
    assert get_reward("wait_norm") is get_reward("Resco_Wait") is REWARDS["resco-wait"]
    with pytest.raises(ValueError, match="wait_norm"):
        get_reward("wait-nrm")


# ----------------------------------------------------------------------------- the state, by hand
def test_observe_resco_counts_approaching_wait_queue_and_speed_per_lane():
    # lane 0: a stopped vehicle that waited 30 s, one approaching at 10 m/s, one on the lane before (unseen);
    # lane 1: one moving at 3 m/s that waited 12 s (RESCO's queue: it has waited here, moving or not)
    s = with_vehicles([0, 0, 0, 1], [0.0, 10.0, 5.0, 3.0], waits=[30.0, 0.0, 0.0, 12.0],
                      seen=[True, True, False, True], green=1)
    expected = [0, 1,  # green 1 of 2
                1 / 28, 30 / 28, 1 / 28, 10 / 20 / 28,  # lane 0: approach, total wait, queue, speed
                0 / 28, 12 / 28, 1 / 28, 3 / 20 / 28]  # lane 1
    obs = observe_resco(s)
    assert obs.dtype == np.float32 and np.allclose(obs, expected, rtol=1e-6, atol=0)


def test_observe_resco_of_a_hand_built_snapshot_sees_every_vehicle_none_waited():
    s = empty_snapshot(n_lanes=2, n_green=3, green=2, veh_lane=np.array([1, 1]), speed=np.array([0.0, 14.0]),
                       mass=np.full(2, 1500.0), waiting=np.array([5.0, 0.0]))
    assert np.allclose(observe_resco(s), [0, 0, 1, 0, 0, 0, 0, 2 / 28, 0, 0, 14 / 20 / 28])
    wrong = empty_snapshot(veh_lane=np.array([0, 1]), speed=np.zeros(2), resco_wait=np.zeros(3))
    with pytest.raises(ValueError, match="resco_wait has 3 values for 2 vehicles"):
        observe_resco(wrong)


def test_the_resco_space_is_unbounded_above_and_the_kits_unchanged():
    x = Intersection.from_net(NET_FILE)
    n_green, n_lanes = len(x.greens), len(x.in_lanes)
    resco, kit = observation_space(x, "resco"), observation_space(x, "kit")
    assert resco.shape == (n_green + 4 * n_lanes,) and resco.low.min() == 0 and np.isinf(resco.high).all()
    assert kit == observation_space(x) and kit.shape == (n_green + 1 + 2 * n_lanes,) and kit.high.max() == 1


# ----------------------------------------------------------------------------- RESCO's wait count
class FakeSumo:
    """The calls a Junction makes at reset and in its RESCO count; waiting times set by the test."""

    def __init__(self):
        self.waiting = {}

    def lane_getLength(self, lane):
        return 100.0

    def trafficlight_setRedYellowGreenState(self, tl, state):
        pass

    def vehicle_getWaitingTime(self, vid):
        return self.waiting.get(vid, 0.0)


def counting_junction(raw):
    junction = Junction(Intersection.from_net(NET_FILE), tsc_kit.Timing())
    junction.reset(raw, episode_seed=0)
    return junction


def test_the_wait_starts_at_the_first_stop_grows_by_the_step_and_resets_when_the_vehicle_leaves():
    raw = FakeSumo()
    a = counting_junction(raw)
    count = lambda t, ids, speeds: list(a._resco(t, ids, np.ones(len(ids), bool), np.array(speeds, float)))
    assert count(0.0, ["v"], [8.0]) == [0.0]  # approaching: no wait yet
    raw.waiting["v"] = 3.0
    assert count(10.0, ["v"], [0.0]) == [3.0]  # first stop: SUMO's waiting time of this stop
    raw.waiting["v"] = 0.0
    assert count(20.0, ["v"], [6.0]) == [13.0]  # moving again: + the step's 10 s all the same
    assert count(30.0, [], []) == []  # it left: forgotten
    assert count(40.0, ["v"], [0.0]) == [0.0]  # back, stopped but SUMO's waiting time is 0: starts again at 0
    raw.waiting["w"] = 7.0
    assert count(40.0, ["w"], [0.5]) == [0.0]  # faster than 0.1 m/s: SUMO has no waiting time for it


def test_a_vehicle_seen_at_two_signals_counts_separately_and_unseen_ones_not_at_all():
    raw = FakeSumo()
    a, b = counting_junction(raw), counting_junction(raw)
    raw.waiting["v"] = 4.0
    assert list(a._resco(10.0, ["v"], np.array([True]), np.zeros(1))) == [4.0]
    assert list(a._resco(20.0, ["v"], np.array([True]), np.zeros(1))) == [14.0]
    raw.waiting["v"] = 2.0  # it moved on and stopped at b: b counts from this stop, not from a's 14 s
    assert list(b._resco(30.0, ["v"], np.array([True]), np.zeros(1))) == [2.0]
    assert list(a._resco(30.0, [], np.zeros(0, bool), np.zeros(0))) == []  # left a
    assert list(b._resco(40.0, ["v", "u"], np.array([True, False]), np.zeros(2))) == [12.0, 0.0]  # u: unseen


# ----------------------------------------------------------------------------- both envs on RESCO's maps
def test_the_single_env_runs_rescos_recipe_on_cologne1():
    env = tsc_kit.make_env(**{**tsc_kit.resco_scenario("cologne1"), "episode_s": SHORT},
                           reward="resco-wait", observation="resco")
    obs, _ = env.reset(seed=1)
    seen = [obs]
    done = False
    while not done:
        obs, reward, _, done, _ = env.step(0)  # one green all along: a queue builds on the others
        seen.append(obs)
    env.close()
    assert env.observation_space.shape == (4 + 4 * 8,) and all(env.observation_space.contains(o) for o in seen)
    assert np.array_equal(seen[-1], observe_resco(env.snapshots[-1]))
    assert np.allclose(env.rewards, tsc_kit.score(env.snapshots, "resco-wait"))
    assert min(env.rewards) < 0 and all(-4 <= r <= 0 for r in env.rewards)
    assert max(s.resco_wait.max(initial=0) for s in env.snapshots) > 0
    assert not any(s.resco_wait[~s.resco_seen].any() for s in env.snapshots)
    # RESCO does not see the lanes before cologne1's short south approach, nor its long west one beyond 200 m
    assert any(not s.resco_seen.all() for s in env.snapshots)


def test_the_network_env_runs_rescos_recipe_with_shared_spaces_on_cologne3():
    env = tsc_kit.make_network_env(**{**tsc_kit.resco_scenario("cologne3"), "episode_s": SHORT},
                                   reward="resco-wait", observation="resco", shared_spaces=True)
    obs, _ = env.reset(seed=2)
    sizes = {a: len(observe_resco(env.snapshots[a][0])) for a in env.possible_agents}
    while env.agents:
        obs, rewards, _, _, _ = env.step({a: 0 for a in env.agents})
        for k, agent in enumerate(env.possible_agents):
            space = env.observation_space(agent)
            assert space.contains(obs[agent]) and np.isinf(space.high).all()
            assert np.array_equal(obs[agent][:sizes[agent]], observe_resco(env.snapshots[agent][-1]))
            assert obs[agent][-3 + k] == 1 and -4 <= rewards[agent] <= 0
    env.close()
    assert len({env.observation_space(a).shape for a in env.possible_agents}) == 1


def test_the_kits_rewards_are_the_same_whatever_the_observation():
    rewards = {}
    for observation in ("kit", "resco"):
        env = tsc_kit.make_env(reward="momentum", observation=observation, episode_s=SHORT, seed=4)
        env.reset()
        for k in range(SHORT // env.delta_t):
            env.step(k // 4 % 2)
        rewards[observation] = {name: tsc_kit.score(env.snapshots, name) for name in ("momentum", "co2", "waiting")}
        assert np.array_equal(env.rewards, rewards[observation]["momentum"])
        env.close()
    for name in ("momentum", "co2", "waiting"):
        assert np.array_equal(rewards["kit"][name], rewards["resco"][name]) and rewards["kit"][name].any()


def test_a_bad_observation_is_refused_before_sumo_starts(monkeypatch):
    monkeypatch.setattr(sumo, "start", lambda *a, **k: pytest.fail("SUMO started"))
    with pytest.raises(ValueError, match=r"observation='drq_norm': choose one of \['kit', 'resco'\]"):
        tsc_kit.make_env(observation="drq_norm")
    with pytest.raises(ValueError, match="choose one of"):
        tsc_kit.make_network_env("arterial3", observation="RESCO")
    with pytest.raises(ValueError, match="choose one of"):
        tsc_kit.SimOptions(observation=None)
    assert tsc_kit.SimOptions().observation == "kit"


def test_the_kits_count_is_rescos_own_loop_run_beside_it():
    """RESCO's Signal.observe and get_vehicles (traffic_signal.py), run on the live cologne1 simulation
    with SUMO's public API after every decision: the same vehicles seen and the same waits."""
    import libsumo

    env = tsc_kit.make_env(**{**tsc_kit.resco_scenario("cologne1"), "episode_s": 600}, isolated=False,  # read here
                           reward="resco-wait",
                           observation="resco")
    waiting_times, last_step = {}, set()

    def rescos_observe():  # Signal.observe's wait count, line by line, with its detectors' 200 m
        nonlocal last_step
        all_vehicles, waits = set(), {}
        for lane in env.intersection.in_lanes:  # RESCO's signal.lanes on cologne1 (its signal_config)
            for vehicle in libsumo.lane.getLastStepVehicleIDs(lane):
                path = libsumo.vehicle.getNextTLS(vehicle)
                if not (path and path[0][2] <= 200):
                    continue
                all_vehicles.add(vehicle)
                if vehicle in waiting_times:
                    waiting_times[vehicle] += env.delta_t
                elif libsumo.vehicle.getWaitingTime(vehicle) > 0:
                    waiting_times[vehicle] = libsumo.vehicle.getWaitingTime(vehicle)
                waits[vehicle] = waiting_times.get(vehicle, 0)
        for vehicle in last_step - all_vehicles:
            waiting_times.pop(vehicle, None)
        last_step = all_vehicles
        s = env.snapshots[-1]
        assert {v: w for v, w, seen in zip(s.veh_id, s.resco_wait, s.resco_seen) if seen} == waits, s.time_s
        return sum(w > 0 for w in waits.values())

    env.reset(seed=3)
    compared = rescos_observe()
    for k in range(60):
        env.step(k // 3 % 4)
        compared += rescos_observe()
    env.close()
    assert compared > 100  # many waiting vehicle-steps compared, not only zeros
