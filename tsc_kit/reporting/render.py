"""Pictures of the intersection: a top-down drawing, an episode's animation, the signal timeline.

SUMO's GUI does not exist in a notebook or on a server, so the kit draws the intersection itself
with matplotlib: lanes and junction from the net file (sumolib), one signal bar per link at the stop
lines, vehicles shaped by type (car, truck, bus, motorcycle) and coloured by speed.

* :func:`capture_frame` reads the live simulation (or an env's own episode, single or network) into
  a :class:`Frame` (positions, types, speeds and the state of every signal); :class:`FrameRecorder`
  captures one every simulation second while an episode runs, and :func:`record_episode` runs a
  whole episode with a policy and returns its frames. Frames outlive the simulation, so an episode
  can be replayed after SUMO moved on.
* :func:`draw_intersection` draws a frame (or an env's episode, or the live simulation) around one
  signal, :func:`draw_network` the whole network of a :class:`tsc_kit.network.NetworkEnv`;
  :func:`animate_episode` turns frames into an animation that plays inside the notebook, offline
  (around one signal, or the whole network with ``net_file=``).
* :func:`signal_runs` and :func:`plot_signal_timeline` show the greens and yellows second by second.

Introduced in notebook 00 (drawing, animation), notebook 01 (signal timeline, recording) and
notebook 08 (networks).
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np
import pandas as pd
from matplotlib.animation import FuncAnimation
from matplotlib.collections import PolyCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Polygon

from ..episode import run_episode
from ..sim.scenario import NET_FILE, Intersection, read_net
from ..sim.sumo import StepHook, current, libsumo
from ..state import HALTING_SPEED

SPEED_CMAP = "RdYlGn"  # red = stopped, green = at the speed limit
MAX_SPEED = 13.89  # m/s, the arms' speed limit (50 km/h): the top of the colour scale
SIGNAL_COLOURS = {"G": "#00d000", "g": "#007a00", "y": "#ffd200", "Y": "#ffd200", "r": "#e00000",
                  "R": "#e00000", "u": "#ff8c00", "o": "#8a5a00", "O": "#00ffff", "s": "#800080"}
ROAD, GRASS, MARKING = "#5a5a5a", "#dfe8d5", "white"


# ----------------------------------------------------------------------------- frames
@dataclass(frozen=True)
class Frame:
    """Everything the drawing needs at one simulation second, copied out of SUMO.

    Per-vehicle arrays cover every vehicle in the network. ``x, y`` is the front bumper (SUMO's
    position), ``angle`` the heading in degrees clockwise from north (SUMO's convention).
    ``signal`` is the state of one signal (the drawn one); ``signals`` that of every traffic light.
    """

    time_s: float
    signal: str  # the signal state string, one character per link
    veh_id: tuple[str, ...]
    veh_type: tuple[str, ...]
    veh_class: tuple[str, ...]  # SUMO's vehicle class: passenger, truck, bus, motorcycle...
    lane: tuple[str, ...]  # the lane each vehicle is on
    x: np.ndarray
    y: np.ndarray
    angle: np.ndarray
    speed: np.ndarray  # m/s
    length: np.ndarray  # m
    width: np.ndarray  # m
    signals: dict[str, str] = field(default_factory=dict)  # every traffic light's id -> its state

    @property
    def n_vehicles(self) -> int:
        return len(self.veh_id)

    def queues(self, lanes: Sequence[str]) -> np.ndarray:
        """Halting vehicles (speed < 0.1 m/s) on each of `lanes`."""
        halted = [lane for lane, v in zip(self.lane, self.speed) if v < HALTING_SPEED]
        return np.array([halted.count(lane) for lane in lanes], dtype=int)


def empty_frame(time_s: float = 0.0, signal: str = "", signals: dict | None = None) -> Frame:
    """A frame with no vehicles (the roads only)."""
    return make_frame([], time_s, signal, signals)


def make_frame(vehicles: Sequence[dict], time_s: float = 0.0, signal: str = "",
               signals: dict | None = None) -> Frame:
    """A hand-made frame from dicts with keys x, y, angle, speed and optionally type, vclass,
    length, width, lane, id; for tests and for drawing situations that SUMO did not produce.
    `signals` maps traffic-light ids to their states (a network's drawing reads them)."""
    sizes = {"passenger": (5.0, 1.8), "truck": (7.5, 2.4), "bus": (12.0, 2.5), "motorcycle": (2.2, 0.9)}
    classes = [v.get("vclass", "passenger") for v in vehicles]
    length, width = zip(*(sizes.get(c, sizes["passenger"]) for c in classes)) if vehicles else ((), ())
    zeros = [0.0] * len(vehicles)
    column = lambda key, defaults: np.array([v.get(key, d) for v, d in zip(vehicles, defaults)], float)
    return Frame(time_s, signal, tuple(str(v.get("id", k)) for k, v in enumerate(vehicles)),
                 tuple(v.get("type", c) for v, c in zip(vehicles, classes)), tuple(classes),
                 tuple(v.get("lane", "") for v in vehicles),
                 column("x", zeros), column("y", zeros), column("angle", zeros), column("speed", zeros),
                 column("length", length), column("width", width), dict(signals or {}))


def sumo_running() -> bool:
    """True while a simulation runs (the one started last, in this process or an env's worker process)."""
    return current() is not None


def capture_frame(tl_id: str | None = None, *, env=None) -> Frame:
    """The live simulation as a :class:`Frame`: every vehicle, the state of every signal, and
    ``signal``, the state of `tl_id` (the first traffic light if None). Needs a running simulation
    (after ``env.reset()``): the one started last.

    With `env` (a single or a network env), the frame of that env's own episode, whatever ran
    since: if its simulation was lost, the episode is replayed first (``env.resume()``); its time
    counts from the episode's start, as the env's snapshots do."""
    if env is not None:
        if not (any(env.snapshots.values()) if env.is_network else env.snapshots):
            raise RuntimeError("this environment has no episode to show yet; call env.reset() first.")
        env.resume()
        frame = env.in_simulation(read_frame, env.possible_agents[0] if env.is_network else env.intersection.tl_id)
        return replace(frame, time_s=frame.time_s - env.begin_s)
    run = current()
    if run is None:
        raise RuntimeError("no SUMO simulation is running; call env.reset() first, or pass a Frame.")
    return run.call(read_frame, tl_id)


def read_frame(tl_id: str | None = None) -> Frame:
    """The :class:`Frame` of the simulation libsumo runs in this process (where SUMO runs)."""
    ls = libsumo()
    lights = ls.trafficlight.getIDList()
    if tl_id is None:
        tl_id = lights[0] if lights else None
    v = ls.vehicle
    ids = tuple(v.getIDList())
    types = tuple(v.getTypeID(i) for i in ids)
    kinds = {t: (ls.vehicletype.getVehicleClass(t), ls.vehicletype.getLength(t), ls.vehicletype.getWidth(t))
             for t in set(types)}
    position = np.array([v.getPosition(i) for i in ids], dtype=float).reshape(-1, 2)
    return Frame(
        time_s=float(ls.simulation.getTime()),
        signal=ls.trafficlight.getRedYellowGreenState(tl_id) if tl_id else "",
        veh_id=ids, veh_type=types, veh_class=tuple(kinds[t][0] for t in types),
        lane=tuple(v.getLaneID(i) for i in ids),
        x=position[:, 0], y=position[:, 1],
        angle=np.array([v.getAngle(i) for i in ids], dtype=float),
        speed=np.array([v.getSpeed(i) for i in ids], dtype=float),
        length=np.array([kinds[t][1] for t in types], dtype=float),
        width=np.array([kinds[t][2] for t in types], dtype=float),
        signals={tl: ls.trafficlight.getRedYellowGreenState(tl) for tl in lights},
    )


class FrameRecorder(StepHook):
    """Records a :class:`Frame` every `every_s` simulation seconds while SUMO runs (notebook 01).

    It listens to SUMO's steps (a libsumo StepListener), so it sees every second inside
    ``env.step`` without changing the environment. Start it after ``env.reset()``::

        obs, info = env.reset(seed=3)
        with FrameRecorder() as recorder:      # captures the current second too
            for _ in range(20):
                env.step(0)
        recorder.frames                        # 1 + 20 * delta_t frames
    """

    def __init__(self, every_s: int = 1, tl_id: str | None = None):
        if not isinstance(every_s, (int, float)) or int(every_s) != every_s or every_s < 1:
            raise ValueError(f"every_s={every_s!r}: record every 1, 2, 3... whole seconds "
                             "(to run an episode without frames, use tsc_kit.run_episode).")
        self.every_s, self.tl_id = int(every_s), tl_id
        self.frames: list[Frame] = []

    def on_step(self) -> None:
        if round(libsumo().simulation.getTime()) % self.every_s == 0:
            self.frames.append(read_frame(self.tl_id))

    def on_attach(self) -> None:
        self.frames.append(read_frame(self.tl_id))  # the current second too


def record_episode(env, policy, *, seed: int | None = None, every_s: int = 1,
                   steps: int | None = None) -> list[Frame]:
    """Run an episode of `policy` on `env` (:func:`tsc_kit.run_episode`: reset with `seed`, `steps`
    decisions, default the whole episode) and return its frames, one every `every_s` seconds
    (notebook 00). `policy` is any kind the runner takes, e.g. ``lambda snapshot: 0``. On a network
    env every signal follows `policy` (notebook 08); the frames hold every signal's state."""
    tl_id = env.possible_agents[0] if env.is_network else env.intersection.tl_id
    recorder = FrameRecorder(every_s=every_s, tl_id=tl_id)
    run_episode(env, policy, seed=seed, steps=steps, hooks=[recorder])
    return recorder.frames


# ----------------------------------------------------------------------------- geometry
@dataclass(frozen=True)
class _Geometry:
    centre: np.ndarray
    lanes: tuple  # (polygon, left boundary, is leftmost lane) of every normal lane
    junctions: tuple  # junction outline polygons
    signal_bars: tuple  # (link index, polygon) of every signalled link
    approaches: tuple  # (label, (axis, side of the incoming lanes, stop line distance), in-lane ids)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / max(float(np.hypot(*v)), 1e-9)


def _offset(shape: np.ndarray, distance: float) -> np.ndarray:
    """The polyline `shape` moved sideways by `distance` (positive: to the driver's left)."""
    points = []
    for k in range(len(shape)):
        a, b = shape[max(k - 1, 0)], shape[min(k + 1, len(shape) - 1)]
        d = _unit(b - a)
        points.append(shape[k] + distance * np.array([-d[1], d[0]]))
    return np.array(points)


def compass(vector) -> str:
    """N, E, S or W: the compass direction of a vector in SUMO's x-east, y-north frame."""
    angle = np.degrees(np.arctan2(vector[0], vector[1])) % 360
    return "NESW"[int(((angle + 45) % 360) // 90)]


@lru_cache(maxsize=8)
def _roads(net_file: str):
    """The sumolib net of `net_file`, its lanes (polygon, left boundary, is leftmost lane) and its
    junction outlines: what every drawing of that net shares."""
    import sumolib  # lazy: sumolib adds ~80 ms to import tsc_kit, IPython ~0.1 s

    net = sumolib.net.readNet(net_file, withInternal=True)
    lanes = []
    for edge in net.getEdges(withInternal=False):
        n = len(edge.getLanes())
        for k, lane in enumerate(edge.getLanes()):
            shape, w = np.array(lane.getShape(), float), lane.getWidth()
            poly = np.vstack([_offset(shape, w / 2), _offset(shape, -w / 2)[::-1]])
            lanes.append((poly, _offset(shape, w / 2), k == n - 1))
    junctions = tuple(np.array(node.getShape(), float) for node in net.getNodes()
                      if len(node.getShape()) >= 3 and node.getType() != "dead_end")
    return net, tuple(lanes), junctions


@lru_cache(maxsize=32)
def _geometry(net_file: str, tl_id: str | None = None, bar_m: float = 1.6) -> _Geometry:
    """The roads of `net_file` and the stop lines, signal bars and approaches of signal `tl_id`.
    The bars reach `bar_m` up the lanes from the stop lines (negative: into the junction)."""
    intersection = _intersection(net_file, tl_id)
    net, lanes, junctions = _roads(net_file)
    stop_lines = {lid: np.array(net.getLane(lid).getShape(), float)[-2:] for lid in intersection.in_lanes}
    centre = np.mean([line[-1] for line in stop_lines.values()], axis=0)
    bars = []
    for k, lane_id in enumerate(intersection.in_lanes):
        links = sorted(m.link for m in intersection.movements if m.in_lane == k)  # right to left
        (a, b), w = stop_lines[lane_id], net.getLane(lane_id).getWidth()
        d = _unit(b - a)
        left = np.array([-d[1], d[0]])
        for j, link in enumerate(links):
            s0, s1 = -w / 2 + j * w / len(links), -w / 2 + (j + 1) * w / len(links)
            p0, p1 = b + s0 * left, b + s1 * left
            bars.append((link, np.array([p0, p1, p1 - bar_m * d, p0 - bar_m * d])))
    approaches = {}
    for lane_id, (a, _) in stop_lines.items():
        approaches.setdefault(compass(a - centre), []).append(lane_id)
    labels = []
    for label, lane_ids in sorted(approaches.items()):
        ends = np.mean([stop_lines[x][1] for x in lane_ids], axis=0)
        axis = {"N": (0, 1), "E": (1, 0), "S": (0, -1), "W": (-1, 0)}[label]
        axis = np.array(axis, float)
        lateral = (ends - centre) - np.dot(ends - centre, axis) * axis  # the incoming lanes' side
        reach = float(np.dot(ends - centre, axis))
        labels.append((label, (axis, _unit(lateral), reach), tuple(lane_ids)))
    return _Geometry(centre, lanes, junctions, tuple(bars), tuple(labels))


@lru_cache(maxsize=32)
def _intersection(net_file: str, tl_id: str | None = None) -> Intersection:
    return Intersection.from_net(net_file, tl_id)


def _signals(net_file: str) -> tuple[Intersection, ...]:
    """Every signal of a net, in the order of a network env's agents (sorted ids)."""
    return tuple(_intersection(net_file, t) for t in sorted(t.getID() for t in read_net(net_file).getTrafficLights()))


def phase_names(intersection: Intersection | None = None) -> list[str]:
    """A readable name for every green phase, from the approaches it serves: ["N-S", "E-W"], and
    "N-S left" for a phase of protected left turns only."""
    x = intersection or _intersection(str(NET_FILE))
    geometry = _geometry(str(x.net_file))
    approach_of = {lane: label for label, _, lanes in geometry.approaches for lane in lanes}
    names = []
    for g in range(len(x.greens)):
        protected = [m for m in x.served(g) if x.greens[g][m.link] == "G"]
        served = {approach_of[x.in_lanes[m.in_lane]] for m in protected}
        left = " left" if protected and all(m.direction.lower() == "l" for m in protected) else ""
        names.append("-".join(c for c in "NSEW" if c in served) + left or f"phase {g}")
    return names


def describe_signal(state: str, intersection: Intersection | None = None) -> str:
    """The signal state in words: "N-S green", "yellow: N-S ends" or the raw string."""
    x = intersection or _intersection(str(NET_FILE))
    names = phase_names(x)
    if state in x.greens:
        return f"{names[x.greens.index(state)]} green"
    if "y" in state.lower():
        ending = [n for n, g in zip(names, x.greens)
                  if all(s in "yY" for s, c in zip(state, g) if c in "Gg")]
        return f"yellow: {ending[0]} ends" if ending else "yellow"
    return state


# ----------------------------------------------------------------------------- drawing
def vehicle_polygon(x: float, y: float, angle: float, length: float, width: float,
                    vclass: str = "passenger") -> np.ndarray:
    """The outline of one vehicle, front bumper at (x, y), heading `angle` (degrees from north,
    clockwise). Cars have a tapered nose, trucks a narrower cab, buses are long boxes and
    motorcycles thin diamonds."""
    L, W = length, width / 2
    if vclass == "motorcycle" or vclass == "bicycle" or vclass == "moped":
        local = [(0, 0), (-0.3 * L, W), (-L, 0.4 * W), (-L, -0.4 * W), (-0.3 * L, -W)]
    elif vclass == "truck" or vclass == "trailer" or vclass == "delivery":
        cab = min(2.0, 0.3 * L)
        local = [(0, 0.8 * W), (-cab, 0.8 * W), (-cab, W), (-L, W), (-L, -W), (-cab, -W),
                 (-cab, -0.8 * W), (0, -0.8 * W)]
    elif vclass == "bus" or vclass == "coach":
        local = [(0, W), (-L, W), (-L, -W), (0, -W)]
    else:
        local = [(0, 0.55 * W), (-0.25 * L, W), (-L, W), (-L, -W), (-0.25 * L, -W), (0, -0.55 * W)]
    a = np.radians(angle)
    forward, left = np.array([np.sin(a), np.cos(a)]), np.array([-np.cos(a), np.sin(a)])
    local = np.array(local, float)
    return np.array([x, y]) + local[:, :1] * forward + local[:, 1:] * left


def _vehicle_polygons(frame: Frame) -> list[np.ndarray]:
    return [vehicle_polygon(*row, c) for *row, c in zip(frame.x, frame.y, frame.angle, frame.length,
                                                          frame.width, frame.veh_class)]


def _bar_colours(signal: str, geometry: _Geometry) -> list[str]:
    return [SIGNAL_COLOURS.get(signal[link], "#999999") if link < len(signal) else "#999999"
            for link, _ in geometry.signal_bars]


def _extent(geometry: _Geometry, margin_m: float = 15.0) -> tuple:
    """The (x, y) limits that hold every lane of the net, with a margin."""
    points = np.vstack([poly for poly, _, _ in geometry.lanes])
    (x0, y0), (x1, y1) = points.min(axis=0) - margin_m, points.max(axis=0) + margin_m
    return (x0, x1), (y0, y1)


def _fitted_size(limits, width: float = 9.0, height: float = 6.5) -> tuple[float, float]:
    """A figure size in inches whose map has the aspect of `limits` (at most `width` x `height`),
    with room for the title, the axes' labels, the colour bar and the legend."""
    (x0, x1), (y0, y1) = limits
    inches_per_m = min(width / (x1 - x0), height / (y1 - y0))
    return inches_per_m * (x1 - x0) + 1.6, inches_per_m * (y1 - y0) + 1.5


class _Scene:
    """The artists of one drawing; `update(frame)` moves the vehicles and switches the signals.

    One signal: the view `radius_m` around it, a queue box per approach. A network (`network`):
    the whole net of `intersections`, axes in metres, every signal labelled with its id and queue.
    Without `ax`, a new figure of `figsize` (default: the net's aspect).
    """

    def __init__(self, intersections: Sequence[Intersection], *, network: bool = False, ax=None,
                 figsize=None, dpi: float | None = None, radius_m: float = 100.0, queues: bool = True,
                 legend: bool = True, colorbar: bool = True):
        self.xs, self.network, self.queues = tuple(intersections), network, queues
        # a network's scale hides bars 1.6 m long: there they fill the junction's mouth, 6 m deep
        self.geometries = [_geometry(str(x.net_file), x.tl_id, -6.0 if network else 1.6) for x in self.xs]
        g = self.geometries[0]
        c = g.centre
        limits = _extent(g) if network else ((c[0] - radius_m, c[0] + radius_m), (c[1] - radius_m, c[1] + radius_m))
        if ax is None:
            ax = Figure(figsize=figsize or _fitted_size(limits), dpi=dpi, layout="constrained").add_subplot()
        self.ax = ax
        ax.set_facecolor(GRASS)
        for poly in [p for p, _, _ in g.lanes] + list(g.junctions):
            ax.add_patch(Polygon(poly, closed=True, facecolor=ROAD, edgecolor=ROAD, lw=0.5, zorder=1))
        scale = 0.4 if network else 1.0  # a network's smaller scale: thinner lines, no lane lines
        for _, boundary, leftmost in g.lanes:
            if leftmost:  # the centre line
                ax.plot(boundary[:, 0], boundary[:, 1], zorder=2, color="#f2c200", lw=1.2 * scale)
            elif not network:
                ax.plot(boundary[:, 0], boundary[:, 1], zorder=2, color=MARKING, lw=0.8, ls=(0, (4, 4)))
        self.bars = PolyCollection([p for geometry in self.geometries for _, p in geometry.signal_bars], zorder=4,
                                   edgecolor="black", lw=0.3 * scale)
        ax.add_collection(self.bars)
        self.norm = Normalize(0.0, MAX_SPEED)
        self.vehicles = PolyCollection([], cmap=SPEED_CMAP, norm=self.norm, edgecolor="black", lw=0.4 * scale,
                                       zorder=5)
        ax.add_collection(self.vehicles)
        self.texts = []
        box = dict(ha="center", va="center", fontsize=8, zorder=6, clip_on=True,
                   bbox=dict(fc="white", ec="none", alpha=0.8))
        if network:  # each signal's label in a corner between two arms, on the side towards the map's middle
            self.texts = [ax.text(*(geometry.centre + 14 * np.array(sides)), "", **{**box, "ha": ha, "va": va})
                          for geometry in self.geometries
                          for sides, ha, va in [_inward(geometry.centre, limits)]]
        elif queues:
            for _, (axis, side, reach), _ in g.approaches:
                position = g.centre + (reach + 0.45 * (radius_m - reach)) * axis + 0.3 * radius_m * side
                self.texts.append(ax.text(*position, "", **box))
        ax.set_xlim(*limits[0])
        ax.set_ylim(*limits[1])
        ax.set_aspect("equal")
        if network:
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
        else:
            ax.set_xticks([])
            ax.set_yticks([])
        self.title = ax.set_title("", fontsize=10)
        if colorbar:
            ax.figure.colorbar(self.vehicles, ax=ax, fraction=0.04, pad=0.02, label="speed (m/s)")
        if legend:
            handles = [Line2D([], [], ls="", marker=vehicle_polygon(0, 0, 90, size, size / 2.5, kind),
                              markersize=14 if kind == "bus" else 11, mfc="#bbbbbb", mec="black", label=label)
                       for kind, label, size in (("passenger", "car", 5), ("truck", "truck", 7.5),
                                                 ("bus", "bus", 12), ("motorcycle", "motorcycle", 2.2))]
            handles += [Line2D([], [], color=SIGNAL_COLOURS[s], lw=5, label=label)
                        for s, label in (("G", "green"), ("g", "green, yield"), ("y", "yellow"), ("r", "red"))]
            if network:  # below the map, where it hides no road
                ax.figure.legend(handles=handles, loc="outside lower center", fontsize=7, ncol=8, framealpha=0.9)
            else:
                ax.legend(handles=handles, loc="lower left", fontsize=7, ncol=2, framealpha=0.9)

    def update(self, frame: Frame, title: str | None = None) -> None:
        self.vehicles.set_verts(_vehicle_polygons(frame))
        self.vehicles.set_array(np.asarray(frame.speed, float))
        states = [frame.signals.get(x.tl_id, "") if self.network else frame.signal for x in self.xs]
        self.bars.set_facecolor([colour for state, geometry in zip(states, self.geometries)
                                 for colour in _bar_colours(state, geometry)])
        if self.network:
            for text, x in zip(self.texts, self.xs):
                text.set_text(f"{x.tl_id}: {int(frame.queues(x.in_lanes).sum())} queued" if self.queues else x.tl_id)
        else:
            for text, (label, _, lanes) in zip(self.texts, self.geometries[0].approaches):
                text.set_text(f"{label}: {int(frame.queues(lanes).sum())} queued")
        if title is None:
            title = f"t = {frame.time_s:.0f} s   {describe_signal(frame.signal, self.xs[0])}" \
                if frame.signal and not self.network else f"t = {frame.time_s:.0f} s"
        self.title.set_text(title)


def _inward(centre, limits) -> tuple[tuple[int, int], str, str]:
    """Where a signal's label goes so that it stays on the map: ((x side, y side), ha, va); north-east of
    the signal, but west of it in the map's eastern half and south of it in its northern quarter."""
    (x0, x1), (y0, y1) = limits
    east = centre[0] > (x0 + x1) / 2
    north = centre[1] > y0 + 0.75 * (y1 - y0)
    return (-1 if east else 1, -1 if north else 1), "right" if east else "left", "top" if north else "bottom"


def _draw(frame: Frame | None, env, intersections: Sequence[Intersection], title: str | None, **scene) -> Figure:
    """Draw `frame`; None draws `env`'s episode now if an `env` is given (:func:`capture_frame`), else
    the live simulation if SUMO is running, else the empty roads (every signal at its first green)."""
    if frame is None and env is not None:
        frame = capture_frame(env=env)
    elif frame is None:
        x = intersections[0]
        frame = capture_frame(x.tl_id) if sumo_running() else \
            empty_frame(signal=x.greens[0], signals={y.tl_id: y.greens[0] for y in intersections})
    drawing = _Scene(intersections, **scene)
    drawing.update(frame, title)
    return drawing.ax.figure


def draw_intersection(frame: Frame | None = None, *, env=None, intersection: Intersection | None = None,
                      ax=None, radius_m: float = 100.0, queues: bool = True, legend: bool = True,
                      colorbar: bool = True, title: str | None = None, figsize=(6.4, 6.0)) -> Figure:
    """Draw the intersection top-down and return the matplotlib Figure (notebook 00).

    `frame` is a recorded :class:`Frame`; None draws `env`'s episode now if an `env` is given
    (:func:`capture_frame`), else the live simulation if SUMO is running, else the empty roads.
    `radius_m` is how far from the centre the view reaches (arms are 200 m). The signal bars at the
    stop lines show each link's state (green, dark green = green but yield, yellow, red); vehicles
    are shaped by type and coloured by speed; the boxes count the halting vehicles of each
    approach. Pass `ax` to draw into an existing axes.
    """
    x = intersection or (env.intersection if env is not None else _intersection(str(NET_FILE)))
    return _draw(frame, env, (x,), title, ax=ax, figsize=figsize, radius_m=radius_m, queues=queues,
                 legend=legend, colorbar=colorbar)


def _network_signals(env=None, net_file=None) -> tuple[Intersection, ...]:
    """Every signal of `env`'s net, or of `net_file`."""
    if env is not None:
        return tuple(env.network.intersections) if env.is_network else (env.intersection,)
    if net_file is None:
        raise ValueError("which network? Pass env= (a network env) or net_file=, e.g. env.network.net_file or "
                         "tsc_kit.network.network_file('arterial3').")
    return _signals(str(net_file))


def draw_network(frame: Frame | None = None, *, env=None, net_file=None, ax=None, queues: bool = True,
                 legend: bool = True, colorbar: bool = True, title: str | None = None, figsize=None) -> Figure:
    """Draw a whole network of signals top-down and return the matplotlib Figure (notebook 08).

    The net is `env`'s (a :class:`tsc_kit.network.NetworkEnv`) or `net_file`'s. `frame` is a
    recorded :class:`Frame` (its ``signals`` give every signal's state); None draws `env`'s episode
    now if an `env` is given, else the live simulation if SUMO is running, else the empty roads.
    As in :func:`draw_intersection`, every signal's bars at its stop lines show its links' states
    and vehicles are shaped by type and coloured by speed; each signal is labelled with its id and
    the halting vehicles on its incoming lanes (``queues=False``: the id only). The axes are in
    metres; the figure takes the network's aspect unless `figsize` is given.
    """
    return _draw(frame, env, _network_signals(env, net_file), title, network=True, ax=ax, figsize=figsize,
                 queues=queues, legend=legend, colorbar=colorbar)


def animate_episode(frames: Sequence[Frame], *, intersection: Intersection | None = None,
                    net_file=None, every: int = 1, max_frames: int | None = 150, interval_ms: int = 150,
                    radius_m: float = 100.0, dpi: int | None = None, figsize=None, html: bool = True):
    """An animation of recorded frames that plays inside the notebook (notebook 00).

    Draws the view around `intersection` (the kit's by default; figure 5.6 x 5.2 in at 72 dpi), or
    with `net_file` the whole network, every signal, as :func:`draw_network` does (at 90 dpi; notebook
    08: ``animate_episode(record_episode(env, "max-pressure"), net_file=env.network.net_file)``).
    Uses every `every`-th frame, at most `max_frames` of them (the first ones), one per
    `interval_ms`. Returns an IPython HTML object with play/pause controls (matplotlib's
    ``to_jshtml``, made to work offline: :func:`offline_player`), or the matplotlib FuncAnimation
    itself with ``html=False``.
    """
    frames = list(frames)[::max(int(every), 1)]
    if max_frames is not None:
        frames = frames[:max_frames]
    if not frames:
        raise ValueError("no frames to animate; record some with record_episode or FrameRecorder.")
    if net_file is not None:
        scene = _Scene(_network_signals(net_file=net_file), network=True, figsize=figsize, dpi=dpi or 90)
    else:
        scene = _Scene((intersection or _intersection(str(NET_FILE)),), figsize=figsize or (5.6, 5.2),
                       dpi=dpi or 72, radius_m=radius_m)
    scene.update(frames[0])
    fig = scene.ax.figure
    fig.draw_without_rendering()  # settle the layout once, then freeze it: every frame has the same layout
    fig.set_layout_engine("none")
    animation = FuncAnimation(fig, lambda k: scene.update(frames[k]), frames=len(frames),
                              interval=interval_ms, blit=False)
    if not html:
        return animation
    from IPython.display import HTML

    return HTML(offline_player(animation.to_jshtml(default_mode="once")))


# matplotlib's player buttons, as Font Awesome classes, and the plain symbols that replace them:
# − ❚◀◀ ❚◀ ◀ ❚❚ ▶ ▶❚ ▶▶❚ + (in DejaVu Sans too); U+FE0E asks for a triangle's text form, not an emoji
_PLAYER_ICONS = {"fa fa-minus": "\u2212", "fa fa-fast-backward": "\u275a\u25c0\ufe0e\u25c0\ufe0e",
                 "fa fa-step-backward": "\u275a\u25c0\ufe0e", "fa fa-play fa-flip-horizontal": "\u25c0\ufe0e",
                 "fa fa-pause": "\u275a\u275a", "fa fa-play": "\u25b6\ufe0e",
                 "fa fa-step-forward": "\u25b6\ufe0e\u275a", "fa fa-fast-forward": "\u25b6\ufe0e\u25b6\ufe0e\u275a",
                 "fa fa-plus": "+"}


def offline_player(html: str) -> str:
    """matplotlib's ``to_jshtml`` player without the one thing it fetches from the network: the Font
    Awesome stylesheet from a CDN (an offline lab answers it with console errors and blank buttons).
    Its icons become plain symbols; every button keeps its title ("Play", "Next frame"...)."""
    html = re.sub(r'<link rel="stylesheet"\s+href="[^"]*font-awesome[^"]*">', "", html)
    return re.sub(r'<i class="(fa [^"]*)"></i>', lambda m: _PLAYER_ICONS.get(m.group(1), "\u2022"), html)


# ----------------------------------------------------------------------------- signal timeline
def signal_runs(signals: Sequence[str], intersection: Intersection | None = None, t0: float = 0.0) -> pd.DataFrame:
    """Cut a per-second sequence of signal states into runs (notebook 01).

    `signals` is, for example, ``env.series()["signal"]``: the state shown in each second, the
    first one starting at `t0`. One row per run of equal states: start_s, end_s, duration_s, state,
    kind ("green", "yellow" or "other") and phase (the green phase shown, or the one a yellow ends).
    """
    x = intersection or _intersection(str(NET_FILE))
    names = phase_names(x)
    rows, t = [], float(t0)
    for state, group in itertools.groupby(signals):
        n = len(list(group))
        if state in x.greens:
            kind, phase = "green", x.greens.index(state)
        elif "y" in state.lower():
            kind = "yellow"
            phase = next((k for k, g in enumerate(x.greens)
                          if all(s in "yY" for s, c in zip(state, g) if c in "Gg")), -1)
        else:
            kind, phase = "other", -1
        rows.append(dict(start_s=t, end_s=t + n, duration_s=float(n), state=state, kind=kind, phase=phase,
                         name=names[phase] if phase >= 0 else ""))
        t += n
    return pd.DataFrame(rows, columns=["start_s", "end_s", "duration_s", "state", "kind", "phase", "name"])


def plot_signal_timeline(signals: Sequence[str], intersection: Intersection | None = None, *,
                         t0: float = 0.0, ax=None, figsize=(9, 1.8)) -> Figure:
    """The signal second by second: one row per green phase, coloured green / yellow / red
    (notebook 01). `signals` as in :func:`signal_runs`."""
    x = intersection or _intersection(str(NET_FILE))
    names = phase_names(x)
    if ax is None:
        fig = Figure(figsize=figsize, layout="constrained")
        ax = fig.add_subplot()
    runs = signal_runs(signals, x, t0)
    for row in range(len(x.greens)):
        for run in runs.itertuples():
            if run.kind == "green" and run.phase == row:
                colour = SIGNAL_COLOURS["G"]
            elif run.kind == "yellow" and run.phase == row:
                colour = SIGNAL_COLOURS["y"]
            else:
                colour = SIGNAL_COLOURS["r"]
            ax.broken_barh([(run.start_s, run.duration_s)], (row - 0.4, 0.8), facecolors=colour)
    ax.set_yticks(range(len(names)), names)
    ax.set_ylim(len(names) - 0.5, -0.5)
    ax.set_xlabel("time (s)")
    if len(runs):
        ax.set_xlim(runs.start_s.iloc[0], runs.end_s.iloc[-1])
    return ax.figure
