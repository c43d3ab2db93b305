"""The gymnasium environment: API, timing rules second by second, determinism, reliability."""

import itertools
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import tsc_kit
from tsc_kit.sim import sumo
from tsc_kit.sim.scenario import NET_FILE, Intersection
from tsc_kit.state import observation_space


def rollout(env, actions, seed):
    obs, _ = env.reset(seed=seed)
    trace = [obs]
    info = {}
    for a in actions:
        obs, reward, terminated, truncated, info = env.step(a)
        trace.append(obs)
        if truncated:
            break
    return np.array(trace), list(env.rewards), info


def green_runs(signal, x):
    """(state, seconds) runs of the per-second signal states SUMO showed."""
    return [(state, len(list(group))) for state, group in itertools.groupby(signal)]


def test_passes_gymnasium_env_checker():
    env = tsc_kit.make_env(episode_s=100)
    check_env(env, skip_render_check=True)
    env.close()


def test_the_observation_space_is_the_one_of_observe():
    env = tsc_kit.make_env(episode_s=20)
    obs, _ = env.reset(seed=1)
    space = observation_space(env.intersection)  # what both envs build their spaces from
    assert env.observation_space == space and space.contains(obs) and not env.is_network
    assert np.array_equal(obs, tsc_kit.observe(env.snapshots[0]))
    env.close()


def test_registered_for_gymnasium_make():
    env = gym.make("tsc_kit/Intersection-v0", reward="queue", episode_s=50)
    obs, _ = env.reset(seed=3)
    assert env.observation_space.contains(obs)
    env.close()


def test_episode_is_200_steps_of_5_seconds_then_truncated():
    env = tsc_kit.make_env(seed=0)
    obs, info = env.reset()
    assert info["time_s"] == 0.0 and info["episode_seed"] == 0
    for k in range(1, 201):
        obs, reward, terminated, truncated, info = env.step(k % 2)
        assert info["time_s"] == 5.0 * k and not terminated
        assert truncated == (k == 200)
    assert set(tsc_kit.METRICS) <= set(info)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(0)
    env.close()


def test_timing_rules_observed_second_by_second():
    env = tsc_kit.make_env(seed=11)
    x = env.intersection
    rng = np.random.default_rng(0)
    env.reset()
    for _ in range(200):
        env.step(int(rng.integers(2)))
    runs = green_runs(env.series()["signal"], x)
    assert sum(n for _, n in runs) == 1000
    for k, (state, n) in enumerate(runs):
        if state in x.greens:
            assert n <= 50, "no green lasts more than max green"
            if 0 < k < len(runs) - 1:
                assert n >= 5, "a green is never cut before min green"
        else:
            assert "y" in state and n == 2, "every change goes through a 2 s yellow"
            assert runs[k - 1][0] != runs[k + 1][0], "a yellow separates two different greens"
    assert env.metrics()["phase_switches"] == sum(1 for s, _ in runs if "y" in s)
    env.close()


def test_early_change_is_refused_and_max_green_is_enforced():
    env = tsc_kit.make_env(seed=1)
    env.reset()
    _, _, _, _, info = env.step(1)  # t=0: green 0 has run 0 s < 5 s min green
    assert info["refused"] and info["green"] == 0
    _, _, _, _, info = env.step(1)  # green 0 has run 5 s: the change goes ahead (2 s yellow)
    assert not info["refused"] and info["green"] == 1
    assert env.snapshots[-1].green_time_s == 3.0
    _, _, _, _, info = env.step(0)  # green 1 has run 3 s: refused
    assert info["refused"] and info["green"] == 1
    for _ in range(40):  # the agent insists on phase 1: the signal still moves on at 50 s
        env.step(1)
    runs = green_runs(env.series()["signal"], env.intersection)
    assert max(n for s, n in runs if s in env.intersection.greens) == 50
    env.close()


def test_custom_timings_are_keywords():
    env = tsc_kit.make_env(seed=2, delta_t=10, yellow_s=3, min_green_s=10, max_green_s=30, episode_s=300)
    env.reset()
    steps = 0
    truncated = False
    while not truncated:
        _, _, _, truncated, _ = env.step(steps % 2)
        steps += 1
    assert steps == 30
    runs = green_runs(env.series()["signal"], env.intersection)
    assert all(n == 3 for s, n in runs if "y" in s)
    assert max(n for s, n in runs if s in env.intersection.greens) <= 30
    env.close()


def test_same_seed_same_actions_bit_identical():
    actions = [0, 1, 1, 0, 1, 0, 0, 1] * 10
    env = tsc_kit.make_env(traffic="heterogeneous")
    obs1, rew1, info1 = rollout(env, actions, seed=42)
    series1 = env.series()
    obs2, rew2, info2 = rollout(env, actions, seed=42)
    assert np.array_equal(obs1, obs2) and rew1 == rew2
    assert series1.equals(env.series())
    obs3, rew3, _ = rollout(env, actions, seed=43)
    assert not np.array_equal(obs1, obs3)
    env.close()


def test_reset_without_seed_draws_new_training_demand():
    env = tsc_kit.make_env(seed=5, episode_s=20)
    seeds = [env.reset()[1]["episode_seed"] for _ in range(4)]
    assert seeds[0] == 5 and len(set(seeds)) == 4
    assert all(s < min(tsc_kit.EVAL_SEEDS) for s in seeds)
    again = tsc_kit.make_env(seed=5, episode_s=20)
    assert [again.reset()[1]["episode_seed"] for _ in range(4)] == seeds
    env.close()
    again.close()


def test_env_reward_equals_the_reward_of_its_snapshots():
    for name, fn in tsc_kit.REWARDS.items():
        env = tsc_kit.make_env(reward=name, traffic="heterogeneous", episode_s=300)
        rollout(env, [1, 1, 0, 0, 0] * 12, seed=9)
        recomputed = [fn(now, before) for before, now in zip(env.snapshots, env.snapshots[1:])]
        assert recomputed == env.rewards, name
        env.close()


def test_snapshot_masses_come_from_sumo():
    env = tsc_kit.make_env(traffic="heterogeneous", episode_s=200)
    rollout(env, [0, 1] * 20, seed=3)
    masses = {(t, m) for s in env.snapshots for t, m in zip(s.veh_type, s.mass)}
    assert masses == {("car", 1500.0), ("truck", 8000.0), ("bus", 12000.0), ("motorcycle", 200.0)}
    env.close()


def test_envs_live_side_by_side_each_in_its_own_process():
    first, second = tsc_kit.make_env(episode_s=50), tsc_kit.make_env(episode_s=50)
    alone = tsc_kit.make_env(episode_s=50)
    rollout(alone, [0, 1, 1, 0] * 2, seed=1)
    expected = (list(alone.rewards), alone.metrics())
    alone.close()
    first.reset(seed=1)
    second.reset(seed=2)
    for action in [0, 1, 1, 0] * 2:  # in turn, as SB3's EvalCallback or PettingZoo's seed test do
        first.step(action)
        second.step(1 - action)
    assert (first.rewards, first.metrics()) == expected
    assert first.in_simulation(os.getpid) != second.in_simulation(os.getpid) != os.getpid()
    first.close()
    second.close()


def test_a_second_env_in_this_process_takes_over_and_the_first_says_why():
    first = tsc_kit.make_env(episode_s=50, isolated=False)
    first.reset(seed=1)
    first.step(0)
    second = tsc_kit.make_env(episode_s=50, isolated=False)
    second.reset(seed=2)
    with pytest.raises(sumo.SimulationTakenOver, match="libsumo runs one per process.*env.resume"):
        first.step(0)
    second.step(0)  # the newer one works
    first.reset(seed=1)  # and the older one can start again
    first.step(0)
    first.close()
    second.close()


def test_resume_replays_the_episode_to_where_it_was():
    env = tsc_kit.make_env(traffic="heterogeneous", episode_s=100, isolated=False)
    env.reset(seed=8)
    for a in [0, 1, 1, 0, 1]:
        env.step(a)
    before = (list(env.rewards), env.snapshots[-1], env.metrics(), env.series())
    assert env.resume() is False  # it still owns the simulation
    other = tsc_kit.make_env(episode_s=50, isolated=False)
    other.reset(seed=1)
    assert env.resume() is True
    assert env.rewards == before[0] and env.metrics() == before[2] and env.series().equals(before[3])
    assert np.array_equal(env.snapshots[-1].speed, before[1].speed) and env.snapshots[-1].time_s == 25
    env.step(0)  # and it goes on
    with pytest.raises(sumo.SimulationTakenOver):
        other.step(0)
    env.close()
    other.close()


def test_an_interrupted_step_ends_only_the_worker_and_resume_replays_it(monkeypatch):
    env = tsc_kit.make_env(traffic="heterogeneous", episode_s=100)
    rollout(env, [0, 1, 1], seed=8)
    before = (list(env.rewards), env.metrics())
    pid = env.in_simulation(os.getpid)

    def interrupted(*args):
        raise KeyboardInterrupt  # as if the user pressed stop while SUMO ran
    monkeypatch.setattr(env._run._conn, "recv_bytes", interrupted)
    with pytest.raises(KeyboardInterrupt):
        env.step(0)
    monkeypatch.undo()
    with pytest.raises(sumo.SimulationGone, match="env.resume"):
        env.step(0)
    assert env.resume() is True and (env.rewards, env.metrics()) == before
    assert env.in_simulation(os.getpid) != pid
    env.close()


def test_bring_your_own_intersection(tmp_path):
    nodes = tmp_path / "t.nod.xml"
    nodes.write_text('<nodes><node id="J" x="0" y="0" type="traffic_light"/><node id="A" x="-150" y="0"/>'
                     '<node id="B" x="150" y="0"/><node id="D" x="0" y="-150"/></nodes>')
    edges = tmp_path / "t.edg.xml"
    edges.write_text("<edges>" + "".join(
        f'<edge id="{a}{b}" from="{a}" to="{b}" numLanes="1" speed="13.9"/>'
        for a, b in [("A", "J"), ("J", "A"), ("B", "J"), ("J", "B"), ("D", "J"), ("J", "D")]) + "</edges>")
    net = tmp_path / "t.net.xml"
    subprocess.run([str(sumo.binary("netconvert")), "-n", str(nodes), "-e", str(edges), "-o", str(net),
                    "--no-turnarounds", "--no-warnings"], check=True, capture_output=True)
    routes = tmp_path / "t.rou.xml"
    routes.write_text('<routes><flow id="f" from="AJ" to="JB" begin="0" end="100" period="4"/>'
                      '<flow id="g" from="DJ" to="JA" begin="0" end="100" period="6"/></routes>')
    env = tsc_kit.make_env(net_file=net, route_file=routes, reward="queue", episode_s=100)
    assert env.action_space.n == len(Intersection.from_net(net).greens) >= 2
    check_env(env, skip_render_check=True)
    _, _, info = rollout(env, [0, 1] * 10, seed=0)
    assert info["throughput"] > 10
    env.close()


@pytest.mark.parametrize("kwargs, message", [
    (dict(reward="speedy"), "unknown reward 'speedy'.*momentum"),
    (dict(traffic="rush-hour"), "unknown traffic 'rush-hour'.*heterogeneous"),
    (dict(min_green_s=60), "min_green_s=60 is above max_green_s=50"),
    (dict(delta_t=0), "must both be positive"),
    (dict(yellow_s=6), "yellow_s=6 must be between 0 and delta_t=5"),
    (dict(delta_t=2.5), "whole seconds"),
    (dict(episode_s=1002), "not a multiple of delta_t"),
    (dict(traffic={"car": 0.5, "bus": 0.3}), "sum to 0.8"),
    (dict(traffic={"car": (1.0, -5)}), "mass > 0"),
    (dict(net_file="nowhere.net.xml"), "does not exist"),
    (dict(route_file="nowhere.rou.xml"), "does not exist"),
    (dict(tls_program="fixed"), "tls_program='fixed'"),
])
def test_bad_input_is_refused_before_sumo_starts(kwargs, message, tmp_path):
    owner_before = sumo._owner
    workdirs = Path(tempfile.gettempdir()).glob("tsc_kit_*")
    before = set(workdirs)
    with pytest.raises((ValueError, FileNotFoundError), match=message):
        tsc_kit.make_env(**kwargs)
    assert sumo._owner is owner_before, "no simulation was started or closed"
    new = set(Path(tempfile.gettempdir()).glob("tsc_kit_*")) - before  # (a collected env may remove its own)
    assert not new, f"nothing was written, but {new} appeared"


@pytest.mark.parametrize("content, message", [
    ("<net><edge id='x'", "not a SUMO network .* no version attribute"),
    ("<net version='1.20'><edge id='x'", "not a SUMO network .* not well-formed XML"),
    ("<routes/>", "its root element is <routes>, not <net>"),
    ("<net><location/></net>", "no version attribute"),
    ('<net version="1.20"><edge id="a"><lane id="a_0"/></edge></net>', "lacks the attribute 'speed'"),
])
def test_a_malformed_net_says_what_is_wrong(content, message, tmp_path):
    net = tmp_path / "bad.net.xml"
    net.write_text(content)
    with pytest.raises(ValueError, match=message):
        tsc_kit.make_env(net_file=net)


def test_malformed_route_files_are_refused(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text("<net><edge id='x'")
    with pytest.raises(ValueError, match="not valid XML"):
        tsc_kit.make_env(route_file=bad)
    wrong = tmp_path / "wrong.rou.xml"
    wrong.write_text('<routes><vehicle id="v" depart="0"><route edges="N2C nowhere"/></vehicle></routes>')
    with pytest.raises(ValueError, match="nowhere"):
        tsc_kit.make_env(route_file=wrong)
    with pytest.raises(ValueError, match="root <net>"):
        tsc_kit.make_env(route_file=NET_FILE)


@pytest.mark.parametrize("call", [
    lambda: tsc_kit.make_env(delta_time=5),
    lambda: tsc_kit.evaluate("max-pressure", delta_time=5),
    lambda: tsc_kit.train_dqn(delta_time=5),
    lambda: tsc_kit.train_dqn(env_options={"delta_time": 5}),
], ids=["make_env", "evaluate", "train_dqn", "train_dqn-env_options"])
def test_an_unknown_keyword_names_the_closest_before_sumo_starts(call):
    owner_before = sumo._owner
    with pytest.raises(TypeError, match=r"'delta_time' \(did you mean 'delta_t'\?.*its keywords are "):
        call()
    assert sumo._owner is owner_before


def test_evaluate_says_seeds_for_seed():
    with pytest.raises(TypeError, match="seeds="):
        tsc_kit.evaluate("max-pressure", seed=3)


def test_metrics_before_the_first_reset_say_what_to_do():
    """Bug: env.metrics() / env.series() before reset() raised AttributeError."""
    env = tsc_kit.make_env(episode_s=20)
    with pytest.raises(RuntimeError, match="call env.reset"):
        env.metrics()
    with pytest.raises(RuntimeError, match="call env.reset"):
        env.series()
    env.reset(seed=0)
    assert env.metrics()["throughput"] == 0 and len(env.series()) == 0
    env.close()


def test_the_libsumo_fast_path_is_in_use_and_agrees_with_the_public_api():
    """sumo.fast() is libsumo's private flat module; this fails loudly if a libsumo release drops it."""
    import libsumo

    raw = sumo.fast()
    assert raw is libsumo._libsumo, "libsumo changed: tsc_kit.sim.sumo.fast() falls back to the slow public API"
    env = tsc_kit.make_env(episode_s=50, isolated=False)  # SUMO in this process, to read it here
    env.reset(seed=1)
    for _ in range(6):
        env.step(0)
    slow = sumo._Flat(libsumo)
    lane = env.intersection.in_lanes[0]
    assert raw.lane_getLastStepVehicleIDs(lane) == slow.lane_getLastStepVehicleIDs(lane)
    vehicles = libsumo.vehicle.getIDList()
    assert vehicles and [raw.vehicle_getSpeed(v) for v in vehicles] == [slow.vehicle_getSpeed(v) for v in vehicles]
    assert raw.trafficlight_getRedYellowGreenState("C") == libsumo.trafficlight.getRedYellowGreenState("C")
    env.close()


def test_bad_action_is_refused():
    env = tsc_kit.make_env(episode_s=20)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="choose 0..1"):
        env.step(2)
    env.close()


@pytest.mark.slow  # a fresh interpreter imports torch and SUMO: seconds; CI runs it
def test_import_has_no_side_effects_and_needs_no_sumo_home():
    code = ("import os, sys; os.environ.pop('SUMO_HOME', None); import tsc_kit; "
            "assert 'libsumo' not in sys.modules and 'SUMO_HOME' not in os.environ; "
            "env = tsc_kit.make_env(episode_s=10); env.reset(seed=0); env.step(0); print('ok')")
    env = {k: v for k, v in os.environ.items() if k != "SUMO_HOME"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120)
    assert out.stdout.strip() == "ok", out.stderr


def test_demand_scale_multiplies_every_rate_and_is_checked():
    counts = {}
    for scale in (1.0, 1.6):
        env = tsc_kit.make_env(episode_s=1000, demand_scale=scale)
        info = tsc_kit.run_episode(env, "max-pressure", seed=1_000_002)
        counts[scale] = info["throughput"] + info["backlog"] + env.in_simulation(
            lambda: __import__("libsumo").vehicle.getIDCount())
        env.close()
    assert 1.45 < counts[1.6] / counts[1.0] < 1.75
    for bad in (0, -1, "2", True):
        with pytest.raises(ValueError, match="demand_scale"):
            tsc_kit.make_env(demand_scale=bad)


def test_the_co2_reward_sees_the_incoming_lanes_share_of_the_network_co2():
    env = tsc_kit.make_env(reward="co2", traffic="heterogeneous", episode_s=300)
    info = tsc_kit.run_episode(env, "fixed-time", seed=4)
    on_approaches = -sum(env.rewards)
    assert env.rewards == [-s.co2_g for s in env.snapshots[1:]]
    assert 0.3 * info["co2_g"] < on_approaches < info["co2_g"]  # the exits and the junction emit the rest
    env.close()


@pytest.mark.parametrize("make", [lambda: tsc_kit.make_env(seed=-3),
                                  lambda: tsc_kit.make_network_env("arterial3", seed=-1),
                                  lambda: tsc_kit.make_env().reset(seed=-2),
                                  lambda: tsc_kit.evaluate("max-pressure", seeds=[5, -1], episode_s=10)])
def test_a_negative_seed_is_refused_before_sumo_starts(make):
    """At construction (or before the first episode), with the problem and the fix, not at SUMO's start."""
    with pytest.raises(ValueError, match=r"-\d.*(a seed is a whole number >= 0|not a seed)"):
        make()
