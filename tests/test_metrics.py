"""Episode metrics against SUMO's own outputs (tripinfo and emission output)."""

import xml.etree.ElementTree as ET

import libsumo
import numpy as np
import pytest

import tsc_kit


@pytest.fixture(scope="module")
def episode(tmp_path_factory):
    out = tmp_path_factory.mktemp("sumo_out")
    env = tsc_kit.make_env(traffic="heterogeneous", sumo_args=(
        "--tripinfo-output", str(out / "trips.xml"), "--emission-output", str(out / "emissions.xml"),
        "--device.emissions.probability", "1"))
    env.reset(seed=5)
    rng = np.random.default_rng(1)
    truncated = False
    while not truncated:
        _, _, _, truncated, info = env.step(int(rng.integers(2)))
    inside, waiting_inside = env.in_simulation(lambda: (  # where the env's SUMO runs
        libsumo.vehicle.getIDList(), sum(map(libsumo.vehicle.getAccumulatedWaitingTime, libsumo.vehicle.getIDList()))))
    series = env.series()
    env.close()  # SUMO writes and closes its output files
    trips = ET.parse(out / "trips.xml").getroot().findall("tripinfo")
    co2_mg = sum(float(e.get("CO2")) for _, e in ET.iterparse(out / "emissions.xml") if e.tag == "vehicle")
    return info, series, trips, len(inside), waiting_inside, co2_mg


def test_throughput_and_travel_time_match_tripinfo(episode):
    info, _, trips, *_ = episode
    assert info["throughput"] == len(trips) > 500
    assert info["travel_time_s"] == pytest.approx(np.mean([float(t.get("duration")) for t in trips]), abs=1e-9)


def test_waiting_time_matches_sumo_accumulated_waiting(episode):
    info, _, trips, n_inside, waiting_inside, _ = episode
    total = sum(float(t.get("waitingTime")) for t in trips) + waiting_inside
    assert info["waiting_time_s"] == pytest.approx(total / (len(trips) + n_inside), rel=1e-9)


def test_co2_matches_emission_output(episode):
    info, *_, co2_mg = episode
    assert info["co2_g"] == pytest.approx(co2_mg / 1000.0, rel=1e-6)


def test_series_ends_on_the_metrics(episode):
    info, series, *_ = episode
    last = series.iloc[-1]
    assert len(series) == 1000 and last["time_s"] == 1000
    for name in ("waiting_time_s", "throughput", "travel_time_s", "co2_g"):
        assert last[name] == pytest.approx(info[name], rel=1e-12), name
    assert series["queue_length"].mean() == pytest.approx(info["queue_length"])
    assert np.all(np.diff(series["throughput"]) >= 0) and np.all(np.diff(series["co2_g"]) >= 0)


def test_backlog_counts_vehicles_that_could_not_enter():
    env = tsc_kit.make_env(seed=1000000, episode_s=500)
    env.reset()
    truncated = False
    while not truncated:  # always ask for North-South: East-West waits up to 50 s each cycle
        _, _, _, truncated, starved = env.step(0)
    env.reset(seed=1000000)
    k = 0
    truncated = False
    while not truncated:
        _, _, _, truncated, fair = env.step((k // 4) % 2)
        k += 1
    env.close()
    assert starved["backlog"] > 20 and fair["backlog"] == 0
    assert starved["throughput"] < fair["throughput"]


def test_delay_counts_every_vehicle_due_and_matches_tripinfo(tmp_path):
    """delay_s = time loss + insertion delay over every vehicle due, the backlog included."""
    trips_file = tmp_path / "trips.xml"
    env = tsc_kit.make_env(traffic="heterogeneous", episode_s=400, demand_scale=2.0, sumo_args=(
        "--tripinfo-output", str(trips_file), "--tripinfo-output.write-unfinished"))
    info = tsc_kit.run_episode(env, lambda s: 0, seed=1_000_001)  # East-West starves: a backlog builds up
    pending, pending_delay = env.in_simulation(lambda: (  # where the env's SUMO runs
        libsumo.simulation.getPendingVehicles(),
        sum(map(libsumo.vehicle.getDepartDelay, libsumo.simulation.getPendingVehicles()))))
    env.close()  # SUMO writes the trips, the unfinished ones included
    trips = ET.parse(trips_file).getroot().findall("tripinfo")
    on_road = [t for t in trips if t.get("vaporized") or float(t.get("arrival")) < 0]
    assert info["backlog"] == len(pending) > 20 and len(on_road) > 0
    lost = sum(float(t.get("timeLoss")) + float(t.get("departDelay")) for t in trips) + pending_delay
    assert info["delay_s"] == pytest.approx(lost / (len(trips) + len(pending)), rel=1e-3)
    assert info["delay_s"] > info["waiting_time_s"]  # waiting time leaves the backlog out


# ----------------------------------------------------------------------------- the registry
def test_every_metric_column_has_one_entry_and_the_old_constants_follow_it():
    from tsc_kit.reporting import plots, tables
    from tsc_kit.sim.metrics import METRIC_INFO, PAPER_METRICS, info
    from tsc_kit.studies import regimes, report

    assert set(tsc_kit.METRICS) | {"co2_per_trip_g"} == set(METRIC_INFO)
    assert all(name == m.name for name, m in METRIC_INFO.items())
    assert PAPER_METRICS == tuple(plots.FIGURES) == (
        "waiting_time_s", "queue_length", "throughput", "travel_time_s", "co2_g")
    assert tables.TABLE_COLUMNS[2] == ("throughput", "Throughput", 0, True)
    assert [c for c, *_ in tables.TABLE_COLUMNS] == [*PAPER_METRICS, "delay_s"]
    assert [m for m in METRIC_INFO if METRIC_INFO[m].larger_better] == ["throughput"]
    assert {m for m in METRIC_INFO if METRIC_INFO[m].backlog_blind} == {"co2_g", "co2_per_trip_g", "throughput"}
    assert regimes.MAP_METRICS["throughput"] == ("throughput (vehicles)", True)
    assert set(report.COLUMNS) <= set(METRIC_INFO)
    assert info("unknown") == tsc_kit.sim.metrics.Metric("unknown", "unknown")  # named by itself, 1 decimal, smaller


def test_co2_per_trip_is_derived_once_and_none_without_a_completed_trip():
    import pandas as pd

    from tsc_kit.sim.metrics import with_derived

    rows = pd.DataFrame({"co2_g": [1000.0, 500.0], "throughput": [10, 0]})
    out = with_derived(rows)
    assert out["co2_per_trip_g"].iloc[0] == 100.0 and np.isnan(out["co2_per_trip_g"].iloc[1])
    assert list(rows.columns) == ["co2_g", "throughput"]  # the rows given are left as they were
