"""tsc_kit.run_episode: the one episode runner, every kind of policy under one convention, hooks."""

import numpy as np
import pytest

import tsc_kit
from tsc_kit.policies import ControllerPolicy, FunctionPolicy, ModelPolicy, Policy, as_policy
from tsc_kit.reporting.render import FrameRecorder
from tsc_kit.sim import sumo

SHORT = {"episode_s": 60}


class ConstantModel:  # what stable-baselines3 offers: predict(obs) -> (action, state)
    def predict(self, obs, deterministic=True):
        return np.array([1]), None


def test_a_plain_function_gets_the_snapshot_and_runs_to_the_end():
    env = tsc_kit.make_env(seed=4, **SHORT)
    seen = []

    def flicker(snapshot):
        seen.append(snapshot)
        return 1 - snapshot.green

    info = tsc_kit.run_episode(env, flicker, seed=4)
    assert all(isinstance(s, tsc_kit.Snapshot) for s in seen) and len(seen) == 12
    assert seen == env.snapshots[:-1]  # each decision sees the latest snapshot
    assert info["time_s"] == 60 and set(tsc_kit.METRICS) <= set(info)
    assert info == {**info, **env.metrics()} and env.metrics()["phase_switches"] == 6
    env.close()


def test_a_step_budget_and_the_envs_own_seed_sequence():
    env = tsc_kit.make_env(seed=7, **SHORT)
    info = tsc_kit.run_episode(env, lambda s: 0, steps=3)
    assert info["time_s"] == 15 and env.actions == [0, 0, 0] and env.episode_seed == 7
    assert "throughput" not in info  # the episode is not over
    env.close()


def test_controllers_models_and_functions_are_one_kind_of_thing():
    class Model:  # what stable-baselines3 offers: predict(obs) -> (action, state)
        def predict(self, obs, deterministic=True):
            assert obs.shape == (19,) and deterministic
            return np.array([1]), None

    lqf = tsc_kit.make_controller("lqf")
    assert type(as_policy("lqf")) is type(as_policy(lqf)) is ControllerPolicy and as_policy(lqf).controller is lqf
    assert type(as_policy(Model())) is ModelPolicy and type(as_policy(lambda s: 0)) is FunctionPolicy
    assert isinstance(as_policy("lqf"), Policy) and as_policy(as_policy("lqf")).name == "lqf"
    assert as_policy("actuated").env_options == {"tls_program": "actuated"}
    env = tsc_kit.make_env(seed=1, **SHORT)
    tsc_kit.run_episode(env, Model(), seed=1)
    assert set(env.actions) == {1}
    mp = tsc_kit.make_controller("max-pressure")
    tsc_kit.run_episode(env, mp, seed=1)  # the runner calls controller.reset(env)
    assert mp.intersection is env.intersection
    env.close()


def test_on_a_network_each_signal_gets_its_own_controller_and_shares_a_function_or_model():
    controllers = as_policy("max-pressure").for_signals(["A1", "A2"])
    assert controllers["A1"].controller is not controllers["A2"].controller  # a controller keeps state
    hold = as_policy(lambda s: 0)
    assert all(p is hold for p in hold.for_signals(["A1", "A2"]).values())
    one_per_signal = as_policy({"A1": ConstantModel()})
    assert one_per_signal.needs_network and one_per_signal.env_options == {"shared_spaces": False}
    with pytest.raises(ValueError, match=r"no model for \['A2'\]"):
        one_per_signal.for_signals(["A1", "A2"])


def test_one_loop_runs_a_single_env_and_a_network_alike():
    seen = []
    hold = lambda snapshot: seen.append(snapshot) or snapshot.green
    single = tsc_kit.make_env(seed=3, **SHORT)
    info = tsc_kit.run_episode(single, hold, steps=4)
    assert info["time_s"] == 20 and seen == single.snapshots[:-1] and single.actions == [0] * 4
    single.close()
    network = tsc_kit.make_network_env("arterial3", seed=3, **SHORT)
    seen.clear()
    info = tsc_kit.run_episode(network, hold)
    assert info == {**info, **network.metrics()} and set(tsc_kit.METRICS) <= set(info)
    assert len(seen) == 3 * 12 and network.agents == [] and len(network.actions) == 12
    assert seen[:3] == [network.snapshots[a][0] for a in network.possible_agents]  # signal by signal
    network.close()


def test_hooks_record_from_the_reset_on_and_detach_at_the_end():
    env = tsc_kit.make_env(seed=2, **SHORT)
    frames = FrameRecorder(every_s=10)
    tsc_kit.run_episode(env, lambda s: 0, seed=2, hooks=[frames])
    assert [f.time_s for f in frames.frames] == [0, 10, 20, 30, 40, 50, 60]
    env.reset(seed=2)
    env.step(0)
    assert len(frames.frames) == 7
    env.close()


def test_the_same_episode_as_evaluate():
    env = tsc_kit.make_env(traffic="heterogeneous", seed=1_000_001, **SHORT)
    info = tsc_kit.run_episode(env, "fixed-time", seed=1_000_001)
    env.close()
    row = tsc_kit.evaluate("fixed-time", "heterogeneous", seeds=[1_000_001], **SHORT).rows.iloc[0]
    assert {k: row[k] for k in tsc_kit.METRICS} == {k: info[k] for k in tsc_kit.METRICS}


def test_a_bad_policy_fails_before_sumo_starts(monkeypatch):
    monkeypatch.setattr(sumo, "start", lambda *a, **k: pytest.fail("SUMO started"))
    env = tsc_kit.make_env(**SHORT)
    with pytest.raises(ValueError, match="unknown policy 'maxpressure'.*max-pressure"):
        tsc_kit.run_episode(env, "maxpressure")
    with pytest.raises(TypeError, match="function snapshot -> green phase"):
        tsc_kit.run_episode(env, 42)
