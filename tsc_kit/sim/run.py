"""One episode of SUMO where it runs: the signals' seconds, SUMO's step and the metrics' record.

A :class:`SumoRun` is the part of an environment that touches libsumo. It starts SUMO with the episode's
arguments, and at every decision asks each :class:`~tsc_kit.sim.junction.Junction` for its green, runs
``delta_t`` seconds (the signal clocks, SUMO's step, the network-wide record of
:mod:`tsc_kit.sim.metrics`) and reads each junction's Snapshot. The environment keeps everything else
(rewards, observations, seeds, the episode's records) and runs its SumoRun either in a clean process of
its own (:mod:`tsc_kit.sim.worker`, the default) or in this one (``isolated=False``). Its methods take and
return only plain, picklable values, so both ways look the same to the environment.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from ..state import Snapshot
from . import sumo
from .metrics import EpisodeRecorder


class SumoRun:
    """The junctions of one simulation and its per-second loop; one episode at a time."""

    def __init__(self, junctions: Sequence, begin_s: float, delta_t: int, episode_s: int):
        self.junctions, self.begin_s, self.delta_t, self.episode_s = list(junctions), begin_s, delta_t, episode_s
        self.recorder: EpisodeRecorder | None = None
        self._hooks: dict[int, object] = {}

    # ------------------------------------------------------------------ the episode
    def start(self, args: list[str], episode_seed: int) -> list[Snapshot]:
        """Start SUMO with `args` (a running simulation of this process is closed first); every
        junction reset; their first Snapshots."""
        sumo.start(args, owner=self)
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
            junction.reset(raw, episode_seed)
        self._time = int(self.begin_s)
        return [junction.snapshot(0.0) for junction in self.junctions]

    def owns(self) -> bool:
        """True while this run's simulation is the one libsumo runs in this process."""
        return sumo.owns(self)

    def decide(self, greens: Sequence[int]) -> tuple[list[Snapshot], list[bool], dict | None, list]:
        """One decision: each junction asked for its green of `greens` (the timing rules decide), ``delta_t``
        seconds run. Returns every junction's Snapshot, whether its change was refused, the episode's
        metrics once it is over (else None), and the junctions' clock counters."""
        refused = [junction.request(green) for junction, green in zip(self.junctions, greens)]
        for _ in range(self.delta_t):
            self._second()
        self.recorder.phase_switches = sum(junction.clock.switches for junction in self.junctions)
        time_s = self._time - self.begin_s
        snapshots = [junction.snapshot(time_s) for junction in self.junctions]
        metrics = self._finish() if time_s >= self.episode_s else None
        return snapshots, refused, metrics, [junction.clock.counters() for junction in self.junctions]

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

    # ------------------------------------------------------------------ results and callers
    def recorded(self, running: bool) -> EpisodeRecorder | None:
        """The episode's record; while it `running`, with the delay so far (over the vehicles due until now)."""
        if running and self.recorder is not None and self.owns():
            self.recorder.delay_s = self._delay_s()
        return self.recorder

    def call(self, function: Callable, *args):
        """`function(*args)` where this simulation runs (it may read libsumo)."""
        return function(*args)

    def attach(self, hook) -> int:
        """Let `hook` (a :class:`~tsc_kit.sim.sumo.StepHook`) see every second from now on; its id."""
        key = id(hook)
        self._hooks[key] = hook
        hook._install()
        return key

    def detach(self, key: int):
        """Stop the hook `key`; the hook as it is here, with what it recorded."""
        hook = self._hooks.pop(key)
        hook._uninstall()
        return hook

    def close(self) -> None:
        sumo.close(owner=self)
