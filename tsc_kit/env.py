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

import shutil
import tempfile
import weakref
from collections.abc import Callable
from pathlib import Path

import gymnasium as gym
import numpy as np

from . import sumo
from .metrics import EpisodeRecorder
from .rewards import get_reward
from .scenario import (
    ACTUATED_FILE,
    DEMAND_RANGES,
    NET_FILE,
    Intersection,
    check_route_file,
    resolve_mix,
    write_demand,
)
from .state import Snapshot, observe
from .timing import SignalClock, Timing

TRAIN_SEEDS_BELOW = 1_000_000  # reset() without a seed draws its demand seed from [0, this)
EVAL_SEEDS = tuple(range(TRAIN_SEEDS_BELOW, TRAIN_SEEDS_BELOW + 10))  # disjoint from training


class TrafficSignalEnv(gym.Env):
    """One signalised intersection in SUMO (libsumo) as a gymnasium environment.

    Observation: [green phase one-hot, min-green flag, density per incoming lane, queue per
    incoming lane], all in [0, 1] (see :func:`tsc_kit.state.observe`). Action: the green phase to
    run for the next ``delta_t`` seconds. Reward: a name of :data:`tsc_kit.REWARDS` or a callable.
    After each step ``env.snapshots`` holds the episode's Snapshots (the reset one first) and, at
    the end, ``info`` holds the episode metrics; ``env.series()`` gives per-second curves.
    """

    metadata = {"render_modes": []}

    def __init__(self, reward: str | Callable = "momentum", traffic: str | dict = "homogeneous",
                 seed: int | None = None, net_file: str | Path | None = None,
                 route_file: str | Path | None = None, delta_t: int = 5, yellow_s: int = 2,
                 min_green_s: int = 5, max_green_s: int = 50, episode_s: int = 1000,
                 demand_ranges: dict | None = None, tls_program: str | None = None,
                 sumo_args: tuple[str, ...] = ()):
        self.timing = Timing(delta_t, yellow_s, min_green_s, max_green_s, episode_s)
        self.reward_name = reward if isinstance(reward, str) else getattr(reward, "__name__", "custom")
        self.reward_fn = get_reward(reward)
        self.mix = resolve_mix(traffic)
        self.traffic = traffic if isinstance(traffic, str) else "custom"
        self.intersection = Intersection.from_net(net_file or NET_FILE)
        self.route_file = Path(route_file) if route_file is not None else None
        if self.route_file is not None:
            check_route_file(self.route_file, self.intersection)
        self.demand_ranges = dict(demand_ranges or DEMAND_RANGES)
        missing = {m.direction.lower() for m in self.intersection.movements} - set(self.demand_ranges) - {"t"}
        if missing and self.route_file is None:
            raise ValueError(f"demand_ranges lacks the directions {sorted(missing)}.")
        if tls_program not in (None, "actuated"):
            raise ValueError(f"tls_program={tls_program!r}: use None (the agent controls the signal) "
                             "or 'actuated' (SUMO's own actuated program; actions are ignored).")
        if tls_program and self.intersection.net_file.resolve() != NET_FILE.resolve():
            raise ValueError("tls_program='actuated' is defined for the kit's own intersection only.")
        self.tls_program = tls_program
        self.sumo_args = tuple(sumo_args)
        self._first_seed = seed

        n_green, n_lanes = len(self.intersection.greens), len(self.intersection.in_lanes)
        self.action_space = gym.spaces.Discrete(n_green)
        self.observation_space = gym.spaces.Box(0.0, 1.0, (n_green + 1 + 2 * n_lanes,), np.float32)
        self._workdir = Path(tempfile.mkdtemp(prefix="tsc_kit_"))
        weakref.finalize(self, shutil.rmtree, self._workdir, True)  # removed with the env
        self.clock = SignalClock(self.intersection.greens, self.timing)
        self._running = False
        self.episode_seed: int | None = None
        self.recorder: EpisodeRecorder | None = None
        self.snapshots: list[Snapshot] = []

    # the timing rules, read from self.timing
    delta_t = property(lambda self: self.timing.delta_t)
    yellow_s = property(lambda self: self.timing.yellow_s)
    min_green_s = property(lambda self: self.timing.min_green_s)
    max_green_s = property(lambda self: self.timing.max_green_s)
    episode_s = property(lambda self: self.timing.episode_s)

    # ------------------------------------------------------------------ gymnasium API
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        if seed is None and self._first_seed is not None:
            seed, self._first_seed = self._first_seed, None
        super().reset(seed=seed)
        self.episode_seed = int(seed) if seed is not None else int(self.np_random.integers(TRAIN_SEEDS_BELOW))
        route_file = self.route_file
        if route_file is None:
            self._workdir.mkdir(exist_ok=True)  # again, after a close()
            route_file = self._workdir / "demand.rou.xml"
            write_demand(route_file, self.episode_seed, self.intersection, self.mix, self.episode_s,
                         self.demand_ranges)
        sumo.start(["-n", str(self.intersection.net_file), "-r", str(route_file),
                    "--seed", str(self.episode_seed % 2**31), "--step-length", "1",
                    "--waiting-time-memory", str(self.episode_s + 1), "--time-to-teleport", "-1",
                    "--no-step-log", "--no-warnings", "--duration-log.disable",
                    "--xml-validation", "never", *self._program_args(), *self.sumo_args], owner=self)
        self._step = sumo.libsumo().simulationStep  # (it also runs the StepHooks' listeners)
        self._raw = sumo.fast()
        self._edges = list(self._raw.edge_getIDList())  # internal edges included
        self._depart: dict[str, float] = {}
        self.recorder = EpisodeRecorder()
        self.clock.reset()
        self._shown = None  # the state last sent to SUMO
        if self.tls_program:
            self._raw.trafficlight_setProgram(self.intersection.tl_id, self.tls_program)
        else:
            self._show(self.clock.state)
        self._time = 0
        self._running = True
        self.snapshots = [self._snapshot()]
        self.actions: list[int] = []
        self.rewards: list[float] = []
        return observe(self.snapshots[-1]), {"time_s": 0.0, "episode_seed": self.episode_seed}

    def step(self, action):
        self._check_running()
        if not self.action_space.contains(action):
            raise ValueError(f"action {action!r} is not a green phase; choose 0..{self.action_space.n - 1}.")
        action = int(action)
        # SUMO's own program (tls_program) ignores the action
        refused = False if self.tls_program else self.clock.request(action)
        for _ in range(self.delta_t):
            self._second()
        self.recorder.phase_switches = self.clock.switches
        before, now = self.snapshots[-1], self._snapshot()
        reward = float(self.reward_fn(now, before))
        self.snapshots.append(now)
        self.actions.append(action)
        self.rewards.append(reward)
        truncated = self._time >= self.episode_s
        info = {"time_s": float(self._time), "green": now.green, "refused": refused}
        if truncated:
            self.recorder.backlog = len(self._raw.simulation_getPendingVehicles())
            info.update(self.recorder.metrics())
            self._running = False
        return observe(now), reward, False, truncated, info

    def close(self):
        sumo.close(owner=self)
        self._running = False
        shutil.rmtree(self._workdir, ignore_errors=True)  # reset() makes it again if needed

    # ------------------------------------------------------------------ results
    def metrics(self) -> dict[str, float]:
        """The metrics of the episode so far (final once the episode is truncated)."""
        return self._recorded().metrics()

    def series(self):
        """Per-second curves of the episode so far, a pandas DataFrame (see tsc_kit.metrics)."""
        return self._recorded().series()

    def _recorded(self) -> EpisodeRecorder:
        if self.recorder is None:
            raise RuntimeError("no episode has run yet, so there are no metrics: call env.reset() first.")
        return self.recorder

    # ------------------------------------------------------------------ one second
    def _show(self, state: str) -> None:
        if state != self._shown:
            self._raw.trafficlight_setRedYellowGreenState(self.intersection.tl_id, state)
            self._shown = state

    def _program_args(self) -> list[str]:
        return ["--additional-files", str(ACTUATED_FILE)] if self.tls_program else []

    def _second(self) -> None:
        """One simulation second: the signal clock, SUMO's step, and the metrics' record."""
        raw = self._raw
        if self.tls_program:  # SUMO's program drives the signal; the clock follows it
            signal = raw.trafficlight_getRedYellowGreenState(self.intersection.tl_id)
            self.clock.follow(signal)
        else:
            signal = self.clock.second()
            self._show(signal)
        self._step()
        self._time += 1

        for vid in raw.simulation_getDepartedIDList():
            self._depart[vid] = raw.vehicle_getDeparture(vid)
        arrived = raw.simulation_getArrivedIDList()
        travel = sum(self._time - 1 - self._depart.pop(vid) for vid in arrived)  # SUMO: arrival = step start
        self.recorder.second(
            self._time,
            sum(map(raw.lane_getLastStepHaltingNumber, self.intersection.in_lanes)),
            sum(map(raw.edge_getLastStepHaltingNumber, self._edges)),
            sum(map(raw.edge_getCO2Emission, self._edges)),
            raw.simulation_getDepartedNumber(),
            len(arrived), travel, signal,
        )

    # ------------------------------------------------------------------ snapshot
    def _snapshot(self) -> Snapshot:
        raw, x = self._raw, self.intersection
        ids, lanes = [], []
        for k, lane in enumerate(x.in_lanes):
            on_lane = raw.lane_getLastStepVehicleIDs(lane)
            ids.extend(on_lane)
            lanes.extend([k] * len(on_lane))
        return Snapshot(
            time_s=float(self._time),
            green=self.clock.next_green,
            n_green=len(x.greens),
            green_time_s=float(self.clock.green_time_s),
            min_green_ok=self.clock.min_green_ok,
            lane_capacity=x.in_capacity,
            out_vehicles=np.array([raw.lane_getLastStepVehicleNumber(o) for o in x.out_lanes]),
            out_halting=np.array([raw.lane_getLastStepHaltingNumber(o) for o in x.out_lanes]),
            veh_lane=np.array(lanes, dtype=int),
            speed=np.array([raw.vehicle_getSpeed(i) for i in ids], dtype=float),
            mass=np.array([raw.vehicle_getMass(i) for i in ids], dtype=float),
            waiting=np.array([raw.vehicle_getAccumulatedWaitingTime(i) for i in ids], dtype=float),
            veh_type=tuple(raw.vehicle_getTypeID(i) for i in ids),
            veh_id=tuple(ids),
            out_capacity=x.out_capacity,
        )

    def _check_running(self) -> None:
        if not self._running:
            raise RuntimeError("the episode is over (or never started); call env.reset() first.")
        if not sumo.owns(self):
            self._running = False
            raise sumo.SimulationTakenOver(
                "this environment's SUMO simulation was replaced: another environment was created "
                "and reset in this process (libsumo runs one simulation per process). Keep using "
                "the newer one, or call reset() on this one to start it again.")


def make_env(reward: str | Callable = "momentum", traffic: str | dict = "homogeneous",
             seed: int | None = None, **options) -> TrafficSignalEnv:
    """The kit's environment; see :class:`TrafficSignalEnv` for the keywords. Notebook 01."""
    return TrafficSignalEnv(reward=reward, traffic=traffic, seed=seed, **options)
