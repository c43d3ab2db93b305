"""tsc_kit.reporting.emissions: per-vehicle CO2 adds up to the env's metric; CO2 per class; the mass hardly
matters to SUMO."""

import numpy as np
import pandas as pd
import pytest

import tsc_kit
from tsc_kit.reporting import emissions
from tsc_kit.reporting.emissions import CLASS_COLUMNS, VehicleRecorder

SHORT = {"episode_s": 200}


@pytest.fixture(scope="module")
def episode():
    return emissions.record_vehicles("fixed-time", "heterogeneous", seed=1_000_003, **SHORT)


def test_the_vehicles_add_up_to_the_episode_metrics(episode):
    metrics, vehicles = episode
    assert list(vehicles.columns) == list(emissions.VEHICLE_COLUMNS)
    assert vehicles["co2_g"].sum() == pytest.approx(metrics["co2_g"], rel=1e-9)
    assert vehicles["completed"].sum() == metrics["throughput"]
    assert vehicles["waiting_s"].mean() == pytest.approx(metrics["waiting_time_s"], rel=1e-9)
    assert set(vehicles["type"]) == set(tsc_kit.MIXES["heterogeneous"])
    assert (vehicles["last_s"] >= vehicles["depart_s"]).all() and vehicles["vehicle"].is_unique


def test_the_same_episode_as_evaluate(episode):
    metrics, _ = episode
    row = tsc_kit.evaluate("fixed-time", "heterogeneous", seeds=[1_000_003], **SHORT).rows.iloc[0]
    assert {k: row[k] for k in metrics} == metrics


def test_class_table(episode):
    _, vehicles = episode
    table = emissions.class_table(vehicles, ["car", "truck", "bus", "motorcycle", "bicycle"])
    assert list(table.index) == ["car", "truck", "bus", "motorcycle", "bicycle"]
    assert table.loc["bicycle", "vehicles"] == 0 and np.isnan(table.loc["bicycle", "co2_per_vehicle_g"])
    assert table["vehicles"].sum() == len(vehicles) and table["co2_g"].sum() == pytest.approx(vehicles.co2_g.sum())
    per_vehicle = table["co2_per_vehicle_g"]
    assert per_vehicle["bus"] > per_vehicle["car"] > per_vehicle["motorcycle"]
    assert per_vehicle["truck"] > per_vehicle["car"]


def test_co2_by_class_and_summary():
    by_class = pd.concat([emissions.co2_by_class(p, seeds=[1_000_000, 1_000_001], **SHORT)
                          for p in ("max-pressure", "fixed-time")], ignore_index=True)
    assert list(by_class.columns) == list(CLASS_COLUMNS) and len(by_class) == 2 * 2 * 4
    totals = by_class.groupby(["method", "eval_seed"])["co2_g"].sum()
    rows = tsc_kit.evaluate("max-pressure", "heterogeneous", seeds=[1_000_000, 1_000_001], **SHORT).rows
    assert totals["max-pressure"].to_numpy() == pytest.approx(rows["co2_g"].to_numpy(), rel=1e-9)
    summary = emissions.class_summary(by_class)
    assert summary.loc["max-pressure", "vehicle_share"].sum() == pytest.approx(1.0)
    assert summary.loc["fixed-time", "co2_share"].sum() == pytest.approx(1.0)
    assert summary.loc["max-pressure", "co2_g"].sum() == pytest.approx(totals["max-pressure"].mean())
    mp = by_class[by_class.method == "max-pressure"]
    waited = (mp.waiting_s * mp.vehicles).groupby(mp.type).sum() / mp.groupby("type").vehicles.sum()
    assert summary.loc["max-pressure", "waiting_s"].to_dict() == pytest.approx(waited.to_dict())
    with pytest.raises(ValueError, match="seeds is empty"):
        emissions.co2_by_class("lqf", seeds=[])


def test_a_custom_mix_and_a_model():
    mix = {"car": (0.5, 1500.0), "bus": (0.5, 20000.0)}
    by_class = emissions.co2_by_class(lambda snapshot: 0, mix, seeds=[1_000_002], name="always N-S", **SHORT)
    assert list(by_class["type"]) == ["car", "bus"] and set(by_class["traffic"]) == {"custom"}
    assert set(by_class["method"]) == {"always N-S"}


def test_the_mass_changes_the_reward_but_not_the_traffic():
    """SUMO's traffic ignores the vType mass; HBEFA's CO2 moves by about a percent."""
    heavy = {**tsc_kit.MIXES["heterogeneous"], "truck": (0.2, 20000.0)}
    light = tsc_kit.evaluate("fixed-time", "heterogeneous", seeds=[1_000_000], **SHORT).rows.iloc[0]
    heavier = tsc_kit.evaluate("fixed-time", heavy, seeds=[1_000_000], **SHORT).rows.iloc[0]
    for metric in ("throughput", "waiting_time_s", "queue_length", "travel_time_s"):
        assert light[metric] == heavier[metric], metric
    assert heavier["co2_g"] != light["co2_g"] and abs(heavier["co2_g"] / light["co2_g"] - 1) < 0.05


def test_recorder_needs_a_simulation():
    import libsumo

    from tsc_kit.sim import sumo

    sumo.close()
    assert not libsumo.simulation.isLoaded()
    with pytest.raises(RuntimeError, match="call env.reset"):
        with VehicleRecorder():
            pass
