"""The environment of a scenario: a single env, or a network env when the scenario has several signals."""

from __future__ import annotations

import contextlib
from pathlib import Path

from .env import make_env
from .network import make_network_env
from .sim.routes import read_sumocfg
from .sim.scenario import count_signals


def is_network(env_options: dict) -> bool:
    """True if the scenario of `env_options` has several signals (``net=``, or a net file or .sumocfg
    with more than one traffic light): it runs as a network env."""
    if env_options.get("net") is not None:
        return True
    net_file = env_options.get("net_file")
    if net_file is None and env_options.get("sumocfg") is not None:
        net_file = read_sumocfg(env_options["sumocfg"])["net_file"]
    return net_file is not None and Path(net_file).is_file() and count_signals(net_file) > 1


def scenario_env(reward="queue", traffic=None, seed: int | None = None, **env_options):
    """make_env, or make_network_env when the scenario has several signals (see is_network)."""
    if is_network(env_options):
        return make_network_env(reward=reward, traffic=traffic, seed=seed, **env_options)
    return make_env(reward=reward, traffic=traffic, seed=seed, **env_options)


@contextlib.contextmanager
def policy_env(policy, traffic=None, seed: int | None = None, **env_options):
    """A fresh environment for `policy` (with the keywords it needs), closed afterwards."""
    env = scenario_env(reward="queue", traffic=traffic, seed=seed, **{**env_options, **policy.env_options})
    try:
        yield env
    finally:
        env.close()
