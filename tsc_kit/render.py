"""Pictures of the intersection: a top-down drawing, an episode's animation, the signal timeline.

SUMO's GUI does not exist in a notebook or on a server, so the kit draws the intersection itself
with matplotlib: lanes and junction from the net file (sumolib), one signal bar per link at the stop
lines, vehicles shaped by type (car, truck, bus, motorcycle) and coloured by speed.

* :func:`capture_frame` reads the live simulation (or an env's own episode) into a :class:`Frame`
  (positions, types, speeds and the signal state); :class:`FrameRecorder` captures one every
  simulation second while an episode runs, and :func:`record_episode` runs a whole episode with a
  policy and returns its frames. Frames outlive the simulation, so an episode can be replayed
  after SUMO moved on.
* :func:`draw_intersection` draws a frame (or an env's episode, or the live simulation);
  :func:`animate_episode` turns frames into an animation that plays inside the notebook, offline.
* :func:`signal_runs` and :func:`plot_signal_timeline` show the greens and yellows second by second.

Introduced in notebook 00 (drawing, animation) and notebook 01 (signal timeline, recording).
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Sequence
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np
import pandas as pd
from matplotlib.collections import PolyCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Polygon

from .episode import run_episode
from .scenario import HALTING_SPEED, NET_FILE, Intersection
from .sumo import StepHook, libsumo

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

    @property
    def n_vehicles(self) -> int:
        return len(self.veh_id)

    def queues(self, lanes: Sequence[str]) -> np.ndarray:
        """Halting vehicles (speed < 0.1 m/s) on each of `lanes`."""
        halted = [lane for lane, v in zip(self.lane, self.speed) if v < HALTING_SPEED]
        return np.array([halted.count(lane) for lane in lanes], dtype=int)


def empty_frame(time_s: float = 0.0, signal: str = "") -> Frame:
    """A frame with no vehicles (the roads only)."""
    z = np.zeros(0)
    return Frame(time_s, signal, (), (), (), (), z, z, z, z, z, z)


def make_frame(vehicles: Sequence[dict], time_s: float = 0.0, signal: str = "") -> Frame:
    """A hand-made frame from dicts with keys x, y, angle, speed and optionally type, vclass,
    length, width, lane, id; for tests and for drawing situations that SUMO did not produce."""
    sizes = {"passenger": (5.0, 1.8), "truck": (7.5, 2.4), "bus": (12.0, 2.5), "motorcycle": (2.2, 0.9)}
    classes = [v.get("vclass", "passenger") for v in vehicles]
    length, width = zip(*(sizes.get(c, sizes["passenger"]) for c in classes)) if vehicles else ((), ())
    zeros = [0.0] * len(vehicles)
    column = lambda key, defaults: np.array([v.get(key, d) for v, d in zip(vehicles, defaults)], float)
    return Frame(time_s, signal, tuple(str(v.get("id", k)) for k, v in enumerate(vehicles)),
                 tuple(v.get("type", c) for v, c in zip(vehicles, classes)), tuple(classes),
                 tuple(v.get("lane", "") for v in vehicles),
                 column("x", zeros), column("y", zeros), column("angle", zeros), column("speed", zeros),
                 column("length", length), column("width", width))


def sumo_running() -> bool:
    """True while a libsumo simulation is loaded in this process."""
    try:
        return bool(libsumo().simulation.isLoaded())
    except Exception:
        return False


def capture_frame(tl_id: str | None = None, *, env=None) -> Frame:
    """The live simulation as a :class:`Frame`: every vehicle, and the signal of `tl_id`
    (the first traffic light if None). Needs a running simulation (after ``env.reset()``).

    With `env`, the frame of that env's own episode, whatever ran since: if another simulation took
    libsumo over, the episode is replayed first (``env.resume()``); its time counts from the
    episode's start, as the env's snapshots do."""
    if env is not None:
        if not env.snapshots:
            raise RuntimeError("this environment has no episode to show yet; call env.reset() first.")
        env.resume()
        frame = capture_frame(env.intersection.tl_id)
        return replace(frame, time_s=frame.time_s - env.begin_s)
    ls = libsumo()
    if not ls.simulation.isLoaded():
        raise RuntimeError("no SUMO simulation is running; call env.reset() first, or pass a Frame.")
    if tl_id is None:
        lights = ls.trafficlight.getIDList()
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
            self.frames.append(capture_frame(self.tl_id))

    def __enter__(self) -> FrameRecorder:
        self.frames.append(capture_frame(self.tl_id))  # the current second too
        return super().__enter__()


def record_episode(env, policy, *, seed: int | None = None, every_s: int = 1,
                   steps: int | None = None) -> list[Frame]:
    """Run an episode of `policy` on `env` (:func:`tsc_kit.run_episode`: reset with `seed`, `steps`
    decisions, default the whole episode) and return its frames, one every `every_s` seconds
    (notebook 00). `policy` is any kind the runner takes, e.g. ``lambda snapshot: 0``."""
    recorder = FrameRecorder(every_s=every_s, tl_id=env.intersection.tl_id)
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
def _geometry(net_file: str) -> _Geometry:
    import sumolib

    intersection = _intersection(net_file)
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
            bars.append((link, np.array([p0, p1, p1 - 1.6 * d, p0 - 1.6 * d])))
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
    return _Geometry(centre, tuple(lanes), junctions, tuple(bars), tuple(labels))


@lru_cache(maxsize=8)
def _intersection(net_file: str) -> Intersection:
    return Intersection.from_net(net_file)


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


class _Scene:
    """The artists of one drawing; `update(frame)` moves the vehicles and switches the signals."""

    def __init__(self, ax, intersection: Intersection, radius_m: float, queues: bool, legend: bool,
                 colorbar: bool):
        self.ax, self.x = ax, intersection
        self.geometry = g = _geometry(str(intersection.net_file))
        ax.set_facecolor(GRASS)
        for poly, _, _ in g.lanes:
            ax.add_patch(Polygon(poly, closed=True, facecolor=ROAD, edgecolor=ROAD, lw=0.5, zorder=1))
        for poly in g.junctions:
            ax.add_patch(Polygon(poly, closed=True, facecolor=ROAD, edgecolor=ROAD, lw=0.5, zorder=1))
        for _, boundary, leftmost in g.lanes:
            style = dict(color="#f2c200", lw=1.2) if leftmost else dict(color=MARKING, lw=0.8, ls=(0, (4, 4)))
            ax.plot(boundary[:, 0], boundary[:, 1], zorder=2, **style)
        self.bars = PolyCollection([p for _, p in g.signal_bars], zorder=4, edgecolor="black", lw=0.3)
        ax.add_collection(self.bars)
        self.norm = Normalize(0.0, MAX_SPEED)
        self.vehicles = PolyCollection([], cmap=SPEED_CMAP, norm=self.norm, edgecolor="black", lw=0.4,
                                       zorder=5)
        ax.add_collection(self.vehicles)
        self.queue_texts = []
        if queues:
            for _, (axis, side, reach), _ in g.approaches:
                position = g.centre + (reach + 0.45 * (radius_m - reach)) * axis + 0.3 * radius_m * side
                self.queue_texts.append(ax.text(*position, "", ha="center", va="center", fontsize=8,
                                                zorder=6, clip_on=True,
                                                bbox=dict(fc="white", ec="none", alpha=0.8)))
        c = g.centre
        ax.set_xlim(c[0] - radius_m, c[0] + radius_m)
        ax.set_ylim(c[1] - radius_m, c[1] + radius_m)
        ax.set_aspect("equal")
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
            ax.legend(handles=handles, loc="lower left", fontsize=7, ncol=2, framealpha=0.9)

    def update(self, frame: Frame, title: str | None = None) -> None:
        self.vehicles.set_verts(_vehicle_polygons(frame))
        self.vehicles.set_array(np.asarray(frame.speed, float))
        self.bars.set_facecolor(_bar_colours(frame.signal, self.geometry))
        for text, (label, _, lanes) in zip(self.queue_texts, self.geometry.approaches):
            text.set_text(f"{label}: {int(frame.queues(lanes).sum())} queued")
        if title is None:
            title = f"t = {frame.time_s:.0f} s   {describe_signal(frame.signal, self.x)}" if frame.signal \
                else f"t = {frame.time_s:.0f} s"
        self.title.set_text(title)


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
    if frame is None and env is not None:
        frame = capture_frame(env=env)
    elif frame is None:
        frame = capture_frame(x.tl_id) if sumo_running() else empty_frame(signal=x.greens[0])
    if ax is None:
        fig = Figure(figsize=figsize, layout="constrained")
        ax = fig.add_subplot()
    scene = _Scene(ax, x, radius_m, queues, legend, colorbar)
    scene.update(frame, title)
    return ax.figure


def animate_episode(frames: Sequence[Frame], *, intersection: Intersection | None = None,
                    every: int = 1, max_frames: int | None = 150, interval_ms: int = 150,
                    radius_m: float = 100.0, dpi: int = 72, figsize=(5.6, 5.2), html: bool = True):
    """An animation of recorded frames that plays inside the notebook (notebook 00).

    Uses every `every`-th frame, at most `max_frames` of them (the first ones), one per
    `interval_ms`. Returns an IPython HTML object with play/pause controls (matplotlib's
    ``to_jshtml``, made to work offline: :func:`offline_player`), or the matplotlib FuncAnimation
    itself with ``html=False``.
    """
    from matplotlib.animation import FuncAnimation

    frames = list(frames)[::max(int(every), 1)]
    if max_frames is not None:
        frames = frames[:max_frames]
    if not frames:
        raise ValueError("no frames to animate; record some with record_episode or FrameRecorder.")
    x = intersection or _intersection(str(NET_FILE))
    fig = Figure(figsize=figsize, dpi=dpi, layout="constrained")
    scene = _Scene(fig.add_subplot(), x, radius_m, queues=True, legend=True, colorbar=True)
    scene.update(frames[0])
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
