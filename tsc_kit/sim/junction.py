"""One signal inside a running simulation: its clock, what it shows and what it senses.

A :class:`Junction` joins the static :class:`~tsc_kit.sim.scenario.Intersection` (lanes, movements,
greens) to the live simulation. Every second it tells SUMO the state its
:class:`~tsc_kit.timing.SignalClock` shows (or follows SUMO's own program) and adds up the CO2 on
its incoming lanes; at every decision it reads the :class:`~tsc_kit.state.Snapshot` the policy and
the reward see: the vehicles on each incoming lane and, where that lane is short, on the lanes before
it up to 200 m from the stop line (:func:`tsc_kit.sim.scenario.approach_lanes`), and RESCO's view of
them (:meth:`Junction._resco`: which ones its detectors see, and how long each has waited at this
signal, a count it keeps per vehicle for the episode). The single environment
has one junction, a network one per signal; both run the same code. What the signal senses
(``penetration_rate``, ``sensing_range_m``) shapes the Snapshot, never the metrics. Introduced in
notebook 06 (sensing) and notebook 08 (networks).
"""

from __future__ import annotations

import zlib

import numpy as np

from ..state import HALTING_SPEED, RESCO_RANGE_M, Snapshot
from ..timing import SignalClock, Timing
from .scenario import CAR_SPACE_M, Intersection


class Junction:
    """One signalised intersection of a running simulation (``raw``: :func:`tsc_kit.sim.sumo.fast`)."""

    def __init__(self, intersection: Intersection, timing: Timing, tls_program: str | None = None,
                 penetration_rate: float = 1.0, sensing_range_m: float | None = None):
        self.intersection, self.tls_program = intersection, tls_program
        self.penetration_rate, self.sensing_range_m = penetration_rate, sensing_range_m
        self._full_sensing = penetration_rate >= 1.0 and sensing_range_m is None  # sees every vehicle
        self.clock = SignalClock(intersection.greens, timing, intersection.yellows)
        self.tl_id = intersection.tl_id
        self._lane_index = {lane: k for k, lane in enumerate(intersection.in_lanes)}

    def reset(self, raw, episode_seed: int) -> None:
        """A new episode: the clock at its first green (or SUMO's program in charge)."""
        self._raw, self.episode_seed = raw, episode_seed
        self.clock.reset()
        self._shown = None  # the state last sent to SUMO
        self._occupied: set[str] | None = None  # the lanes with a vehicle now, if known (None: read all)
        if self.tls_program:
            program = self.intersection.program_id if self.tls_program == "static" else "actuated"
            raw.trafficlight_setProgram(self.tl_id, program)
        else:
            self._show(self.clock.state)
        self._equipped: dict[str, bool] = {}
        self._type_mass: dict[str, tuple[str, float]] = {}  # a vehicle's type and mass, read once
        self._lane_co2_mg = [0.0] * len(self.intersection.in_lanes)  # during the current step
        self._resco_waits: dict[str, float] = {}  # RESCO's wait at this signal of each vehicle that has stopped
        self._resco_time = 0.0  # when they were counted
        self._long_lanes = {lane: length for lane in self.intersection.in_lanes  # beyond RESCO's reach
                            if (length := raw.lane_getLength(lane)) > RESCO_RANGE_M}

    def request(self, action: int) -> bool:
        """The green wanted for the next step; True if refused (min green). SUMO's program ignores it."""
        return False if self.tls_program else self.clock.request(action)

    # ------------------------------------------------------------------ every second
    def before_second(self) -> str:
        """The state shown during the coming second: the clock's, sent to SUMO, or SUMO's own program's."""
        if self.tls_program:  # SUMO's program drives the signal; the clock follows it
            signal = self._raw.trafficlight_getRedYellowGreenState(self.tl_id)
            self.clock.follow(signal)
            return signal
        signal = self.clock.second()
        self._show(signal)
        return signal

    def after_second(self, lanes: list[str] | None = None, occupied: set[str] | None = None) -> int:
        """After SUMO's step: the CO2 on the incoming lanes added up; returns their halting vehicles.
        Only `lanes` are read (None: all), the ones that hold a vehicle: an empty lane adds nothing.
        `occupied`, every lane of the network that holds one (None: unknown), lets the snapshot skip
        the empty lanes too until the next second."""
        raw, co2, index = self._raw, self._lane_co2_mg, self._lane_index
        self._occupied = occupied
        if lanes is None:
            lanes = self.intersection.in_lanes
        for lane in lanes:
            co2[index[lane]] += raw.lane_getCO2Emission(lane)  # mg/s over this second
        return sum(map(raw.lane_getLastStepHaltingNumber, lanes))

    def _show(self, state: str) -> None:
        if state != self._shown:
            self._raw.trafficlight_setRedYellowGreenState(self.tl_id, state)
            self._shown = state

    # ------------------------------------------------------------------ at a decision
    def snapshot(self, time_s: float) -> Snapshot:
        """What the signal senses now (episode time `time_s`); the step's CO2 count starts again."""
        raw, x, occupied = self._raw, self.intersection, self._occupied  # a lane seen empty holds no vehicle
        ids, lanes, resco_seen = [], [], []
        for k, lane in enumerate(x.in_lanes):
            on_lane = self._seen(raw.lane_getLastStepVehicleIDs(lane), lane, from_end=True) \
                if occupied is None or lane in occupied else []
            sees = self._resco_sees(on_lane, lane)
            for before, offset in x.approaches[k] if x.approaches else ():  # a short lane's approach
                if occupied is None or before in occupied:
                    on_lane += self._seen(raw.lane_getLastStepVehicleIDs(before), before, True, offset)
            resco_seen += sees + [False] * (len(on_lane) - len(sees))  # RESCO sees the incoming lane only
            ids.extend(on_lane)
            lanes.extend([k] * len(on_lane))
        speed = np.array([raw.vehicle_getSpeed(i) for i in ids], dtype=float)
        resco_seen = np.array(resco_seen, dtype=bool)
        if self._full_sensing:
            out_vehicles = self._out_counts(raw.lane_getLastStepVehicleNumber)
            out_halting = self._out_counts(raw.lane_getLastStepHaltingNumber)
        else:
            out = [self._seen(raw.lane_getLastStepVehicleIDs(o), o, from_end=False)
                   if occupied is None or o in occupied else [] for o in x.out_lanes]
            out_vehicles = np.array([len(v) for v in out])
            out_halting = np.array([sum(raw.vehicle_getSpeed(i) < HALTING_SPEED for i in v) for v in out])
        type_mass = self._type_mass
        for vid in ids:
            if vid not in type_mass:
                type_mass[vid] = raw.vehicle_getTypeID(vid), raw.vehicle_getMass(vid)
        return Snapshot(
            time_s=float(time_s),
            green=self.clock.next_green,
            n_green=len(x.greens),
            green_time_s=float(self.clock.green_time_s),
            min_green_ok=self.clock.min_green_ok,
            lane_capacity=self._capacity(x.in_capacity),
            out_vehicles=out_vehicles,
            out_halting=out_halting,
            veh_lane=np.array(lanes, dtype=int),
            speed=speed,
            mass=np.array([type_mass[i][1] for i in ids], dtype=float),
            waiting=np.array([raw.vehicle_getAccumulatedWaitingTime(i) for i in ids], dtype=float),
            veh_type=tuple(type_mass[i][0] for i in ids),
            veh_id=tuple(ids),
            out_capacity=self._capacity(x.out_capacity),
            lane_co2_g=self._step_co2_g(),
            resco_seen=resco_seen,
            resco_wait=self._resco(time_s, ids, resco_seen, speed),
        )

    def _resco_sees(self, ids: list[str], lane: str) -> list[bool]:
        """Which vehicles of `ids` (on incoming `lane`) RESCO's detectors see: those within 200 m of the stop
        line (``Signal.get_vehicles``; its distance to the next signal is the lane's length minus the position).
        One difference: RESCO misses a vehicle whose route ends on the lane (no next signal); the kit sees it."""
        length = self._long_lanes.get(lane)
        if length is None:  # a lane of 200 m or less: all of it
            return [True] * len(ids)
        return [length - self._raw.vehicle_getLanePosition(i) <= RESCO_RANGE_M for i in ids]

    def _resco(self, time_s: float, ids: list[str], seen: np.ndarray, speed: np.ndarray) -> np.ndarray:
        """Each vehicle's wait at this signal as RESCO counts it (``Signal.observe`` in its
        ``traffic_signal.py``), at each decision: a seen vehicle already counted adds the step's length
        (moving or not); one not yet counted starts at SUMO's waiting time (its current stop) if it has
        one; a vehicle no longer seen is forgotten (it left; back later, it starts again). 0 for the rest."""
        step_s, self._resco_time = time_s - self._resco_time, time_s
        before, waits = self._resco_waits, {}
        for vid, is_seen, v in zip(ids, seen, speed):
            if not is_seen:
                continue
            if vid in before:
                waits[vid] = before[vid] + step_s
            elif v <= HALTING_SPEED and (wait := self._raw.vehicle_getWaitingTime(vid)) > 0:  # SUMO counts
                waits[vid] = wait  # waiting only at <= 0.1 m/s, so a faster vehicle needs no read
        self._resco_waits = waits
        return np.array([waits.get(vid, 0.0) for vid in ids], dtype=float)

    def _out_counts(self, read) -> np.ndarray:
        """`read` (SUMO's vehicle or halting count) of every outgoing lane; 0 on one seen empty."""
        out, occupied = self.intersection.out_lanes, self._occupied
        if occupied is None:
            return np.array(list(map(read, out)))
        return np.array([read(o) if o in occupied else 0 for o in out])

    def _step_co2_g(self) -> np.ndarray:
        co2 = np.array(self._lane_co2_mg) / 1000.0
        self._lane_co2_mg = [0.0] * len(co2)
        return co2

    # ------------------------------------------------------------------ what the signal can sense
    def _capacity(self, capacity: np.ndarray) -> np.ndarray:
        """Vehicles that fit on the stretch of each lane the detectors cover."""
        if self.sensing_range_m is None:
            return capacity
        return np.minimum(capacity, max(self.sensing_range_m / CAR_SPACE_M, 1.0))

    def _seen(self, ids, lane: str, from_end: bool, offset_m: float = 0.0) -> list[str]:
        """The vehicles of `ids` on `lane` that the signal sees: equipped ones (a seeded share of
        ``penetration_rate``) within ``sensing_range_m`` of the stop line (the lane's start for exits;
        `offset_m` from the lane's end to the stop line for a lane before an incoming one)."""
        if self._full_sensing:
            return list(ids)
        raw, reach = self._raw, self.sensing_range_m
        length = raw.lane_getLength(lane) + offset_m if from_end else 0.0
        seen = []
        for vid in ids:
            if vid not in self._equipped:  # the same vehicles for the same seed, whatever the policy
                draw = zlib.crc32(f"{self.episode_seed}:{vid}".encode()) / 2**32
                self._equipped[vid] = draw < self.penetration_rate
            if self._equipped[vid] and (reach is None or abs(length - raw.vehicle_getLanePosition(vid)) <= reach):
                seen.append(vid)
        return seen
