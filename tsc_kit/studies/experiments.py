"""The reproduction of the paper's Tables I and II, declared on the study engine. Lesson 05.

The grid: DQN with each reward of :data:`GRID_REWARDS` (``speed``, the mass-blind momentum, only in
heterogeneous traffic: with cars only it *is* the momentum reward) x the training seeds x both
traffic mixes, plus the classical controllers of :data:`GRID_CONTROLLERS`. It is a
:class:`tsc_kit.studies.study.Study` (:data:`PRESETS`), so it runs here, in local processes or on a Dask
cluster, resumes cell by cell and writes the engine's one layout (:mod:`tsc_kit.studies.study`) and report
(:mod:`tsc_kit.studies.report`); this module adds what only the paper has: Tables I and II beside the
paper's, the Figs. 3-7 and the intervals of the tables.

    python -m tsc_kit reproduce --preset class --out results/class --jobs 2

refuses a folder that already holds a finished reproduction (the shipped ``results/paper``) unless
``--force``, and writes into ``--out`` (besides the engine's files): ``tables.md`` (Tables I and II,
with the paper's beside them), ``intervals.md`` and ``figures/`` (the paper's Figs. 3-7, the paired
differences and the learning curves). ``homogeneous.csv`` and ``heterogeneous.csv`` hold one row
per evaluation episode; ``checkpoints/<traffic>/dqn-<reward>_seed<seed>.zip`` the trained models.
"""

from __future__ import annotations

import json
import os
import shutil
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import matplotlib
import pandas as pd

from ..arguments import add_jobs
from ..env import EVAL_SEEDS
from ..reporting.methods import label
from ..reporting.paper import paper_table
from ..reporting.plots import FIGURES, plot_all_series, plot_differences, plot_learning_curves, plot_series
from ..reporting.tables import interval_table, markdown_table, seed_table, summary_table
from ..sim.metrics import METRICS
from ..sim.paths import SHIPPED_RESULTS
from .engine import run_study
from .shipped import load_curves, load_rows, load_series, run_info
from .study import TRAFFICS, Scenario, Study, grid
from .study import checkpoint_path as in_study

GRID_REWARDS = {
    "homogeneous": ("waiting", "queue", "diff-waiting", "momentum"),
    "heterogeneous": ("waiting", "queue", "diff-waiting", "speed", "momentum"),
}
GRID_CONTROLLERS = ("max-pressure", "lqf", "fixed-time", "actuated")
TRAIN_SEEDS = (0, 1, 2)  # the paper: "each experiment is repeated across 3 random seeds"
CSV_COLUMNS = ("method", "train_seed", "eval_seed", *METRICS)
METHODS = (*(f"dqn-{r}" for r in GRID_REWARDS["heterogeneous"]), *GRID_CONTROLLERS)
PAIRS = tuple(("dqn-momentum", m) for m in METHODS if m != "dqn-momentum")  # MBRF against every other row


def paper_study(preset: str, total_timesteps: int, checkpoint_every: int, n_eval_seeds: int, n_curve_seeds: int,
                episode_s: int = 1000, train_seeds: Sequence[int] = TRAIN_SEEDS, purpose: str = "") -> Study:
    """The paper's grid at one size; the paper does not give its number of training steps."""
    return Study("paper", grid(TRAFFICS, episode_s=episode_s), METHODS, train_seeds=tuple(train_seeds),
                 eval_seeds=EVAL_SEEDS[:n_eval_seeds], total_timesteps=total_timesteps,
                 checkpoint_every=checkpoint_every,
                 curve_seeds=EVAL_SEEDS[:n_curve_seeds], series=True, pairs=PAIRS,
                 pair_metrics=("waiting_time_s", "co2_g", "co2_per_trip_g", "delay_s"), claims=True,
                 purpose=purpose, preset=preset)


PRESETS = {
    "smoke": paper_study("smoke", 600, 10, 2, 1, 100, (0, 1),
                         "CI: every code path in under a minute on 2 cores; the numbers mean nothing "
                         "(600 steps, 100 s episodes, 2 training seeds)"),
    "class": paper_study("class", 12_000, 5, 5, 2,
                         purpose="a lecture break: an estimated 10-17 minutes on 2 cores"),
    "paper": paper_study("paper", 50_000, 5, 10, 3, purpose="the full grid: 39.4 minutes measured on 2 cores"),
}
# Steps: the paper does not say how many. Its reference configuration trains 100,000; here the
# learning curves flatten by about 10,000 steps (50 episodes), so `paper` trains 50,000 (250
# episodes, 5x that) to fit 27 runs into an hour on 2 cores, and `class` 12,000 (60 episodes).
# Measured on the shared 2-core machine: paper 39.4 min; class 20.9 min at 15,000 steps while two
# other processes took a core's worth of CPU, hence 12,000 (benchmarks/bench_training.py).
# The agents train with the paper's Table I as it stands (no reward normalization): this is the
# reproduction. results/collapse measures what that costs the co2 and waiting rewards.


def get_preset(preset: str | Study) -> Study:
    """A preset by name (or a Study of your own); a clear error for an unknown name."""
    if isinstance(preset, Study):
        return preset
    if preset not in PRESETS:
        raise ValueError(f"unknown preset {preset!r}; choose one of {list(PRESETS)}.")
    return PRESETS[preset]


def grid_methods(traffic: str) -> list[str]:
    """The methods of the grid in one traffic mix, in the order of the paper's tables."""
    return [f"dqn-{r}" for r in GRID_REWARDS[traffic]] + list(GRID_CONTROLLERS)


def choose(study: Study, traffics: Sequence[str] | None = None, methods: Sequence[str] | None = None) -> Study:
    """The study with only some traffic mixes and methods (names checked)."""
    for traffic in traffics or ():
        if traffic not in TRAFFICS:
            raise ValueError(f"unknown traffic {traffic!r}; the grid has {list(TRAFFICS)}.")
    known = [m.name for m in study.methods]
    for name in methods or ():
        if name not in known:
            raise ValueError(f"unknown method {name!r}; the grid has {known}.")
    scenarios = tuple(s for s in study.scenarios if traffics is None or s.traffic in traffics)
    kept = tuple(m for m in study.methods if methods is None or m.name in methods)
    pairs = tuple(p for p in study.pairs if {p[0], p[1]} <= {m.name for m in kept})
    return replace(study, scenarios=scenarios, methods=kept, pairs=pairs)


def reproduce(preset: str | Study = "smoke", out: str | Path | None = None, jobs: int = 1,
              scheduler=None, traffics: Sequence[str] | None = None, methods: Sequence[str] | None = None,
              progress: bool = True, force: bool = False) -> dict[str, pd.DataFrame]:
    """Run the grid of `preset` and write its files into `out` (default ``results/<preset>``).

    A folder that already holds a finished reproduction (its ``run.json`` and every cell), such as
    the shipped ``results/paper``, is refused before anything runs: ``force=True`` (``--force``)
    runs it all again. An unfinished one resumes: only the missing cells run.
    ``jobs=N`` runs N cells at a time in worker processes on this machine (-1: one per core);
    `scheduler`, a Dask scheduler address or a ``dask.distributed.Client``, runs them on that
    cluster's workers instead. Returns the per-episode rows of each traffic, as in the CSVs.
    """
    study = choose(get_preset(preset), traffics, methods)
    out = Path(out if out is not None else Path("results") / (study.preset or study.name))
    jobs = (os.cpu_count() or 1) if jobs == -1 else int(jobs)
    if jobs < 1:
        raise ValueError(f"jobs={jobs}: use a positive number of processes (or -1 for every core).")
    finished = (out / "run.json").is_file() and not json.loads((out / "run.json").read_text()).get("cells_missing")
    if finished and not force:
        what = "the results the kit ships" if out.resolve() == SHIPPED_RESULTS.resolve() else "a reproduction"
        raise FileExistsError(f"{out} already holds {what} (its run.json), which this run would overwrite. "
                              "Choose another --out, or pass --force (force=True) to overwrite it.")
    if force:
        shutil.rmtree(out / "cells", ignore_errors=True)
    run_study(study, out, jobs, scheduler, progress, force=True)
    write_paper_tables(out)
    if progress:
        print(f"tables in {out / 'tables.md'}; report in {out / 'report.md'}", flush=True)
    return {t: pd.read_csv(out / f"{t}.csv").astype({"train_seed": "Int64"})
            for t in TRAFFICS if (out / f"{t}.csv").is_file()}


def checkpoint_path(out: str | Path, traffic: str, reward: str, seed: int) -> Path:
    """Where a reproduction keeps a trained model: ``out/checkpoints/<traffic>/dqn-<reward>_seed<seed>.zip``."""
    return in_study(out, Scenario(traffic), f"dqn-{reward}", seed)


def write_paper_tables(out: str | Path) -> None:
    """``tables.md`` (Tables I and II beside the paper's), ``intervals.md`` and the figures of a
    reproduction's folder, from its CSVs only."""
    out = Path(out)
    run = json.loads((out / "run.json").read_text())
    preset = run["preset"]
    episodes = preset["total_timesteps"] // (preset["episode_s"] // 5)
    notes = [f"# tsc_kit reproduction, preset `{preset['name']}`", "",
             f"{preset['purpose']}. DQN: {preset['total_timesteps']:,} training steps per run "
             f"({episodes:,} episodes of {preset['episode_s']} s), "
             f"training seeds {list(preset['train_seeds'])}; every policy evaluated greedily on "
             f"{preset['n_eval_seeds']} held-out demand seeds ({run['eval_seeds'][0]}...). "
             f"Wall time {run['wall_s'] / 60:.1f} min on {run['ran_on']}.", ""]
    for traffic in TRAFFICS:
        if not (out / f"{traffic}.csv").is_file():
            continue
        every = load_rows(traffic, out, learned_only=False)
        rows = load_rows(traffic, out)
        number = "I" if traffic == "homogeneous" else "II"
        agents = every[every["train_seed"].notna()].groupby("method", sort=False)
        counts = [f"{label(m)} {int(g.groupby('train_seed')['learned'].first().sum())} of {g['train_seed'].nunique()}"
                  for m, g in agents] if "learned" in every else []
        notes += [f"## Table {number}: {traffic} traffic", "",
                  "Mean ± std over the training seeds of each seed's mean over the evaluation episodes "
                  "(controllers, which are not trained: over the evaluation episodes). Best per column "
                  "in bold. Only the agents that learned (`agents.csv`): " + ("; ".join(counts) or "all") + ".",
                  "", markdown_table(seed_table(rows)), "",
                  "The same, mean ± std over all evaluation episodes pooled:", "",
                  markdown_table(summary_table(rows)), "",
                  f"The paper's Table {number}:", "", markdown_table(paper_table(traffic)), ""]
    (out / "tables.md").write_text("\n".join(notes))
    write_intervals(out)
    redraw_figures(out)


def write_intervals(out: str | Path) -> Path:
    """``intervals.md``: Tables I and II with 95 % intervals over training seeds and demands, from the CSVs."""
    out = Path(out)
    notes = ["# 95 % intervals of Tables I and II", "",
             "Mean [95 % interval] over training seeds and evaluation demands (controllers, which are not trained: "
             "over the demands), `tsc_kit.reporting.tables.interval_table`: a random-effects interval that counts "
             "the training seed as the unit (`tsc_kit.reporting.stats`). With three training seeds an interval is "
             "wide; paired differences between two methods are in `report.md` and in the claims "
             "(`tsc_kit.studies.claims.check_claims`, column `interval`).", ""]
    for traffic in TRAFFICS:
        if (out / f"{traffic}.csv").is_file():
            rows = load_rows(traffic, out)  # the agents that learned
            number = "I" if traffic == "homogeneous" else "II"
            notes += [f"## Table {number}: {traffic} traffic", "", markdown_table(interval_table(rows)), ""]
    (out / "intervals.md").write_text("\n".join(notes))
    return out / "intervals.md"


def draw_figures(figures: Path, traffic: str, rows: pd.DataFrame, series: pd.DataFrame,
                 curves: pd.DataFrame | None, n_curve_seeds: int) -> None:
    """Draw one traffic's figures into the folder `figures`: the paper's Figs. 3-7 (one file each
    and all five), the paired differences to Max Pressure, and the learning curves."""
    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt  # lazy: pyplot adds ~18 ms to import tsc_kit

    figures.mkdir(parents=True, exist_ok=True)
    for k, metric in enumerate(FIGURES, 3):
        ax = plot_series(series, metric)
        ax.set_title(f"{traffic}: {ax.get_title()}", fontsize=10)
        ax.figure.savefig(figures / f"{traffic}_fig{k}_{metric}.png", dpi=110, bbox_inches="tight")
        plt.close(ax.figure)
    fig = plot_all_series(series)
    fig.savefig(figures / f"{traffic}_figs3-7.png", dpi=90, bbox_inches="tight")
    plt.close(fig)
    if "max-pressure" in set(rows["method"]) and rows["method"].nunique() > 1:
        fig = plot_differences(rows)
        fig.suptitle(f"{traffic}: at the end of the episode, against Max Pressure", fontsize=10)
        fig.savefig(figures / f"{traffic}_differences.png", dpi=110, bbox_inches="tight")
        plt.close(fig)
    if curves is not None and len(curves):
        fig = plot_learning_curves(curves)
        fig.suptitle(f"{traffic}: learning curves (greedy policy, {n_curve_seeds} held-out "
                     "demand seed(s) per point)", fontsize=10)
        fig.savefig(figures / f"{traffic}_learning_curves.png", dpi=110, bbox_inches="tight")
        plt.close(fig)


def redraw_figures(out: str | Path) -> None:
    """Draw the figures of a reproduction's folder again from its CSVs (no simulation runs)."""
    n_curve_seeds = len(run_info(out)["curve_seeds"])
    for traffic in TRAFFICS:
        if (Path(out) / f"{traffic}.csv").is_file():
            rows, series = load_rows(traffic, out), load_series(traffic, out)  # the agents that learned
            kept = rows[["method", "train_seed"]].drop_duplicates().astype({"train_seed": "Int64"})
            series = series.astype({"train_seed": "Int64"}).merge(kept, on=["method", "train_seed"])
            draw_figures(Path(out) / "figures", traffic, rows, series, load_curves(traffic, out), n_curve_seeds)


# ----------------------------------------------------------------------------- command line
def add_reproduce(subparsers) -> None:
    """The ``reproduce`` command of ``python -m tsc_kit``."""
    p = subparsers.add_parser(
        "reproduce", help="run the paper's grid (DQN x rewards x seeds x traffic, and the controllers)",
        description="Train and evaluate the grid of the paper's Tables I and II and write the CSVs, "
                    "tables, figures and checkpoints into --out. Presets: " +
                    "; ".join(f"{k}: {p.purpose}" for k, p in PRESETS.items()) + ".")
    p.add_argument("--preset", choices=list(PRESETS), default="smoke", help="how big (default: %(default)s)")
    p.add_argument("--out", metavar="DIR", help="output folder (default: results/<preset>)")
    add_jobs(p, "tasks run at a time in local worker processes (default: %(default)s; -1: every core)")
    p.add_argument("--scheduler", metavar="ADDRESS",
                   help="a Dask scheduler, e.g. tcp://host:8786: the tasks run on its workers instead "
                        "(start them with --nthreads 1; they need tsc_kit installed)")
    p.add_argument("--traffic", nargs="+", choices=TRAFFICS, help="only these traffic mixes")
    p.add_argument("--methods", nargs="+", metavar="METHOD",
                   help="only these methods, e.g. dqn-momentum max-pressure")
    p.add_argument("--force", action="store_true",
                   help="overwrite a folder that already holds a reproduction (such as the shipped results/paper)")
    p.set_defaults(func=_run_reproduce)


def _run_reproduce(args) -> int:
    reproduce(args.preset, args.out, jobs=args.jobs, scheduler=args.scheduler, traffics=args.traffic,
              methods=args.methods, force=args.force)
    return 0


