"""The field's benchmark on RESCO's eight maps: the study, its summary and README. Notebook 09.

:func:`resco_study` declares it on the study engine (every controller on every map, DQN agents on
four: on the networks both RESCO's IDQN, one DQN per signal (``idqn-waiting``, :mod:`tsc_kit.independent`),
and one DQN shared by every signal (``dqn-waiting``)), :func:`run` runs it (``python -m tsc_kit resco``),
:func:`write_summary` writes ``summary.csv`` and :func:`write_readme` the README that sets the kit's
delays beside RESCO's published ones (:data:`PUBLISHED`). The maps and RESCO's settings are in
:mod:`tsc_kit.sim.resco_maps`.
"""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from ..arguments import add_jobs
from ..env import EVAL_SEEDS
from ..reporting.stats import mean_interval
from ..sim.resco_maps import EPISODE_S, INSTALL, MAPS, resco_folder, resco_scenario, signals
from .beside_resco import FAIR_TABLE, LOCKUP_BACKLOG, SOURCE, write_fair_table
from .beside_resco import markdown as fair_markdown
from .engine import run_study
from .report import compare, load, usable, verdict
from .study import ROUTE_FILE, Scenario, Study, load_study

__all__ = ["MAPS", "resco_scenario", "signals", "resco_study", "run", "summary", "write_summary", "write_readme"]

# ----------------------------------------------------------------------------- the benchmark study
CONTROLLERS = ("static", "fixed-time", "max-pressure", "actuated")  # RESCO's Fixed Time is "static"
TRAINED_MAPS = ("cologne1", "ingolstadt1", "grid4x4", "cologne3")
REWARDS = ("waiting", "momentum", "co2")  # RESCO's IDQN learns from waiting; the emissions question
EPISODES = {"cologne1": 30, "ingolstadt1": 30, "grid4x4": 8, "cologne3": 15}  # one-hour training episodes per agent
# the rewards trained on each map: all three on one signal; on the networks only waiting (RESCO's IDQN's),
# for the 2-core budget of the shipped run (an hour of a network costs 10-60 s, a gridlocked one more)
MAP_REWARDS = {"cologne1": REWARDS, "ingolstadt1": REWARDS, "grid4x4": ("waiting",), "cologne3": ("waiting",)}
# on a network each reward trains two agents: one DQN shared by every signal (dqn-, padded spaces) and one DQN
# per signal (idqn-, RESCO's IDQN); on one signal the two are the same thing, dqn-
AGENT_KINDS = ("dqn", "idqn")
PRESETS = {  # name -> (maps with agents, training seeds, evaluation seeds, episodes factor, episode (s), maps run)
    "controllers": ((), 0, 3, 1.0, EPISODE_S, tuple(MAPS)),
    "full": (TRAINED_MAPS, 3, 3, 1.0, EPISODE_S, tuple(MAPS)),
    # every code path in about a minute on 2 cores: two maps, their first 5 minutes, a few dozen decisions per agent
    "smoke": (("cologne1", "cologne3"), 1, 1, 0.1, 300, ("cologne1", "cologne3")),
    "recipe": (("cologne1", "ingolstadt1", "cologne3", "grid4x4"), 3, 3, 1.0, EPISODE_S, tuple(MAPS)),  # recipe_study
}
PRESET_HELP = {  # what --help and the command say of each preset
    "controllers": "the four controllers on the eight maps, three one-hour episodes each, no agents",
    "full": "also 3 rewards x 3 training seeds on " + ", ".join(TRAINED_MAPS) + ", trained for hours",
    "smoke": "every code path in about two minutes on 2 cores (15 cells: cologne1 and cologne3, their first 5 "
             "minutes, brief agents); the numbers mean nothing",
    "recipe": "RESCO's recipe and budget (100 one-hour episodes per agent) on four maps"}
# RESCO's recipe and budget (recipe_study): its reward and the momentum one, 100 one-hour episodes per agent
RECIPE_REWARDS = ("resco-wait", "momentum")
RECIPE_EPISODES = 100


def map_agents(name: str) -> tuple[str, ...]:
    """The agents trained on map `name` (when its preset trains there): see :data:`MAP_REWARDS`."""
    kinds = AGENT_KINDS if MAPS[name][3] > 1 else ("dqn",)
    return tuple(f"{kind}-{r}" for kind in kinds for r in MAP_REWARDS.get(name, REWARDS))


def resco_study(preset: str = "full", maps=None):
    """The RESCO study: every controller on every map; DQN agents with the rewards of :data:`MAP_REWARDS`
    on the maps of the preset, reward-normalized (results/collapse): on one signal one DQN (``dqn-``,
    RESCO's IDQN there), on a network both one DQN per signal with its own spaces (``idqn-``, RESCO's IDQN,
    :func:`tsc_kit.independent.train_independent`) and one policy shared by every signal (``dqn-``,
    ``shared_spaces=True``). A training budget is counted in one-hour episodes (:data:`EPISODES`: RESCO
    trains 100; the kit 30 on one signal and fewer on networks, on 2 cores) times the signals (decisions of
    all signals): the same simulated hours for the shared and the independent agents."""
    if preset not in PRESETS:
        raise ValueError(f"unknown preset {preset!r}; choose one of {list(PRESETS)}.")
    trained, n_train, n_eval, factor, episode_s, preset_maps = PRESETS[preset]
    maps = preset_maps if maps is None else tuple(maps)  # None: the preset's maps
    if preset == "recipe":  # its own maps (of those asked for), in its order: the cheap ones first
        return recipe_study(tuple(m for m in PRESETS["recipe"][0] if m in maps))
    for name in maps:
        resco_scenario(name)  # names checked, files found, before anything runs
    scenarios = []
    for name in maps:
        begin_s, step, _, n = MAPS[name]
        steps = max(int(EPISODES.get(name, 0) * factor * episode_s // step) * n, 1)
        agents = map_agents(name) if name in trained else False
        scenarios.append(Scenario(ROUTE_FILE, 1.0, name, episode_s, (("shared_spaces", True),) if n > 1 else (),
                                  agents=agents, train_steps=steps))  # the idqn- agents use each signal's own spaces
    trained_here = {a for sc in scenarios if sc.agents for a in sc.agents}
    agents = tuple(f"{kind}-{r}" for kind in AGENT_KINDS for r in REWARDS if f"{kind}-{r}" in trained_here)
    pairs = [("dqn-momentum", "dqn-waiting"), ("dqn-co2", "dqn-waiting"), ("dqn-waiting", "max-pressure"),
             ("idqn-waiting", "dqn-waiting"), ("idqn-waiting", "max-pressure")]
    return Study("resco", tuple(scenarios), (*CONTROLLERS, *agents), train_seeds=tuple(range(n_train)),
                 eval_seeds=EVAL_SEEDS[:n_eval], total_timesteps=1,
                 curve_seeds=EVAL_SEEDS[:1], train_options=(("normalize_reward", True),),
                 pairs=tuple((a, b) for a, b in pairs if {a, b} <= {*agents, *CONTROLLERS}),
                 pair_metrics=("delay_s", "co2_per_trip_g", "throughput"),
                 purpose="RESCO's eight maps: the controllers everywhere, DQN agents (one per signal and shared) on "
                         f"{', '.join(trained) or 'none'}", preset=preset)


def recipe_study(maps=PRESETS["recipe"][0]):
    """RESCO's recipe at RESCO's budget on its maps (the issue "agents that hold their own"): every agent learns
    from RESCO's state (``observation="resco"``, drq_norm) with RESCO's DQN (``settings="resco"``: exploration
    1.0 -> 0.0 over 80 %, a 10,000-step buffer, no reward normalization) for :data:`RECIPE_EPISODES` one-hour
    episodes, on RESCO's reward (``resco-wait``, wait_norm) and on the momentum reward; one DQN per signal on a
    network (``idqn-``, RESCO's IDQN). A checkpoint every 5 episodes is evaluated on the validation demands
    (:data:`tsc_kit.checkpoints.VALIDATION_SEEDS`, which are also the learning curve's), the best is the agent,
    and the test demands (``EVAL_SEEDS[:3]``) are played by it alone. The controllers run on the same maps."""
    from ..checkpoints import VALIDATION_SEEDS

    maps = tuple(maps)
    for name in maps:
        resco_scenario(name)
    scenarios, agents = [], []
    for name in maps:
        begin_s, step, _, n = MAPS[name]
        kind = "idqn" if n > 1 else "dqn"
        mine = tuple(f"{kind}-{r}" for r in RECIPE_REWARDS)
        agents += [a for a in mine if a not in agents]
        options = (("observation", "resco"), *((("shared_spaces", True),) if n > 1 else ()))
        scenarios.append(Scenario(ROUTE_FILE, 1.0, name, EPISODE_S, options, agents=mine,
                                  train_steps=RECIPE_EPISODES * (EPISODE_S // step) * n))
    pairs = [(f"{k}-momentum", f"{k}-resco-wait") for k in AGENT_KINDS] + \
        [(f"{k}-resco-wait", "max-pressure") for k in AGENT_KINDS] + \
        [(f"{k}-momentum", "max-pressure") for k in AGENT_KINDS]
    return Study("resco", tuple(scenarios), (*CONTROLLERS, *agents), train_seeds=(0, 1, 2),
                 eval_seeds=EVAL_SEEDS[:3], total_timesteps=1, checkpoint_every=5, curve_seeds=VALIDATION_SEEDS,
                 validation_seeds=VALIDATION_SEEDS, train_options=(("settings", "resco"),),
                 pairs=tuple((a, b) for a, b in pairs if {a, b} <= {*agents, *CONTROLLERS}),
                 pair_metrics=("delay_s", "co2_per_trip_g", "throughput"),
                 purpose="RESCO's recipe and budget on " + ", ".join(maps) + ": RESCO's state, DQN and reward, and the "
                         "momentum reward, 100 one-hour episodes, checkpoints chosen on validation demands",
                 preset="recipe")


# ----------------------------------------------------------------------------- the summary and its README
SUMMARY_METRICS = ("delay_s", "waiting_time_s", "travel_time_s", "queue_length", "throughput", "backlog", "co2_g",
                   "co2_per_trip_g")
# RESCO's published average delay (s), its Table 1: the best training episode of the mean over 5 seeds
# (RESCO's utils/graph.py takes the minimum over episodes), so a learner's number is optimistic beside
# the kit's final greedy policy. Transcribed from the paper by a third party (PUBLISHED_SOURCE); the
# IDQN row was checked against the paper's text there, the others were not. Table 1 has no row for
# the controllers and no column for grid4x4 and arterial4x4: those are absent, never filled in.
PUBLISHED: dict[str, dict[str, float]] = {
    "IDQN": {"cologne1": 26.05, "cologne3": 23.99, "cologne8": 22.06, "ingolstadt1": 21.48, "ingolstadt7": 31.19,
             "ingolstadt21": 59.64},
    "IPPO": {"cologne1": 55.07, "cologne3": 22.13, "cologne8": 21.49, "ingolstadt1": 19.85, "ingolstadt7": 30.7,
             "ingolstadt21": 67.65},
    "MPLight": {"cologne1": 28.74, "cologne3": 83.65, "cologne8": 60.42, "ingolstadt7": 48.21, "ingolstadt21": 78.16},
    "FMA2C": {"cologne1": 30.12, "cologne3": 25.37, "cologne8": 33.28, "ingolstadt1": 25.36, "ingolstadt7": 48.99,
              "ingolstadt21": 90.42},
}
PUBLISHED_SOURCE = ("Ault and Sharon 2021, Table 1, as transcribed in github.com/E-nej/Adaptive-Traffic-Signal-Control "
                    "docs/PLAN_REALISM.md (commit a6680984) and configs/v6/summarize.py (commit 0f1df254); the "
                    "ingolstadt7 column agrees with an independent copy (a 2026 slide deck citing RESCO).")
# the kit's methods nearest to a RESCO row: on a network idqn-waiting is RESCO's IDQN (one DQN per signal on the
# waiting time) and dqn-waiting (one DQN shared by every signal) stands beside it; on one signal dqn-waiting is IDQN
KIT_FOR = {"idqn-waiting": "IDQN", "dqn-waiting": "IDQN"}


def kit_idqn(map_name: str) -> str:
    """The kit's method that is RESCO's IDQN on `map_name`: one DQN per signal."""
    return "dqn-waiting" if MAPS[map_name][3] == 1 else "idqn-waiting"


def summary(out: str | Path) -> pd.DataFrame:
    """``summary.csv`` of a RESCO study folder, from its CSVs: one row per (map, method), the mean of
    every metric over training seeds and evaluation episodes (agents that learned), the delay's
    95 % interval, and how many agents learned of how many."""
    study, rows, agents = load(out)
    kept = usable(rows)
    table = []
    for (net, method), df in kept.groupby(["net", "method"], sort=False):
        iv = mean_interval(df, method, "delay_s")
        counted = agents[(agents["net"] == net) & (agents["method"] == method)] if len(agents) else agents
        table.append({"map": net, "method": method, "signals": signals(net),
                      **{m: float(df[m].mean()) for m in SUMMARY_METRICS},
                      "delay_low": iv["low"], "delay_high": iv["high"], "delay_median": float(df["delay_s"].median()),
                      "delay_min": float(df["delay_s"].min()),
                      "delay_max": float(df["delay_s"].max()), "train_seeds": iv["seeds"],
                      "eval_seeds": iv["demands"],
                      "learned": f"{int(counted['learned'].sum())} of {len(counted)}" if len(counted) else None})
    order = {name: k for k, name in enumerate(MAPS)}
    return pd.DataFrame(table).sort_values("map", key=lambda c: c.map(order), kind="stable").reset_index(drop=True)


def write_summary(out: str | Path) -> Path:
    """Write ``summary.csv`` (see :func:`summary`) into the study folder."""
    path = Path(out) / "summary.csv"
    summary(out).round(3).to_csv(path, index=False)
    return path


def beside_published(table: pd.DataFrame) -> pd.DataFrame:
    """The kit's delays beside RESCO's published ones: map x (method, kit / RESCO / ratio)."""
    rows = []
    for r in table.itertuples():
        published = PUBLISHED.get(KIT_FOR.get(r.method, ""), {}).get(r.map)
        rows.append({"map": r.map, "method": r.method, "kit delay (s)": r.delay_s,
                     "RESCO (s)": published, "kit / RESCO": r.delay_s / published if published else None})
    return pd.DataFrame(rows)


def run(preset: str = "full", out: str | Path = "runs/resco", jobs: int = 1, scheduler=None, force: bool = False,
        maps=None, progress: bool = True) -> pd.DataFrame:
    """Run (or resume) the RESCO study into `out`, then write ``summary.csv`` and ``README.md``; `maps`
    None: the preset's (every map, or smoke's two)."""
    run_study(resco_study(preset, maps), out, jobs, scheduler, progress, force)
    write_summary(out)
    write_fair_table(out)
    write_readme(out)
    return pd.read_csv(Path(out) / "summary.csv")


def add_resco(subparsers) -> None:
    """The ``resco`` command of ``python -m tsc_kit``."""
    p = subparsers.add_parser(
        "resco", help="RESCO's eight maps: controllers everywhere, agents on four (resumable)",
        description="Run the controllers on RESCO's maps and train DQN agents on the preset's maps (on networks "
                    "one DQN per signal, idqn-waiting, and one shared by every signal, dqn-waiting); "
                    "write resco.csv, summary.csv (map, method, delay_s...), report.md and README.md (beside "
                    f"RESCO's published delays) into --out. Needs {INSTALL}.")
    p.add_argument("--preset", choices=list(PRESETS), default="controllers",
                   help="; ".join(f"{k}: {v}" for k, v in PRESET_HELP.items()) + " (default: %(default)s)")
    p.add_argument("--maps", nargs="+", choices=list(MAPS), default=None, metavar="MAP",
                   help=f"which maps ({', '.join(MAPS)}; default: the preset's, every map but smoke's two)")
    p.add_argument("--out", metavar="DIR", default="runs/resco", help="output folder")
    add_jobs(p, "cells run at a time in local processes (default: %(default)s; -1: every core)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="a Dask scheduler (pip install 'tsc_kit[cluster]')")
    p.add_argument("--force", action="store_true", help="allow writing into the kit's shipped results/ folder")
    p.set_defaults(func=_run_resco)


def _run_resco(args) -> int:
    resco_folder()  # the extra, before anything is written
    print(f"resco --preset {args.preset}: {PRESET_HELP[args.preset]}", flush=True)
    table = run(args.preset, args.out, args.jobs, args.scheduler, args.force, args.maps)
    shown = table[["map", "method", "delay_s", "co2_per_trip_g", "backlog", "learned"]].round(1)
    print(shown.fillna({"learned": ""}).to_string(index=False))  # a controller learns nothing: blank, not NaN
    print(f"wrote {Path(args.out) / 'summary.csv'} and {Path(args.out) / 'README.md'}")
    return 0


RATIO_NOTE = 1.5  # a delay this many times RESCO's (or less than 1/1.5 of it) is listed as a difference


def write_readme(out: str | Path) -> Path:
    """``README.md`` of a RESCO study folder, from ``summary.csv`` and the report's comparisons only."""
    out = Path(out)
    study, rows, _ = load(out)
    table = pd.read_csv(out / "summary.csv")
    name = study.label
    run_json = json.loads((out / "run.json").read_text())
    seeds = study.train_seeds
    lines = ["# RESCO's eight maps, run by tsc_kit", "",
             f"Written by `tsc_kit.studies.resco.write_readme` from `summary.csv` and `resco.csv` (preset "
             f"`{load_study(out).preset}`, {run_json.get('wall_s', 0) / 60:.0f} min on this machine): every number "
             "and sentence below comes from those files. Regenerate with "
             f"`python -m tsc_kit resco --preset {study.preset} --out DIR --jobs 2` (needs `pip install "
             "'tsc_kit[resco]'`).", "",
             "## Settings", "",
             "RESCO's own (its `map_config.py`): one hour per map from the begin below, a decision every step with "
             "the yellow inside it; the kit adds a 120 s maximum green (RESCO has none), SUMO "
             f"{run_json.get('versions', {}).get('sumo', '1.28')} instead of RESCO's 1.9, teleporting off as in "
             f"RESCO. {len(study.eval_seeds)} evaluation episodes per policy (SUMO's random seed; the demand is the "
             "map's route file).", "",
             "| map | signals | begin (s) | step (s) | yellow (s) |", "|---|---|---|---|---|"]
    lines += [f"| {m} | {n} | {b:,} | {st} | {y} |" for m, (b, st, y, n) in MAPS.items()]
    lines += ["", "Licences: the Cologne maps come from TAPAS Cologne (CC BY-NC-SA 3.0), the Ingolstadt maps from "
              "InTAS (GNU GPL v3); RESCO ships grid4x4 with a CC BY-NC-SA 4.0 licence. The files stay in the "
              "sumo-rl package; the kit never copies them.", ""]
    methods = list(dict.fromkeys(table["method"]))
    delay = table.pivot(index="map", columns="method", values="delay_s").reindex(
        [m for m in MAPS if m in set(table["map"])])[methods]
    learned = table.set_index(["map", "method"])["learned"].fillna("")
    lines += ["## Delay per vehicle (s), every method on every map", "",
              "`delay_s`: time loss plus departure delay, with the vehicles that never entered counted (RESCO's "
              "metric). Agents: only those that learned enter a mean; `k/n` says how many learned. On a network "
              f"{name('dqn-waiting')} is one DQN shared by every signal and {name('idqn-waiting')} one DQN per signal "
              "(RESCO's IDQN); on one signal they are the same, and only the first is trained.", "",
              "| map | " + " | ".join(name(m) for m in methods) + " |", "|---|" + "---|" * len(methods)]
    for m, r in delay.iterrows():
        cells = []
        for method in methods:
            v, k = r[method], learned.get((m, method), "")
            text = "" if pd.isna(v) else f"{v:.1f}"
            if isinstance(k, str) and k:
                text = f"{text} ({k.replace(' of ', '/')})" if text else f"none learned ({k.replace(' of ', '/')})"
            cells.append(text)
        lines.append(f"| {m} | " + " | ".join(cells) + " |")
    best = table[table["method"].isin(CONTROLLERS)].sort_values("delay_s").groupby("map", sort=False).head(1)
    counts = best["method"].value_counts()
    lines += ["", "Lowest delay among the controllers: " + "; ".join(
        f"{name(k)} on {v} of {len(best)} maps ({', '.join(best.loc[best['method'] == k, 'map'])})"
        for k, v in counts.items()) + ".", ""]
    spread = table[(table["delay_max"] > 2 * table["delay_min"]) & (table["delay_max"] - table["delay_min"] > 60)]
    lines += ["Episodes far apart (the worst more than twice the best, and over a minute more): "
              + ("; ".join(f"{name(r.method)} on {r.map} ({r.delay_min:.1f}-{r.delay_max:.1f} s)"
                           for r in spread.itertuples()) or "none")
              + ". With teleporting off (as in RESCO) a junction can lock up for the rest of the hour, vehicles "
              "blocking each other inside it, and one such episode moves a mean: read the range beside it "
              "(`delay_min`, `delay_max` in `summary.csv`).", "",
              "Same seed, same episode: every episode runs SUMO in a clean process of its own (tsc_kit.sim.worker). "
              "libsumo kept state between the simulations of one process, and on cologne1 the same seed then gave "
              "another hour (plain libsumo, no kit code: 38.54 s or 39.04 s of time loss; `python "
              "benchmarks/check_repeat.py` shows both ways). The shipped cologne1 rows were made that way and were "
              "re-evaluated with the shipped policies (results/migrations/reevaluate_cologne1.py); "
              "`tests/test_repeat.py` repeats every map in one process and in a fresh one.", ""]
    # beside RESCO, on the same footing (beside_resco.csv) and as published
    fair = out / FAIR_TABLE
    if fair.is_file():
        lines += ["## Beside RESCO on the same footing", "",
                  "RESCO publishes a learner's best training episode (per episode the mean over its trials, then the "
                  "minimum over 100 episodes, exploration on); its own curves are in its repository "
                  f"({SOURCE}, extracted into `resco_curves.csv`). Here both footings stand side by side, from "
                  "`beside_resco.csv` (`tsc_kit.studies.beside_resco`): RESCO's best and last-10 mean (IDQN for every "
                  "learner, its Fixed for the net's program, its MaxPressure for Max Pressure); the kit's training "
                  "episodes computed the same way; and the kit's chosen policies on held-out demands, every agent "
                  f"counted. A lock-up is a held-out hour that left >= {LOCKUP_BACKLOG} vehicles outside.", ""]
        lines += fair_markdown(pd.read_csv(fair), name) + [""]
    lines += ["## Beside RESCO's published delays", "",
              "RESCO's Table 1 reports the learners only, on the six real maps, and as the best training episode "
              "(of the mean over 5 seeds): an optimistic figure beside the kit's final greedy policy. Source: "
              f"{PUBLISHED_SOURCE} It has no row for Fixed Time or Max Pressure (they are dashed lines in its "
              "figure) and no grid4x4 or arterial4x4 column, so those cells have no RESCO number here.", "",
              "The kit's IDQN is RESCO's method, one DQN per signal on the waiting time: `idqn-waiting` on a "
              "network (each signal its own observation and greens, `tsc_kit.independent`), `dqn-waiting` on one "
              "signal (one DQN for its one signal is the same thing). Beside it on a network, `dqn-waiting` is one "
              "DQN shared by every signal (padded observations and the signal's one-hot, `shared_spaces=True`): "
              "not a RESCO row.", "",
              "| map | kit IDQN, mean (median) | kit shared DQN-Wait, mean (median) | kit: best agent, mean (median) | "
              "kit: Max Pressure, mean (median) | RESCO IDQN | kit / RESCO IDQN (means) | RESCO IPPO | "
              "RESCO MPLight | RESCO FMA2C |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    far, compared = [], []
    fmt = lambda v: "" if v is None or (isinstance(v, float) and pd.isna(v)) else f"{v:.1f}"  # noqa: E731
    both = lambda t: f"{t['delay_s'].iloc[0]:.1f} ({t['delay_median'].iloc[0]:.1f})"  # noqa: E731
    for m in MAPS:
        here = table[table["map"] == m]
        kit = here[here["method"] == kit_idqn(m)]
        shared = here[here["method"] == "dqn-waiting"] if signals(m) > 1 else here.iloc[:0]
        mp = here[here["method"] == "max-pressure"]
        agents = here[~here["method"].isin(CONTROLLERS)].sort_values("delay_s")
        best_agent = f"{name(agents['method'].iloc[0])}: {both(agents)}" if len(agents) else ""
        idqn = PUBLISHED["IDQN"].get(m)
        ratios = []
        for label, t in (("IDQN", kit), ("shared", shared)):
            if len(t) and idqn:
                ratio = t["delay_s"].iloc[0] / idqn
                ratios.append(f"{label} {ratio:.2f}")
                compared.append(f"{m} ({label})")
                if not 1 / RATIO_NOTE <= ratio <= RATIO_NOTE:
                    far.append(f"{m} ({'the shared DQN-Wait, ' if label == 'shared' else ''}{ratio:.2f}x)")
        kit_cell = f"{name(kit_idqn(m))}: {both(kit)}" if len(kit) else "not trained"
        shared_cell = "(one signal: the IDQN)" if signals(m) == 1 else both(shared) if len(shared) else "not trained"
        lines.append(f"| {m} | {kit_cell} | {shared_cell} | {best_agent} | {both(mp) if len(mp) else ''} | "
                     f"{fmt(idqn)} | {', '.join(ratios)} | {fmt(PUBLISHED['IPPO'].get(m))} | "
                     f"{fmt(PUBLISHED['MPLight'].get(m))} | {fmt(PUBLISHED['FMA2C'].get(m))} |")
    lines += ["", f"Kit agents set beside RESCO's IDQN: {len(compared)}"
              + (f" ({', '.join(compared)})" if compared else "") + ". Delays more than 1.5x apart: "
              + (", ".join(far) if far else "none") + ".", "",
              "Why the kit's numbers differ: SUMO 1.28 against 1.9 (car-following and insertion changed); the "
              "kit's observation (phase, per-lane density and queue) and reward against RESCO's (IDQN: per-lane "
              "waiting, queue, approaching vehicles and speeds; reward -waiting/224, clipped); Table I's DQN "
              "(exploration 0.05 -> 0.01, a replay buffer of every step) against RESCO's (1.0 -> 0.0, 10,000 "
              "steps); for the shared DQN-Wait, one DQN for every signal against RESCO's one per signal; the "
              "training budget (below); and RESCO's best training episode against the kit's final policy on "
              "held-out seeds.", ""]
    # the emissions question: totals beside per trip and the backlog
    lines += ["## CO2: totals beside per trip and the backlog", "",
              "Under a backlog the total favours a policy that keeps vehicles out, so CO2 per completed trip and "
              "the vehicles that never entered stand beside it.", "",
              "| map | method | CO2 (kg) | CO2 per trip (g) | throughput | backlog |", "|---|---|---|---|---|---|"]
    for r in table.itertuples():
        lines.append(f"| {r.map} | {name(r.method)} | {r.co2_g / 1000:.1f} | {r.co2_per_trip_g:.1f} | "
                     f"{r.throughput:.0f} | {r.backlog:.1f} |")
    trained = [m for m in study.methods if m.trained]
    if trained:
        episodes = lambda sc: sc.train_steps // (sc.episode_s // MAPS[sc.net][1]) // MAPS[sc.net][3]  # noqa: E731
        length = "one-hour" if study.scenarios[0].episode_s == EPISODE_S else f"{study.scenarios[0].episode_s} s"
        budget = "; ".join(f"{sc.net} {sc.train_steps:,} decisions ({episodes(sc)} {length} episodes)"
                           for sc in study.scenarios if sc.agents)
        kinds = ("one DQN per signal (`idqn-`, RESCO's IDQN) and one shared by every signal (`dqn-`)"
                 if any(m.algo == "idqn" for m in trained) else "one DQN shared by every signal (`dqn-`)")
        recipe = ("RESCO's DQN settings (`settings=\"resco\"`, `tsc_kit.settings.RESCO_DQN`) and its state "
                  "(`observation=\"resco\"`)" if dict(study.train_options).get("settings") == "resco"
                  else "Table I's settings, reward-normalized")
        lines += ["", "## Agents", "",
                  f"DQN with {recipe}: on one signal one DQN (`dqn-`), on a network "
                  f"{kinds}. Training seeds {list(seeds)}: {budget} (decisions of all signals: the same simulated "
                  "hours for every agent of a map). RESCO trains IDQN for 100 episodes per map.", ""]
        for sc in study.scenarios:
            if not sc.agents:
                continue
            here = rows[rows["net"] == sc.net]
            for a, b in [(a, b) for a, b in study.pairs if {a, b} <= set(here["method"])]:
                for metric in ("delay_s", "co2_per_trip_g"):
                    lines.append(f"- {sc.net}: " + verdict(compare(here, a, b, metric), name))
        lines.append("")
    path = out / "README.md"
    path.write_text("\n".join(lines))
    return path
