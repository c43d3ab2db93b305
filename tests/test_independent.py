"""Independent DQN per signal (RESCO's IDQN): own spaces, SB3's learn() step for step, seeds, evaluation,
save/load, the study engine, the RESCO study, and the errors before SUMO starts."""

import json

import numpy as np
import pandas as pd
import pytest
import torch

import tsc_kit
from tsc_kit.independent import Lockstep, run_lockstep, train_independent
from tsc_kit.models import IndependentModels
from tsc_kit.sb3_models import normalized
from tsc_kit.settings import TABLE_I
from tsc_kit.sim.metrics import METRICS
from tsc_kit.sim.scenario import NET_FILE
from tsc_kit.studies import resco
from tsc_kit.studies.engine import run_study
from tsc_kit.studies.study import ConstantAction, Scenario, Study, checkpoint_path
from tsc_kit.vec_envs import shared_policy_env, signal_env

SEEDS = tsc_kit.EVAL_SEEDS[:2]
SHORT = {"episode_s": 100}  # 20 decisions of 5 s on the kit's nets


def cologne3(episode_s=100):
    return {**tsc_kit.resco_scenario("cologne3"), "episode_s": episode_s}


def same_weights(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


@pytest.fixture(scope="module")
def arterial():
    """Three signals, 120 decisions of all signals (40 each, two episodes), the learning curve on one seed."""
    return train_independent("queue", net="arterial3", seed=7, total_timesteps=120, checkpoint_every=1,
                             curve_seeds=SEEDS[:1], validation_seeds=(), env_options=SHORT, progress_bar=False)


def test_every_signal_has_its_own_dqn_with_its_own_spaces():
    result = train_independent("waiting", env_options=cologne3(), seed=0, total_timesteps=60, curve_seeds=(),
                               validation_seeds=(), progress_bar=False)
    models = result.model
    env = tsc_kit.make_network_env(**cologne3())
    try:
        assert list(models) == env.possible_agents
        for agent, model in models.items():
            assert model.observation_space.shape == env.observation_space(agent).shape
            assert model.action_space.n == env.action_space(agent).n
        assert len({m.action_space.n for m in models.values()}) > 1  # cologne3: 3 and 4 greens
        assert len({m.observation_space.shape for m in models.values()}) == 3
    finally:
        env.close()
    assert models.name == "idqn-waiting" and models.num_timesteps == 60
    for model in models.values():  # 20 decisions each, Table I's schedules on its own steps
        assert model.num_timesteps == 20 and model._n_updates == 20 and model.replay_buffer.pos == 20
        assert model.exploration_rate == TABLE_I.exploration_final_eps
    assert len(result.training_episodes) == 2  # 10 decisions of 10 s per 100 s episode


@pytest.mark.parametrize("normalize", [False, True])
def test_the_lockstep_loop_is_sb3_learn_step_for_step(normalize):
    """On one signal the lockstep gives the weights, buffer and schedules of DQN.learn() on the same env,
    across episode ends (20 decisions each), with a train_freq of 3 and the reward normalization."""
    from stable_baselines3 import DQN

    options = {**TABLE_I.sb3_keywords(), "buffer_size": 100, "target_update_interval": 20, "train_freq": 3}
    scenario = dict(net_file=NET_FILE, reward="queue", **SHORT)
    env = tsc_kit.make_network_env(**scenario)
    venv = shared_policy_env(env)
    learned = DQN("MlpPolicy", normalized(venv, 0.99) if normalize else venv, seed=3, device="cpu", **options)
    learned.learn(45)
    env.close()
    env = tsc_kit.make_network_env(**scenario)
    lockstep = Lockstep(env, 3)
    venv = signal_env(lockstep, "C")
    mine = DQN("MlpPolicy", normalized(venv, 0.99) if normalize else venv, seed=3, device="cpu", **options)
    run_lockstep({"C": mine}, lockstep, 45)
    env.close()
    assert mine.num_timesteps == learned.num_timesteps == 45 and mine._n_updates == learned._n_updates == 15
    assert mine._episode_num == learned._episode_num == 2
    assert same_weights(mine.policy.state_dict(), learned.policy.state_dict())
    for field in ("observations", "next_observations", "actions", "rewards", "dones", "timeouts"):
        assert np.array_equal(getattr(mine.replay_buffer, field)[:45], getattr(learned.replay_buffer, field)[:45])


def test_the_same_seed_gives_the_same_weights(arterial):
    again = train_independent("queue", net="arterial3", seed=7, total_timesteps=120, curve_seeds=(),
                              validation_seeds=(), env_options=SHORT, progress_bar=False)
    other = train_independent("queue", net="arterial3", seed=8, total_timesteps=120, curve_seeds=(),
                              validation_seeds=(), env_options=SHORT, progress_bar=False)
    for agent in arterial.model:
        assert same_weights(arterial.model.weights()[agent], again.model.weights()[agent])
        assert not same_weights(arterial.model.weights()[agent], other.model.weights()[agent])
    start = arterial.untrained_weights  # the signals start from different weights (seeded by their index)
    assert not same_weights(start["A1"], start["A2"]) and not same_weights(start["A1"], arterial.model.weights()["A1"])
    pd.testing.assert_frame_equal(arterial.training_episodes, again.training_episodes)
    assert list(arterial.training_episodes["episode_seed"])[0] == 7  # the first demand seed is the seed


def test_the_learning_curve_is_the_networks_metrics_at_each_point(arterial):
    curve = arterial.learning_curve
    assert list(curve["timesteps"]) == [0, 60, 120] and set(curve["method"]) == {"idqn-queue"}  # every episode
    assert set(METRICS) <= set(curve.columns) and (curve["train_seed"] == 7).all()
    models = arterial.model
    final = models.weights()
    models.set_weights(arterial.untrained_weights)  # the curve's first point is the untrained models
    try:
        start = tsc_kit.evaluate(models, net="arterial3", seeds=SEEDS[:1], **SHORT).rows
    finally:
        models.set_weights(final)
    assert start["delay_s"].iloc[0] == pytest.approx(curve["delay_s"].iloc[0], rel=1e-12)
    end = tsc_kit.evaluate(models, net="arterial3", seeds=SEEDS[:1], **SHORT).rows
    assert end["delay_s"].iloc[0] == pytest.approx(curve["delay_s"].iloc[-1], rel=1e-12)


def test_evaluate_runs_one_model_per_signal_and_saved_folders_give_the_same_actions(arterial, tmp_path):
    arterial = arterial.model
    rows = tsc_kit.evaluate(arterial, net="arterial3", seeds=SEEDS, **SHORT).rows
    assert list(rows.columns) == ["method", "traffic", "eval_seed", *METRICS]
    assert list(rows["method"]) == ["idqn-queue"] * 2 and (rows["throughput"] > 0).all()
    folder = arterial.save(tmp_path / "idqn")
    assert sorted(p.name for p in folder.iterdir()) == ["A1.zip", "A2.zip", "A3.zip", "signals.json"]
    loaded = tsc_kit.load_model(folder)
    assert isinstance(loaded, IndependentModels) and list(loaded) == list(arterial)
    rng = np.random.default_rng(0)
    for _ in range(20):
        obs = {a: rng.random(m.observation_space.shape, dtype=np.float32) for a, m in arterial.items()}
        assert loaded.act(obs) == arterial.act(obs)
    for policy in (folder, str(folder), dict(arterial.models)):  # the folder, its name, a plain dict
        again = tsc_kit.evaluate(policy, net="arterial3", seeds=SEEDS, name="idqn-queue", **SHORT).rows
        pd.testing.assert_frame_equal(again, rows)


def test_saved_file_names_are_safe_for_any_traffic_light_id(arterial, tmp_path):
    arterial = arterial.model
    ids = ["cluster_1234_5678", "GS:cluster/1#2", "GS_cluster_1_2"]
    models = IndependentModels(dict(zip(ids, arterial.models.values())))
    folder = models.save(tmp_path / "odd")
    files = json.loads((folder / "signals.json").read_text())["signals"]
    assert len(set(files.values())) == 3 and all(f.replace("_", "").replace(".", "").isalnum() for f in files.values())
    assert list(IndependentModels.load(folder)) == ids


def test_a_constant_action_runs_on_signals_with_different_greens():
    """Past a signal's own greens a constant keeps its green, as shared_spaces=True does: the same episodes."""
    own = tsc_kit.evaluate(ConstantAction(3), seeds=[1], **cologne3(120)).rows
    shared = tsc_kit.evaluate(ConstantAction(3), seeds=[1], shared_spaces=True, **cologne3(120)).rows
    pd.testing.assert_frame_equal(own, shared)


def test_bad_inputs_name_the_problem_and_the_fix_before_sumo_starts(arterial):
    arterial = arterial.model
    with pytest.raises(ValueError, match=r"unknown algo 'ppo'.*train_network"):
        train_independent("queue", "ppo", net="arterial3")
    with pytest.raises(ValueError, match="which network"):
        train_independent("queue")
    with pytest.raises(ValueError, match=r"one signal.*train_agent\('dqn'"):
        train_independent("queue", env_options={"net_file": NET_FILE})
    with pytest.raises(TypeError, match="did you mean 'learning_rate'"):
        train_independent("queue", net="arterial3", learning_rte=1e-3)
    with pytest.raises(TypeError, match="env_options"):
        train_independent("queue", net="arterial3", episode_s=100)
    with pytest.raises(ValueError, match="unknown network 'arterial4'"):
        train_independent("queue", net="arterial4")
    with pytest.raises(ValueError, match="one signal"):
        tsc_kit.evaluate(arterial, seeds=SEEDS[:1], **SHORT)  # the kit's one intersection
    with pytest.raises(ValueError, match="another network"):
        tsc_kit.evaluate(arterial, net="grid2x2", seeds=SEEDS[:1], **SHORT)
    with pytest.raises(ValueError, match=r"'idqn-queue' trains one DQN per signal.*'dqn-queue'"):
        Study("x", (Scenario("homogeneous"),), ("idqn-queue",), train_seeds=(0,))
    with pytest.raises(ValueError, match="idqn"):
        Study("x", (Scenario("homogeneous"),), ("iqdn-queue",), train_seeds=(0,))


def test_the_rescos_study_has_idqn_beside_the_shared_dqn_on_networks():
    study = resco.resco_study("full")
    agents = {sc.net: sc.agents for sc in study.scenarios if sc.agents}
    assert agents["cologne3"] == agents["grid4x4"] == ("dqn-waiting", "idqn-waiting")
    assert "idqn-waiting" not in agents["cologne1"] and "idqn-waiting" not in agents["ingolstadt1"]
    assert ("idqn-waiting", "dqn-waiting") in study.pairs
    assert resco.KIT_FOR["idqn-waiting"] == resco.KIT_FOR["dqn-waiting"] == "IDQN"
    assert resco.kit_idqn("cologne3") == "idqn-waiting" and resco.kit_idqn("cologne1") == "dqn-waiting"
    smoke = resco.resco_study("smoke")
    assert any("idqn-waiting" in (sc.agents or ()) for sc in smoke.scenarios)


def test_the_study_engine_trains_checks_and_checkpoints_an_idqn(tmp_path):
    study = Study("tiny", (Scenario("homogeneous", 1.0, "arterial3", 40),), ("idqn-queue", "max-pressure"),
                  train_seeds=(0,), eval_seeds=SEEDS, total_timesteps=48, checkpoint_every=1, curve_seeds=SEEDS[:1],
                  pairs=(("idqn-queue", "max-pressure"),))
    rows = run_study(study, tmp_path, progress=False)
    agent = rows[rows["method"] == "idqn-queue"]
    assert len(agent) == 2 and agent["learned"].notna().all()
    checks = pd.read_csv(tmp_path / "checks.csv")
    assert {"untrained idqn-queue", "constant-0", "constant-1"} == set(checks["method"])
    assert pd.read_csv(tmp_path / "agents.csv")["method"].tolist() == ["idqn-queue"]
    assert list(pd.read_csv(tmp_path / "learning_curves.csv")["timesteps"].unique()) == [0, 24, 48]
    folder = checkpoint_path(tmp_path, study.scenarios[0], "idqn-queue", 0)
    assert (folder / "signals.json").is_file() and len(list(folder.glob("*.zip"))) == 3
    again = tsc_kit.evaluate(folder, seeds=SEEDS, name="idqn-queue", **study.scenarios[0].env_options).rows
    for metric in METRICS:
        assert np.allclose(again[metric], agent[metric]), metric


@pytest.mark.slow  # two processes
def test_parallel_evaluation_gives_the_serial_rows(arterial):
    arterial = arterial.model
    serial = tsc_kit.evaluate(arterial, net="arterial3", seeds=SEEDS, **SHORT).rows
    parallel = tsc_kit.evaluate(arterial, net="arterial3", seeds=SEEDS, jobs=2, **SHORT).rows
    pd.testing.assert_frame_equal(parallel, serial)
