"""The vehicle mixes and the seeded demand. Introduced in notebook 01.

* A *mix* says which vehicle types enter and their masses: ``{"car": (share, mass_kg), ...}``.
  The types themselves (length, acceleration, emission class) live in ``sumo_assets/vtypes.xml``.
* :func:`write_demand` turns a seed into a route file for a scene (an
  :class:`~tsc_kit.sim.scenario.Intersection` or a :class:`~tsc_kit.sim.scenario.Network`): the arrival
  rate of every route is drawn from :data:`DEMAND_RANGES`, then Poisson departures over the episode.
  Same seed, same file.
"""

from __future__ import annotations

import functools
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from .paths import ASSETS

VTYPES_FILE = ASSETS / "vtypes.xml"

# Arrival rate of each movement in vehicles per hour, drawn uniformly per episode, by the
# movement's direction: s = through, l = left, r = right. Calibrated so that a good controller
# completes about 600-700 vehicles in 1000 s (the regime of the paper's Table I).
DEMAND_RANGES = {"s": (300.0, 500.0), "l": (50.0, 150.0), "r": (50.0, 150.0)}

MIXES = {  # the paper's two traffic mixes: type -> (share, mass in kg)
    "homogeneous": {"car": (1.0, 1500.0)},
    "heterogeneous": {
        "car": (0.50, 1500.0),
        "truck": (0.20, 8000.0),
        "bus": (0.15, 12000.0),
        "motorcycle": (0.15, 200.0),
    },
}


# ----------------------------------------------------------------------------- vehicle mixes
@functools.cache
def vehicle_types(vtypes_file: str | Path = VTYPES_FILE) -> dict[str, dict[str, str]]:
    """The vType definitions of `vtypes_file`: id -> XML attributes (read once)."""
    root = ET.parse(vtypes_file).getroot()
    return {v.get("id"): dict(v.attrib) for v in root.iter("vType")}


def resolve_mix(traffic: str | dict) -> dict[str, tuple[float, float]]:
    """A mix name or a user mix -> {type: (share, mass_kg)}, checked before SUMO sees it.

    A user mix maps vehicle types of ``sumo_assets/vtypes.xml`` to a share, or to (share, mass_kg).
    """
    if isinstance(traffic, str):
        if traffic not in MIXES:
            raise ValueError(f"unknown traffic {traffic!r}; choose one of {sorted(MIXES)} or pass "
                             "a mix such as {'car': (0.7, 1500), 'truck': (0.3, 8000)}.")
        return dict(MIXES[traffic])
    known = vehicle_types()
    mix = {}
    for name, value in dict(traffic).items():
        if name not in known:
            raise ValueError(f"unknown vehicle type {name!r} in the mix; known types: {sorted(known)}.")
        share, mass = value if isinstance(value, (tuple, list)) else (value, float(known[name]["mass"]))
        if not share >= 0 or not mass > 0:
            raise ValueError(f"vehicle type {name!r}: share must be >= 0 and mass > 0 kg, got "
                             f"share={share}, mass={mass}.")
        mix[name] = (float(share), float(mass))
    total = sum(share for share, _ in mix.values())
    if not mix or abs(total - 1.0) > 1e-6:
        raise ValueError(f"the shares of the mix sum to {total:g}; they must sum to 1.")
    return mix


# ----------------------------------------------------------------------------- demand
def draw_rates(seed: int, scene, ranges: dict = DEMAND_RANGES) -> dict:
    """Arrival rate (veh/h) of every route, drawn uniformly from `ranges` by direction (a Network's
    routes get their share of it)."""
    rng = np.random.default_rng([seed, 0])
    return {(a, b): rng.uniform(*ranges[d]) * scene.route_share(a, b) for a, b, d in scene.routes}


def write_demand(path: str | Path, seed: int, scene, mix: dict,
                 duration_s: int, ranges: dict = DEMAND_RANGES, begin_s: float = 0.0) -> int:
    """Write the route file of episode `seed`: Poisson departures for every route during
    [begin_s, begin_s + duration_s). Returns the count."""
    rates = draw_rates(seed, scene, ranges)
    rng = np.random.default_rng([seed, 1])
    names, shares = list(mix), np.array([share for share, _ in mix.values()])
    departures = []
    for (a, b), rate in rates.items():
        n = rng.poisson(rate * duration_s / 3600.0)
        for t in rng.uniform(0.0, duration_s, n):
            departures.append((round(float(t), 1), a, b))
    departures.sort()
    types = rng.choice(len(names), size=len(departures), p=shares / shares.sum())

    known = vehicle_types()
    lines = ["<routes>"]
    for name, (_, mass) in mix.items():
        attrs = {**known[name], "mass": f"{mass:g}"}
        lines.append("    <vType " + " ".join(f'{k}="{v}"' for k, v in attrs.items()) + "/>")
    for a, b in rates:
        lines.append(f'    <route id="{a}.{b}" edges="{" ".join(scene.route_edges(a, b))}"/>')
    for k, ((t, a, b), ty) in enumerate(zip(departures, types)):
        lines.append(f'    <vehicle id="{k}" type="{names[ty]}" route="{a}.{b}" depart="{t + begin_s:.1f}" '
                     'departLane="best" departSpeed="max"/>')
    lines.append("</routes>")
    Path(path).write_text("\n".join(lines) + "\n")
    return len(departures)
