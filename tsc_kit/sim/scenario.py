"""The nets: the intersection and the network, read with sumolib. Introduced in notebook 01.

* :class:`Intersection` reads any SUMO net with one traffic light: its incoming and outgoing lanes,
  the movements through it and the green phases of its signal program.
* :class:`Network` reads a net with several: its signals and the routes through it.
* :func:`read_net` and :func:`build_net` read (once) and build the shipped nets.

The vehicle mixes and the seeded demand are :mod:`tsc_kit.sim.demand`.
"""

from __future__ import annotations

import functools
import subprocess
import xml.etree.ElementTree as ET
import xml.sax
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..timing import yellow_between
from .paths import ASSETS
from .sumo import binary

NET_FILE = ASSETS / "intersection.net.xml"
PROTECTED_LEFT = ASSETS / "protected_left"  # a second junction: four greens, a 7:00 morning peak
NETS = {  # the shipped nets, each built by netconvert from plain XML sources <folder>/src/<name>.*.xml
    "intersection": ASSETS,
    "protected_left": PROTECTED_LEFT,
    "arterial3": ASSETS / "arterial3",  # three signals A1-A3 on a west-east corridor, 300 m apart
    "grid2x2": ASSETS / "grid2x2",  # four signals G11-G22 (row, column) on a 300 m grid
}
NET_SOURCES = {"--node-files": "nod", "--edge-files": "edg", "--connection-files": "con", "--tllogic-files": "tll"}

CAR_SPACE_M = 7.5  # a passenger car's length (5 m) plus its minimum gap (2.5 m)

# ----------------------------------------------------------------------------- the intersection
def _not_a_net(path: Path) -> str | None:
    """What makes `path` plainly not a SUMO network, in words (None if its root looks like one)."""
    try:
        with open(path, "rb") as f:
            _, root = next(ET.iterparse(f, events=("start",)))
    except (ET.ParseError, StopIteration) as error:
        return f"it is not XML ({error or 'empty file'})"
    if root.tag != "net":
        return f"its root element is <{root.tag}>, not <net> (a route, configuration or other SUMO file?)"
    if "version" not in root.attrib:
        return "its <net> element has no version attribute, which netconvert always writes"
    return None


@dataclass(frozen=True)
class Movement:
    """One way through the intersection, from an incoming lane to an outgoing lane."""

    in_lane: int  # index into Intersection.in_lanes
    out_lane: int  # index into Intersection.out_lanes
    link: int  # the signal's link index
    direction: str  # SUMO's dir: s, l, r (L, R partial, t turnaround)


@dataclass(frozen=True)
class Intersection:
    """The static description of a one-traffic-light SUMO net, read with sumolib."""

    net_file: Path
    tl_id: str
    in_lanes: tuple[str, ...]
    out_lanes: tuple[str, ...]
    in_capacity: np.ndarray  # vehicles that fit on each incoming lane: length / CAR_SPACE_M
    out_capacity: np.ndarray
    movements: tuple[Movement, ...]
    greens: tuple[str, ...]  # signal state of each green phase; the action picks one
    routes: tuple[tuple[str, str, str], ...]  # (from edge, to edge, direction) for the demand
    yellows: dict = field(default_factory=dict)  # (green, next green) -> the program's own yellow state
    program_id: str = "0"  # the net's own (static) program
    # per incoming lane, the lanes before it that its detectors also cover: (lane, metres from that lane's
    # end to the stop line); empty unless the lane is shorter than APPROACH_M (see approach_lanes)
    approaches: tuple[tuple[tuple[str, float], ...], ...] = ()

    def yellow(self, green: int, target: int) -> str:
        """Yellow state between two greens: the program's own where it has one, else the links that
        lose their green show yellow."""
        return self.yellows.get((green, target)) or yellow_between(self.greens[green], self.greens[target])

    def served(self, green: int) -> list[Movement]:
        """Movements that have green (G or g) in a green phase."""
        return [m for m in self.movements if self.greens[green][m.link] in "Gg"]

    # the demand's view of the scene (a Network has the same three)
    intersections = property(lambda self: (self,))

    def route_edges(self, a: str, b: str) -> tuple[str, ...]:
        return (a, b)

    def route_share(self, a: str, b: str) -> float:
        return 1.0

    @classmethod
    def from_net(cls, net_file: str | Path = NET_FILE, tl_id: str | None = None) -> Intersection:
        """Parse `net_file`; a clear ValueError if it is missing, malformed or not one signal.

        A net with several signals needs `tl_id`, the one to read (``make_network_env`` reads them all).
        """
        path = Path(net_file)
        net = read_net(path)
        lights = net.getTrafficLights()
        if tl_id is None and len(lights) > 1:
            raise ValueError(f"net file {path} has {len(lights)} traffic lights "
                             f"({', '.join(sorted(t.getID() for t in lights))}); make_env controls one. For a "
                             "network of signals use tsc_kit.make_network_env(net_file=...), one agent per signal.")
        if not lights:
            raise ValueError(f"net file {path} has no traffic light; tsc_kit controls signalised junctions. Give "
                             "the junction type=\"traffic_light\" in the nodes file and rebuild it with netconvert.")
        by_id = {t.getID(): t for t in lights}
        if tl_id is not None and tl_id not in by_id:
            raise ValueError(f"net file {path} has no traffic light {tl_id!r}; its signals are {sorted(by_id)}.")
        tls = by_id[tl_id] if tl_id is not None else lights[0]
        links = sorted(tls.getConnections(), key=lambda c: c[2])
        in_lanes = tuple(dict.fromkeys(c[0].getID() for c in links))
        out_lanes = tuple(dict.fromkeys(c[1].getID() for c in links))
        lane_length = {c[i].getID(): c[i].getLength() for c in links for i in (0, 1)}
        directions = {}
        for edge in net.getEdges():
            for conns in edge.getOutgoing().values():
                for conn in conns:
                    if conn.getTLSID() == tls.getID():
                        directions[conn.getTLLinkIndex()] = conn.getDirection()
        movements = tuple(
            Movement(in_lanes.index(a.getID()), out_lanes.index(b.getID()), k, directions.get(k, "s"))
            for a, b, k in links
        )
        programs = tls.getPrograms()
        program_id = next(iter(programs), "0")
        phases = [p.state for p in programs[program_id].getPhases()] if programs else []
        is_green = lambda state: "y" not in state and any(s in "Gg" for s in state)
        greens = tuple(dict.fromkeys(p for p in phases if is_green(p)))
        if len(greens) < 2:
            raise ValueError(f"traffic light {tls.getID()} in {path} has {len(greens)} green phase(s); the "
                             "agent chooses between greens, so the program needs at least two.")
        yellows = {}  # the first yellow after each green, before the next green of the program
        for k, state in enumerate(phases):
            if is_green(state):
                after = phases[k + 1:] + phases[:k + 1]
                nxt = next(j for j, p in enumerate(after) if is_green(p))
                yellow = next((p for p in after[:nxt] if "y" in p), None)
                if yellow and after[nxt] != state:
                    yellows[(greens.index(state), greens.index(after[nxt]))] = yellow
        routes = tuple(dict.fromkeys(
            (a.getEdge().getID(), b.getEdge().getID(), m.direction.lower())
            for (a, b, _), m in zip(links, movements) if m.direction != "t"
        ))
        approaches = tuple(approach_lanes(net, lane) for lane in in_lanes)
        covered = {x: lane_length[x] + sum(net.getLane(u).getLength() for u, _ in a)
                   for x, a in zip(in_lanes, approaches)}
        capacity = lambda lanes, length: np.array([max(length[x] / CAR_SPACE_M, 1.0) for x in lanes])
        return cls(path, tls.getID(), in_lanes, out_lanes, capacity(in_lanes, covered),
                   capacity(out_lanes, lane_length), movements, greens, routes, yellows, program_id,
                   approaches if any(approaches) else ())



APPROACH_M = 200.0  # what a signal's detectors cover upstream of the stop line (RESCO's max_distance)


def approach_lanes(net, lane_id: str, reach_m: float = APPROACH_M) -> tuple[tuple[str, float], ...]:
    """The lanes before incoming lane `lane_id` within `reach_m` of its stop line, up to the previous
    signal: (lane, metres from its end to the stop line). Real maps (RESCO's Ingolstadt) cut an approach
    into lanes of a few metres; a signal that saw only the last one would miss its queue. Lanes of the
    kit's own nets are long enough: they get none."""
    found, frontier = {}, [(net.getLane(lane_id), 0.0)]
    while frontier:
        lane, offset = frontier.pop(0)
        offset += lane.getLength()
        if offset >= reach_m or lane.getEdge().getFromNode().getType().startswith("traffic_light"):
            continue
        for c in lane.getIncomingConnections():  # not a U-turn: those vehicles come from the other side
            before = c.getFromLane()
            if c.getDirection() != "t" and before.getID() not in found and before.getID() != lane_id:
                found[before.getID()] = offset
                frontier.append((before, offset))
    return tuple(found.items())


@dataclass(frozen=True)
class Network:
    """A net with several signals: one :class:`Intersection` per traffic light, and the routes of
    the kit's demand across it. Notebook 08.

    The demand's routes run from every entry at the network's edge to every exit (no U-turns), by
    the shortest path. A route's rate is drawn from :data:`~tsc_kit.sim.demand.DEMAND_RANGES` by the direction of its
    first turn (through, left, right), divided among the routes that share that first movement: so
    every entry's first movements carry the single intersection's demand, and what turns in from the
    side streets adds to it downstream.
    """

    net_file: Path
    intersections: tuple[Intersection, ...]
    routes: tuple[tuple[str, str, str], ...]  # (entry edge, exit edge, direction of the first turn)
    paths: dict  # (entry, exit) -> the route's edges
    shares: dict  # (entry, exit) -> 1 / the routes sharing its first movement

    @property
    def tl_ids(self) -> tuple[str, ...]:
        return tuple(x.tl_id for x in self.intersections)

    def route_edges(self, a: str, b: str) -> tuple[str, ...]:
        return self.paths[(a, b)]

    def route_share(self, a: str, b: str) -> float:
        return self.shares[(a, b)]

    @classmethod
    def from_net(cls, net_file: str | Path) -> Network:
        """Every signal of `net_file` and the demand's routes; a clear ValueError if it has no signal."""
        path = Path(net_file)
        net = read_net(path)
        lights = sorted(t.getID() for t in net.getTrafficLights())
        if not lights:
            raise ValueError(f"net file {path} has no traffic light; a network env has one agent per signal. "
                             "Give junctions type=\"traffic_light\" in the nodes file and rebuild with netconvert.")
        intersections = tuple(Intersection.from_net(path, tl) for tl in lights)
        edges = [e for e in net.getEdges() if e.allows("passenger")]
        neighbours = lambda node: ({e.getFromNode() for e in node.getIncoming()}
                                   | {e.getToNode() for e in node.getOutgoing()})
        fringe = lambda node: len(neighbours(node)) == 1  # a dead end: where the network meets the world
        entries = [e for e in edges if fringe(e.getFromNode())]
        exits = [e for e in edges if fringe(e.getToNode())]
        first, paths = {}, {}
        for a in entries:
            for b in exits:
                if b.getToNode() is a.getFromNode():
                    continue  # a U-turn
                route, _ = net.getShortestPath(a, b)
                if route and len(route) >= 2:
                    ids = tuple(e.getID() for e in route)
                    paths[(ids[0], ids[-1])] = ids
                    first[(ids[0], ids[-1])] = (ids[0], ids[1], a.getConnections(route[1])[0].getDirection().lower())
        if not paths:
            raise ValueError(f"net file {path}: no route leads from an entry at the network's edge to an exit.")
        sharing = {}
        for movement in first.values():
            sharing[movement] = sharing.get(movement, 0) + 1
        routes = tuple((a, b, first[(a, b)][2]) for a, b in paths)
        shares = {key: 1.0 / sharing[first[key]] for key in paths}
        return cls(path, intersections, routes, paths, shares)

@functools.lru_cache(maxsize=16)
def _read_net(path: Path, mtime: float):
    import sumolib  # lazy: sumolib adds ~80 ms to import tsc_kit

    problem = _not_a_net(path)
    if problem is None:
        try:
            return sumolib.net.readNet(str(path), withPrograms=True, withInternal=False)
        except KeyError as error:  # sumolib reads attributes as attrs[name]
            problem = f"an element lacks the attribute {error}, which every SUMO network has"
        except xml.sax.SAXParseException as error:
            problem = f"it is not well-formed XML ({error})"
        except Exception as error:  # ValueErrors... on a damaged file
            problem = f"sumolib cannot read it ({type(error).__name__}: {error})"
    raise ValueError(f"net file {path} is not a SUMO network (.net.xml): {problem}. SUMO networks "
                     "are written by netconvert.")


def read_net(net_file: str | Path):
    """The sumolib net of `net_file` (read once per version of the file); a clear error if it is not one."""
    path = Path(net_file).resolve()
    if not path.is_file():
        raise FileNotFoundError(f"net file {net_file} does not exist; pass the path of a .net.xml.")
    return _read_net(path, path.stat().st_mtime)


def count_signals(net_file: str | Path) -> int:
    """How many traffic lights a net has (read once per file)."""
    return len(read_net(net_file).getTrafficLights())


def build_net(name: str = "intersection", out_file: str | Path | None = None) -> Path:
    """Rebuild a shipped net (:data:`NETS`) from its plain XML sources with netconvert."""
    folder = NETS[name]
    out_file = Path(out_file) if out_file is not None else folder / f"{name}.net.xml"
    args = [str(binary("netconvert"))]
    for option, kind in NET_SOURCES.items():
        source = folder / "src" / f"{name}.{kind}.xml"
        if source.is_file():
            args += [option, str(source)]
    args += ["--output-file", str(out_file), "--no-warnings", "--xml-validation", "never"]
    subprocess.run(args, check=True, capture_output=True, text=True)
    return Path(out_file)
