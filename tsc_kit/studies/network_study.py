"""A study on a network of signals, declared on the study engine. Lesson 08.

    python -m tsc_kit network --net arterial3 --out results/networks/arterial3 [--jobs 2] [--scheduler ADDR]

:func:`network_study` declares it: every controller (one per signal) and DQN policies shared by
every signal (:func:`tsc_kit.train_network`) for each reward, both traffic mixes, the training seeds
and the evaluation demands. It runs on the engine (:mod:`tsc_kit.studies.study`): cells, resuming, the
``learned`` check (constant actions shared by every signal; each agent's untrained start), the one
results layout (``network.csv``, ``intersections.csv``: one row per episode and signal) and the
report (:mod:`tsc_kit.studies.report`). :func:`write_tables` adds the tables by signal (``tables.md``).
"""

from __future__ import annotations

import argparse
import json
from dataclasses import replace
from pathlib import Path

import pandas as pd

from ..arguments import add_jobs, count, seed
from ..checkpoints import VALIDATION_SEEDS
from ..env import EVAL_SEEDS
from ..network import NETWORKS
from ..reporting.methods import label
from ..reporting.tables import markdown_table
from ..sim.metrics import with_derived
from .engine import run_study
from .report import usable
from .study import Study, grid

CONTROLLERS = ("max-pressure", "lqf", "fixed-time", "green-wave", "actuated")
REWARDS = ("momentum", "queue")


def network_study(net: str = "arterial3", total_timesteps: int = 30_000, train_seeds=range(5), n_eval: int = 10,
                  rewards=REWARDS, controllers=CONTROLLERS, algo: str = "dqn",
                  traffics=("homogeneous", "heterogeneous"), episode_s: int = 1000, recipe: bool = False) -> Study:
    """The network study of `net` (the defaults: the shipped ``results/networks``). `total_timesteps`
    counts the decisions of all signals: 30,000 is 10,000 per signal on the arterial. `recipe`: RESCO's
    recipe as in the regime study's (:func:`tsc_kit.studies.regimes.recipe_study`): RESCO's state, its DQN
    settings on the normalized reward, checkpoints chosen on validation demands every 5 episodes."""
    agents = tuple(f"{algo}-{r}" for r in rewards)
    pairs = [(agents[0], a) for a in agents[1:]]
    if "max-pressure" in controllers:
        pairs.append((agents[0], "max-pressure"))
    if {"green-wave", "fixed-time"} <= set(controllers):
        pairs.append(("green-wave", "fixed-time"))
    names = {a: f"shared {algo.upper()} ({a.split('-', 1)[1]})" for a in agents}
    scenarios = grid(traffics, nets=(net,), episode_s=episode_s)
    extra = {"curve_seeds": EVAL_SEEDS[:1]}
    if recipe:
        scenarios = tuple(replace(sc, options=(("observation", "resco"),)) for sc in scenarios)
        extra = {"curve_seeds": VALIDATION_SEEDS, "validation_seeds": VALIDATION_SEEDS, "checkpoint_every": 5,
                 "preset": "recipe", "train_options": (("normalize_reward", True),
                                                       *((("settings", "resco"),) if algo == "dqn" else ()))}
    return Study("network", scenarios, (*agents, *controllers),
                 train_seeds=tuple(train_seeds), eval_seeds=EVAL_SEEDS[:n_eval], total_timesteps=total_timesteps,
                 per_intersection=True, pairs=tuple(pairs),
                 pair_metrics=("waiting_time_s", "delay_s", "co2_per_trip_g"),
                 purpose=f"controllers and shared {algo.upper()} agents on {net}"
                 + (", RESCO's recipe (its state and DQN settings, checkpoints chosen on validation demands)"
                    if recipe else ""), labels=tuple(names.items()), **extra)


def run(study: Study, out: str | Path, jobs: int = 1, scheduler=None, progress: bool = True,
        force: bool = False) -> pd.DataFrame:
    """Run (or resume) a network study into `out`, then write its tables by signal; the rows."""
    rows = run_study(study, out, jobs, scheduler, progress, force)
    write_tables(out)
    return rows


def write_tables(out: str | Path) -> Path:
    """``tables.md`` of a network study folder, from its CSVs only: per traffic mix, CO2 per trip
    and the backlog beside the totals, and each signal's queue and CO2 (agents that learned)."""
    out = Path(out)
    run_json = json.loads((out / "run.json").read_text())
    study = run_json["study"]
    labels = dict(map(tuple, study["labels"]))
    rows = with_derived(usable(pd.read_csv(out / "network.csv").astype({"train_seed": "Int64",
                                                                         "learned": "boolean"})))
    signals = pd.read_csv(out / "intersections.csv").astype({"train_seed": "Int64"})
    kept = rows[["method", "traffic", "train_seed"]].drop_duplicates()
    signals = signals.merge(kept, on=["method", "traffic", "train_seed"]) if len(signals) else signals
    net = study["scenarios"][0]["net"]
    lines = [f"# Network study: {net}, signal by signal", "",
             "Written by `tsc_kit.studies.network_study.write_tables` from `network.csv` and `intersections.csv` "
             "(agents "
             f"that learned only; `report.md` has the network's tables, intervals and verdicts); "
             f"{len(study['eval_seeds'])} evaluation episodes of {study['scenarios'][0]['episode_s']} s per policy.",
             ""]
    for traffic, df in rows.groupby("traffic", sort=False):
        fair = df.groupby("method", sort=False)[["co2_g", "co2_per_trip_g", "throughput", "backlog"]].mean()
        fair["co2_g"] = fair["co2_g"] / 1000.0
        fair = fair.round(1)
        fair.index = pd.Index([label(m, labels) for m in fair.index], name="Method")
        fair.columns = ["CO2 (kg)", "CO2 per completed trip (g)", "throughput", "backlog (vehicles not yet entered)"]
        lines += [f"## {traffic}: totals beside per trip and the backlog", "", markdown_table(fair), ""]
        per = signals[signals["traffic"] == traffic].pivot_table(
            index="method", columns="intersection", values=["queue_length", "co2_g"], sort=False)
        per.columns = [f"{signal} {'queue' if metric == 'queue_length' else 'CO2 (kg)'}"
                       for metric, signal in per.columns]
        per = per.apply(lambda c: c / 1000.0 if "CO2" in c.name else c).round(2)
        per.index = pd.Index([label(m, labels) for m in per.index], name="Method")
        lines += [f"## {traffic}: signal by signal (mean over episodes)", "", markdown_table(per), ""]
    path = out / "tables.md"
    path.write_text("\n".join(lines))
    return path


def add_network(subparsers) -> None:
    parser = subparsers.add_parser("network", help="controllers and shared agents on a network (a study, resumable)",
                                   description=__doc__.splitlines()[0])
    parser.add_argument("--net", default="arterial3", choices=sorted(NETWORKS), help="a shipped network")
    parser.add_argument("--out", required=True, metavar="DIR", help="output folder (required)")
    parser.add_argument("--steps", type=count("training decisions"), default=30_000,
                        help="training decisions per agent (all signals)")
    parser.add_argument("--train-seeds", nargs="+", type=seed, default=list(range(5)), metavar="SEED",
                        help="training seeds (whole numbers >= 0), a list, one agent each per reward, as evaluate's "
                             "--seeds lists its demands (default: 0 1 2 3 4)")
    parser.add_argument("--seeds", nargs="+", type=_renamed, help=argparse.SUPPRESS)  # the old count: says what to use
    parser.add_argument("--recipe", action="store_true", help="RESCO's recipe: its state and DQN settings, "
                        "checkpoints chosen on validation demands")
    add_jobs(parser, "cells at a time on this machine (default: %(default)s; -1: every core)")
    parser.add_argument("--scheduler", default=None, help="a Dask scheduler address (pip install 'tsc_kit[cluster]')")
    parser.add_argument("--force", action="store_true", help="allow writing into the kit's shipped results/ folder")
    parser.set_defaults(func=_run_network)


def _renamed(text: str):
    raise argparse.ArgumentTypeError("network takes --train-seeds, the list of training seeds (e.g. --train-seeds "
                                     "0 1 2), as evaluate's --seeds lists its demand seeds")


def _run_network(args) -> int:
    study = network_study(args.net, args.steps, args.train_seeds, recipe=args.recipe)
    run(study, args.out, args.jobs, args.scheduler, force=args.force)
    print(Path(args.out, "report.md").read_text())
    return 0
