"""The intersection assets, the vehicle mixes and the seeded demand."""

import math
import re
import xml.etree.ElementTree as ET

import pytest

from tsc_kit.sim import demand, scenario
from tsc_kit.sim.demand import draw_rates, resolve_mix, write_demand
from tsc_kit.sim.scenario import Intersection


def without_header(text: str) -> str:
    return re.sub(r"<!--.*?-->", "", text, count=1, flags=re.S)


@pytest.mark.parametrize("name", list(scenario.NETS))
def test_committed_nets_match_their_sources(name, tmp_path):
    rebuilt = scenario.build_net(name, tmp_path / "rebuilt.net.xml").read_text()
    committed = scenario.NETS[name] / f"{name}.net.xml"
    assert without_header(rebuilt) == without_header(committed.read_text())


@pytest.mark.parametrize("name, tl_ids", [("arterial3", ["A1", "A2", "A3"]), ("grid2x2", ["G11", "G12", "G21", "G22"])])
def test_shipped_networks_have_their_signals(name, tl_ids):
    import sumolib

    net = sumolib.net.readNet(str(scenario.NETS[name] / f"{name}.net.xml"), withPrograms=True)
    assert sorted(t.getID() for t in net.getTrafficLights()) == tl_ids
    for tl in net.getTrafficLights():
        assert len({a.getID() for a, _, _ in tl.getConnections()}) == 8
        (program,) = tl.getPrograms().values()
        assert len([p for p in program.getPhases() if "G" in p.state]) == 2
    inner = [e for e in net.getEdges() if {e.getFromNode().getID(), e.getToNode().getID()} <= set(tl_ids)]
    assert len(inner) == {"arterial3": 4, "grid2x2": 8}[name]  # both ways between neighbouring signals
    for e in inner:
        assert math.dist(e.getFromNode().getCoord(), e.getToNode().getCoord()) == pytest.approx(300.0)


def test_intersection_is_four_arms_two_phases():
    x = Intersection.from_net()
    assert len(x.in_lanes) == 8 and len(x.out_lanes) == 8
    assert len(x.greens) == 2
    assert {d for _, _, d in x.routes} == {"s", "l", "r"} and len(x.routes) == 12
    north_south = {x.in_lanes[m.in_lane][:3] for m in x.served(0)}
    assert north_south == {"N2C", "S2C"}
    assert x.yellow(0, 1).count("y") == 8


def test_vehicle_types_have_the_papers_masses():
    types = demand.vehicle_types()
    assert {k: float(v["mass"]) for k, v in types.items()} == {
        "car": 1500.0, "truck": 8000.0, "bus": 12000.0, "motorcycle": 200.0}
    assert all(v["emissionClass"].startswith("HBEFA4/") for v in types.values())


def test_mixes():
    het = resolve_mix("heterogeneous")
    assert {k: s for k, (s, _) in het.items()} == {"car": 0.5, "truck": 0.2, "bus": 0.15, "motorcycle": 0.15}
    assert resolve_mix({"car": 0.6, "bus": (0.4, 15000)}) == {"car": (0.6, 1500.0), "bus": (0.4, 15000.0)}
    with pytest.raises(ValueError, match="sum to 0.9"):
        resolve_mix({"car": 0.5, "truck": 0.4})
    with pytest.raises(ValueError, match="mass > 0"):
        resolve_mix({"car": (1.0, 0)})
    with pytest.raises(ValueError, match="unknown vehicle type 'tank'"):
        resolve_mix({"tank": 1.0})
    with pytest.raises(ValueError, match="heterogeneous.*homogeneous"):
        resolve_mix("mixed")


def test_same_seed_same_demand_other_seed_other_demand(tmp_path):
    x, mix = Intersection.from_net(), resolve_mix("heterogeneous")
    a, b, c = (tmp_path / f"{k}.rou.xml" for k in "abc")
    write_demand(a, 7, x, mix, 1000)
    write_demand(b, 7, x, mix, 1000)
    write_demand(c, 8, x, mix, 1000)
    assert a.read_text() == b.read_text() != c.read_text()
    assert draw_rates(7, x) != draw_rates(8, x)


def test_demand_rates_stay_in_their_ranges_and_types_follow_the_mix(tmp_path):
    x = Intersection.from_net()
    for seed in range(20):
        for (a, b), rate in draw_rates(seed, x).items():
            direction = next(d for f, t, d in x.routes if (f, t) == (a, b))
            low, high = demand.DEMAND_RANGES[direction]
            assert low <= rate <= high
    path = tmp_path / "d.rou.xml"
    counts = {}
    for seed in range(5):
        write_demand(path, seed, x, resolve_mix("heterogeneous"), 1000)
        for v in ET.parse(path).getroot().iter("vehicle"):
            counts[v.get("type")] = counts.get(v.get("type"), 0) + 1
    total = sum(counts.values())
    assert abs(counts["car"] / total - 0.5) < 0.03 and abs(counts["truck"] / total - 0.2) < 0.03
    assert 2500 < total < 4000  # about 700 vehicles per 1000 s episode
