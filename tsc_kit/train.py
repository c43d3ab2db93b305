"""Training: DQN with the paper's Table I (and PPO, A2C, one DQN per signal), one pipeline. Notebook 03.

:func:`train_agent` trains ``"dqn"``, ``"ppo"`` or ``"a2c"`` on one intersection, or one policy shared by
every signal of a network (:func:`train_network`); ``"idqn"`` one DQN per signal (:mod:`tsc_kit.independent`).
Every trainer returns a :class:`~tsc_kit.checkpoints.TrainingResult`; settings: :mod:`tsc_kit.settings`.
Training uses one torch thread, so parallel runs do not fight over the cores, and the same seed gives
the same weights.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from pathlib import Path

from . import checkpoints as ck
from .env import make_env
from .env_factory import is_network
from .independent import train_independent
from .models import torch_threads as use_torch_threads
from .network import make_network_env
from .options import ENV_OPTIONS, check_keywords
from .sb3_models import forget_last_observation, sb3_model
from .settings import Settings, resolve
from .sim.metrics import METRICS
from .vec_envs import shared_policy_env


def _recorder(checkpoints: ck.Checkpoints, episodes: list):
    """The SB3 callback that logs the training episodes and keeps the checkpoints."""
    from stable_baselines3.common.callbacks import BaseCallback

    class Recorder(BaseCallback):
        def _episode_seed(self):
            return (self.training_env.unwrapped.reset_infos[0] or {}).get("episode_seed")

        def _on_training_start(self) -> None:
            self._seed = self._episode_seed()
            checkpoints.keep(0, 0)

        def _on_step(self) -> bool:
            infos = self.locals["infos"]
            if "episode" in infos[0]:  # Monitor's end-of-episode record; the env already reset
                returns = [float(info["episode"]["r"]) for info in infos if "episode" in info]
                episodes.append({"timesteps": int(self.num_timesteps), "episode_seed": self._seed,
                                 "return": sum(returns) / len(returns),  # a network's: mean over signals
                                 **{k: infos[0][k] for k in METRICS if k in infos[0]}})
                self._seed = self._episode_seed()
                checkpoints.episode_finished(self.num_timesteps, len(episodes))
            return True

        def _on_training_end(self) -> None:
            checkpoints.keep(self.num_timesteps, len(episodes))

    return Recorder()


def train_dqn(reward: str | Callable = "momentum", traffic: str | dict | None = None, seed: int = 0,
              total_timesteps: int = 100_000, **options) -> ck.TrainingResult:
    """Train a DQN agent with the paper's Table I settings: ``train_agent("dqn", ...)``. Notebook 03."""
    return train_agent("dqn", reward, traffic, seed, total_timesteps, **options)


def train_agent(algo: str = "dqn", reward: str | Callable = "momentum", traffic: str | dict | None = None,
                seed: int = 0, total_timesteps: int = 100_000, *, settings: Settings | str | None = None,
                env_options: dict | None = None, checkpoint_every: int = ck.CHECKPOINT_EVERY,
                curve_seeds: Sequence[int] = ck.CURVE_SEEDS, validation_seeds: Sequence[int] = ck.VALIDATION_SEEDS,
                validation_metric: str = "delay_s", checkpoint_dir: str | Path | None = None,
                progress_bar: bool = True, **overrides) -> ck.TrainingResult:
    """Train ``"dqn"``, ``"ppo"``, ``"a2c"`` or ``"idqn"`` (one DQN per signal) on the kit's env; a TrainingResult.

    `reward`: a name of :data:`tsc_kit.REWARDS` or your ``f(now, before)``; `traffic`: a mix. Every training
    episode draws a new demand seed (below 1,000,000; the first is `seed`). `settings`: :mod:`tsc_kit.settings`
    (``settings="resco"``: RESCO's DQN); other keywords override its fields (``learning_rate=3e-4``,
    ``normalize_reward=True``; an unknown one is a TypeError naming the closest). `env_options` go to
    :func:`tsc_kit.make_env` (with ``net=``, :func:`tsc_kit.make_network_env`) for training and evaluation.
    Checkpoints every `checkpoint_every` training episodes make the learning curve (on `curve_seeds`) and
    the model (the best `validation_metric` on `validation_seeds`; ``()``: the final weights), see
    :mod:`tsc_kit.checkpoints`; `checkpoint_dir` keeps a ``.zip`` of each. The same seed gives the same
    weights on this machine, in any process (``tests/test_repeat.py``); another CPU or torch build may round
    differently.
    """
    algo = str(algo).lower()
    if algo == "idqn":  # one DQN per signal: the lockstep loop
        return train_independent(reward, traffic=traffic, seed=seed, total_timesteps=total_timesteps,
                                 settings=settings, env_options=env_options, checkpoint_every=checkpoint_every,
                                 curve_seeds=curve_seeds, validation_seeds=validation_seeds,
                                 validation_metric=validation_metric, checkpoint_dir=checkpoint_dir,
                                 progress_bar=progress_bar, **overrides)
    settings = resolve(algo, settings, f"train_agent({algo!r})", **overrides)
    if int(total_timesteps) < 1:
        raise ValueError(f"total_timesteps={total_timesteps} must be positive.")
    env_options = dict(env_options or {})
    check_keywords(f"train_agent({algo!r}, env_options=...)", env_options, ENV_OPTIONS)
    ck.check_pipeline(checkpoint_every, curve_seeds, validation_seeds, validation_metric)
    if is_network(env_options):  # one policy shared by every signal
        from stable_baselines3.common.vec_env import VecMonitor

        network_env = make_network_env(reward=reward, traffic=traffic, **env_options)
        env, reward_name = VecMonitor(shared_policy_env(network_env)), network_env.reward_name
    else:
        env = make_env(reward, traffic, **env_options)  # unknown reward / traffic names fail here
        reward_name = env.reward_name
    method = f"{algo}-{reward_name}"

    with use_torch_threads(1):
        model = sb3_model(settings, env, seed)
        checkpoints, episodes = ck.Checkpoints(model, checkpoint_every, checkpoint_dir, f"{method}_seed{seed}"), []
        start = time.perf_counter()
        model.learn(int(total_timesteps), callback=_recorder(checkpoints, episodes), progress_bar=progress_bar)
        seconds = time.perf_counter() - start
        env.close()
        forget_last_observation(model)  # the evaluation below replaces the simulation
        return ck.finish(model, checkpoints, method=method, seed=seed, traffic=traffic, env_options=env_options,
                      train_seconds=seconds, episodes=episodes, curve_seeds=curve_seeds,
                      validation_seeds=validation_seeds, validation_metric=validation_metric)


def train_network(reward: str | Callable = "momentum", algo: str = "dqn", net: str | None = "arterial3",
                  traffic: str | dict | None = None, seed: int = 0, total_timesteps: int = 100_000, *,
                  env_options: dict | None = None, **options) -> ck.TrainingResult:
    """:func:`train_agent` of one policy shared by every signal of a network (parameter sharing). Notebook 08.

    `net`: a shipped network (or ``net=None, env_options={"net_file": ...}``). ``total_timesteps`` counts
    the decisions of all signals (:func:`tsc_kit.vec_envs.shared_policy_env`): 100,000 on the arterial is
    about 33,000 per signal. The model runs every signal: ``evaluate(result.model, net="arterial3")``.
    """
    env_options = dict(env_options or {})
    if net is not None:
        env_options["net"] = net
    if not is_network(env_options):
        raise ValueError("train_network() trains on a network of signals: pass net= (one of "
                         "tsc_kit.network.NETWORKS) or env_options={'net_file': <a net with several signals>}; "
                         "for one intersection use train_agent().")
    return train_agent(algo, reward, traffic, seed, total_timesteps, env_options=env_options, **options)
