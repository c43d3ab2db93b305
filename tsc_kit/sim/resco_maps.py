"""RESCO's eight SUMO maps: where their files are and RESCO's settings for each. Notebook 09.

RESCO (Ault and Sharon, "Reinforcement Learning Benchmarks for Traffic Signal Control", NeurIPS 2021
Datasets and Benchmarks) has three real maps of Cologne (1, 3 and 8 signals), three of Ingolstadt
(1, 7 and 21) and two synthetic ones (grid4x4, arterial4x4). Its metric is the kit's ``delay_s``.

The files are never copied into the kit: they come from the sumo-rl package (``pip install
'tsc_kit[resco]'``), which carries them in ``sumo_rl/nets/RESCO/``. Licences (RESCO distributes each
map under its original licence): the Cologne maps are cut from TAPAS Cologne (SUMO's scenario,
CC BY-NC-SA 3.0: no commercial use), the Ingolstadt maps from InTAS (GNU GPL v3); RESCO ships a
CC BY-NC-SA 4.0 licence with grid4x4. Read them before you redistribute a result's files.

:func:`resco_scenario` gives the keywords of :func:`tsc_kit.make_env` (one signal) or
:func:`tsc_kit.make_network_env` (several) for a map::

    env = tsc_kit.make_network_env(**tsc_kit.resco_scenario("cologne3"), reward="queue")

The benchmark itself (the study, its summary and README beside RESCO's published delays) is in
:mod:`tsc_kit.studies.resco`.

Settings, from RESCO's ``resco_benchmark/config/map_config.py`` (and where the kit chooses):

* begin and end: Cologne 25,200-28,800 s (7:00-8:00), Ingolstadt 57,600-61,200 s (16:00-17:00),
  the synthetic maps 0-3,600 s: one hour each (sumo-rl's configurations agree);
* a decision every 10 s with a 3 s yellow; arterial4x4 every 5 s with a 2 s yellow (RESCO's
  ``step_length`` and ``yellow_length``; sumo-rl's defaults are 5 s and 2 s everywhere);
* RESCO has no minimum green beyond one step and no maximum green; the kit's clock needs a
  maximum, so it is 120 s (the longest of RESCO's later max-green sweep). Choice of the kit.
* the demand is the map's own route file (RESCO's), so there is no traffic mix to choose; the
  evaluation seed is SUMO's random seed (insertion and driver imperfection).
* grid4x4 and arterial4x4: RESCO trains run r of an episode on ``<map>_<r>.rou.xml``, one route file per
  episode from its ``grid4x4.zip`` (``multi_signal.py``, ``reset``); sumo-rl ships only the first,
  ``grid4x4_1.rou.xml`` (and ``arterial4x4_1.rou.xml``), so the kit trains and evaluates on that one.

RESCO's recipe, its IDQN's and IPPO's (``config/agent_config.py``): the reward ``wait_norm``
(``reward="resco-wait"``, :func:`tsc_kit.rewards.resco_wait`) and the state ``drq_norm``
(``observation="resco"``, :func:`tsc_kit.state.observe_resco`), over the vehicles its detectors see
(``Snapshot.resco_seen``: the incoming lane itself, 200 m from the stop line) with its count of their
wait at this signal (``Snapshot.resco_wait``)::

    env = tsc_kit.make_env(**tsc_kit.resco_scenario("cologne1"), reward="resco-wait", observation="resco")
"""

from __future__ import annotations

import difflib
import importlib.util
from pathlib import Path

# map -> (begin_s, decision step s, yellow s, signals): RESCO's map_config; the signal counts are the maps'
MAPS = {
    "cologne1": (25_200, 10, 3, 1),
    "cologne3": (25_200, 10, 3, 3),
    "cologne8": (25_200, 10, 3, 8),
    "ingolstadt1": (57_600, 10, 3, 1),
    "ingolstadt7": (57_600, 10, 3, 7),
    "ingolstadt21": (57_600, 10, 3, 21),
    "grid4x4": (0, 10, 3, 16),
    "arterial4x4": (0, 5, 2, 16),
}
EPISODE_S = 3600  # every RESCO map: one hour
MAX_GREEN_S = 120  # the kit's choice: RESCO has no maximum green
INSTALL = "pip install 'tsc_kit[resco]'  (the sumo-rl package carries RESCO's maps)"


def resco_folder() -> Path:
    """Where sumo-rl keeps RESCO's maps (found without importing sumo_rl, which wants SUMO_HOME)."""
    spec = importlib.util.find_spec("sumo_rl")
    if spec is None or not spec.submodule_search_locations:
        raise ModuleNotFoundError(f"RESCO's maps come from the resco extra: {INSTALL}.")
    folder = Path(list(spec.submodule_search_locations)[0]) / "nets" / "RESCO"
    if not folder.is_dir():
        raise FileNotFoundError(f"{folder} is missing: this sumo-rl has no RESCO maps; reinstall with {INSTALL}.")
    return folder


def resco_scenario(name: str) -> dict:
    """The keywords of make_env / make_network_env for RESCO map `name` (see the module's settings).

    ``{"sumocfg": ..., "begin_s": ..., "episode_s": 3600, "delta_t": ..., "yellow_s": ...,
    "max_green_s": 120}``. An unknown name gets a did-you-mean; a missing extra names the install.
    """
    if name not in MAPS:
        close = difflib.get_close_matches(str(name).lower(), list(MAPS), n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise ValueError(f"unknown RESCO map {name!r}{hint}; the eight are {list(MAPS)}.")
    begin_s, step, yellow, _ = MAPS[name]
    sumocfg = resco_folder() / name / f"{name}.sumocfg"
    if not sumocfg.is_file():
        raise FileNotFoundError(f"{sumocfg} is missing; reinstall the resco extra: {INSTALL}.")
    return {"sumocfg": str(sumocfg), "begin_s": begin_s, "episode_s": EPISODE_S, "delta_t": step,
            "yellow_s": yellow, "max_green_s": MAX_GREEN_S}


def signals(name: str) -> int:
    """How many signals map `name` has (1: it runs as make_env's single intersection)."""
    if name not in MAPS:
        resco_scenario(name)  # the did-you-mean
    return MAPS[name][3]
