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

import difflib
import inspect
import shutil
import tempfile
import weakref
import zlib
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path

import gymnasium as gym
import numpy as np

from . import sumo
from .controllers import actuated_program
from .metrics import EpisodeRecorder
from .rewards import get_reward, reward_key
from .routes import check_route_files, read_sumocfg
from .scenario import CAR_SPACE_M, DEMAND_RANGES, HALTING_SPEED, NET_FILE, Intersection, resolve_mix, write_demand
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

    def __init__(self, reward: str | Callable = "momentum", traffic: str | dict | None = None,
                 seed: int | None = None, net_file: str | Path | None = None,
                 route_file: str | Path | Sequence[str | Path] | None = None, sumocfg: str | Path | None = None,
                 begin_s: float | None = None, delta_t: int = 5, yellow_s: int = 2, min_green_s: int = 5,
                 max_green_s: int = 50, episode_s: int = 1000, demand_ranges: dict | None = None,
                 tls_program: str | None = None, penetration_rate: float = 1.0,
                 sensing_range_m: float | None = None, demand_scale: float = 1.0, sumo_args: tuple[str, ...] = ()):
        self.timing = Timing(delta_t, yellow_s, min_green_s, max_green_s, episode_s)
        self.reward_name = reward_key(reward) if isinstance(reward, str) else getattr(reward, "__name__", "custom")
        self.reward_fn = get_reward(reward)
        config = read_sumocfg(sumocfg) if sumocfg is not None else {}
        self.intersection = Intersection.from_net(net_file or config.get("net_file") or NET_FILE)
        if route_file is not None:
            route_files = [route_file] if isinstance(route_file, (str, Path)) else list(route_file)
        else:
            route_files = config.get("route_files", [])
        self.route_files = tuple(Path(f) for f in route_files)
        self.additional_files = tuple(config.get("additional_files", ()))
        self.begin_s = float(config.get("begin_s", 0.0) if begin_s is None else begin_s)
        if not (self.begin_s >= 0 and self.begin_s.is_integer()):
            raise ValueError(f"begin_s={begin_s!r}: the episode starts at a whole second >= 0 of simulation time.")
        if self.route_files and traffic is not None:
            raise ValueError("traffic= sets the mix of the kit's own generated demand; a route file brings its own "
                             "vehicles and types. Leave traffic out, or change the vTypes in the route file.")
        self.mix = resolve_mix(traffic or "homogeneous")
        self.traffic = "route file" if self.route_files else traffic if isinstance(traffic, str) else \
            "homogeneous" if traffic is None else "custom"
        if self.route_files:
            edges = _net_edges(self.intersection.net_file)
            check_route_files(self.route_files, edges, self.begin_s, self.timing.episode_s)
        self.demand_ranges = dict(demand_ranges or DEMAND_RANGES)
        missing = {m.direction.lower() for m in self.intersection.movements} - set(self.demand_ranges) - {"t"}
        if missing and not self.route_files:
            raise ValueError(f"demand_ranges lacks the directions {sorted(missing)}.")
        if tls_program not in (None, "actuated", "static"):
            raise ValueError(f"tls_program={tls_program!r}: use None (the agent controls the signal), 'actuated' "
                             "(SUMO's gap-based actuated logic on the net's greens) or 'static' (the net's own "
                             "fixed program); with either of the last two, actions are ignored.")
        self.tls_program = tls_program
        if not 0.0 <= penetration_rate <= 1.0:
            raise ValueError(f"penetration_rate={penetration_rate!r}: the share of vehicles that report to the "
                             "signal is between 0 and 1 (default 1: every vehicle).")
        if sensing_range_m is not None and not sensing_range_m > 0:
            raise ValueError(f"sensing_range_m={sensing_range_m!r}: give the detectors' reach from the stop line "
                             "in metres (> 0), or None for the whole lane.")
        self.penetration_rate, self.sensing_range_m = float(penetration_rate), sensing_range_m
        if isinstance(demand_scale, bool) or not isinstance(demand_scale, (int, float)) or not demand_scale > 0:
            raise ValueError(f"demand_scale={demand_scale!r}: every movement's rate is multiplied by it; give a "
                             "number > 0 (1: the kit's demand, 1.6: 60 % more).")
        self.demand_scale = float(demand_scale)
        self.sumo_args = tuple(sumo_args)
        self._first_seed = seed

        n_green, n_lanes = len(self.intersection.greens), len(self.intersection.in_lanes)
        self.action_space = gym.spaces.Discrete(n_green)
        self.observation_space = gym.spaces.Box(0.0, 1.0, (n_green + 1 + 2 * n_lanes,), np.float32)
        self._workdir = Path(tempfile.mkdtemp(prefix="tsc_kit_"))
        weakref.finalize(self, shutil.rmtree, self._workdir, True)  # removed with the env
        self.clock = SignalClock(self.intersection.greens, self.timing, self.intersection.yellows)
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
        self._workdir.mkdir(exist_ok=True)  # again, after a close()
        route_files = list(self.route_files)
        if not route_files:
            route_files = [self._workdir / "demand.rou.xml"]
            ranges = {d: (low * self.demand_scale, high * self.demand_scale) for d, (low, high)
                      in self.demand_ranges.items()}
            write_demand(route_files[0], self.episode_seed, self.intersection, self.mix, self.episode_s,
                         ranges, self.begin_s)
        additional = list(self.additional_files)
        if self.tls_program == "actuated":
            additional.append(self._workdir / "actuated.add.xml")
            additional[-1].write_text(actuated_program(self.intersection, self.timing))
        sumo.start(["-n", str(self.intersection.net_file), "-r", ",".join(map(str, route_files)),
                    *(["--additional-files", ",".join(map(str, additional))] if additional else []),
                    "--begin", f"{self.begin_s:g}", "--seed", str(self.episode_seed % 2**31), "--step-length", "1",
                    "--waiting-time-memory", str(self.episode_s + 1), "--time-to-teleport", "-1",
                    "--device.tripinfo.probability", "1",  # SUMO's trip statistics, for delay_s
                    *(["--scale", f"{self.demand_scale:g}"] if self.route_files and self.demand_scale != 1 else []),
                    "--no-step-log", "--no-warnings", "--duration-log.disable",
                    "--xml-validation", "never", *self.sumo_args], owner=self)
        self._step = sumo.libsumo().simulationStep  # (it also runs the StepHooks' listeners)
        self._raw = sumo.fast()
        self._edges = list(self._raw.edge_getIDList())  # internal edges included
        self._depart: dict[str, float] = {}
        self.recorder = EpisodeRecorder()
        self.clock.reset()
        self._shown = None  # the state last sent to SUMO
        if self.tls_program:
            program = self.intersection.program_id if self.tls_program == "static" else "actuated"
            self._raw.trafficlight_setProgram(self.intersection.tl_id, program)
        else:
            self._show(self.clock.state)
        self._equipped: dict[str, bool] = {}
        self._lane_co2_mg = [0.0] * len(self.intersection.in_lanes)  # during the current step
        self._time = int(self.begin_s)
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
        truncated = now.time_s >= self.episode_s
        info = {"time_s": now.time_s, "green": now.green, "refused": refused}
        if truncated:
            self.recorder.backlog = len(self._raw.simulation_getPendingVehicles())
            self.recorder.delay_s = self._delay_s()
            info.update(self.recorder.metrics())
            self._running = False
        return observe(now), reward, False, truncated, info

    def resume(self) -> bool:
        """Take the simulation back after another one replaced it: this episode again (same seed),
        its actions replayed to where it was, so snapshots, rewards and metrics are exactly as before
        (the kit's episodes are deterministic). True if it had to replay, False if nothing was lost."""
        if sumo.owns(self) or not self.snapshots:
            return False
        actions, seed = list(self.actions), self.episode_seed
        self.reset(seed=seed)
        for action in actions:
            self.step(action)
        return True

    def close(self):
        sumo.close(owner=self)
        self._running = False
        shutil.rmtree(self._workdir, ignore_errors=True)  # reset() makes it again if needed

    # ------------------------------------------------------------------ results
    def metrics(self) -> dict[str, float]:
        """The metrics of the episode so far (final once the episode is truncated)."""
        recorder = self._recorded()
        if self._running and sumo.owns(self):
            recorder.delay_s = self._delay_s()  # so far: over the vehicles due until now
        return recorder.metrics()

    def series(self):
        """Per-second curves of the episode so far, a pandas DataFrame (see tsc_kit.metrics)."""
        return self._recorded().series()

    def _recorded(self) -> EpisodeRecorder:
        if self.recorder is None:
            raise RuntimeError("no episode has run yet, so there are no metrics: call env.reset() first.")
        return self.recorder

    def _delay_s(self) -> float:
        """The delay_s metric (tsc_kit.metrics): time loss + insertion delay of every vehicle due."""
        raw = self._raw
        stat = lambda key: float(raw.simulation_getParameter("", f"device.tripinfo.{key}"))
        completed = int(stat("count"))
        lost = completed * (stat("timeLoss") + stat("departDelay"))
        running, pending = raw.vehicle_getIDList(), raw.simulation_getPendingVehicles()
        lost += sum(raw.vehicle_getTimeLoss(v) + raw.vehicle_getDepartDelay(v) for v in running)
        lost += sum(raw.vehicle_getDepartDelay(v) for v in pending)
        due = completed + len(running) + len(pending)
        return lost / due if due else 0.0

    # ------------------------------------------------------------------ one second
    def _show(self, state: str) -> None:
        if state != self._shown:
            self._raw.trafficlight_setRedYellowGreenState(self.intersection.tl_id, state)
            self._shown = state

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
        for k, lane in enumerate(self.intersection.in_lanes):
            self._lane_co2_mg[k] += raw.lane_getCO2Emission(lane)  # mg/s over this second
        self.recorder.second(
            self._time - self.begin_s,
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
            on_lane = self._seen(raw.lane_getLastStepVehicleIDs(lane), lane, from_end=True)
            ids.extend(on_lane)
            lanes.extend([k] * len(on_lane))
        if self._full_sensing:
            out_vehicles = np.array([raw.lane_getLastStepVehicleNumber(o) for o in x.out_lanes])
            out_halting = np.array([raw.lane_getLastStepHaltingNumber(o) for o in x.out_lanes])
        else:
            out = [self._seen(raw.lane_getLastStepVehicleIDs(o), o, from_end=False) for o in x.out_lanes]
            out_vehicles = np.array([len(v) for v in out])
            out_halting = np.array([sum(raw.vehicle_getSpeed(i) < HALTING_SPEED for i in v) for v in out])
        return Snapshot(
            time_s=float(self._time - self.begin_s),
            green=self.clock.next_green,
            n_green=len(x.greens),
            green_time_s=float(self.clock.green_time_s),
            min_green_ok=self.clock.min_green_ok,
            lane_capacity=self._capacity(x.in_capacity),
            out_vehicles=out_vehicles,
            out_halting=out_halting,
            veh_lane=np.array(lanes, dtype=int),
            speed=np.array([raw.vehicle_getSpeed(i) for i in ids], dtype=float),
            mass=np.array([raw.vehicle_getMass(i) for i in ids], dtype=float),
            waiting=np.array([raw.vehicle_getAccumulatedWaitingTime(i) for i in ids], dtype=float),
            veh_type=tuple(raw.vehicle_getTypeID(i) for i in ids),
            veh_id=tuple(ids),
            out_capacity=self._capacity(x.out_capacity),
            lane_co2_g=self._step_co2_g(),
        )

    def _step_co2_g(self) -> np.ndarray:
        co2 = np.array(self._lane_co2_mg) / 1000.0
        self._lane_co2_mg = [0.0] * len(co2)
        return co2

    # ------------------------------------------------------------------ what the signal can sense
    @property
    def _full_sensing(self) -> bool:
        return self.penetration_rate >= 1.0 and self.sensing_range_m is None

    def _capacity(self, capacity: np.ndarray) -> np.ndarray:
        """Vehicles that fit on the stretch of each lane the detectors cover."""
        if self.sensing_range_m is None:
            return capacity
        return np.minimum(capacity, max(self.sensing_range_m / CAR_SPACE_M, 1.0))

    def _seen(self, ids, lane: str, from_end: bool) -> list[str]:
        """The vehicles of `ids` on `lane` that the signal sees: equipped ones (a seeded share of
        ``penetration_rate``) within ``sensing_range_m`` of the stop line (the lane's start for exits)."""
        if self._full_sensing:
            return list(ids)
        raw, reach = self._raw, self.sensing_range_m
        length = raw.lane_getLength(lane) if from_end else 0.0
        seen = []
        for vid in ids:
            if vid not in self._equipped:  # the same vehicles for the same seed, whatever the policy
                draw = zlib.crc32(f"{self.episode_seed}:{vid}".encode()) / 2**32
                self._equipped[vid] = draw < self.penetration_rate
            if self._equipped[vid] and (reach is None or abs(length - raw.vehicle_getLanePosition(vid)) <= reach):
                seen.append(vid)
        return seen

    def _check_running(self) -> None:
        if not self._running:
            raise RuntimeError("the episode is over (or never started); call env.reset() first.")
        if not sumo.owns(self):
            self._running = False
            raise sumo.SimulationTakenOver(
                "this environment's SUMO simulation was replaced: another environment (or this one's "
                "evaluation or training) started a simulation in this process, and libsumo runs one per "
                "process. Call env.resume() to replay this episode to where it was, or env.reset().")


def _net_edges(net_file: Path) -> set[str]:
    import sumolib

    return {e.getID() for e in sumolib.net.readNet(str(net_file)).getEdges()}


ENV_KEYWORDS = tuple(inspect.signature(TrafficSignalEnv.__init__).parameters)[1:]  # reward, traffic, seed, ...
EPISODE_KEYWORDS = ENV_KEYWORDS[3:]  # what evaluate(), train_dqn(env_options=) and the runners pass on


def check_keywords(where: str, given: Iterable[str], valid: Sequence[str],
                   elsewhere: Mapping[str, str] | None = None) -> None:
    """A TypeError for keywords of `given` not in `valid`: the closest valid one and the list of all.

    `elsewhere` maps keywords that belong to another place to a hint where they go.
    """
    elsewhere = dict(elsewhere or {})
    unknown = [k for k in given if k not in valid]
    if not unknown:
        return
    notes = []
    for k in unknown:
        close = difflib.get_close_matches(k, [*valid, *elsewhere], n=1, cutoff=0.6)
        if k in elsewhere:
            notes.append(f"{k!r} ({elsewhere[k]})")
        elif close:
            where_it_goes = f" {elsewhere[close[0]]}" if close[0] in elsewhere else ""
            notes.append(f"{k!r} (did you mean {close[0]!r}?{where_it_goes})")
        else:
            notes.append(repr(k))
    raise TypeError(f"{where} got an unexpected keyword {', '.join(notes)}; "
                    f"its keywords are {', '.join(valid)}.")


def make_env(reward: str | Callable = "momentum", traffic: str | dict | None = None,
             seed: int | None = None, **options) -> TrafficSignalEnv:
    """The kit's environment; see :class:`TrafficSignalEnv` for the keywords. Notebook 01.

    An unknown keyword (``delta_time=5``) is a TypeError that names the closest one (``delta_t``).
    """
    check_keywords("make_env()", options, ENV_KEYWORDS)
    return TrafficSignalEnv(reward=reward, traffic=traffic, seed=seed, **options)
