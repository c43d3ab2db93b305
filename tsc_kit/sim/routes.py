"""A user's scenario files, read before SUMO starts: the .sumocfg and the demand of route files.

* :func:`read_sumocfg` takes the net, route and additional files and the begin time from a SUMO
  configuration (paths relative to the configuration's folder, as SUMO reads them).
* :func:`read_streams` turns route files into *streams*: every ``<vehicle>``, ``<trip>`` and
  ``<flow>`` (begin, end, period, probability, vehsPerHour, number) as (from edge, to edge,
  begin, end, vehicles). :func:`check_route_files` uses them to refuse a route file whose vehicles
  all depart outside the episode (a silent, empty episode otherwise); :func:`stream_rates` gives the
  demand the fixed-time plan (Webster) is computed for.

Introduced in notebook 06.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Stream:
    """Vehicles departing between `begin` and `end` (s) on a route through `edges`."""

    edges: tuple[str, ...]  # the route's edges (only the first and last for a trip or flow with from/to)
    begin: float
    end: float  # == begin for a single vehicle
    vehicles: float  # how many depart in [begin, end] (a probability flow: the expected number)

    def within(self, start: float, stop: float) -> float:
        """Vehicles of the stream departing in [start, stop), spread evenly over its interval."""
        if self.end <= self.begin:
            return self.vehicles if start <= self.begin < stop else 0.0
        overlap = max(0.0, min(stop, self.end) - max(start, self.begin))
        return self.vehicles * overlap / (self.end - self.begin)


def _xml_root(path: Path, what: str, tag: str) -> ET.Element:
    if not path.is_file():
        raise FileNotFoundError(f"{what} {path} does not exist; pass the path of a {tag} file.")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as error:
        raise ValueError(f"{what} {path} is not valid XML: {error}") from None
    return root


def read_sumocfg(path: str | Path) -> dict:
    """The files and begin time of a SUMO configuration: net_file, route_files, additional_files, begin_s."""
    path = Path(path)
    root = _xml_root(path, "SUMO configuration", ".sumocfg")
    if root.tag not in ("configuration", "sumoConfiguration"):
        raise ValueError(f"{path} has root <{root.tag}>; a SUMO configuration has <configuration>.")

    def value(*names: str) -> str | None:
        for name in names:
            element = root.find(f".//{name}")
            if element is not None and element.get("value"):
                return element.get("value")
        return None

    def files(*names: str) -> tuple[Path, ...]:
        text = value(*names) or ""
        return tuple((path.parent / f.strip()).resolve() for f in text.replace(" ", ",").split(",") if f.strip())

    net = files("net-file", "n")
    if not net:
        raise ValueError(f"{path} names no network (<net-file value=...>): add one, or pass net_file=.")
    begin = value("begin", "b")
    return {"net_file": net[0], "route_files": files("route-files", "r"),
            "additional_files": files("additional-files", "a"), "begin_s": float(begin) if begin else 0.0}


def _time(text: str | None, default: float) -> float:
    try:
        return float(text) if text is not None else default
    except ValueError:  # "triggered", "now", "begin"...: not a time the check can use
        return default


def read_streams(route_files: Iterable[str | Path]) -> list[Stream]:
    """Every vehicle, trip and flow of the route files as a :class:`Stream`."""
    streams = []
    for path in map(Path, route_files):
        root = _xml_root(path, "route file", ".rou.xml")
        if root.tag != "routes":
            raise ValueError(f"route file {path} has root <{root.tag}>; a SUMO route file has <routes>.")
        named = {r.get("id"): tuple((r.get("edges") or "").split()) for r in root.iter("route") if r.get("id")}
        for element in root:
            if element.tag not in ("vehicle", "trip", "flow"):
                continue
            inner = element.find("route")
            route = element.get("route")
            if inner is not None:
                edges = tuple((inner.get("edges") or "").split())
            elif route in named:
                edges = named[route]
            else:
                edges = tuple(e for e in (element.get("from"), element.get("to")) if e)
            if element.tag != "flow":
                depart = _time(element.get("depart"), math.nan)
                if not math.isnan(depart):
                    streams.append(Stream(edges, depart, depart, 1.0))
                continue
            begin = _time(element.get("begin"), 0.0)
            end = _time(element.get("end"), math.inf)
            number = _time(element.get("number"), math.nan)
            period = _time(element.get("period") or element.get("repetitionOffset"), math.nan)
            per_hour = _time(element.get("vehsPerHour"), math.nan)
            probability = _time(element.get("probability"), math.nan)
            rate = (1.0 / period if period > 0 else per_hour / 3600.0 if per_hour > 0 else
                    probability if probability > 0 else math.nan)  # vehicles per second
            if not math.isnan(number):
                end = min(end, begin + number / rate) if rate > 0 else (begin if math.isinf(end) else end)
                streams.append(Stream(edges, begin, end, number))
            elif rate > 0 and not math.isinf(end):
                streams.append(Stream(edges, begin, end, rate * (end - begin)))
            elif rate > 0:
                streams.append(Stream(edges, begin, begin + 24 * 3600.0, rate * 24 * 3600.0))
    return streams


def check_route_files(route_files: Sequence[str | Path], edges: set[str], begin_s: float,
                      episode_s: float) -> list[Stream]:
    """Refuse route files that use unknown edges or send no vehicle during [begin_s, begin_s + episode_s);
    returns their streams (read once: the controllers that plan from the demand use them)."""
    streams = read_streams(route_files)
    names = ", ".join(Path(p).name for p in route_files)
    for stream in streams:
        unknown = [e for e in stream.edges if e not in edges]
        if unknown:
            raise ValueError(f"route file {names} uses edges {unknown} that the network lacks.")
    if streams and sum(s.within(begin_s, begin_s + episode_s) for s in streams) == 0:
        first = min(s.begin for s in streams)
        raise ValueError(f"no vehicle of {names} departs during the episode [{begin_s:g}, {begin_s + episode_s:g}) s: "
                         f"the first departs at {first:g} s. Pass begin_s={first:g} (or a .sumocfg with its begin).")
    return streams


def stream_rates(streams: Sequence[Stream], pairs: Iterable[tuple[str, str]], begin_s: float,
                 episode_s: float) -> dict[tuple[str, str], float]:
    """Vehicles per hour of each (incoming edge, outgoing edge) pair during the episode."""
    rates = dict.fromkeys(pairs, 0.0)
    for stream in streams:
        for pair in zip(stream.edges, stream.edges[1:]):
            if pair in rates:
                rates[pair] += stream.within(begin_s, begin_s + episode_s) * 3600.0 / episode_s
    return rates
