"""The peer in the benchmarks: sumo-rl's multi-agent env on the same files, with random actions.

sumo-rl (``pip install 'tsc_kit[resco]'``) is optional: :func:`available` says whether it imports.
It runs on libsumo in this process, its fast path (``LIBSUMO_AS_TRACI``), with its default observation
and reward. sumo-rl 1.4.5 predates PettingZoo 1.25's rename of ``agent_selector``; that is patched here.
:func:`sumo_rl_training_steps_per_s` trains stable-baselines3's DQN on its single-agent env.
"""

from __future__ import annotations

import importlib.util
import os
import sys
import time
from collections.abc import Sequence

import numpy as np

from tsc_kit.sim import sumo


def available() -> bool:
    return importlib.util.find_spec("sumo_rl") is not None


def _import_sumo_rl():
    """sumo_rl, on libsumo in this process (its fast path), with PettingZoo's renamed agent selector."""
    import libsumo

    os.environ.setdefault("SUMO_HOME", str(sumo.sumo_home()))
    os.environ["LIBSUMO_AS_TRACI"] = "quiet"  # sumo-rl's fast path: libsumo in this process, as traci
    sys.modules["traci"] = libsumo
    import sumo_rl
    import sumo_rl.environment.env as sumo_rl_env
    from pettingzoo.utils.agent_selector import AgentSelector

    sumo_rl_env.agent_selector = AgentSelector
    sumo.close()  # whatever ran before; sumo-rl starts its own
    return sumo_rl


def sumo_rl_training_steps_per_s(net_file, route_file, episode_s: int, delta_t: int, yellow_s: int,
                                 min_green_s: int, max_green_s: int, settings, steps: int, seed: int) -> float:
    """Steps per second of stable-baselines3's model of `settings` (the kit's builder, one torch thread)
    learning `steps` on sumo-rl's ``SumoEnvironment(single_agent=True)`` over the same files (its own
    observation and reward); the model's construction and the env's first start are not timed."""
    from tsc_kit.models import torch_threads
    from tsc_kit.sb3_models import sb3_model

    sumo_rl = _import_sumo_rl()
    env = sumo_rl.SumoEnvironment(net_file=str(net_file), route_file=str(route_file), num_seconds=int(episode_s),
                                  delta_time=int(delta_t), yellow_time=int(yellow_s), min_green=int(min_green_s),
                                  max_green=int(max_green_s), sumo_seed=seed, single_agent=True, use_gui=False,
                                  sumo_warnings=False)
    with torch_threads(1):
        model = sb3_model(settings, env, seed)
        model.learn(1)  # the first reset (SUMO's start) outside the timing
        start = time.perf_counter()
        model.learn(int(steps), reset_num_timesteps=False)
        seconds = time.perf_counter() - start
    env.close()
    return steps / seconds


def sumo_rl_episode(net_file, route_files: Sequence, begin_s: float, episode_s: int, delta_t: int, yellow_s: int,
                    min_green_s: int, max_green_s: int, seed: int) -> float:
    """Wall time of one episode of ``sumo_rl.parallel_env`` (SumoEnvironment(single_agent=False)),
    SUMO's start included, random actions for every signal."""
    sumo_rl = _import_sumo_rl()
    rng = np.random.default_rng(seed)
    start = time.perf_counter()
    env = sumo_rl.parallel_env(net_file=str(net_file), route_file=",".join(map(str, route_files)),
                               begin_time=int(begin_s), num_seconds=int(episode_s), delta_time=int(delta_t),
                               yellow_time=int(yellow_s), min_green=int(min_green_s), max_green=int(max_green_s),
                               sumo_seed=seed, use_gui=False, sumo_warnings=False)
    env.reset(seed=seed)
    while env.agents:
        env.step({a: int(rng.integers(env.action_space(a).n)) for a in env.agents})
    env.close()
    return time.perf_counter() - start
