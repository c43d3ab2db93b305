"""train_dqn: Table I defaults, seeding, fresh demand every episode, checkpoints, validation, the TrainingResult."""

import pandas as pd
import pytest
import torch

import tsc_kit
from tsc_kit.checkpoints import VALIDATION_SEEDS, TrainingResult
from tsc_kit.settings import RESCO_DQN, TABLE_I
from tsc_kit.sim.metrics import METRICS
from tsc_kit.train import train_dqn

SHORT = {"episode_s": 100}  # 20 decisions per episode keep the file fast


def tiny(seed=0, steps=200, **options):
    options.setdefault("curve_seeds", ())
    options.setdefault("validation_seeds", ())
    return train_dqn("momentum", "homogeneous", seed, steps, progress_bar=False,
                     env_options=options.pop("env_options", SHORT), **options)


def weights(result):
    return {k: v.clone() for k, v in result.model.policy.state_dict().items()}


def test_defaults_are_the_papers_table_i():
    model = train_dqn(total_timesteps=10, curve_seeds=(), validation_seeds=(), progress_bar=False).model  # 1000 s
    assert isinstance(model, __import__("stable_baselines3").DQN)
    assert model.learning_rate == 1e-3 and model.gamma == 0.99
    assert model.target_update_interval == 500 and model.tau == 1.0
    assert model.exploration_initial_eps == 0.05 and model.exploration_final_eps == 0.01
    assert model.learning_starts == 0 and model.gradient_steps == 1
    assert model.train_freq.frequency == 1 and model.train_freq.unit.value == "step"
    assert model.buffer_size == TABLE_I.buffer_size and model.batch_size == 32
    layers = list(model.policy.q_net.q_net)
    assert [m.out_features for m in layers if isinstance(m, torch.nn.Linear)] == [64, 64, 2]
    assert sum(isinstance(m, torch.nn.ReLU) for m in layers) == 2
    assert model.env.get_attr("episode_s") == [1000] and model.env.get_attr("reward_name") == ["momentum"]


def test_same_seed_same_weights_other_seed_other_weights():
    first, again, other = (weights(tiny(seed, steps=60)) for seed in (0, 0, 1))  # 60 gradient steps each
    assert all(torch.equal(first[k], again[k]) for k in first)
    assert not all(torch.equal(first[k], other[k]) for k in first)


def test_every_training_episode_draws_a_new_training_demand():
    episodes = tiny(3, steps=100).training_episodes
    assert len(episodes) == 5 and episodes["timesteps"].tolist() == list(range(20, 101, 20))
    seeds = episodes["episode_seed"].tolist()
    assert seeds[0] == 3 and len(set(seeds)) == len(seeds)
    assert max(seeds) < min(tsc_kit.EVAL_SEEDS)  # training demand never touches the evaluation seeds
    assert set(METRICS) <= set(episodes.columns) and (episodes["throughput"] > 0).all()


def test_checkpoints_make_the_curve_and_validation_chooses_the_model(tmp_path):
    seeds = tsc_kit.EVAL_SEEDS[:2]
    result = tiny(0, steps=100, checkpoint_every=2, curve_seeds=seeds, validation_seeds=VALIDATION_SEEDS[:2],
                  checkpoint_dir=tmp_path / "ck")
    curve = result.learning_curve
    assert curve["timesteps"].unique().tolist() == [0, 40, 80, 100]  # start, every 2 episodes of 20 steps, end
    assert curve.groupby("timesteps")["eval_seed"].apply(list).tolist() == [list(seeds)] * 4
    assert list(curve.columns) == ["method", "traffic", "train_seed", "timesteps", "eval_seed", *METRICS]
    assert sorted(p.name for p in (tmp_path / "ck").iterdir()) == sorted(
        f"dqn-momentum_seed0_{n}_steps.zip" for n in (0, 40, 80, 100))
    validation = result.validation
    assert validation["timesteps"].tolist() == [0, 40, 80, 100] and validation["episodes"].tolist() == [0, 2, 4, 5]
    best = validation["score"].min()
    assert result.chosen == validation.loc[validation["score"] == best, "timesteps"].max()
    assert result.validation_seeds == VALIDATION_SEEDS[:2] and result.validation_metric == "delay_s"
    # the model is the chosen checkpoint: its validation delay and its curve point, evaluated again
    again = tsc_kit.evaluate(result.model, seeds=VALIDATION_SEEDS[:2], **SHORT).rows
    assert again["delay_s"].mean() == pytest.approx(best, rel=1e-12)
    chosen_file = tsc_kit.evaluate(tmp_path / "ck" / f"dqn-momentum_seed0_{result.chosen}_steps.zip", seeds=seeds,
                                   **SHORT).rows
    point = curve[curve["timesteps"] == result.chosen].reset_index(drop=True)
    pd.testing.assert_frame_equal(chosen_file[list(METRICS)], point[list(METRICS)])


def test_without_validation_seeds_the_final_weights_stay_and_bad_seeds_are_refused():
    result = tiny(0, steps=60, checkpoint_every=1)
    assert result.chosen == result.timesteps == 60 and len(result.validation) == 0
    assert result.steps_per_second == pytest.approx(60 / result.train_seconds)
    assert set(VALIDATION_SEEDS).isdisjoint(tsc_kit.EVAL_SEEDS) and min(VALIDATION_SEEDS) >= 1_000_000
    with pytest.raises(ValueError, match="validation_seeds.*held apart"):
        tiny(0, steps=20, validation_seeds=tsc_kit.EVAL_SEEDS[:1])
    with pytest.raises(ValueError, match="validation_seeds.*held apart"):
        tiny(0, steps=20, validation_seeds=(5,))  # a training demand
    with pytest.raises(ValueError, match="unknown validation_metric 'delay'"):
        tiny(0, steps=20, validation_seeds=VALIDATION_SEEDS, validation_metric="delay")
    with pytest.raises(ValueError, match="checkpoint_every=0"):
        tiny(0, steps=20, checkpoint_every=0)


@pytest.mark.slow  # 100 training episodes and 21 evaluations: about 10 s
def test_a_hundred_episodes_give_a_curve_of_twenty_points_and_more():
    result = tiny(0, steps=200, env_options={"episode_s": 10}, curve_seeds=tsc_kit.EVAL_SEEDS[:1])
    assert len(result.training_episodes) == 100 and result.learning_curve["timesteps"].nunique() >= 20


def test_a_training_result_saved_and_loaded_keeps_what_a_study_needs(tmp_path):
    result = tiny(0, steps=40, checkpoint_every=1, curve_seeds=tsc_kit.EVAL_SEEDS[:1],
                  validation_seeds=VALIDATION_SEEDS[:1])
    loaded = TrainingResult.load(result.save(tmp_path / "run"))
    assert sorted(p.name for p in (tmp_path / "run").iterdir()) == [
        "learning_curve.csv", "model.zip", "training.json", "training_episodes.csv", "untrained.pt", "validation.csv"]
    assert (loaded.method, loaded.chosen, loaded.timesteps, loaded.validation_seeds) == \
        (result.method, result.chosen, result.timesteps, result.validation_seeds)
    assert loaded.train_seconds == result.train_seconds
    for mine, theirs in ((loaded.learning_curve, result.learning_curve), (loaded.validation, result.validation),
                         (loaded.training_episodes, result.training_episodes)):
        pd.testing.assert_frame_equal(mine, theirs, check_dtype=False)
    assert weights(loaded).keys() == weights(result).keys()
    assert all(torch.equal(weights(loaded)[k], weights(result)[k]) for k in weights(result))
    assert all(torch.equal(loaded.untrained_weights[k], result.untrained_weights[k]) for k in result.untrained_weights)
    with pytest.raises(FileNotFoundError, match="training.json"):
        TrainingResult.load(tmp_path)


def test_rescos_dqn_preset_and_settings_checked_by_their_fields():
    model = tiny(0, steps=20, settings="resco").model
    assert (model.exploration_initial_eps, model.exploration_final_eps, model.exploration_fraction) == (1.0, 0.0, 0.8)
    assert (model.buffer_size, model.learning_starts, model.batch_size, model.target_update_interval) == \
        (10_000, 32, 32, 500)
    assert model.learning_rate == 1e-3 and model.gamma == 0.99 and model.max_grad_norm == float("inf")
    assert tiny(0, steps=20, settings=RESCO_DQN).model.buffer_size == 10_000
    assert TABLE_I.exploration_initial_eps == 0.05 and RESCO_DQN.normalize_reward is False
    with pytest.raises(TypeError, match="did you mean 'exploration_fraction'"):
        tiny(0, steps=20, exploration_fractoin=0.5)
    with pytest.raises(ValueError, match="unknown settings 'rescoe'.*resco"):
        tiny(0, steps=20, settings="rescoe")
    with pytest.raises(TypeError, match="not dqn's.*DQNSettings"):
        tiny(0, steps=20, settings="ppo")


def test_training_uses_one_torch_thread_and_restores_the_setting():
    seen = []

    def momentum_watching_threads(now, before):
        seen.append(torch.get_num_threads())
        return tsc_kit.REWARDS["momentum"](now, before)

    before = torch.get_num_threads()
    train_dqn(momentum_watching_threads, total_timesteps=30, curve_seeds=(), validation_seeds=(), progress_bar=False,
              env_options=SHORT)
    assert set(seen) == {1} and torch.get_num_threads() == before


def test_training_can_go_on_after_train_dqn_evaluated_in_this_process():
    """The evaluation replaced the simulation; SB3's set_env(force_reset=True) makes learn() reset the env."""
    model = tiny(0, steps=40, curve_seeds=tsc_kit.EVAL_SEEDS[:1]).model
    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # as train_dqn trains: two threads on a busy 2-core machine take seconds here
    try:
        model.learn(40, reset_num_timesteps=False)  # the evaluation replaced the simulation: no error
    finally:
        torch.set_num_threads(threads)
    assert model.num_timesteps == 80


def test_options_override_table_i_and_bad_arguments_fail_clearly():
    model = tiny(0, steps=20, learning_rate=5e-4, net_arch=[32]).model
    assert model.learning_rate == 5e-4
    assert [m.out_features for m in model.policy.q_net.q_net if isinstance(m, torch.nn.Linear)] == [32, 2]
    with pytest.raises(ValueError, match="unknown reward 'speedy'.*momentum"):
        train_dqn("speedy", total_timesteps=10)
    with pytest.raises(ValueError, match="unknown traffic"):
        train_dqn(traffic="rush-hour", total_timesteps=10)
    with pytest.raises(ValueError, match="total_timesteps=0"):
        train_dqn(total_timesteps=0)


def test_plot_learning_curves_draws_one_line_per_policy():
    two = tiny(0, steps=40, checkpoint_every=1, curve_seeds=tsc_kit.EVAL_SEEDS[:2]).learning_curve
    curve = two[two["eval_seed"] == tsc_kit.EVAL_SEEDS[0]]  # what eval_seeds=EVAL_SEEDS[:1] records
    fig = tsc_kit.plot_learning_curves(curve, metrics=["throughput", "co2_g"])
    assert len(fig.axes) == 2 and len(fig.axes[0].lines) == 1
    assert [ax.get_ylabel() for ax in fig.axes] == ["throughput (vehicles)", "CO2 (g)"]
    note = fig.legends[0].get_title().get_text()
    assert len(fig.legends) == 1 and "band" not in note  # one seed, one episode: no spread to draw, none claimed
    assert [ax.get_title() for ax in fig.axes] == ["Throughput", "CO2 (g)"]
    note = tsc_kit.plot_learning_curves(two, metrics=["phase_switches"]).legends[0].get_title().get_text()
    assert "band: ±1 std over 2 evaluation episodes" in note
    with pytest.raises(ValueError, match="unknown metrics"):
        tsc_kit.plot_learning_curves(curve, metrics=["speed"])


@pytest.mark.parametrize("algo, rollouts", [pytest.param("ppo", {"n_steps": 30, "batch_size": 30}, id="ppo"),
                                             pytest.param("a2c", {}, id="a2c"),
                                             pytest.param("ppo", {}, marks=pytest.mark.slow, id="ppo-defaults")])
def test_ppo_and_a2c_train_and_their_saved_files_evaluate(algo, rollouts, tmp_path):
    """The inner loop trains PPO on rollouts of 30 steps; CI also on its default (200 steps)."""
    import stable_baselines3

    result = tsc_kit.train_agent(algo, "co2", "heterogeneous", seed=0, total_timesteps=60, checkpoint_every=2,
                                 curve_seeds=tsc_kit.EVAL_SEEDS[:1], validation_seeds=(), progress_bar=False,
                                 env_options=SHORT, **rollouts)
    model = result.model
    model.save(tmp_path / "agent.zip")
    assert isinstance(model, getattr(stable_baselines3, algo.upper()))
    assert set(result.learning_curve["method"]) == {f"{algo}-co2"}
    assert sorted(result.learning_curve["timesteps"].unique())[-1] >= 60
    again = tsc_kit.evaluate(tmp_path / "agent.zip", "heterogeneous", seeds=tsc_kit.EVAL_SEEDS[:1], **SHORT).rows
    live = tsc_kit.evaluate(model, "heterogeneous", seeds=tsc_kit.EVAL_SEEDS[:1], **SHORT).rows
    pd.testing.assert_frame_equal(again.drop(columns="method"), live.drop(columns="method"))


def test_an_unknown_algorithm_lists_the_known_ones():
    with pytest.raises(ValueError, match="unknown algo 'sac'.*dqn.*ppo.*a2c"):
        tsc_kit.train_agent("sac", total_timesteps=10)
