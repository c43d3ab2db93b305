"""Classical signal controllers: Max Pressure, Longest Queue First, fixed time, SUMO actuated.

A controller looks at the :class:`~tsc_kit.state.Snapshot` at each decision and returns the green
phase it wants for the next ``delta_t`` seconds. It never handles yellows or minimum and maximum
greens: the environment enforces those timing rules for every policy alike (a change asked for
too early is refused, a green that reaches ``max_green_s`` is ended). So all controllers, the DQN
agents and any function of the observation obey the same rules. Introduced in notebook 03.

Every controller shares one small interface, :class:`Controller`:

* ``reset(env)`` is called at the start of every episode with the environment (the controller
  reads what it needs of the scenario: ``env.intersection``, the options ``env.options``, the demand);
* ``act(snapshot) -> int`` is a pure function of the snapshot, so it can be tested on hand-built
  snapshots (:func:`tsc_kit.state.empty_snapshot`) without SUMO;
* ``env_options`` are keywords that :func:`tsc_kit.evaluate` passes to :func:`tsc_kit.make_env`.

Queue definition used by Max Pressure and LQF: the *halting* vehicles of a lane (speed below
0.1 m/s, SUMO's threshold), the same queue as the ``queue_length`` metric. Tie rule of both: if the
current green is among the best phases it stays (a switch costs a yellow); otherwise the best phase
with the lowest index wins.

Make one by name with :func:`make_controller` (``"max-pressure"``, ``"lqf"``, ``"fixed-time"``,
``"actuated"``). Your own function of a Snapshot needs no wrapping: every runner takes it as it is
(:func:`tsc_kit.run_episode`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from .sim.demand import DEMAND_RANGES, vehicle_types
from .sim.routes import stream_rates
from .sim.scenario import CAR_SPACE_M, Intersection, read_net
from .state import Snapshot

SATURATION_FLOW = 1800.0  # veh/h of green per lane, the textbook passenger-car value
STARTUP_LOST_S = 2.0  # seconds of each green lost while the queue starts moving


class Controller:
    """Base class: a controller returns the green phase it wants, given a Snapshot."""

    name = "controller"
    env_options: ClassVar[dict] = {}  # keywords evaluate() passes to make_env for this controller

    def reset(self, env) -> None:
        """Called at the start of every episode; the default does nothing."""

    def act(self, snapshot: Snapshot) -> int:
        """The green phase (0 .. n_green - 1) wanted for the next decision step."""
        raise NotImplementedError

    def __call__(self, snapshot: Snapshot) -> int:
        return self.act(snapshot)

    def __repr__(self) -> str:
        return f"{type(self).__name__}()"


def best_phase(scores, current: int) -> int:
    """The phase with the largest score; ties keep `current`, else the lowest index wins."""
    scores = np.asarray(scores, dtype=float)
    best = np.flatnonzero(scores == scores.max())
    return int(current) if current in best else int(best[0])


class _NeedsIntersection(Controller):
    """A controller that reads the movements of the intersection (the kit's own by default)."""

    def __init__(self, intersection: Intersection | None = None):
        self.intersection = intersection

    def reset(self, env) -> None:
        self.intersection = env.intersection

    def _x(self) -> Intersection:
        if self.intersection is None:
            self.intersection = Intersection.from_net()
        return self.intersection


class MaxPressure(_NeedsIntersection):
    """Varaiya's Max Pressure: run the green phase with the largest pressure.

    pressure(phase) = sum over the movements with green in that phase of
    (queue on the movement's incoming lane - queue on its outgoing lane).

    A lane that feeds two movements of the same phase (a shared through/right lane) counts once
    per movement, as in Varaiya's per-movement sum. ``queue="halting"`` (default) counts halting
    vehicles, ``queue="vehicles"`` all vehicles on the lane (the variant used by PressLight).
    Ties: the current green stays if it is among the best, else the lowest phase index.

    On the kit's intersection every lane feeds two movements of its phase and every exit lane is
    fed by one movement of each phase, so the exits cancel out: pressure = 2 x LQF's queue - the
    same constant for both phases, and Max Pressure picks exactly what LQF picks. They differ on
    other nets, or with ``queue="vehicles"``.
    """

    name = "max-pressure"

    def __init__(self, intersection: Intersection | None = None, queue: str = "halting"):
        super().__init__(intersection)
        if queue not in ("halting", "vehicles"):
            raise ValueError(f"queue={queue!r}: use 'halting' (speed < 0.1 m/s) or 'vehicles'.")
        self.queue = queue

    def pressures(self, snapshot: Snapshot) -> np.ndarray:
        """The pressure of every green phase."""
        x = self._x()
        if self.queue == "halting":
            upstream, downstream = snapshot.lane_halting, snapshot.out_halting
        else:
            upstream, downstream = snapshot.lane_vehicles, snapshot.out_vehicles
        return np.array([sum(float(upstream[m.in_lane]) - float(downstream[m.out_lane]) for m in x.served(g))
                         for g in range(len(x.greens))])

    def act(self, snapshot: Snapshot) -> int:
        return best_phase(self.pressures(snapshot), snapshot.green)


class LongestQueueFirst(_NeedsIntersection):
    """Longest Queue First: the green phase whose incoming lanes hold the most halting vehicles.

    Each incoming lane with at least one green movement in the phase counts once (its halting
    vehicles, speed < 0.1 m/s). Ties: the current green stays if it is among the best, else the
    lowest phase index.
    """

    name = "lqf"

    def queues(self, snapshot: Snapshot) -> np.ndarray:
        """Halting vehicles on the lanes served by every green phase."""
        x = self._x()
        halting = snapshot.lane_halting
        return np.array([sum(float(halting[k]) for k in {m.in_lane for m in x.served(g)})
                         for g in range(len(x.greens))])

    def act(self, snapshot: Snapshot) -> int:
        return best_phase(self.queues(snapshot), snapshot.green)


# ----------------------------------------------------------------------------- fixed time
@dataclass(frozen=True)
class WebsterPlan:
    """Webster's signal plan for one demand, and the same plan on the decision grid.

    ``flow_ratios`` y_i are the critical lane flow over the saturation flow of each phase, ``Y``
    their sum, ``lost_s`` L the lost time per cycle; ``cycle_s`` is Webster's optimum
    C0 = (1.5 L + 5) / (1 - Y) and ``greens_s`` the effective greens g_i = (C0 - L) y_i / Y.
    ``slots_s`` is what runs: each phase's green plus the yellow that ends it, rounded to whole
    decision steps and kept within the minimum and maximum green.
    """

    flow_ratios: tuple[float, ...]
    Y: float
    lost_s: float
    cycle_s: float
    greens_s: tuple[float, ...]
    slots_s: tuple[int, ...]
    note: str = ""  # why the plan is not Webster's own (no measured flow at this signal)

    @property
    def run_cycle_s(self) -> int:
        """The cycle as it runs: the sum of the slots."""
        return int(sum(self.slots_s))

    def describe(self) -> str:
        """One line for a lesson or a log."""
        y = ", ".join(f"{v:.3f}" for v in self.flow_ratios)
        g = " + ".join(f"{v:.1f}" for v in self.greens_s)
        s = " + ".join(str(v) for v in self.slots_s)
        return (f"Webster: y = [{y}], Y = {self.Y:.3f}, L = {self.lost_s:g} s -> cycle C0 = "
                f"{self.cycle_s:.1f} s, effective greens {g} s; runs as {s} = {self.run_cycle_s} s "
                "(green + yellow per phase, on the decision grid)" + (f"; {self.note}" if self.note else ""))


def mean_pcu(mix: dict) -> float:
    """Passenger-car units of an average vehicle of `mix`: its road space over a car's (7.5 m)."""
    types = vehicle_types()
    space = {name: float(t["length"]) + float(t.get("minGap", 2.5)) for name, t in types.items()}
    total = sum(share for share, _ in mix.values())
    return sum(share * space[name] / CAR_SPACE_M for name, (share, _) in mix.items()) / total


def webster_plan(intersection: Intersection, demand_ranges: dict = DEMAND_RANGES, pcu: float = 1.0,
                 yellow_s: int = 2, delta_t: int = 5, min_green_s: int = 5, max_green_s: int = 50,
                 saturation_flow: float = SATURATION_FLOW, startup_lost_s: float = STARTUP_LOST_S,
                 rates: dict[tuple[str, str], float] | None = None, strict: bool = True) -> WebsterPlan:
    """Webster's plan over all green phases for the mean demand: every route at the middle of its
    range in `demand_ranges`, or the `rates` (veh/h per (incoming edge, outgoing edge)) of a route file.

    Assumptions, written down: a route's vehicles spread evenly over the lanes that lead to its exit;
    a phase's critical flow ratio is that of its busiest lane (the flow of the movements it lets go
    there); the saturation flow is `saturation_flow` PCU per hour of green per lane (the permissive
    left turns' loss to oncoming traffic is ignored); each phase loses its yellow and
    `startup_lost_s`. `pcu` converts vehicles to passenger-car units (see :func:`mean_pcu`).

    Two cases Webster's formula does not cover get a plan and a ``note``: no measured flow through
    the signal (Y = 0: equal greens) and, with ``strict=False``, an oversaturated one (Y >= 1: the
    busiest phase gets the maximum green, the others in proportion; ``strict=True`` refuses it).
    """
    x = intersection
    edge = lambda lane: lane.rsplit("_", 1)[0]
    if rates is None:
        rates = {(a, b): (demand_ranges[d][0] + demand_ranges[d][1]) / 2.0 for a, b, d in x.routes}
    share = {}  # (incoming lane, exit edge) -> PCU per hour
    for (a, b), rate in rates.items():
        lanes = {m.in_lane for m in x.movements
                 if edge(x.in_lanes[m.in_lane]) == a and edge(x.out_lanes[m.out_lane]) == b}
        for lane in lanes:
            share[(lane, b)] = pcu * rate / len(lanes)
    ratios = []
    for g in range(len(x.greens)):
        lane_flow = {}
        for lane, b in {(m.in_lane, edge(x.out_lanes[m.out_lane])) for m in x.served(g)}:
            lane_flow[lane] = lane_flow.get(lane, 0.0) + share.get((lane, b), 0.0)
        ratios.append(max(lane_flow.values(), default=0.0) / saturation_flow)
    Y = sum(ratios)
    note = ""
    if Y == 0.0:  # no route through this signal that the route files let us measure: equal greens
        ratios, note = [1.0] * len(ratios), "no measured flow through this signal: equal greens at Y = 0"
    lost_per_phase = yellow_s + startup_lost_s
    L = lost_per_phase * len(ratios)
    if Y >= 1.0:
        if strict:
            raise ValueError(f"the demand needs Y = {Y:.2f} >= 1 of the saturation flow: no fixed plan can "
                             "serve it; lower the demand or raise saturation_flow (or pass strict=False).")
        # oversaturated: Webster's cycle is infinite; run the longest greens, in proportion to the flow
        note = f"oversaturated (Y = {Y:.2f} >= 1): the busiest phase gets the maximum green, the others in proportion"
        greens = [max_green_s * y / max(ratios) for y in ratios]
        cycle = sum(greens) + L
    else:
        cycle = (1.5 * L + 5.0) / (1.0 - Y)
        greens = [(cycle - L) * y / sum(ratios) for y in ratios]
    shortest = -(-(min_green_s + yellow_s) // delta_t) * delta_t  # whole steps, at least min green
    longest = max((max_green_s + yellow_s) // delta_t * delta_t, shortest)
    slots = [int(min(max(round((g + lost_per_phase) / delta_t) * delta_t, shortest), longest)) for g in greens]
    return WebsterPlan(tuple(0.0 if Y == 0.0 else y for y in ratios), Y, L, cycle, tuple(greens), tuple(slots), note)


class FixedTime(Controller):
    """A fixed cycle: every green phase in turn for its slot of the cycle, whatever the traffic.

    By default the split comes from Webster's method for the scenario's mean demand, computed at
    ``reset`` from the environment's demand ranges, vehicle mix (in passenger-car units) and
    timings: see :func:`webster_plan`; ``controller.plan.describe()`` writes it down. Or pass
    ``slots_s``, the seconds of each phase (its green plus the yellow that ends it), in multiples
    of ``delta_t``. The phase is a function of the snapshot's clock only; no ties to break.
    """

    name = "fixed-time"

    def __init__(self, slots_s: tuple[int, ...] | None = None):
        self.slots_s = tuple(int(s) for s in slots_s) if slots_s is not None else None
        self.plan: WebsterPlan | None = None
        if self.slots_s is not None and (not self.slots_s or min(self.slots_s) <= 0):
            raise ValueError(f"slots_s={slots_s}: give one positive duration (s) per green phase.")

    def reset(self, env) -> None:
        if self.slots_s is not None:
            if len(self.slots_s) != len(env.intersection.greens):
                raise ValueError(f"slots_s has {len(self.slots_s)} durations but the signal has "
                                 f"{len(env.intersection.greens)} green phases.")
            return
        self.plan = scenario_plan(env, env.intersection, env.streams)

    def slots(self) -> tuple[int, ...]:
        """The seconds of each phase in the cycle (Webster's for the kit's defaults before reset)."""
        if self.slots_s is not None:
            return self.slots_s
        if self.plan is None:
            self.plan = webster_plan(Intersection.from_net())
        return self.plan.slots_s

    offset_s = 0  # the cycle at this signal runs this many seconds behind (see GreenWave)

    def act(self, snapshot: Snapshot) -> int:
        slots = self.slots()
        t = (snapshot.time_s - self.offset_s) % sum(slots)
        ends = np.cumsum(slots)
        return int(np.searchsorted(ends, t, side="right"))


def scenario_plan(env, intersection: Intersection, streams=None) -> WebsterPlan:
    """Webster's plan at `intersection` for the env's demand (its `streams`, else its demand ranges), vehicle
    mix and timing rules; an oversaturated demand gets a plan too (``strict=False``)."""
    timing = env.options.timing
    rates = None
    if streams is not None:  # a user's demand: the rates of its route files during the episode
        rates = stream_rates(streams, {(a, b) for a, b, _ in intersection.routes}, env.begin_s, timing.episode_s)
    return webster_plan(intersection, env.demand_ranges, mean_pcu(env.mix), timing.yellow_s, timing.delta_t,
                        timing.min_green_s, timing.max_green_s, rates=rates, strict=False)


class GreenWave(FixedTime):
    """Fixed time with green-wave offsets: eastbound traffic meets green after green. Notebook 08.

    Every signal runs the fixed-time plan (Webster's, see :class:`FixedTime`); the green that lets
    west-east through traffic go starts at each signal ``offset_s`` = (its distance east of the
    westernmost signal) / (the speed limit of its western approach) later than at the first, rounded
    to whole decision steps (``delta_t``: decisions are only made that often). On the arterial
    (300 m, 13.89 m/s) that is 21.6 s -> 20 s per signal; on the grid each row gets the same wave.
    All signals must run one cycle. On a single intersection it is plain fixed time.
    """

    name = "green-wave"

    def cycles(self, env) -> list[int]:
        """The cycles (s) of the plans the signals of `env`'s network would run: a wave needs one."""
        return sorted({sum(self.slots_s) if self.slots_s else scenario_plan(env, x, env.streams).run_cycle_s
                       for x in env.scene.intersections})

    def reset(self, env) -> None:
        super().reset(env)
        self.offset_s, scene = 0, env.scene
        if not env.is_network:  # one intersection: plain fixed time
            return
        cycles = self.cycles(env)
        if len(cycles) > 1:
            raise ValueError(f"a green wave needs one cycle at every signal; Webster gives {cycles} s here. Pass "
                             "GreenWave(slots_s=(...)) for one plan at all signals, or choose another controller.")
        net = read_net(scene.net_file)
        x0 = min(_eastbound(x, net)[0] for x in scene.intersections)
        x, speed, self.wave_green = _eastbound(env.intersection, net)
        delta_t = env.options.delta_t
        self.offset_s = int(round((x - x0) / speed / delta_t) * delta_t)


def _eastbound(x: Intersection, net) -> tuple[float, float, int]:
    """A signal's x position, the speed limit of its western approach and the green of its W-E through traffic."""
    def heading(lane_id: str) -> tuple[float, float]:
        edge = net.getLane(lane_id).getEdge()
        (x1, y1), (x2, y2) = edge.getFromNode().getCoord(), edge.getToNode().getCoord()
        return x2 - x1, y2 - y1

    eastward = [m for m in x.movements if m.direction == "s"
                and heading(x.in_lanes[m.in_lane])[0] > abs(heading(x.in_lanes[m.in_lane])[1])]
    if not eastward:
        raise ValueError(f"signal {x.tl_id} has no west-east through movement for a green wave.")
    lane = net.getLane(x.in_lanes[eastward[0].in_lane])
    green = int(np.argmax([sum(x.greens[g][m.link] in "Gg" for m in eastward) for g in range(len(x.greens))]))
    return lane.getEdge().getToNode().getCoord()[0], lane.getSpeed(), green


class Actuated(Controller):
    """SUMO's own gap-based actuated program (:func:`actuated_program`), on any one-signal net.

    Each green lasts 5-50 s (the env's minimum and maximum green) and is extended while detectors
    on the incoming lanes keep seeing vehicles less than 3 s apart; the yellow is the env's. SUMO
    drives the signal (the environment is made with ``tls_program="actuated"`` and ignores
    actions), so ``act`` only echoes the green. Queues and ties: SUMO's detectors decide.
    """

    name = "actuated"
    env_options: ClassVar[dict] = {"tls_program": "actuated"}

    def reset(self, env) -> None:
        program = self.env_options["tls_program"]  # the SUMO program this controller leaves in charge
        if env.options.tls_program != program:
            raise ValueError(f"the {self.name} controller needs an environment made with "
                             f"make_env(..., tls_program='{program}'); tsc_kit.evaluate does this for you.")

    def act(self, snapshot: Snapshot) -> int:
        return snapshot.green


class NetProgram(Actuated):
    """The net's own signal program, as its file defines it (SUMO runs ``tls_program="static"``):
    RESCO's Fixed Time. SUMO drives the signal; ``act`` only echoes the green."""

    name = "static"
    env_options: ClassVar[dict] = {"tls_program": "static"}


CONTROLLERS: dict[str, type[Controller]] = {
    "max-pressure": MaxPressure,
    "lqf": LongestQueueFirst,
    "fixed-time": FixedTime,
    "green-wave": GreenWave,
    "actuated": Actuated,
    "static": NetProgram,
}


def make_controller(name: str, **options) -> Controller:
    """A new controller by name, e.g. ``make_controller("max-pressure", queue="vehicles")``."""
    if name not in CONTROLLERS:
        raise ValueError(f"unknown controller {name!r}; choose one of {sorted(CONTROLLERS)}.")
    return CONTROLLERS[name](**options)
