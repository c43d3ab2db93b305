"""Episode metrics and per-second time series, each definition next to the paper's wording.

The environment feeds one record per simulation second; :meth:`EpisodeRecorder.metrics` gives the
episode's numbers under the column names that evaluation tables use, :meth:`EpisodeRecorder.series`
the per-second curves behind the paper's Figs. 3-7. Introduced in notebook 02.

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

import numpy as np
import pandas as pd

METRICS = ("waiting_time_s", "queue_length", "throughput", "travel_time_s", "co2_g",
           "phase_switches", "backlog", "delay_s")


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
