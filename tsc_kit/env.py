"""The gymnasium environment: one SUMO intersection, one agent choosing the green phase.

Timing (all keywords of :func:`make_env`, in whole seconds): every decision lasts ``delta_t`` = 5 s.
Asking for another green inserts a ``yellow_s`` = 2 s yellow first, which counts inside the step;
a change asked for before the current green has run ``min_green_s`` = 5 s is refused and the green
goes on. No green ever lasts more than ``max_green_s`` = 50 s: when it is reached the signal moves on
to the next green by itself, whatever the agent asks. SUMO advances one second at a time, and the
metrics see every second. An episode is ``episode_s`` = 1000 s: ``reset()`` starts at t = 0 and the
200th step reaches t = 1000 with ``truncated=True``. Introduced in notebook 01.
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

TRAIN_SEEDS_BELOW = 1_000_000  # reset() without a seed draws its demand seed from [0, this)
EVAL_SEEDS = tuple(range(TRAIN_SEEDS_BELOW, TRAIN_SEEDS_BELOW + 10))  # disjoint from training


def check_timing(delta_t: int, yellow_s: int, min_green_s: int, max_green_s: int, episode_s: int) -> None:
    """Raise a ValueError that names the impossible timing, if any."""
    values = dict(delta_t=delta_t, yellow_s=yellow_s, min_green_s=min_green_s,
                  max_green_s=max_green_s, episode_s=episode_s)
    for name, value in values.items():
        if isinstance(value, bool) or not float(value).is_integer():
            raise ValueError(f"{name}={value!r}: timings are whole seconds (SUMO steps 1 s at a time).")
    if delta_t <= 0 or episode_s <= 0:
        raise ValueError(f"delta_t={delta_t} and episode_s={episode_s} must both be positive.")
    if not 0 <= yellow_s <= delta_t:
        raise ValueError(f"yellow_s={yellow_s} must be between 0 and delta_t={delta_t}: "
                         "the yellow is inserted inside one decision step.")
    if min_green_s < 0 or max_green_s <= 0:
        raise ValueError(f"min_green_s={min_green_s} must be >= 0 and max_green_s={max_green_s} > 0.")
    if min_green_s > max_green_s:
        raise ValueError(f"min_green_s={min_green_s} is above max_green_s={max_green_s}; "
                         "lower the minimum or raise the maximum.")
    if episode_s % delta_t:
        raise ValueError(f"episode_s={episode_s} is not a multiple of delta_t={delta_t}.")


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
        check_timing(delta_t, yellow_s, min_green_s, max_green_s, episode_s)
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
        self.delta_t, self.yellow_s = int(delta_t), int(yellow_s)
        self.min_green_s, self.max_green_s, self.episode_s = int(min_green_s), int(max_green_s), int(episode_s)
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
        self._running = False
        self.episode_seed: int | None = None
        self.snapshots: list[Snapshot] = []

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
        import libsumo

        self._ls = libsumo
        self._raw = libsumo._libsumo  # the functions behind libsumo's wrappers: half the cost per call
        self._edges = [e for e in libsumo.edge.getIDList()]  # internal edges included
        self._depart: dict[str, float] = {}
        self.recorder = EpisodeRecorder()
        self._green, self._target, self._green_time, self._yellow_left = 0, 0, 0, 0
        if self.tls_program:
            libsumo.trafficlight.setProgram(self.intersection.tl_id, self.tls_program)
        else:
            self._set_signal(self.intersection.greens[0])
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
        refused = False
        if self.tls_program:
            pass  # SUMO's own program drives the signal; the action is ignored
        elif action != self._green and self._yellow_left == 0:
            if self._green_time >= self.min_green_s:
                self._change_to(action)
            else:
                refused = True
        for _ in range(self.delta_t):
            self._second()
        before, now = self.snapshots[-1], self._snapshot()
        reward = float(self.reward_fn(now, before))
        self.snapshots.append(now)
        self.actions.append(action)
        self.rewards.append(reward)
        truncated = self._time >= self.episode_s
        info = {"time_s": float(self._time), "green": now.green, "refused": refused}
        if truncated:
            self.recorder.backlog = len(self._ls.simulation.getPendingVehicles())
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
        return self.recorder.metrics()

    def series(self):
        """Per-second curves of the episode so far, a pandas DataFrame (see tsc_kit.metrics)."""
        return self.recorder.series()

    # ------------------------------------------------------------------ signal logic
    def _set_signal(self, state: str) -> None:
        self._ls.trafficlight.setRedYellowGreenState(self.intersection.tl_id, state)

    def _change_to(self, target: int) -> None:
        """Start the change to green `target`: a yellow first, if there is one."""
        self._target = target
        if self.yellow_s == 0:
            self._end_yellow()
        else:
            self._yellow_left = self.yellow_s
            self._set_signal(self.intersection.yellow(self._green, target))

    def _end_yellow(self) -> None:
        self._green, self._green_time = self._target, 0
        self.recorder.phase_switches += 1
        self._set_signal(self.intersection.greens[self._green])

    def _program_args(self) -> list[str]:
        return ["--additional-files", str(ACTUATED_FILE)] if self.tls_program else []

    def _follow_program(self, signal: str) -> None:
        """Track greens, yellows and switches of a signal that SUMO's own program drives."""
        greens = self.intersection.greens
        if signal in greens:
            green = greens.index(signal)
            if green != self._green:
                self._green, self._green_time = green, 0
                self.recorder.phase_switches += 1
            self._green_time += 1
            self._yellow_left = 0
        else:
            self._yellow_left, self._green_time = 1, 0
            self._target = (self._green + 1) % len(greens)

    def _second(self) -> None:
        """One simulation second: the signal rules, SUMO's step, and the metrics' record."""
        ls = self._ls
        if not self.tls_program and self._yellow_left == 0 and self._green_time >= self.max_green_s:
            self._change_to((self._green + 1) % len(self.intersection.greens))  # max green reached
        signal = self._raw.trafficlight_getRedYellowGreenState(self.intersection.tl_id)  # shown this second
        ls.simulationStep()
        self._time += 1
        if self.tls_program:
            self._follow_program(signal)
        elif self._yellow_left > 0:
            self._yellow_left -= 1
            if self._yellow_left == 0:
                self._end_yellow()
        else:
            self._green_time += 1

        raw = self._raw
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
            green=self._target if self._yellow_left else self._green,
            n_green=len(x.greens),
            green_time_s=float(self._green_time if not self._yellow_left else 0),
            min_green_ok=self._yellow_left == 0 and self._green_time >= self.min_green_s,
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
