"""What the single and the network environment share: checked options, SUMO's start, every second.

:class:`SignalSimulation` is the engine under :class:`tsc_kit.TrafficSignalEnv` (one signal) and
:class:`tsc_kit.NetworkEnv` (several): it checks the scenario's keywords before SUMO starts, writes
the episode's demand, starts libsumo, and then runs one simulated second at a time: every
:class:`~tsc_kit.sim.junction.Junction` shows its state, SUMO steps, and the network-wide metrics get
their record (:mod:`tsc_kit.sim.metrics`). Its decision step is both environments': every junction's green
asked for under the timing rules, ``delta_t`` seconds run, then every junction's Snapshot, reward and
observation; the single env is its one-junction case. ``env.is_network`` tells the two apart.
"""

from __future__ import annotations

import shutil
import tempfile
import weakref
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from ..options import SimOptions, checked_begin_s
from ..rewards import get_reward, reward_key
from ..state import Snapshot, observe
from . import sumo
from .demand import DEMAND_RANGES, resolve_mix, write_demand
from .junction import Junction
from .metrics import EpisodeRecorder
from .programs import actuated_program
from .routes import check_route_files, read_sumocfg
from .scenario import read_net

TRAIN_SEEDS_BELOW = 1_000_000  # reset() without a seed draws its demand seed from [0, this)


class ScenarioOptions:
    """The scenario's options as attributes (``env.delta_t``, ``env.tls_program``, ...), read from
    ``self.options`` (the one source); the timing rules from its Timing."""

    timing = property(lambda self: self.options.timing)
    tls_program = property(lambda self: self.options.tls_program)
    penetration_rate = property(lambda self: self.options.penetration_rate)
    sensing_range_m = property(lambda self: self.options.sensing_range_m)
    demand_scale = property(lambda self: self.options.demand_scale)
    sumo_args = property(lambda self: self.options.sumo_args)
    delta_t = property(lambda self: self.timing.delta_t)
    yellow_s = property(lambda self: self.timing.yellow_s)
    min_green_s = property(lambda self: self.timing.min_green_s)
    max_green_s = property(lambda self: self.timing.max_green_s)
    episode_s = property(lambda self: self.timing.episode_s)


class SignalSimulation(ScenarioOptions):
    """Options, SUMO, the per-second loop and the decision step for one or several signals
    (``self.junctions``); each junction's Snapshots and rewards of the episode, in junction order."""

    is_network = False  # the one way to ask: True for tsc_kit.NetworkEnv (PettingZoo's API, an agent per signal)

    def __init__(self, reward, traffic, seed, options: SimOptions, read_scene: Callable) -> None:
        """Resolve the scenario's files and check what needs them (a ValueError names the problem and
        the fix); nothing starts yet. `options` checked itself when it was made.

        `read_scene(net_file)` returns the scene: an Intersection (one signal) or a Network.
        """
        self.options = options
        self.reward_name = reward_key(reward) if isinstance(reward, str) else getattr(reward, "__name__", "custom")
        self.reward_fn = get_reward(reward)
        config = read_sumocfg(options.sumocfg) if options.sumocfg is not None else {}
        self.scene = read_scene(options.net_file or config.get("net_file"))
        route_file = options.route_file
        if route_file is not None:
            route_files = [route_file] if isinstance(route_file, (str, Path)) else list(route_file)
        else:
            route_files = config.get("route_files", [])
        self.route_files = tuple(Path(f) for f in route_files)
        self.additional_files = tuple(config.get("additional_files", ()))
        self.begin_s = options.begin_s if options.begin_s is not None else checked_begin_s(config.get("begin_s", 0.0))
        if self.route_files and traffic is not None:
            raise ValueError("traffic= sets the mix of the kit's own generated demand; a route file brings its own "
                             "vehicles and types. Leave traffic out, or change the vTypes in the route file.")
        self.mix = resolve_mix(traffic or "homogeneous")
        self.traffic = "route file" if self.route_files else traffic if isinstance(traffic, str) else \
            "homogeneous" if traffic is None else "custom"
        self.streams = None  # the route files' demand, read once (None: the kit's generated demand)
        if self.route_files:
            edges = {e.getID() for e in read_net(self.scene.net_file).getEdges()}
            self.streams = check_route_files(self.route_files, edges, self.begin_s, self.timing.episode_s)
        self.demand_ranges = dict(options.demand_ranges or DEMAND_RANGES)
        missing = {d for _, _, d in self.scene.routes} - set(self.demand_ranges)
        if missing and not self.route_files:
            raise ValueError(f"demand_ranges lacks the directions {sorted(missing)}.")
        self._first_seed = seed
        self.junctions = [Junction(x, self.timing, self.tls_program, self.penetration_rate, self.sensing_range_m)
                          for x in self.scene.intersections]
        self._workdir = Path(tempfile.mkdtemp(prefix="tsc_kit_"))
        weakref.finalize(self, shutil.rmtree, self._workdir, True)  # removed with the env
        self._running = False
        self.episode_seed: int | None = None
        self.recorder: EpisodeRecorder | None = None
        self._snapshots: list[list[Snapshot]] = [[] for _ in self.junctions]  # by junction: the reset one first
        self._rewards: list[list[float]] = [[] for _ in self.junctions]
        self.actions: list = []  # the env's actions, one per step (resume() replays them)

    # ------------------------------------------------------------------ the episode's start
    def _take_seed(self, seed: int | None) -> int | None:
        """The seed of this reset: the one given, else (once) the constructor's."""
        if seed is None and self._first_seed is not None:
            seed, self._first_seed = self._first_seed, None
        return seed

    def _start(self, seed: int | None, rng) -> tuple[list[np.ndarray], list[dict]]:
        """Write the episode's files and start SUMO with them; every junction reset. Without a
        seed, the demand's seed is drawn from `rng` (the env's np_random). Returns every junction's
        first observation and info."""
        self.episode_seed = int(seed) if seed is not None else int(rng.integers(TRAIN_SEEDS_BELOW))
        self._workdir.mkdir(exist_ok=True)  # again, after a close()
        route_files = list(self.route_files)
        if not route_files:
            route_files = [self._workdir / "demand.rou.xml"]
            ranges = {d: (low * self.demand_scale, high * self.demand_scale) for d, (low, high)
                      in self.demand_ranges.items()}
            write_demand(route_files[0], self.episode_seed, self.scene, self.mix, self.episode_s,
                         ranges, self.begin_s)
        additional = list(self.additional_files)
        if self.tls_program == "actuated":
            additional.append(self._workdir / "actuated.add.xml")
            additional[-1].write_text(actuated_program(self.scene.intersections, self.timing))
        sumo.start(["-n", str(self.scene.net_file), "-r", ",".join(map(str, route_files)),
                    *(["--additional-files", ",".join(map(str, additional))] if additional else []),
                    "--begin", f"{self.begin_s:g}", "--seed", str(self.episode_seed % 2**31), "--step-length", "1",
                    "--waiting-time-memory", str(self.episode_s + 1), "--time-to-teleport", "-1",
                    "--device.tripinfo.probability", "1",  # SUMO's trip statistics, for delay_s
                    *(["--scale", f"{self.demand_scale:g}"] if self.route_files and self.demand_scale != 1 else []),
                    "--no-step-log", "--no-warnings", "--duration-log.disable",
                    "--xml-validation", "never", *self.sumo_args], owner=self)
        self._step = sumo.libsumo().simulationStep  # (it also runs the StepHooks' listeners)
        self._raw = raw = sumo.fast()
        self._edges = list(raw.edge_getIDList())  # internal edges included
        self._edge_of = {f"{edge}_{i}": k for k, edge in enumerate(self._edges)  # lane -> its edge's index
                         for i in range(raw.edge_getLaneNumber(edge))}
        self._signal_of = {lane: j for j, junction in enumerate(self.junctions)  # incoming lane -> its signal
                           for lane in junction.intersection.in_lanes}
        self._depart: dict[str, float] = {}
        self.recorder = EpisodeRecorder()
        for junction in self.junctions:
            junction.reset(raw, self.episode_seed)
        self._time = int(self.begin_s)
        self._running = True
        self._snapshots = [[junction.snapshot(0.0)] for junction in self.junctions]
        self._rewards = [[] for _ in self.junctions]
        self.actions = []
        observations = [self._observe(k, snapshots[0]) for k, snapshots in enumerate(self._snapshots)]
        return observations, [{"time_s": 0.0, "episode_seed": self.episode_seed} for _ in self.junctions]

    # ------------------------------------------------------------------ one decision
    def _decide(self, greens: Sequence[int]) -> tuple[list[np.ndarray], list[float], list[dict], bool]:
        """One decision step: each junction asked for its green of `greens` (the timing rules decide),
        ``delta_t`` seconds run, then each junction's Snapshot, reward and observation. Returns the
        observations, rewards and infos, by junction, and whether the episode is over (the infos then
        hold its metrics)."""
        refused = [junction.request(green) for junction, green in zip(self.junctions, greens)]
        for _ in range(self.delta_t):
            self._second()
        self.recorder.phase_switches = sum(junction.clock.switches for junction in self.junctions)
        time_s = self._time - self.begin_s
        observations, rewards, infos = [], [], []
        for k, junction in enumerate(self.junctions):
            before, now = self._snapshots[k][-1], junction.snapshot(time_s)
            self._snapshots[k].append(now)
            rewards.append(float(self.reward_fn(now, before)))
            self._rewards[k].append(rewards[-1])
            observations.append(self._observe(k, now))
            infos.append({"time_s": now.time_s, "green": now.green, "refused": refused[k]})
        done = time_s >= self.episode_s
        if done:
            metrics = self._finish()
            for info in infos:
                info.update(metrics)
        return observations, rewards, infos, done

    def _observe(self, k: int, snapshot: Snapshot) -> np.ndarray:
        """Junction k's observation of `snapshot` (a network with shared spaces pads it)."""
        return observe(snapshot)

    # ------------------------------------------------------------------ one second
    def _second(self) -> None:
        """One simulation second: the signal clocks, SUMO's step, and the metrics' record."""
        raw = self._raw
        signals = [junction.before_second() for junction in self.junctions]
        self._step()
        self._time += 1

        for vid in raw.simulation_getDepartedIDList():
            self._depart[vid] = raw.vehicle_getDeparture(vid)
        arrived = raw.simulation_getArrivedIDList()
        travel = sum(self._time - 1 - self._depart.pop(vid) for vid in arrived)  # SUMO: arrival = step start
        occupied = self._occupied_lanes()
        if occupied is None:  # read every edge and every signal's lanes
            edges, queues = self._edges, [junction.after_second() for junction in self.junctions]
        else:  # only the occupied edges (in SUMO's order), each signal its own occupied lanes
            edges = [self._edges[k] for k in sorted({self._edge_of[lane] for lane in occupied})]
            by_signal = [[] for _ in self.junctions]
            for lane in occupied:
                if lane in self._signal_of:
                    by_signal[self._signal_of[lane]].append(lane)
            queues = [junction.after_second(lanes, occupied) for junction, lanes in zip(self.junctions, by_signal)]
        self.recorder.second(
            self._time - self.begin_s,
            sum(queues),
            sum(map(raw.edge_getLastStepHaltingNumber, edges)),
            sum(map(raw.edge_getCO2Emission, edges)),  # an empty edge would add exactly 0
            raw.simulation_getDepartedNumber(),
            len(arrived), travel, signals[0] if len(signals) == 1 else " ".join(signals),
            queues,
        )

    def _occupied_lanes(self) -> set[str] | None:
        """The lanes with a vehicle on them when vehicles are fewer than edges (RESCO's maps: most lanes
        are empty, and an empty one adds exactly 0), else None: read them all. A vehicle is on the lane
        of its front, as SUMO's lane and edge sums count it."""
        vehicles = self._raw.vehicle_getIDList()  # (SUMO's count costs as much as the list)
        if len(vehicles) >= len(self._edges):
            return None
        lane_of = self._raw.vehicle_getLaneID
        occupied = {lane_of(vehicle) for vehicle in vehicles}
        occupied.discard("")  # (a vehicle off the road, e.g. parked, is on no lane's count either)
        return occupied

    def _finish(self) -> dict[str, float]:
        """The episode is over: its metrics."""
        self.recorder.backlog = len(self._raw.simulation_getPendingVehicles())
        self.recorder.delay_s = self._delay_s()
        self._running = False
        return self.recorder.metrics()

    def _delay_s(self) -> float:
        """The delay_s metric (tsc_kit.sim.metrics): time loss + insertion delay of every vehicle due."""
        raw = self._raw
        stat = lambda key: float(raw.simulation_getParameter("", f"device.tripinfo.{key}"))
        completed = int(stat("count"))
        lost = completed * (stat("timeLoss") + stat("departDelay"))
        running, pending = raw.vehicle_getIDList(), raw.simulation_getPendingVehicles()
        lost += sum(raw.vehicle_getTimeLoss(v) + raw.vehicle_getDepartDelay(v) for v in running)
        lost += sum(raw.vehicle_getDepartDelay(v) for v in pending)
        due = completed + len(running) + len(pending)
        return lost / due if due else 0.0

    def resume(self) -> bool:
        """Take the simulation back after another one replaced it: this episode again (same seed),
        its actions replayed to where it was, so snapshots, rewards and metrics are exactly as before
        (the kit's episodes are deterministic). True if it had to replay, False if nothing was lost."""
        if sumo.owns(self) or self.episode_seed is None:
            return False
        actions, seed = list(self.actions), self.episode_seed
        self.reset(seed=seed)
        for action in actions:
            self.step(action)
        return True

    # ------------------------------------------------------------------ results
    def metrics(self) -> dict[str, float]:
        """The metrics of the episode so far (final once the episode is over)."""
        recorder = self._recorded()
        if self._running and sumo.owns(self):
            recorder.delay_s = self._delay_s()  # so far: over the vehicles due until now
        return recorder.metrics()

    def series(self):
        """Per-second curves of the episode so far, a pandas DataFrame (see tsc_kit.sim.metrics)."""
        return self._recorded().series()

    def _recorded(self) -> EpisodeRecorder:
        if self.recorder is None:
            raise RuntimeError("no episode has run yet, so there are no metrics: call env.reset() first.")
        return self.recorder

    def close(self):
        sumo.close(owner=self)
        self._running = False
        shutil.rmtree(self._workdir, ignore_errors=True)  # reset() makes it again if needed

    def _check_running(self) -> None:
        if not self._running:
            raise RuntimeError("the episode is over (or never started); call env.reset() first.")
        if not sumo.owns(self):
            self._running = False
            raise sumo.SimulationTakenOver(
                "this environment's SUMO simulation was replaced: another environment (or this one's "
                "evaluation or training) started a simulation in this process, and libsumo runs one per "
                "process. Call env.resume() to replay this episode to where it was, or env.reset().")

