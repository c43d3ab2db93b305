"""Stable-baselines3 models of the kit's settings: the model on an env, its reward normalization, and a
fresh start after its simulation closed. Both trainers (:mod:`tsc_kit.train`, :mod:`tsc_kit.independent`)
build their models here."""

from __future__ import annotations

from .settings import Settings


def normalized(env, gamma: float):
    """`env` (a gymnasium env or an SB3 VecEnv) with its rewards scaled by a running return std."""
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv, VecNormalize

    venv = env if isinstance(env, VecEnv) else DummyVecEnv([lambda: Monitor(env)])
    return VecNormalize(venv, norm_obs=False, norm_reward=True, gamma=gamma)


def forget_last_observation(model) -> None:
    """Make the model's next ``learn()`` start with ``env.reset()``: its simulation is gone (SB3's public
    ``set_env(..., force_reset=True)`` drops the observation it kept)."""
    model.set_env(model.get_env(), force_reset=True)


def sb3_model(settings: Settings, env, seed: int, verbose: int = 0):
    """The stable-baselines3 model of `settings` on `env` (an MLP with ReLU, Adam's fused kernel)."""
    import stable_baselines3  # lazy: SB3 and torch add ~1.4 s to import tsc_kit
    import torch

    if settings.normalize_reward:
        env = normalized(env, settings.gamma)
    optimizer = {"fused": True} if settings.algo != "a2c" else {}  # A2C runs RMSprop
    policy_kwargs = {"net_arch": list(settings.net_arch), "activation_fn": torch.nn.ReLU, "optimizer_kwargs": optimizer}
    return getattr(stable_baselines3, settings.algo.upper())(
        "MlpPolicy", env, seed=seed, device="cpu", verbose=verbose, policy_kwargs=policy_kwargs,
        **settings.sb3_keywords())
