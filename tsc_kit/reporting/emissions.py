"""Who emits the CO2: per-vehicle records of an episode and CO2 per vehicle class. Notebook 04.

The environment's ``co2_g`` metric is one number for the whole network (it sums SUMO's per-edge CO2
every second). In heterogeneous traffic the question is *whose* CO2 it is: a 12 t bus stopping and
starting again emits far more than a motorcycle doing the same. :class:`VehicleRecorder` listens to
SUMO's steps (a libsumo StepListener, like :class:`tsc_kit.reporting.render.FrameRecorder`, so the environment is
unchanged) and keeps, for every vehicle that entered the network, its type, the CO2 it emitted
(SUMO's emission model, HBEFA 4.2 classes of ``sumo_assets/vtypes.xml``), its accumulated waiting time
and whether it completed its trip. The CO2 of all vehicles adds up to the ``co2_g`` metric.

* :func:`record_vehicles` runs one evaluation episode of any policy (:func:`tsc_kit.run_episode`
  with a :class:`VehicleRecorder` hooked in) and returns its metrics and the per-vehicle table;
* :func:`co2_by_class` does it over seeds and sums per vehicle type: vehicles, completed trips, CO2,
  CO2 per vehicle, mean waiting time;
* :func:`class_summary` pools seeds and adds each class's share of the vehicles and of the CO2.
"""

from __future__ import annotations

from collections.abc import Sequence

import pandas as pd

from ..env import EVAL_SEEDS
from ..env_factory import policy_env
from ..episode import run_episode
from ..policies import as_policy
from ..sim.demand import resolve_mix
from ..sim.metrics import METRICS
from ..sim.sumo import StepHook, fast

VEHICLE_COLUMNS = ("vehicle", "type", "depart_s", "last_s", "completed", "co2_g", "waiting_s")
CLASS_COLUMNS = ("method", "traffic", "eval_seed", "type", "vehicles", "completed", "co2_g", "co2_per_vehicle_g",
                 "waiting_s")


class VehicleRecorder(StepHook):
    """Per-vehicle CO2, waiting time and completion while SUMO runs; start it after ``env.reset()``.

    For example::

        obs, info = env.reset(seed=1_000_000)
        with VehicleRecorder() as recorder:
            ...  # env.step(...) until the episode ends
        recorder.vehicles()  # one row per vehicle that entered the network
    """

    def __init__(self) -> None:
        self._type: dict[str, str] = {}
        self._depart: dict[str, float] = {}
        self._last: dict[str, float] = {}
        self._co2_mg: dict[str, float] = {}
        self._waiting: dict[str, float] = {}
        self._completed: set[str] = set()

    def on_step(self) -> None:
        raw = fast()
        t, dt = raw.simulation_getTime(), raw.simulation_getDeltaT()
        self._completed.update(raw.simulation_getArrivedIDList())
        for vid in raw.vehicle_getIDList():
            if vid not in self._type:
                self._type[vid] = raw.vehicle_getTypeID(vid)
                self._depart[vid] = raw.vehicle_getDeparture(vid)
                self._co2_mg[vid] = 0.0
            self._last[vid] = t
            self._co2_mg[vid] += raw.vehicle_getCO2Emission(vid) * dt  # mg/s over the step
            self._waiting[vid] = raw.vehicle_getAccumulatedWaitingTime(vid)

    def vehicles(self) -> pd.DataFrame:
        """One row per vehicle that entered the network: ``vehicle``, ``type``, ``depart_s``,
        ``last_s`` (last second seen), ``completed``, ``co2_g``, ``waiting_s`` (accumulated waiting
        time when last seen: time at speed < 0.1 m/s)."""
        ids = list(self._type)
        return pd.DataFrame({
            "vehicle": ids,
            "type": [self._type[v] for v in ids],
            "depart_s": [self._depart[v] for v in ids],
            "last_s": [self._last[v] for v in ids],
            "completed": [v in self._completed for v in ids],
            "co2_g": [self._co2_mg[v] / 1000.0 for v in ids],
            "waiting_s": [self._waiting[v] for v in ids],
        }, columns=list(VEHICLE_COLUMNS))


def record_vehicles(policy, traffic: str | dict = "heterogeneous", seed: int = EVAL_SEEDS[0], *,
                    name: str | None = None, **env_options) -> tuple[dict, pd.DataFrame]:
    """One evaluation episode of `policy` (any kind :func:`tsc_kit.run_episode` takes) with a
    :class:`VehicleRecorder`: (the episode's metrics, the per-vehicle table). SUMO runs here."""
    pol = as_policy(policy, name).load()
    recorder = VehicleRecorder()
    with policy_env(pol, traffic, seed, **env_options) as env:
        info = run_episode(env, pol, seed=seed, hooks=[recorder])
    return {k: info[k] for k in METRICS}, recorder.vehicles()


def class_table(vehicles: pd.DataFrame, types: Sequence[str] | None = None) -> pd.DataFrame:
    """Per vehicle type: vehicles, completed trips, total CO2 (g), CO2 per vehicle (g), mean waiting (s).

    `types` fixes the rows and their order (a type with no vehicle gets zeros); default: the types
    in order of first appearance.
    """
    types = list(dict.fromkeys(vehicles["type"])) if types is None else list(types)
    grouped = vehicles.groupby("type")
    table = pd.DataFrame({
        "vehicles": grouped.size(),
        "completed": grouped["completed"].sum(),
        "co2_g": grouped["co2_g"].sum(),
        "waiting_s": grouped["waiting_s"].mean(),
    }).reindex(types).fillna(0.0)
    table["vehicles"] = table["vehicles"].astype(int)
    table["completed"] = table["completed"].astype(int)
    table["co2_per_vehicle_g"] = table["co2_g"] / table["vehicles"].where(table["vehicles"] > 0)
    table.index.name = "type"
    return table[["vehicles", "completed", "co2_g", "co2_per_vehicle_g", "waiting_s"]]


def co2_by_class(policy, traffic: str | dict = "heterogeneous", seeds: Sequence[int] | None = None, *,
                 name: str | None = None, **env_options) -> pd.DataFrame:
    """CO2 per vehicle class of `policy`, one row per (seed, vehicle type) (notebook 04).

    Columns: ``method``, ``traffic``, ``eval_seed``, ``type``, ``vehicles`` (that entered the network),
    ``completed``, ``co2_g`` (their total), ``co2_per_vehicle_g`` and ``waiting_s`` (mean accumulated
    waiting time per vehicle). The ``co2_g`` of one seed's rows add up to that episode's ``co2_g``
    metric. `seeds` default to :data:`tsc_kit.EVAL_SEEDS`; other keywords go to
    :func:`tsc_kit.make_env`.
    """
    pol = as_policy(policy, name)
    seeds = [int(s) for s in (EVAL_SEEDS if seeds is None else seeds)]
    if not seeds:
        raise ValueError("seeds is empty; give at least one evaluation seed.")
    types = list(resolve_mix(traffic))
    traffic_name = traffic if isinstance(traffic, str) else "custom"
    parts = []
    for seed in seeds:
        _, vehicles = record_vehicles(pol, traffic, seed, **env_options)
        table = class_table(vehicles, types).reset_index()
        parts.append(table.assign(method=pol.name, traffic=traffic_name, eval_seed=seed))
    return pd.concat(parts, ignore_index=True)[list(CLASS_COLUMNS)]


def class_summary(by_class: pd.DataFrame) -> pd.DataFrame:
    """Pool the seeds of :func:`co2_by_class` rows (several methods concatenated): per (method, type)
    the vehicles, CO2 (g, mean per episode), CO2 per vehicle (g), mean waiting (s, per vehicle), and
    each class's share of the policy's vehicles and of its CO2."""
    df = by_class.assign(waiting_total=by_class["waiting_s"] * by_class["vehicles"])
    keys = ["method", "type"]
    g = df.groupby(keys, sort=False)
    episodes = df.groupby("method", sort=False)["eval_seed"].nunique()
    out = pd.DataFrame({"vehicles": g["vehicles"].sum(), "co2_g": g["co2_g"].sum(),
                        "waiting_total": g["waiting_total"].sum()})
    out["co2_per_vehicle_g"] = out["co2_g"] / out["vehicles"].where(out["vehicles"] > 0)
    out["waiting_s"] = out["waiting_total"] / out["vehicles"].where(out["vehicles"] > 0)
    method = out.index.get_level_values("method")
    out["vehicle_share"] = out["vehicles"] / out.groupby(level="method")["vehicles"].transform("sum")
    out["co2_share"] = out["co2_g"] / out.groupby(level="method")["co2_g"].transform("sum")
    out["co2_g"] = out["co2_g"] / episodes.reindex(method).to_numpy()
    return out[["vehicles", "vehicle_share", "co2_g", "co2_share", "co2_per_vehicle_g", "waiting_s"]]
