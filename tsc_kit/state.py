"""The Snapshot of the intersection at a decision step, and the observation made from it.

The one idea of the kit: observations, rewards and classical controllers are *pure functions of a
Snapshot*. They can be tested on hand-built snapshots without SUMO, recorded rollouts can be
re-scored with other weights or masses, and a student's own reward is just another function.
Introduced in notebook 01.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace

import gymnasium as gym
import numpy as np

HALTING_SPEED = 0.1  # m/s; below it a vehicle counts as halting (SUMO's threshold)
RESCO_RANGE_M = 200.0  # RESCO's detectors' reach from the stop line (its agents' max_distance)


@dataclass(frozen=True)
class Snapshot:
    """The intersection at the end of a step. Per-vehicle arrays cover the incoming lanes only
    (the paper's "intersection region"); units are SI: s, m/s, kg."""

    time_s: float
    green: int  # the green phase being shown (during a yellow: the one coming next)
    n_green: int  # how many green phases the signal has
    green_time_s: float  # seconds the current green has lasted (0 during a yellow)
    min_green_ok: bool  # True once the current green has run its minimum time
    lane_capacity: np.ndarray  # vehicles that fit on each incoming lane
    out_vehicles: np.ndarray  # vehicles on each outgoing lane
    out_halting: np.ndarray  # halting vehicles on each outgoing lane
    veh_lane: np.ndarray  # index of the incoming lane of each vehicle
    speed: np.ndarray  # m/s
    mass: np.ndarray  # kg, as SUMO reports it
    waiting: np.ndarray  # accumulated waiting time of each vehicle, s (whole-episode memory)
    veh_type: tuple[str, ...] = ()
    veh_id: tuple[str, ...] = ()
    out_capacity: np.ndarray = field(default_factory=lambda: np.zeros(0))
    lane_co2_g: np.ndarray = field(default_factory=lambda: np.zeros(0))  # CO2 emitted on each incoming lane
    # during the step that ended here, in grams (SUMO's per-lane emission sums, second by second)
    # RESCO's view of each vehicle (resco_reward, observe_resco); empty: every vehicle seen, none has waited
    resco_seen: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))  # on the incoming lane itself,
    # within RESCO_RANGE_M of the stop line (RESCO's detectors; a lane before a short one is not seen)
    resco_wait: np.ndarray = field(default_factory=lambda: np.zeros(0))  # s waited at this signal (RESCO's
    # count): from the vehicle's first stop while seen, + each step's length since; 0 when unseen or not stopped

    @property
    def co2_g(self) -> float:
        """CO2 emitted on the incoming lanes during the step, in grams."""
        return float(self.lane_co2_g.sum())

    @property
    def n_lanes(self) -> int:
        return len(self.lane_capacity)

    @property
    def lane_vehicles(self) -> np.ndarray:
        """Vehicles on each incoming lane."""
        return np.bincount(self.veh_lane, minlength=self.n_lanes)

    @property
    def lane_halting(self) -> np.ndarray:
        """Halting vehicles (speed < 0.1 m/s) on each incoming lane."""
        return np.bincount(self.veh_lane[self.speed < HALTING_SPEED], minlength=self.n_lanes)

    @property
    def halting(self) -> int:
        """q_t: halting vehicles on the incoming lanes."""
        return int(np.count_nonzero(self.speed < HALTING_SPEED))

    @property
    def total_waiting(self) -> float:
        """w_t: the sum of the accumulated waiting times of the vehicles on the incoming lanes."""
        return float(self.waiting.sum())

    def __reduce__(self):
        """Pickled compactly (every decision crosses the worker's pipe): the arrays' bytes in one blob,
        which :func:`_unpickle_snapshot` cuts back into arrays of the same dtypes, shapes and values."""
        own, layout = self.__dict__, []
        values = [own[name] for name in _FIELDS]
        for k, v in enumerate(values):
            if type(v) is np.ndarray and v.dtype.kind != "O":
                layout.append((k, v.dtype.str, v.size, v.shape if v.ndim != 1 else None))
                values[k] = v.tobytes()
        return _unpickle_snapshot, (values, layout)

    def with_masses(self, masses: dict[str, float]) -> Snapshot:
        """The same snapshot with other masses per vehicle type, e.g. ``{"truck": 20000}``."""
        mass = np.array([masses.get(t, m) for t, m in zip(self.veh_type, self.mass)], dtype=float)
        return replace(self, mass=mass.reshape(self.mass.shape))


_FIELDS = tuple(f.name for f in fields(Snapshot))


def _unpickle_snapshot(values: list, layout: list) -> Snapshot:
    """A Snapshot from :meth:`Snapshot.__reduce__`'s parts (each array a writable copy of its bytes)."""
    for k, dtype, size, shape in layout:
        array = np.frombuffer(values[k], dtype, size).copy()
        values[k] = array if shape is None else array.reshape(shape)
    return Snapshot(*values)


def observe(snapshot: Snapshot) -> np.ndarray:
    """The paper's state s = [phase one-hot, min-green flag, density per lane, queue per lane].

    density = vehicles / capacity and queue = halting vehicles / capacity, where the capacity of a
    lane is its length over a car's length plus gap (7.5 m); both are clipped to [0, 1].
    """
    n_green, n_lanes = snapshot.n_green, snapshot.n_lanes
    obs = np.zeros(n_green + 1 + 2 * n_lanes, np.float32)
    obs[snapshot.green] = 1.0
    obs[n_green] = float(snapshot.min_green_ok)
    obs[n_green + 1:n_green + 1 + n_lanes] = np.minimum(snapshot.lane_vehicles / snapshot.lane_capacity, 1.0)
    obs[n_green + 1 + n_lanes:] = np.minimum(snapshot.lane_halting / snapshot.lane_capacity, 1.0)  # (both >= 0)
    return obs


RESCO_SCALE = 28.0  # RESCO's drq_norm: counts and waits per lane / 28, speeds / 20 / 28
RESCO_SPEED = 20.0  # m/s


def observe_resco(snapshot: Snapshot) -> np.ndarray:
    """RESCO's state ``drq_norm`` (its IDQN's and IPPO's, ``resco_benchmark/states.py``), option
    ``observation="resco"``: [green one-hot, then per incoming lane: approaching / 28, total wait / 28,
    queue / 28, sum of speeds / 20 / 28], over the vehicles RESCO's detectors see (``resco_seen``).

    As RESCO counts them: a vehicle that has waited at this signal (``resco_wait`` > 0, RESCO's queue)
    adds its wait to the lane's total; one that has not is approaching, moving or not. Not bounded above.
    The one difference is the phase: RESCO sets a 1 in the first column of lane i when i is the phase's
    index (a one-hot over the lanes, lost when a signal has more greens than lanes); the kit gives the
    same one-hot over the greens, once, before the lanes.
    """
    n_green, n_lanes, n = snapshot.n_green, snapshot.n_lanes, len(snapshot.speed)
    seen = _per_vehicle(snapshot, "resco_seen", np.ones(n, bool))
    wait = _per_vehicle(snapshot, "resco_wait", np.zeros(n))
    lane, stopped = snapshot.veh_lane[seen], wait[seen] > 0
    lanes = np.stack([np.bincount(lane[~stopped], minlength=n_lanes),  # approaching
                      np.bincount(lane, wait[seen], minlength=n_lanes),  # total wait, s
                      np.bincount(lane[stopped], minlength=n_lanes),  # queue
                      np.bincount(lane, snapshot.speed[seen] / RESCO_SPEED, minlength=n_lanes)], axis=1)
    obs = np.zeros(n_green + 4 * n_lanes, np.float32)
    obs[snapshot.green] = 1.0
    obs[n_green:] = (lanes / RESCO_SCALE).reshape(-1)  # lane by lane
    return obs


def _per_vehicle(snapshot: Snapshot, name: str, default: np.ndarray) -> np.ndarray:
    """Field `name` of `snapshot`, one value per vehicle (`default` when left empty, as in hand-built ones)."""
    values = getattr(snapshot, name)
    if len(values) == len(snapshot.speed):
        return values
    if len(values) == 0:
        return default
    raise ValueError(f"Snapshot.{name} has {len(values)} values for {len(snapshot.speed)} vehicles: give one "
                     "per vehicle (in the order of speed), or leave it empty.")


OBSERVATIONS = {"kit": observe, "resco": observe_resco}  # SimOptions(observation=...) -> what the agent sees


def observation_space(intersection, observation: str = "kit") -> gym.spaces.Box:
    """The space of the observations named `observation` (:data:`OBSERVATIONS`) at `intersection` (a
    :class:`tsc_kit.Intersection`; both environments build theirs here)."""
    n_green, n_lanes = len(intersection.greens), len(intersection.in_lanes)
    if observation == "resco":
        return gym.spaces.Box(0.0, np.inf, (n_green + 4 * n_lanes,), np.float32)
    return gym.spaces.Box(0.0, 1.0, (n_green + 1 + 2 * n_lanes,), np.float32)


def empty_snapshot(n_lanes: int = 8, n_out: int = 8, n_green: int = 2, **fields) -> Snapshot:
    """A snapshot with no vehicles, for building hand-made states in tests and lessons."""
    base = dict(time_s=0.0, green=0, n_green=n_green, green_time_s=0.0, min_green_ok=False,
                lane_capacity=np.full(n_lanes, 25.0), out_vehicles=np.zeros(n_out, int),
                out_halting=np.zeros(n_out, int), veh_lane=np.zeros(0, int), speed=np.zeros(0),
                mass=np.zeros(0), waiting=np.zeros(0), out_capacity=np.full(n_out, 25.0),
                lane_co2_g=np.zeros(n_lanes))
    base.update(fields)
    return Snapshot(**base)
