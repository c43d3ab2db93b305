"""The gymnasium environment: one SUMO intersection, one agent choosing the green phase.

Timing (all keywords of :func:`make_env`, in whole seconds): every decision lasts ``delta_t`` = 5 s.
Asking for another green inserts a ``yellow_s`` = 2 s yellow first, which counts inside the step;
a change asked for before the current green has run ``min_green_s`` = 5 s is refused and the green
goes on. No green ever lasts more than ``max_green_s`` = 50 s: when it is reached the signal moves on
to the next green by itself, whatever the agent asks. The rules are :class:`tsc_kit.timing.Timing`
and its :class:`~tsc_kit.timing.SignalClock`, pure and tested without SUMO; the env runs the clock
and SUMO side by side, one second at a time, and the metrics see every second. An episode is
``episode_s`` = 1000 s: ``reset()`` starts at t = 0 and the 200th step reaches t = 1000 with
``truncated=True``. Introduced in notebook 01.
"""

from __future__ import annotations

from collections.abc import Callable

import gymnasium as gym

from .options import OPTION_KEYWORDS, SimOptions, check_keywords, sim_options
from .sim.scenario import NET_FILE, Intersection
from .sim.simulation import TRAIN_SEEDS_BELOW, SignalSimulation
from .state import OBSERVATIONS, observation_space

EVAL_SEEDS = tuple(range(TRAIN_SEEDS_BELOW, TRAIN_SEEDS_BELOW + 10))  # disjoint from training


class TrafficSignalEnv(SignalSimulation, gym.Env):
    """One signalised intersection in SUMO (libsumo) as a gymnasium environment.

    Observation: [green phase one-hot, min-green flag, density per incoming lane, queue per
    incoming lane], all in [0, 1] (see :func:`tsc_kit.state.observe`); with ``observation="resco"``,
    RESCO's state (:func:`tsc_kit.state.observe_resco`). Action: the green phase to
    run for the next ``delta_t`` seconds. Reward: a name of :data:`tsc_kit.REWARDS` or a callable.
    After each step ``env.snapshots`` holds the episode's Snapshots (the reset one first) and, at
    the end, ``info`` holds the episode metrics; ``env.series()`` gives per-second curves.
    The scenario's options are keywords (``delta_t=10``) or one :class:`tsc_kit.SimOptions`
    (``options=SimOptions(delta_t=10)``; keywords given too replace its fields), kept as ``env.options``.
    SUMO's start, the per-second loop and the decision step are :class:`tsc_kit.sim.simulation.SignalSimulation`'s,
    shared with the network env (this env is its one-signal case, ``env.is_network`` False); the signal
    itself is a :class:`tsc_kit.sim.junction.Junction`.
    """

    metadata = {"render_modes": []}

    def __init__(self, reward: str | Callable = "momentum", traffic: str | dict | None = None,
                 seed: int | None = None, *, options: SimOptions | None = None, **keywords):
        options = sim_options("TrafficSignalEnv()", options, keywords, (*ENV_KEYWORDS, "options"))
        super().__init__(reward, traffic, seed, options, lambda path: Intersection.from_net(path or NET_FILE))
        self.junction = self.junctions[0]
        self.intersection, self.clock = self.scene, self.junction.clock
        self.action_space = gym.spaces.Discrete(len(self.intersection.greens))
        self.observation_space = observation_space(self.intersection, self.options.observation)

    # the episode so far, the engine's record of the one junction: its Snapshots (the reset one first), rewards
    snapshots = property(lambda self: self._snapshots[0])
    rewards = property(lambda self: self._rewards[0])

    # ------------------------------------------------------------------ gymnasium API
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        seed = self._take_seed(seed)
        super().reset(seed=seed)
        (obs,), (info,) = self._start(seed, self.np_random)
        return obs, info

    def _observe(self, k: int, snapshot):
        return OBSERVATIONS[self.options.observation](snapshot)  # the kit's (observe) unless told

    def step(self, action):
        self._check_running()
        if not self.action_space.contains(action):
            raise ValueError(f"action {action!r} is not a green phase; choose 0..{self.action_space.n - 1}.")
        (obs,), (reward,), (info,), truncated = self._decide([int(action)])
        self.actions.append(int(action))
        return obs, reward, False, truncated, info


ENV_KEYWORDS = ("reward", "traffic", "seed", *OPTION_KEYWORDS)  # make_env's keywords
NETWORK_KEYWORDS = ("shared_spaces",)  # what only a network env takes besides them (tsc_kit.NetworkEnv)


def make_env(reward: str | Callable = "momentum", traffic: str | dict | None = None,
             seed: int | None = None, **options) -> TrafficSignalEnv:
    """The kit's environment; see :class:`TrafficSignalEnv` for the keywords. Notebook 01.

    An unknown keyword (``delta_time=5``) is a TypeError that names the closest one (``delta_t``).
    """
    check_keywords("make_env()", options, ENV_KEYWORDS)
    return TrafficSignalEnv(reward=reward, traffic=traffic, seed=seed, options=SimOptions(**options))
