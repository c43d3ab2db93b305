"""The kit beside RESCO on the same footing: RESCO's own learning curves and the fair table. Notebook 09.

RESCO publishes the best *training* episode of a learner: per episode the mean over its trials, then the
minimum over its 100 episodes, with exploration on. Its curves for every method and map are in its
repository (:data:`SOURCE`); :func:`read_resco_curves` reads that file (a dict literal, parsed, never
executed) into ``results/resco/resco_curves.csv`` (:data:`CURVES`).

:func:`fair_table` sets both footings side by side, one row per (map, method):

* ``resco_best_s``, ``resco_last10_s``: RESCO's curve of the matching method (:data:`RESCO_METHOD`: IDQN
  for every learner, its Fixed and MaxPressure for the net's program and Max Pressure), its minimum and
  the mean of its last 10 episodes;
* ``kit_best_training_s``, ``kit_last10_training_s``: the kit's training episodes computed RESCO's way
  (the mean over training seeds per episode, then its minimum, and the mean of its last 10);
* ``kit_heldout_mean_s``, ``kit_heldout_median_s``: the kit's chosen policies (or controllers) on the
  held-out test demands, every agent counted, learned or not; ``lockups``: of those hours, the ones that
  left >= :data:`LOCKUP_BACKLOG` vehicles outside;
* ``learned``, ``beat_own_program``, ``beat_best_controller``: "k of n" agents that beat a constant action
  and their untrained selves, the net's own program (``static``) and the map's best controller, each on the
  same test demands (an agent's mean delay below the controller's).

RESCO's delay is the kit's ``delay_s`` (time loss plus departure delay, the vehicles never entered
counted: its ``utils/readXML.py``).
"""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pandas as pd

from ..sim.paths import SHIPPED_RESCO
from ..sim.resco_maps import MAPS
from .report import beats, load

__all__ = ["SOURCE", "CURVES", "read_resco_curves", "resco_figures", "fair_table", "write_fair_table"]

SOURCE = "github.com/Pi-Star-Lab/RESCO, commit fc65e91, resco_benchmark/utils/avg_timeLoss.py"
CURVES = SHIPPED_RESCO / "resco_curves.csv"  # RESCO's curves, extracted once from SOURCE
FAIR_TABLE = "beside_resco.csv"
FOLDERS = ("resco", "resco_recipe")  # the shipped studies under results/ its fair table is made of (later ones win)
LOCKUP_BACKLOG = 100  # an hour that left this many vehicles outside is a lock-up
LAST = 10  # RESCO's "last 10 episodes"
CONTROLS = ("static", "fixed-time", "max-pressure", "actuated")  # the classical controllers the kit ships
OWN_PROGRAM = "static"  # the net's own fixed program (RESCO's Fixed)
RESCO_METHOD = {"static": "FIXED", "max-pressure": "MAXPRESSURE"}  # a controller's counterpart; a learner's: IDQN
KEPT = ("IDQN", "FIXED", "MAXPRESSURE", "MAXWAVE")  # RESCO's methods in CURVES (its file has IPPO, FMA2C, ... too)
COLUMNS = ["map", "method", "settings", "resco_best_s", "resco_last10_s", "kit_best_training_s",
           "kit_last10_training_s",
           "kit_heldout_mean_s", "kit_heldout_median_s", "lockups", "train_seeds", "episodes", "learned",
           "beat_own_program", "beat_best_controller"]


# ----------------------------------------------------------------------------- RESCO's own curves
def read_resco_curves(path: str | Path) -> pd.DataFrame:
    """RESCO's ``avg_timeLoss.py`` as rows (map, resco_method, state, reward, episode, delay_s, yerr). Its keys
    read "METHOD map trial state reward" (``_yerr``: the spread over trials); an empty curve is left out."""
    tree = ast.parse(Path(path).read_text())
    try:  # `delays = {...}`, the file's one statement
        curves = ast.literal_eval(tree.body[0].value)
    except (IndexError, AttributeError, ValueError) as e:
        raise ValueError(f"{path} is not RESCO's avg_timeLoss.py (one `delays = {{...}}` of numbers): {e}; "
                         f"pass resco_benchmark/utils/avg_timeLoss.py of {SOURCE.split(',')[0]}.") from None
    rows = []
    for key, values in curves.items():
        if key.endswith("_yerr") or not values:
            continue
        method, name, _, state, reward = key.split()
        spread = curves.get(key + "_yerr") or [np.nan] * len(values)
        rows += [{"map": name, "resco_method": method, "state": state, "reward": reward, "episode": k + 1,
                  "delay_s": v, "yerr": e} for k, (v, e) in enumerate(zip(values, spread))]
    return pd.DataFrame(rows)


def resco_figures(curves: pd.DataFrame | None = None) -> pd.DataFrame:
    """Per (map, resco_method): ``best`` (the curve's minimum), ``last10`` (the mean of its last 10) and
    its number of ``episodes``."""
    curves = pd.read_csv(CURVES) if curves is None else curves
    return curves.groupby(["map", "resco_method"]).agg(
        best=("delay_s", "min"), last10=("delay_s", lambda d: d.iloc[-LAST:].mean()),
        episodes=("delay_s", "size")).reset_index()


# ----------------------------------------------------------------------------- the kit, RESCO's way
def training_figures(episodes: pd.DataFrame) -> pd.DataFrame:
    """Per (net, method): the kit's training episodes RESCO's way, the mean over training seeds of episode
    k, then its minimum (``best``) and the mean of its last 10 (``last10``), and the episodes per seed."""
    episodes = episodes.sort_values(["net", "method", "train_seed", "timesteps"], kind="stable")
    episodes = episodes.assign(episode=episodes.groupby(["net", "method", "train_seed"]).cumcount() + 1)
    per_episode = episodes.groupby(["net", "method", "episode"])["delay_s"].mean().reset_index()
    return per_episode.groupby(["net", "method"]).agg(
        best=("delay_s", "min"), last10=("delay_s", lambda d: d.iloc[-LAST:].mean()),
        episodes=("episode", "max")).reset_index()


def _k_of_n(wins: pd.Series) -> str:
    return f"{int(wins.sum())} of {len(wins)}"


def _fair_rows(folder: Path, resco: pd.DataFrame, controls: pd.DataFrame) -> list[dict]:
    """The table's rows of one study folder; an agent is judged against `controls` (every folder's
    controller rows, on the same demands)."""
    study, rows, agents = load(folder)
    settings = dict(study.train_options).get("settings") or "table-i"  # the agents' DQN: Table I or RESCO's
    episodes = folder / "training_episodes.csv"
    training = training_figures(pd.read_csv(episodes, dtype={"net": str})) if episodes.is_file() else None
    out = []
    for net, mine in rows.groupby("net", sort=False):
        theirs = controls[controls["net"] == net]
        means = theirs.groupby("method")["delay_s"].mean()
        best_control = means.idxmin() if len(means) else None
        judged = pd.concat([mine[mine["train_seed"].notna()], theirs])
        for method, df in mine.groupby("method", sort=False):
            figure = resco[(resco["map"] == net) & (resco["resco_method"] == RESCO_METHOD.get(method, "IDQN"))]
            if method in CONTROLS and method not in RESCO_METHOD:
                figure = figure.iloc[:0]
            row = {"map": net, "method": method, "settings": None if method in CONTROLS else settings,
                   "resco_best_s": figure["best"].max(),
                   "resco_last10_s": figure["last10"].max(),
                   "kit_heldout_mean_s": df["delay_s"].mean(), "kit_heldout_median_s": df["delay_s"].median(),
                   "lockups": f"{int((df['backlog'] >= LOCKUP_BACKLOG).sum())} of {len(df)}"}
            if df["train_seed"].notna().any():  # an agent: its training footing and its counts
                mine_agents = agents[(agents["net"] == net) & (agents["method"] == method)]
                checked = not mine_agents["why_not"].astype(str).str.startswith("not checked").any()
                t = training[(training["net"] == net) & (training["method"] == method)] \
                    if training is not None else pd.DataFrame()
                row |= {"kit_best_training_s": t["best"].max() if len(t) else np.nan,
                        "kit_last10_training_s": t["last10"].max() if len(t) else np.nan,
                        "train_seeds": df["train_seed"].nunique(),
                        "episodes": int(t["episodes"].max()) if len(t) else np.nan,
                        "learned": _k_of_n(mine_agents["learned"].astype(bool)) if checked else "not checked",
                        "beat_own_program": _k_of_n(beats(judged, method, OWN_PROGRAM, "delay_s"))
                        if OWN_PROGRAM in means.index else None,
                        "beat_best_controller": _k_of_n(beats(judged, method, best_control, "delay_s"))
                        if best_control else None}
            out.append(row)
    return out


def fair_table(*folders: str | Path, curves: pd.DataFrame | None = None) -> pd.DataFrame:
    """The fair table (see the module) of one or more study folders on RESCO's maps; a (map, method, settings)
    in several folders is taken from the last one, and the controllers of every folder judge every agent.
    ``settings``: the agents' DQN settings (``table-i``, or ``resco``: :data:`tsc_kit.settings.RESCO_DQN` with
    RESCO's state)."""
    resco = resco_figures(curves)
    loaded = [load(Path(f))[1] for f in folders]
    controls = pd.concat([r[r["method"].isin(CONTROLS)] for r in loaded]).drop_duplicates(
        ["net", "method", "eval_seed"], keep="last")
    rows = [r for folder in folders for r in _fair_rows(Path(folder), resco, controls)]
    table = pd.DataFrame(rows, columns=COLUMNS).drop_duplicates(["map", "method", "settings"], keep="last")
    rank = {**{name: k for k, name in enumerate(MAPS)}, **{c: k for k, c in enumerate(CONTROLS)}}
    return table.sort_values(["map", "method"], key=lambda c: c.map(rank).fillna(len(CONTROLS)),
                             kind="stable").reset_index(drop=True)  # per map: the controllers, then the agents


def shipped_folders() -> list[Path]:
    """The shipped study folders of :data:`FOLDERS` that exist."""
    return [p for f in FOLDERS if (p := SHIPPED_RESCO.parent / f).is_dir()]


def write_fair_table(out: str | Path = SHIPPED_RESCO, *folders: str | Path) -> Path:
    """Write :func:`fair_table` of `folders` (default: `out` itself; for the shipped ``results/resco``,
    the shipped studies of :data:`FOLDERS`) to ``out/beside_resco.csv``."""
    out = Path(out)
    if not folders:
        folders = shipped_folders() if out.resolve() == SHIPPED_RESCO.resolve() else [out]
    path = out / FAIR_TABLE
    fair_table(*folders).round(3).to_csv(path, index=False)
    return path


# ----------------------------------------------------------------------------- the fair table in words
TARGET = {"cologne1": 1.0, "ingolstadt1": 1.0, "grid4x4": 1.2, "cologne3": 1.5}  # held-out <= x RESCO's best


SETTINGS_NAMES = {"table-i": "Table I, 30 episodes or fewer", "resco": "RESCO's recipe, 100 episodes"}


def _pair(a, b) -> str:
    return "" if pd.isna(a) else f"{a:.1f} / {b:.1f}"


def row_name(r, label=str) -> str:
    """A row's method in words, with its settings where it is an agent."""
    settings = getattr(r, "settings", None)
    return label(r.method) + ("" if pd.isna(settings) else f" ({SETTINGS_NAMES.get(settings, settings)})")


def markdown(table: pd.DataFrame, label=str) -> list[str]:
    """The fair table as README lines, then :func:`sentences`."""
    lines = ["| map | method | RESCO best / last 10 | kit training best / last 10 | kit held-out mean (median) | "
             "lock-ups | learned | beat the net's program | beat the best controller |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in table.itertuples():
        lines.append(f"| {r.map} | {row_name(r, label)} | {_pair(r.resco_best_s, r.resco_last10_s)} | "
                     f"{_pair(r.kit_best_training_s, r.kit_last10_training_s)} | "
                     f"{r.kit_heldout_mean_s:.1f} ({r.kit_heldout_median_s:.1f}) | {r.lockups} | "
                     + " | ".join("" if pd.isna(v) else v for v in (r.learned, r.beat_own_program,
                                                                     r.beat_best_controller)) + " |")
    said = sentences(table, label)
    return lines + (["", *said] if said else [])


def sentences(table: pd.DataFrame, label=str) -> list[str]:
    """What the fair table says, in sentences computed from it: how many agents learned, beat the net's own
    program and the best controller; which learned but lose to the program; per map of :data:`TARGET` the
    kit's best trained method held out against RESCO's best training episode."""
    agents = table[table["train_seeds"].notna()]
    if not len(agents):
        return []
    wins = lambda rows, column: rows[column].str.extract(r"^(\d+) of ")[0].astype(float)  # noqa: E731 ("k of n")
    lines = []
    for settings, rows in agents.groupby("settings", sort=False):
        count = lambda column, rows=rows: int(wins(rows, column).sum())  # noqa: E731
        unchecked = int(rows.loc[rows["learned"] == "not checked", "train_seeds"].sum())
        lines.append(f"{SETTINGS_NAMES.get(settings, settings)}: of {int(rows['train_seeds'].sum())} trained agents, "
                     f"{count('learned')} learned (beat a constant action and their untrained selves"
                     + (f"; {unchecked} not checked yet: the constant actions have not run" if unchecked else "")
                     + f"), {count('beat_own_program')} beat the net's own program and "
                     f"{count('beat_best_controller')} the map's best controller, each on the same held-out demands.")
    lost = agents[(wins(agents, "learned").fillna(1) > 0) & (wins(agents, "beat_own_program") < agents["train_seeds"])]
    if len(lost):
        lines.append("Agents that learned but lose to the net's own program: " + "; ".join(
            f"{row_name(r, label)} on {r.map} ({int(r.train_seeds - k)} of {int(r.train_seeds)})"
            for r, k in zip(lost.itertuples(), wins(agents, "beat_own_program")[lost.index])) + ".")
    verdicts = []
    for name, x in TARGET.items():
        mine = agents[agents["map"] == name].sort_values("kit_heldout_mean_s")
        if not len(mine):
            continue
        best = mine.iloc[0]
        bar = x * best["resco_best_s"]
        verdicts.append(f"{name}: {row_name(best, label)} {best['kit_heldout_mean_s']:.1f} s against "
                        f"{'' if x == 1 else f'{x:g} x '}RESCO's best {best['resco_best_s']:.2f} s, "
                        + ("within" if best["kit_heldout_mean_s"] <= bar else "above") + f" ({bar:.1f} s)")
    if verdicts:
        lines += ["", "The kit's best trained method per map, held out, against RESCO's best training episode (the "
                  "kit's targets: at or below it on cologne1 and ingolstadt1, within 1.2 x on grid4x4 and 1.5 x on "
                  "cologne3): " + "; ".join(verdicts) + "."]
    return lines
