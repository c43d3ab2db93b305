"""Re-scoring recorded rollouts (tsc_kit.rewards): other rewards, weights and masses, without SUMO."""

import numpy as np
import pytest

import tsc_kit
from tsc_kit import rewards
from tsc_kit.state import empty_snapshot


def test_score_reproduces_the_env_rewards():
    for reward in ("momentum", "diff-waiting"):
        env = tsc_kit.make_env(seed=2, traffic="heterogeneous", reward=reward, episode_s=100)
        tsc_kit.run_episode(env, lambda s: int(s.time_s // 15) % 2)
        assert rewards.score(env.snapshots, reward) == pytest.approx(env.rewards, abs=1e-12)
        assert rewards.score(env.snapshots, env.reward_fn) == pytest.approx(env.rewards, abs=1e-12)
        env.close()


def test_masses_rescale_the_momentum(rollouts):
    snapshots = rollouts["flicker"]
    momentum = rewards.score(snapshots, "momentum")
    masses = rewards.masses_of(rollouts)
    assert masses == {"car": 1500, "truck": 8000, "bus": 12000, "motorcycle": 200}
    as_cars = rewards.score(snapshots, "momentum", {t: 1500.0 for t in masses})
    assert as_cars == pytest.approx(rewards.score(snapshots, "speed"))
    doubled = rewards.score(snapshots, "momentum", {t: 2 * m for t, m in masses.items()})
    assert doubled == pytest.approx(2 * momentum)
    assert rewards.score(snapshots, "queue", {"truck": 1e5}) == pytest.approx(rewards.score(snapshots, "queue"))


def test_diff_waiting_telescopes(rollouts):
    s = rollouts["hold"]
    assert rewards.score(s, "diff-waiting").sum() == pytest.approx(s[0].total_waiting - s[-1].total_waiting)


def test_score_of_a_hand_made_rollout():
    before = empty_snapshot(veh_lane=np.array([0, 1]), speed=np.array([0.0, 10.0]), mass=np.array([1500.0, 3000.0]),
                            waiting=np.array([4.0, 0.0]), veh_type=("car", "truck"))
    now = empty_snapshot(veh_lane=np.array([0]), speed=np.array([2.0]), mass=np.array([1500.0]),
                         waiting=np.array([1.0]), veh_type=("car",))
    assert list(rewards.score([before, now], "momentum")) == [2.0]
    assert list(rewards.score([before, now], "diff-waiting")) == [3.0]
    assert list(rewards.score([before], "momentum")) == []


def test_score_table(rollouts):
    table = rewards.score_table(rollouts)
    assert list(table.index) == ["flicker", "hold"] and list(table.columns) == list(tsc_kit.REWARDS)
    assert table.loc["hold", "queue"] == pytest.approx(rewards.score(rollouts["hold"], "queue").mean())
    small = rewards.score_table(rollouts, ["momentum"], masses={"truck": 1500})
    assert list(small.columns) == ["momentum"]


def test_combined_scores(rollouts):
    plain = rewards.combined_scores(rollouts, {"momentum": 1.0}, normalise=False)
    assert plain["hold"] == pytest.approx(rewards.score(rollouts["hold"], "momentum"))
    mixed = rewards.combined_scores(rollouts, {"momentum": 1.0, "queue": 0.5, "waiting": 0.0}, normalise=False)
    expected = rewards.score(rollouts["flicker"], "momentum") + 0.5 * rewards.score(rollouts["flicker"], "queue")
    assert mixed["flicker"] == pytest.approx(expected)
    scaled = rewards.combined_scores(rollouts, {"waiting": 1.0}, normalise=True)
    pooled = np.concatenate(list(scaled.values()))
    assert pooled.std() == pytest.approx(1.0)
    nothing = rewards.combined_scores(rollouts, {"momentum": 0.0})
    assert all(len(v) == len(rollouts[k]) - 1 and not v.any() for k, v in nothing.items())


def test_class_contributions_add_up_to_the_momentum(rollouts):
    snapshots = rollouts["hold"]
    parts = rewards.class_contributions(snapshots)
    assert set(parts.index) == {"car", "truck", "bus", "motorcycle"}
    assert parts.sum() == pytest.approx(rewards.score(snapshots, "momentum").mean())
    as_cars = rewards.class_contributions(snapshots, {t: 1500.0 for t in parts.index})
    assert as_cars.sum() == pytest.approx(rewards.score(snapshots, "speed").mean())
    heavier = rewards.class_contributions(snapshots, {"bus": 24000.0})
    assert heavier["bus"] == pytest.approx(2 * parts["bus"]) and heavier["car"] == pytest.approx(parts["car"])
    fixed = rewards.class_contributions(snapshots, types=["bus", "bicycle"])
    assert list(fixed.index) == ["bus", "bicycle"] and fixed["bicycle"] == 0


def test_class_contributions_of_a_hand_made_step():
    before = empty_snapshot()
    now = empty_snapshot(veh_lane=np.array([0, 1]), speed=np.array([2.0, 4.0]), mass=np.array([1500.0, 12000.0]),
                         waiting=np.zeros(2), veh_type=("car", "bus"))
    parts = rewards.class_contributions([before, now, before])  # the last step has no vehicle: 0
    assert parts.to_dict() == pytest.approx({"car": 0.5 * 2.0 / 2, "bus": 0.5 * 8 * 4.0 / 2})


def test_class_shares(rollouts):
    shares = rewards.class_shares(rollouts, co2_share={"car": 3, "truck": 1, "bus": 1, "motorcycle": 0})
    assert list(shares.columns) == ["vehicles", "momentum", "speed", "CO2"]
    assert shares.sum().to_numpy() == pytest.approx(np.ones(4))
    assert shares.loc["car", "CO2"] == pytest.approx(0.6)
    heavy = shares.loc[["truck", "bus"]].sum()
    assert heavy["momentum"] > heavy["vehicles"] and shares.loc["motorcycle", "momentum"] < 0.05
    assert "CO2" not in rewards.class_shares(rollouts).columns
