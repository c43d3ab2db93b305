"""Episode metrics and per-second time series, each definition next to the paper's wording.

The environment feeds one record per simulation second; :meth:`EpisodeRecorder.metrics` gives the
episode's numbers under the column names that evaluation tables use, :meth:`EpisodeRecorder.series`
the per-second curves behind the paper's Figs. 3-7. Introduced in notebook 02.

:data:`METRIC_INFO` is what every table, figure and sentence of the kit knows of a column (a
:class:`Metric`: label, unit, header, decimals, direction), the derived ``co2_per_trip_g`` too, which
:func:`with_derived` adds to a table of rows.

The columns::

    | column           | paper            | definition here                                                   |
    |------------------|------------------|-------------------------------------------------------------------|
    | waiting_time_s   | Average Waiting  | mean, over all vehicles that entered the network during the        |
    |                  | Time (s)         | episode, of their accumulated waiting time (time at speed < 0.1    |
    |                  |                  | m/s): at arrival, or at the end for those still in the network     |
    | queue_length     | Average Queue    | mean over simulation seconds of the halting vehicles on the        |
    |                  | Length           | incoming lanes                                                    |
    | throughput       | Throughput       | vehicles that completed their trip                                 |
    |                  | (veh. completed) |                                                                   |
    | travel_time_s    | Average Travel   | mean of arrival - departure over completed trips (SUMO's tripinfo  |
    |                  | Time (s)         | "duration"; time spent waiting to enter is not included)           |
    | co2_g            | Total CO2        | CO2 of all vehicles in the network summed over all simulation      |
    |                  | Emissions        | seconds, in grams, from SUMO's emission model (HBEFA 4.2)          |
    | phase_switches   | (flicker)        | changes of green phase                                            |
    | backlog          | -                | vehicles whose departure time has come but that are still waiting |
    |                  |                  | to enter (a controller that starves an approach must not look good)|
    | delay_s          | -                | mean, over every vehicle due to depart in the episode (the backlog |
    |                  |                  | included), of its time loss plus its insertion delay (SUMO's       |
    |                  |                  | timeLoss + departDelay; so far, for vehicles still on the road or  |
    |                  |                  | still waiting to enter). Unlike waiting_time_s it cannot hide a    |
    |                  |                  | backlog. Completed trips come from SUMO's tripinfo statistics,     |
    |                  |                  | which it reports to 0.01 s.                                        |

"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pandas as pd

METRICS = ("waiting_time_s", "queue_length", "throughput", "travel_time_s", "co2_g",
           "phase_switches", "backlog", "delay_s")


# ----------------------------------------------------------------------------- what the kit knows of each column
@dataclass(frozen=True)
class Metric:
    """Everything the tables, figures and sentences of the kit know of one metric column."""

    name: str  # the column
    label: str  # its name in a sentence ("waiting time")
    unit: str = ""  # its unit in a sentence ("s", "vehicles")
    header: str | None = None  # its header in the kit's Tables I/II; None: not a column of them
    decimals: int = 1  # as tables and sentences print it
    larger_better: bool = False
    backlog_blind: bool = False  # a backlog can flatter it: vehicles kept out of the network count for nothing
    figure: tuple[str, str] | None = None  # (the paper's figure, y-axis label) of its per-second curve
    derive: Callable[[pd.DataFrame], pd.Series] | None = None  # a column computed from a row's others


def _per_trip(rows: pd.DataFrame) -> pd.Series:
    """CO2 per completed trip; NaN where no trip completed."""
    return rows["co2_g"] / rows["throughput"].where(rows["throughput"] > 0)


METRIC_INFO: dict[str, Metric] = {m.name: m for m in (  # the order of the tables' columns
    Metric("waiting_time_s", "waiting time", "s", "Waiting (s)", figure=("Fig. 3", "average waiting time (s)")),
    Metric("queue_length", "queue", "vehicles", "Queue", figure=("Fig. 4", "queue length (halting vehicles)")),
    Metric("throughput", "throughput", "vehicles", "Throughput", 0, larger_better=True, backlog_blind=True,
           figure=("Fig. 5", "cumulative throughput (vehicles)")),
    Metric("travel_time_s", "travel time", "s", "Travel (s)", figure=("Fig. 6", "average travel time (s)")),
    Metric("co2_g", "CO2", "g", "CO2 (g)", backlog_blind=True, figure=("Fig. 7", "cumulative CO2 (g)")),
    Metric("delay_s", "delay", "s", "Delay (s)"),  # not in the paper; shown when the rows have it
    Metric("co2_per_trip_g", "CO2 per completed trip", "g", backlog_blind=True, derive=_per_trip),
    Metric("backlog", "backlog", "vehicles"),
    Metric("phase_switches", "phase switches"),
)}
PAPER_METRICS = tuple(m.name for m in METRIC_INFO.values() if m.figure)  # the paper's five: its tables, Figs. 3-7


def info(name: str) -> Metric:
    """The :class:`Metric` of column `name`; a column the kit does not know: named by itself, 1 decimal,
    smaller is better."""
    return METRIC_INFO.get(name) or Metric(name, name)


def with_derived(rows: pd.DataFrame) -> pd.DataFrame:
    """`rows` with the derived columns (``co2_per_trip_g``: under a backlog the total CO2 favours
    whoever keeps vehicles out)."""
    return rows.assign(**{m.name: m.derive(rows) for m in METRIC_INFO.values() if m.derive})


class EpisodeRecorder:
    """Accumulates one row per simulation second (the hot path: appends only)."""

    def __init__(self) -> None:
        self.time_s: list[float] = []
        self.queue: list[int] = []  # halting vehicles on the incoming lanes
        self.halting: list[int] = []  # halting vehicles anywhere in the network
        self.co2_mg: list[float] = []  # CO2 emitted in this second, all vehicles
        self.departed: list[int] = []  # vehicles that entered in this second
        self.arrived: list[int] = []  # vehicles that completed their trip in this second
        self.travel_s: list[float] = []  # sum of the travel times of those trips
        self.signal: list[str] = []  # the signal state SUMO shows in this second (networks: one per signal)
        self.junction_queues: list[list[int]] = []  # halting vehicles on each signal's incoming lanes
        self.phase_switches = 0
        self.backlog = 0
        self.delay_s = 0.0  # set by the env, which asks SUMO (see the table above)

    def second(self, time_s, queue, halting, co2_mg, departed, arrived, travel_s, signal,
               junction_queues=()) -> None:
        self.time_s.append(time_s)
        self.queue.append(queue)
        self.halting.append(halting)
        self.co2_mg.append(co2_mg)
        self.departed.append(departed)
        self.arrived.append(arrived)
        self.travel_s.append(travel_s)
        self.signal.append(signal)
        self.junction_queues.append(junction_queues)

    def metrics(self) -> dict[str, float]:
        """The episode's metrics (see the table in this module's docstring)."""
        entered, completed = sum(self.departed), sum(self.arrived)
        return {
            # every halting vehicle accumulates one second of waiting per simulation second
            "waiting_time_s": sum(self.halting) / entered if entered else 0.0,
            "queue_length": float(np.mean(self.queue)) if self.queue else 0.0,
            "throughput": completed,
            "travel_time_s": sum(self.travel_s) / completed if completed else 0.0,
            "co2_g": sum(self.co2_mg) / 1000.0,
            "phase_switches": self.phase_switches,
            "backlog": self.backlog,
            "delay_s": self.delay_s,
        }

    def series(self) -> pd.DataFrame:
        """Per-second curves for the paper's Figs. 3-7.

        ``queue_length`` is the queue in that second; ``waiting_time_s``, ``travel_time_s`` are the
        running means and ``throughput``, ``co2_g`` the running totals, so that their last row
        equals :meth:`metrics`.
        """
        entered = np.cumsum(self.departed)
        completed = np.cumsum(self.arrived)
        with np.errstate(invalid="ignore", divide="ignore"):
            waiting = np.where(entered > 0, np.cumsum(self.halting) / np.maximum(entered, 1), 0.0)
            travel = np.where(completed > 0, np.cumsum(self.travel_s) / np.maximum(completed, 1), 0.0)
        return pd.DataFrame({
            "time_s": self.time_s,
            "queue_length": self.queue,
            "waiting_time_s": waiting,
            "throughput": completed,
            "travel_time_s": travel,
            "co2_g": np.cumsum(self.co2_mg) / 1000.0,
            "halting": self.halting,
            "entered": entered,
            "signal": self.signal,
        })
