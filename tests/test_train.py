"""train_dqn: Table I defaults, seeding, fresh demand every episode, learning curves, checkpoints."""

import pandas as pd
import pytest
import torch

import tsc_kit
from tsc_kit.sim.metrics import METRICS
from tsc_kit.train import TABLE_I, train_dqn

SHORT = {"episode_s": 100}  # 20 decisions per episode keep the file fast


def tiny(seed=0, steps=200, **options):
    options.setdefault("eval_seeds", ())
    return train_dqn("momentum", "homogeneous", seed, steps, progress_bar=False,
                     env_options=options.pop("env_options", SHORT), **options)


def weights(model):
    return {k: v.clone() for k, v in model.policy.state_dict().items()}


def test_defaults_are_the_papers_table_i():
    model = train_dqn(total_timesteps=10, eval_seeds=(), progress_bar=False)  # 1000 s episodes
    assert isinstance(model, __import__("stable_baselines3").DQN)
    assert model.learning_rate == 1e-3 and model.gamma == 0.99
    assert model.target_update_interval == 500 and model.tau == 1.0
    assert model.exploration_initial_eps == 0.05 and model.exploration_final_eps == 0.01
    assert model.learning_starts == 0 and model.gradient_steps == 1
    assert model.train_freq.frequency == 1 and model.train_freq.unit.value == "step"
    assert model.buffer_size == TABLE_I["buffer_size"] and model.batch_size == 32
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


def test_learning_curve_checkpoints_and_the_saved_model(tmp_path):
    seeds = tsc_kit.EVAL_SEEDS[:2]
    model = tiny(0, steps=50, eval_freq=20, eval_seeds=seeds, checkpoint_dir=tmp_path / "ck",
                 save_path=tmp_path / "final.zip")
    curve = model.learning_curve
    assert curve["timesteps"].unique().tolist() == [0, 20, 40, 50]  # start, every eval_freq, end
    assert curve.groupby("timesteps")["eval_seed"].apply(list).tolist() == [list(seeds)] * 4
    assert list(curve.columns) == ["method", "traffic", "train_seed", "timesteps", "eval_seed", *METRICS]
    assert sorted(p.name for p in (tmp_path / "ck").iterdir()) == [
        f"dqn-momentum_seed0_{n}_steps.zip" for n in (0, 20, 40, 50)]
    # the last point of the curve is the saved model, evaluated again from its file
    again = tsc_kit.evaluate(tmp_path / "final.zip", seeds=seeds, **SHORT).rows
    last = curve[curve["timesteps"] == 50].reset_index(drop=True)
    pd.testing.assert_frame_equal(again[list(METRICS)], last[list(METRICS)])


def test_training_uses_one_torch_thread_and_restores_the_setting():
    seen = []

    def momentum_watching_threads(now, before):
        seen.append(torch.get_num_threads())
        return tsc_kit.REWARDS["momentum"](now, before)

    before = torch.get_num_threads()
    train_dqn(momentum_watching_threads, total_timesteps=30, eval_seeds=(), progress_bar=False,
              env_options=SHORT)
    assert set(seen) == {1} and torch.get_num_threads() == before


def test_training_can_go_on_after_train_dqn_evaluated_in_this_process():
    """The one use of SB3's private state (model._last_obs): fails loudly if SB3 changes it."""
    model = tiny(0, steps=40, eval_freq=20, eval_seeds=tsc_kit.EVAL_SEEDS[:1])
    assert hasattr(model, "_last_obs") and model._last_obs is None, "stable-baselines3 renamed _last_obs"
    threads = torch.get_num_threads()
    torch.set_num_threads(1)  # as train_dqn trains: two threads on a busy 2-core machine take seconds here
    try:
        model.learn(40, reset_num_timesteps=False)  # the evaluation replaced the simulation: no error
    finally:
        torch.set_num_threads(threads)
    assert model.num_timesteps == 80


def test_options_override_table_i_and_bad_arguments_fail_clearly():
    model = tiny(0, steps=20, learning_rate=5e-4, policy_kwargs={"net_arch": [32]})
    assert model.learning_rate == 5e-4
    assert [m.out_features for m in model.policy.q_net.q_net if isinstance(m, torch.nn.Linear)] == [32, 2]
    with pytest.raises(ValueError, match="unknown reward 'speedy'.*momentum"):
        train_dqn("speedy", total_timesteps=10)
    with pytest.raises(ValueError, match="unknown traffic"):
        train_dqn(traffic="rush-hour", total_timesteps=10)
    with pytest.raises(ValueError, match="total_timesteps=0"):
        train_dqn(total_timesteps=0)


def test_plot_learning_curves_draws_one_line_per_policy():
    two = tiny(0, steps=40, eval_freq=20, eval_seeds=tsc_kit.EVAL_SEEDS[:2]).learning_curve
    curve = two[two["eval_seed"] == tsc_kit.EVAL_SEEDS[0]]  # what eval_seeds=EVAL_SEEDS[:1] records
    fig = tsc_kit.plot_learning_curves(curve, metrics=["throughput", "co2_g"])
    assert len(fig.axes) == 2 and len(fig.axes[0].lines) == 1
    assert [ax.get_ylabel() for ax in fig.axes] == ["throughput (vehicles per episode)", "CO2 per episode (g)"]
    note = fig.legends[0].get_title().get_text()
    assert len(fig.legends) == 1 and "band" not in note  # one seed, one episode: no spread to draw, none claimed
    assert [ax.get_title() for ax in fig.axes] == ["Throughput", "CO2 (g)"]
    note = tsc_kit.plot_learning_curves(two, metrics=["phase_switches"]).legends[0].get_title().get_text()
    assert "band: ±1 std over 2 evaluation episodes" in note
    with pytest.raises(ValueError, match="unknown metrics"):
        tsc_kit.plot_learning_curves(curve, metrics=["speed"])


def test_forgetting_the_last_observation_names_what_changed():
    from tsc_kit.train import forget_last_observation

    class NotStableBaselines:
        pass

    with pytest.raises(RuntimeError, match="_last_obs"):
        forget_last_observation(NotStableBaselines())


@pytest.mark.parametrize("algo, rollouts", [pytest.param("ppo", {"n_steps": 30, "batch_size": 30}, id="ppo"),
                                             pytest.param("a2c", {}, id="a2c"),
                                             pytest.param("ppo", {}, marks=pytest.mark.slow, id="ppo-defaults")])
def test_ppo_and_a2c_train_and_their_saved_files_evaluate(algo, rollouts, tmp_path):
    """The inner loop trains PPO on rollouts of 30 steps; CI also on its default (200 steps)."""
    import stable_baselines3

    model = tsc_kit.train_agent(algo, "co2", "heterogeneous", seed=0, total_timesteps=60, eval_freq=30,
                                eval_seeds=tsc_kit.EVAL_SEEDS[:1], save_path=tmp_path / "agent.zip",
                                progress_bar=False, env_options=SHORT, **rollouts)
    assert isinstance(model, getattr(stable_baselines3, algo.upper()))
    assert set(model.learning_curve["method"]) == {f"{algo}-co2"}
    assert sorted(model.learning_curve["timesteps"].unique())[-1] >= 60
    again = tsc_kit.evaluate(tmp_path / "agent.zip", "heterogeneous", seeds=tsc_kit.EVAL_SEEDS[:1], **SHORT).rows
    live = tsc_kit.evaluate(model, "heterogeneous", seeds=tsc_kit.EVAL_SEEDS[:1], **SHORT).rows
    pd.testing.assert_frame_equal(again.drop(columns="method"), live.drop(columns="method"))


def test_an_unknown_algorithm_lists_the_known_ones():
    with pytest.raises(ValueError, match="unknown algo 'sac'.*dqn.*ppo.*a2c"):
        tsc_kit.train_agent("sac", total_timesteps=10)
