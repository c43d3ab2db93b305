"""The algorithms' settings: one documented frozen dataclass per algorithm, checked by its fields.

Every trainer (:func:`tsc_kit.train_agent`, :func:`tsc_kit.train_network`,
:func:`tsc_kit.train_independent`) takes ``settings=`` (an instance below, or a preset's name:
``settings="resco"``) and keyword overrides of its fields (``learning_rate=3e-4``); an unknown
keyword is a TypeError naming the closest field. Defaults: :data:`ALGO_DEFAULTS`.

:data:`TABLE_I` is the paper's Table I (learning rate 0.001, discount 0.99, a target network every 500
steps, epsilon-greedy 0.05 -> 0.01, a replay buffer, an MLP of 2 x 64 ReLU) as the public reference
configuration it follows (sumo-rl's ``experiments/dqn_2way-single-intersection.py``) spells it in
stable-baselines3's names; what both leave out is stable-baselines3's default (lesson 03 sets them side
by side). Adam runs as PyTorch's fused kernel (the same algorithm, about 15 % faster here); A2C runs RMSprop.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import ClassVar

from .options import OPTION_KEYWORDS, check_keywords

_NOT_SB3 = ("net_arch", "normalize_reward")  # fields the kit applies itself, not SB3 constructor keywords


@dataclass(frozen=True)
class Settings:
    """Every algorithm's: the hidden layers, and ``normalize_reward`` (the reward divided by a running std of
    the return, SB3's ``VecNormalize``; not in the paper: without it ``co2`` agents collapse, results/collapse)."""

    algo: ClassVar[str] = ""
    net_arch: tuple[int, ...] = (64, 64)  # two hidden layers of 64, ReLU (PPO, A2C: policy and value)
    normalize_reward: bool = False

    def sb3_keywords(self) -> dict:
        """The stable-baselines3 constructor's keywords."""
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self) if f.name not in _NOT_SB3}


@dataclass(frozen=True)
class DQNSettings(Settings):
    """DQN (stable-baselines3's); the defaults are the paper's Table I (:data:`TABLE_I`)."""

    algo: ClassVar[str] = "dqn"
    learning_rate: float = 1e-3
    gamma: float = 0.99
    target_update_interval: int = 500
    exploration_initial_eps: float = 0.05
    exploration_final_eps: float = 0.01
    exploration_fraction: float = 0.1  # not in the paper: stable-baselines3's default, as in the reference
    learning_starts: int = 0
    train_freq: int = 1
    gradient_steps: int = 1
    buffer_size: int = 1_000_000  # stable-baselines3's default: every step of a 100,000-step run fits
    batch_size: int = 32
    max_grad_norm: float = 10.0  # stable-baselines3's default gradient clipping


@dataclass(frozen=True)
class PPOSettings(Settings):
    """PPO: not in the paper; stable-baselines3's defaults with a rollout of one 1000 s episode."""

    algo: ClassVar[str] = "ppo"
    learning_rate: float = 3e-4
    n_steps: int = 200  # one episode of 200 decisions per update
    batch_size: int = 50
    n_epochs: int = 10
    gamma: float = 0.99
    gae_lambda: float = 0.95
    clip_range: float = 0.2
    ent_coef: float = 0.0


@dataclass(frozen=True)
class A2CSettings(Settings):
    """A2C: not in the paper; stable-baselines3's defaults (RMSprop, 5-step rollouts)."""

    algo: ClassVar[str] = "a2c"
    learning_rate: float = 7e-4
    n_steps: int = 5
    gamma: float = 0.99
    gae_lambda: float = 1.0
    ent_coef: float = 0.0


TABLE_I = DQNSettings()
RESCO_DQN = DQNSettings(  # RESCO's IDQN: Pi-Star-Lab/RESCO fc65e91, agents/pfrl_dqn.py, config/agent_config.py
    # pfrl's DQN: epsilon 1.0 -> 0.0 over 80 % of the steps (main.py), ReplayBuffer(10000), replay_start_size =
    # minibatch = 32, a hard target copy every 500, gamma 0.99, torch's Adam at its default 1e-3, an update every
    # step, no gradient clipping. Its Q-network (a 2x2 convolution of 64, then 64 and 64 units over RESCO's
    # drq_norm state) is stood in for by the kit's MLP of two layers of 64 on the kit's observation.
    learning_rate=1e-3, gamma=0.99, target_update_interval=500, exploration_initial_eps=1.0,
    exploration_final_eps=0.0, exploration_fraction=0.8, learning_starts=32, train_freq=1, gradient_steps=1,
    buffer_size=10_000, batch_size=32, max_grad_norm=float("inf"), normalize_reward=False)
PPO_DEFAULTS, A2C_DEFAULTS = PPOSettings(), A2CSettings()
ALGO_DEFAULTS = {"dqn": TABLE_I, "ppo": PPO_DEFAULTS, "a2c": A2C_DEFAULTS}
NAMED = {"table-i": TABLE_I, "resco": RESCO_DQN, "ppo": PPO_DEFAULTS, "a2c": A2C_DEFAULTS}  # settings="resco"


def resolve(algo: str, settings: Settings | str | None = None, where: str = "train_agent()", **overrides) -> Settings:
    """`algo`'s settings: `settings` (an instance, a name of :data:`NAMED`, or None: :data:`ALGO_DEFAULTS`)
    with `overrides` replacing its fields; an unknown field is a TypeError naming the closest."""
    if algo not in ALGO_DEFAULTS:
        raise ValueError(f"unknown algo {algo!r}; choose one of {list(ALGO_DEFAULTS)}.")
    if isinstance(settings, str):
        if settings not in NAMED:
            raise ValueError(f"unknown settings {settings!r}; the named ones are {list(NAMED)} (or pass an instance "
                             "such as tsc_kit.settings.DQNSettings(...)).")
        settings = NAMED[settings]
    settings = ALGO_DEFAULTS[algo] if settings is None else settings
    if not isinstance(settings, Settings) or settings.algo != algo:
        raise TypeError(f"settings={settings!r} are not {algo}'s; pass a {type(ALGO_DEFAULTS[algo]).__name__}.")
    fields = [f.name for f in dataclasses.fields(settings)]
    check_keywords(where, overrides, fields,
                   {k: f"an environment keyword: pass env_options={{{k!r}: ...}}" for k in OPTION_KEYWORDS})
    if "net_arch" in overrides:
        overrides["net_arch"] = tuple(overrides["net_arch"])
    return dataclasses.replace(settings, **overrides)
