"""When does the reward matter? The demand-regime study, declared on the study engine. Lesson 07.

At the kit's demand every sensible controller serves the demand; the paper's claims live in congested
traffic. The regime study trains and evaluates rewards at several demand levels (``demand_scale``)
with DQN and PPO, beside the classical controllers::

    python -m tsc_kit sweep --preset full --out runs/regimes --jobs 2

It is a :class:`tsc_kit.studies.study.Study` (cells, resuming, ``learned``, the report: :mod:`tsc_kit.studies.study`,
:mod:`tsc_kit.studies.report`); this module only declares its presets and draws its regime map. Every agent
trains on the reward divided by a running return scale (``normalize_reward=True``): without it the
``co2`` reward's agents stay on one constant action (``results/collapse``).
"""

from __future__ import annotations

import json
import os
import textwrap
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from ..arguments import add_jobs
from ..checkpoints import VALIDATION_SEEDS
from ..env import EVAL_SEEDS
from ..reporting.methods import label, style
from ..reporting.stats import difference_interval
from ..sim.metrics import METRIC_INFO, with_derived
from ..sim.paths import SHIPPED_REGIMES
from .engine import run_study
from .report import BACKLOG_VEHICLES, usable
from .study import Method, Scenario, Study, grid

CONTROLLERS = ("max-pressure", "lqf", "fixed-time", "actuated")
AGENTS = ("dqn-momentum", "dqn-speed", "dqn-queue", "dqn-co2", "ppo-momentum", "ppo-co2")
PAIRS = (("dqn-momentum", "dqn-co2"), ("ppo-momentum", "ppo-co2"),  # momentum or CO2 as the training signal
         ("dqn-momentum", "dqn-speed"),  # weighting by mass
         ("dqn-momentum", "ppo-momentum"), ("dqn-co2", "ppo-co2"),  # DQN or PPO
         ("dqn-momentum", "max-pressure"))  # the best agent's reward against the best controller
NORMALIZED = (("normalize_reward", True),)
MAP_METRICS = {m: (title, METRIC_INFO[m].larger_better) for m, title in (  # regime map: metric -> (title, larger?)
    ("co2_per_trip_g", "CO2 per completed trip (g)"), ("delay_s", "delay per vehicle due (s)"),
    ("throughput", "throughput (vehicles)"))}


def regime_study(name: str, levels, train_seeds, n_eval: int, steps: int, episode_s: int = 1000,
                 purpose: str = "", traffics=("heterogeneous",)) -> Study:
    """The regime study at one size (the presets below)."""
    return Study("regimes", grid(traffics, levels, episode_s=episode_s), (*AGENTS, *CONTROLLERS),
                 train_seeds=tuple(train_seeds), eval_seeds=EVAL_SEEDS[:n_eval], total_timesteps=steps,
                 train_options=NORMALIZED, pairs=PAIRS,
                 purpose=f"preset {name}: {purpose}")


def recipe_study(levels=(1.6, 1.3, 1.0), train_seeds=range(5), n_eval: int = 10, steps: int = 20_000) -> Study:
    """The regime study with RESCO's recipe where it applies (the recipe of the RESCO campaign,
    ``resco_study("recipe")`` of :mod:`tsc_kit.studies.resco`): RESCO's state (``observation="resco"``), its
    DQN settings (:data:`tsc_kit.settings.RESCO_DQN`) for the DQN methods, and for every agent the checkpoint chosen on
    validation demands every 5 episodes. PPO keeps its own settings. The kit's rewards are not on RESCO's
    scale (its ``wait_norm`` is divided by 224 and clipped), so every agent trains on the normalized reward, as
    in the first regime study. 20,000 decisions of 5 s are 100 episodes of 1,000 s: RESCO's budget. The
    congested levels come first: a campaign cut short (it takes about 12 hours on 2 cores) has them."""
    agents = tuple(Method(m, m.split("-")[0], m.split("-", 1)[1], (("settings", "resco"),) if m.startswith("dqn-")
                          else ()) for m in AGENTS)
    scenarios = tuple(Scenario(sc.traffic, sc.demand_scale, sc.net, sc.episode_s, (("observation", "resco"),))
                      for sc in grid(("heterogeneous",), levels, episode_s=1000))
    return Study("regimes", scenarios, (*agents, *CONTROLLERS), train_seeds=tuple(train_seeds),
                 eval_seeds=EVAL_SEEDS[:n_eval], total_timesteps=steps, train_options=NORMALIZED, pairs=PAIRS,
                 checkpoint_every=5, curve_seeds=VALIDATION_SEEDS, validation_seeds=VALIDATION_SEEDS,
                 preset="recipe", purpose="preset recipe: the regime study with RESCO's state, its DQN settings and "
                 "checkpoints chosen on validation demands, 100 episodes per agent")


SWEEP_PRESETS = {
    "smoke": regime_study("smoke", (1.0, 1.6), (0,), 2, 200, 100, "every code path in about a minute; the numbers "
                          "mean nothing"),
    "class": regime_study("class", (1.0, 1.6), (0, 1, 2), 5, 10_000, 1000, "a lecture: about 25 minutes on 2 cores"),
    "full": regime_study("full", (1.0, 1.3, 1.6), range(5), 10, 20_000, 1000,
                         "the shipped results/regimes: heterogeneous traffic at three demand levels, 90 agents "
                         "(5 training seeds x 6 methods x 3 levels) and the four controllers"),
    "recipe": recipe_study(),
}


EXPLORING = (("exploration_initial_eps", 1.0), ("exploration_final_eps", 0.05), ("exploration_fraction", 0.2))


def collapse_study(train_seeds=range(3), steps: int = 20_000, n_eval: int = 10,
                   rewards=("co2", "waiting"), explore: bool = False) -> Study:
    """Why do agents stay on one constant action? DQN on the rewards of a few hundred per step, with
    Table I as it stands and with the reward normalized (``normalize_reward=True``); with `explore`
    also with more exploration (epsilon 1.0 -> 0.05 over the first 20 %). Heterogeneous traffic at the
    kit's demand."""
    methods, pairs, labels = [], [], []
    for reward in rewards:
        name = f"dqn-{reward}"
        methods += [Method(name, "dqn", reward), Method(f"{name}+norm", "dqn", reward, NORMALIZED)]
        kit = label(name)  # the kit's own row name of the method, so a lesson names it one way (DQN-CO2)
        labels += [(name, f"{kit}, Table I"), (f"{name}+norm", f"{kit}, normalized reward")]
        pairs.append((f"{name}+norm", name))
        if explore:
            methods.append(Method(f"{name}+explore", "dqn", reward, EXPLORING))
            labels.append((f"{name}+explore", f"{kit}, more exploration"))
            pairs.append((f"{name}+explore", name))
    return Study("collapse", grid(("heterogeneous",)), tuple(methods), train_seeds=tuple(train_seeds),
                 eval_seeds=EVAL_SEEDS[:n_eval], total_timesteps=steps, pairs=tuple(pairs),
                 pair_metrics=("delay_s", "phase_switches"), labels=tuple(labels), preset="collapse",
                 purpose="reward scale and exploration against collapse to a constant action: DQN, 20,000 steps, "
                         "heterogeneous traffic at the kit's demand")


def sweep(preset: str | Study = "smoke", out: str | Path = "runs/regimes", jobs: int = 1, scheduler=None,
          force: bool = False, progress: bool = True) -> pd.DataFrame:
    """Run the cells of a preset that `out` does not hold yet, then write the results; the rows."""
    if isinstance(preset, str):
        if preset not in SWEEP_PRESETS:
            raise ValueError(f"unknown preset {preset!r}; choose one of {list(SWEEP_PRESETS)}.")
        preset = SWEEP_PRESETS[preset]
    return run_study(preset, out, jobs, scheduler, progress, force)


def load_regimes(results: str | Path | None = None) -> pd.DataFrame:
    """The rows of a regime study: `results`, else ``$TSC_KIT_REGIMES``, else the shipped ``results/regimes``."""
    folder = Path(results or os.environ.get("TSC_KIT_REGIMES") or SHIPPED_REGIMES)
    if not (folder / "regimes.csv").is_file():
        raise FileNotFoundError(f"{folder} holds no regime study (no regimes.csv). Make one with `python -m "
                                f"tsc_kit sweep --preset smoke --out {folder}`, or set TSC_KIT_REGIMES to its folder.")
    rows = pd.read_csv(folder / "regimes.csv")
    return rows.astype({"train_seed": "Int64", "learned": "boolean"})


# ----------------------------------------------------------------------------- the regime map
def ranking(rows: pd.DataFrame, metric: str, larger_better: bool) -> pd.DataFrame:
    """Methods of one (level, traffic) ordered best first on `metric` (learned agents only), with the
    95 % interval of each method's difference to the best (over training seeds and demands)."""
    rows = with_derived(usable(rows))
    means = rows.groupby("method", sort=False)[metric].mean().sort_values(ascending=not larger_better)
    best, out = means.index[0], []
    for method, value in means.items():
        gap = difference_interval(rows, method, best, metric) if method != best else None
        out.append({"method": method, "mean": value, "low": gap["low"] if gap else np.nan,
                    "high": gap["high"] if gap else np.nan, "separated": bool(gap and gap["separated"])})
    return pd.DataFrame(out)


def like_for_like(ranked: pd.DataFrame, backlog: pd.Series) -> int:
    """The position in `ranked` of the best method on a backlog-blind metric under the report's rule
    (:func:`tsc_kit.studies.report.verdict`): a method wins over one ranked below it only if it left no more
    vehicles outside, unless both left fewer than ``BACKLOG_VEHICLES``. The first that wins so over every
    method below it; the methods above it had a better figure by keeping more vehicles out."""
    kept = backlog.loc[ranked["method"]].to_numpy()
    fair = lambda i: all(max(kept[i], b) < BACKLOG_VEHICLES or kept[i] <= b for b in kept[i + 1:])  # noqa: E731
    return next(i for i in range(len(kept)) if fair(i))


def regime_map(rows: pd.DataFrame) -> pd.DataFrame:
    """Per (traffic, level, metric): the best method, its mean, the runner-up and whether their
    difference's interval excludes 0 (``separated``). On CO2 per trip and throughput (backlog-blind) the best
    is named like for like (:func:`like_for_like`); ``passed_over``: the methods with a better figure that
    left more vehicles outside."""
    out = []
    for (traffic, level), group in rows.groupby(["traffic", "demand_scale"], sort=False):
        backlog = usable(group).groupby("method")["backlog"].mean()
        for metric, (_, larger) in MAP_METRICS.items():
            ranked = ranking(group, metric, larger)
            k = like_for_like(ranked, backlog) if METRIC_INFO[metric].backlog_blind else 0
            if k:  # the runner-up and its interval against the best named like for like
                ranked = ranking(group[group["method"].isin(ranked["method"].iloc[k:])], metric, larger)
            best, second = ranked.iloc[0], ranked.iloc[1]
            out.append({"traffic": traffic, "demand_scale": level, "metric": metric, "best": best["method"],
                        "mean": best["mean"], "runner_up": second["method"], "runner_up_mean": second["mean"],
                        "separated": bool(second["separated"]), "backlog": float(backlog[best["method"]]),
                        "passed_over": ", ".join(ranking(group, metric, larger)["method"].iloc[:k])})
    return pd.DataFrame(out)


def cell_text(row) -> str:
    """The text of one cell of the regime map, wrapped to lines that fit its width."""
    lines = [f"{label(row.best)}{'*' if row.separated else ''}", f"{row['mean']:.1f}", f"next: {label(row.runner_up)}"]
    if row.passed_over:
        lines += [f"{len(row.passed_over.split(', '))} passed over", "(more outside)"]
    return "\n".join(textwrap.fill(line, 22) for line in lines)


def plot_regime_map(table: pd.DataFrame):
    """The regime map: per metric a row of demand levels naming the best method, in its colour;
    ``*`` where its interval against the runner-up excludes 0."""
    levels = sorted(table["demand_scale"].unique())
    traffics = list(dict.fromkeys(table["traffic"]))
    fig = Figure(figsize=(5.4 * len(MAP_METRICS), 1.6 + 1.2 * len(traffics)), layout="constrained")
    axes = fig.subplots(1, len(MAP_METRICS), squeeze=False)[0]
    for ax, (metric, (title, _)) in zip(axes, MAP_METRICS.items()):
        for i, traffic in enumerate(traffics):
            for j, level in enumerate(levels):
                row = table[(table.traffic == traffic) & (table.demand_scale == level) & (table.metric == metric)]
                if row.empty:
                    continue
                row = row.iloc[0]
                ax.add_patch(Rectangle((j, i), 1, 1, facecolor=style(row.best).get("color", "#cccccc"), alpha=0.55,
                                       edgecolor="white", lw=2))
                ax.text(j + 0.5, i + 0.5, cell_text(row), ha="center", va="center", fontsize=6.8)
        ax.set(xlim=(0, len(levels)), ylim=(len(traffics), 0), title=title)
        ax.set_xticks(np.arange(len(levels)) + 0.5, [f"demand x{v:g}" for v in levels])
        ax.set_yticks(np.arange(len(traffics)) + 0.5, traffics)
        ax.tick_params(length=0)
    fig.suptitle("the best method per demand level (* : its 95 % interval against the runner-up, over training "
                 "seeds and demands, excludes 0; on CO2 per trip and throughput a method that left more vehicles "
                 "outside is passed over)", fontsize=10)
    return fig


# ----------------------------------------------------------------------------- Table I or the recipe?
SETTINGS = {"Table I": "table-i", "the recipe": "recipe"}  # the two regime studies' settings, as the tables name them


def settings_table(table_i: pd.DataFrame, recipe: pd.DataFrame, metric: str = "delay_s") -> pd.DataFrame:
    """Per demand level and trained method in both studies: the agents under Table I (the shipped regime study)
    and under the recipe (:func:`recipe_study`), on the same held-out demands. Columns: each one's mean `metric`
    over its agents that learned, how many learned and how many beat Webster's plan (``fixed-time``) and SUMO
    actuated (every agent counted), and recipe - Table I with its 95 % interval over training seeds and demands
    (``separated``: it excludes 0) and the verdict sentence of :func:`tsc_kit.studies.report.verdict`."""
    from .report import beats, compare, verdict

    out = []
    for level in sorted(set(recipe["demand_scale"]) & set(table_i["demand_scale"])):
        here = {k: rows[np.isclose(rows["demand_scale"], level)] for k, rows in (("table-i", table_i),
                                                                                  ("recipe", recipe))}
        controls = next(r for r in (here["recipe"], here["table-i"])  # the recipe's own where it has run them
                        if {"fixed-time", "actuated"} <= set(r["method"]))
        controls = controls[controls["train_seed"].isna()]
        for method in dict.fromkeys(m for m in here["recipe"]["method"] if m in set(here["table-i"]["method"])):
            if here["recipe"].loc[here["recipe"]["method"] == method, "train_seed"].isna().all():
                continue  # a controller
            named = {k: rows[rows["method"] == method].assign(method=f"{method} ({k})") for k, rows in here.items()}
            both = pd.concat([*named.values(), controls], ignore_index=True)
            row = {"demand_scale": level, "method": method}
            for k in here:
                mine = named[k]
                agents = mine["train_seed"].nunique()
                row[f"{k}_mean"] = float(usable(mine)[metric].mean()) if usable(mine).size else np.nan
                row[f"{k}_learned"] = f"{mine.groupby('train_seed')['learned'].first().sum()} of {agents}"
                for c in ("fixed-time", "actuated"):
                    row[f"{k}_beat_{c}"] = f"{int(beats(both, f'{method} ({k})', c, metric).sum())} of {agents}"
            p = compare(both, f"{method} (recipe)", f"{method} (table-i)", metric)
            names = {f"{method} ({k})": f"{label(method)} ({title})" for title, k in SETTINGS.items()}
            row.update(difference=p["difference"], low=p["low"], high=p["high"], separated=p["separated"],
                       verdict=verdict(p, names.get))
            out.append(row)
    return pd.DataFrame(out)


def settings_sentences(table: pd.DataFrame, complete: bool = True) -> list[str]:
    """What the comparison says, counted from :func:`settings_table` (the only place these words are made);
    not `complete`: the study has cells still to run, and the verdict is only so far."""
    if not len(table):
        return ["The recipe's regime study has no trained method beside Table I's yet."]
    lower = int((table["separated"] & (table["difference"] < 0)).sum())
    higher = int((table["separated"] & (table["difference"] > 0)).sum())
    n = len(table)
    count = lambda col: sum(int(x.split(" of ")[0]) for x in table[col])  # noqa: E731
    agents = lambda k: sum(int(x.split(" of ")[1]) for x in table[f"{k}_learned"])  # noqa: E731
    keep = ("the recipe replaces Table I in the regime study" if lower > higher else
            "Table I with normalization stays in the regime study" if higher > lower else
            "neither settings wins on delay: Table I with normalization stays, the simpler")
    return [f"Over {n} (method, demand level) pairs the recipe lowers the mean delay, separated, in {lower} and "
            f"raises it in {higher}; the rest cannot be told apart.",
            f"Agents that beat Webster's plan: {count('recipe_beat_fixed-time')} of {agents('recipe')} under the "
            f"recipe, {count('table-i_beat_fixed-time')} of {agents('table-i')} under Table I; SUMO actuated: "
            f"{count('recipe_beat_actuated')} and {count('table-i_beat_actuated')}.",
            f"So {keep}." if complete else f"So far (cells are missing), {keep}."]


def write_settings(recipe: str | Path, table_i: str | Path = SHIPPED_REGIMES) -> list[str]:
    """``settings.csv`` and ``README.md`` of the recipe's regime study folder `recipe`, beside Table I's
    (`table_i`, the shipped ``results/regimes``); the README's lines."""
    recipe = Path(recipe)
    table = settings_table(load_regimes(table_i), load_regimes(recipe))
    table.to_csv(recipe / "settings.csv", index=False)
    missing = json.loads((recipe / "run.json").read_text()).get("cells_missing", [])
    shown = lambda v: "-" if pd.isna(v) else f"{v:.1f}"  # noqa: E731
    lines = ["# The regime study under RESCO's recipe, beside Table I", "",
             "Made by `python -m tsc_kit sweep --preset recipe --out campaign/regimes_recipe --jobs 1` (resumable), "
             "shipped by `python results/migrations/ship_regimes_recipe.py`. The agents learn from RESCO's state with "
             "RESCO's DQN settings (exploration 1.0 -> 0.0 over 80 %, buffer 10,000, 100 episodes of 1000 s), each "
             "policy the checkpoint chosen on validation demands every 5 episodes (`tsc_kit.studies.regimes."
             "recipe_study`); PPO keeps its settings. `../regimes` is the same study under Table I with the reward "
             "normalized; both play the same 10 held-out demands per level.", ""]
    if missing:
        lines += [f"**Incomplete**: {len(missing)} cells have not run yet; the sentences count what has.", ""]
    lines += [f"- {x}" for x in settings_sentences(table, complete=not missing)] + [""]
    lines += ["| demand | method | delay, Table I (s) | delay, the recipe (s) | recipe - Table I [95 %] | learned | "
              "beat Webster | beat actuated |", "|---|---|---|---|---|---|---|---|"]
    for r in table.to_dict("records"):
        gap = "-" if pd.isna(r["difference"]) else (f"{r['difference']:+.1f} [{r['low']:+.1f}, {r['high']:+.1f}]"
                                                    + (" separated" if r["separated"] else ""))
        both = lambda what, r=r: f"{r['table-i_' + what]} / {r['recipe_' + what]}"  # noqa: E731
        lines.append(f"| x{r['demand_scale']:g} | {label(r['method'])} | {shown(r['table-i_mean'])} | "
                     f"{shown(r['recipe_mean'])} | {gap} | {both('learned')} | {both('beat_fixed-time')} | "
                     f"{both('beat_actuated')} |")
    lines += ["", "Learned, beat Webster, beat actuated: Table I / the recipe, every agent counted, on the same "
              "demands "
              "(the mean delay over the 10 demands). Delay: the mean over the agents that learned. The study's own "
              "report, every table and paired comparison: `report.md`.", ""]
    (recipe / "README.md").write_text("\n".join(lines))
    return lines


# ----------------------------------------------------------------------------- command line
def add_sweep(subparsers) -> None:
    """The ``sweep`` command of ``python -m tsc_kit``."""
    p = subparsers.add_parser(
        "sweep", help="demand levels x rewards x DQN/PPO, beside the controllers (resumable)",
        description="Train and evaluate every reward at several demand levels and write regimes.csv, agents.csv "
                    "and report.md into --out; a rerun runs only the missing cells. Presets: "
                    + "; ".join(f"{k}: {p.purpose.split(': ', 1)[1]}" for k, p in SWEEP_PRESETS.items()) + ".")
    p.add_argument("--preset", choices=list(SWEEP_PRESETS), default="smoke", help="how big")
    p.add_argument("--out", metavar="DIR", default="runs/regimes", help="output folder")
    add_jobs(p, "cells run at a time in local processes (default: %(default)s; -1: every core)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="a Dask scheduler, e.g. tcp://host:8786 "
                   "(needs pip install 'tsc_kit[cluster]')")
    p.add_argument("--force", action="store_true", help="allow writing into the kit's shipped results/ folder")
    p.set_defaults(func=_run_sweep)


def _run_sweep(args) -> int:
    sweep(args.preset, args.out, args.jobs, args.scheduler, args.force)
    return 0
