"""The reproduction of the paper's Tables I and II: a grid of independent tasks, run anywhere.

The grid: DQN with each reward of :data:`GRID_REWARDS` (``speed``, the mass-blind momentum, only in
heterogeneous traffic: with cars only it *is* the momentum reward) x the training seeds x both
traffic mixes, plus the classical controllers of :data:`GRID_CONTROLLERS`. Each task trains and
evaluates one (traffic, reward, seed), or evaluates one controller, on its own: the tasks run in
this process (``jobs=1``), in worker processes on this machine (``jobs=N``, joblib) or on the
workers of a Dask cluster (``scheduler="tcp://host:8786"``), with the same results. A task returns
everything it made (rows, curves, the model's bytes) and this process writes the files, so Dask
workers need no shared disk; they need tsc_kit installed.

    python -m tsc_kit reproduce --preset class --out results/class --jobs 2

refuses a folder that already holds a reproduction (the shipped ``results/paper``) unless ``--force``,
and writes into ``--out``: ``homogeneous.csv`` and ``heterogeneous.csv`` (one row per evaluation
episode: ``method``, ``train_seed``, ``eval_seed`` and the metric columns of
:func:`tsc_kit.evaluate`), ``tables.md`` (Tables I and II, with the paper's beside them),
``figures/`` (the paper's Figs. 3-7 and the learning curves), ``checkpoints/<traffic>/
dqn-<reward>_seed<seed>.zip``, ``learning_curves.csv``, ``training_episodes.csv``,
``series_<traffic>.csv.gz`` (the per-second curves, every 10th second), ``tasks.csv`` (time and
speed of every task) and ``run.json`` (the preset, the versions, the wall time).
Introduced in notebook 05.
"""

from __future__ import annotations

import json
import platform
import tempfile
import threading
import time
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import pandas as pd

from .env import EVAL_SEEDS
from .metrics import METRICS
from .paths import SHIPPED_RESULTS
from .tables import markdown_table, paper_table, seed_table, summary_table
from .timing import Timing

TRAFFICS = ("homogeneous", "heterogeneous")
GRID_REWARDS = {
    "homogeneous": ("waiting", "queue", "diff-waiting", "momentum"),
    "heterogeneous": ("waiting", "queue", "diff-waiting", "speed", "momentum"),
}
GRID_CONTROLLERS = ("max-pressure", "lqf", "fixed-time", "actuated")
TRAIN_SEEDS = (0, 1, 2)  # the paper: "each experiment is repeated across 3 random seeds"
CSV_COLUMNS = ("method", "train_seed", "eval_seed", *METRICS)
SERIES_EVERY_S = 10  # the per-second curves are kept every 10th second


@dataclass(frozen=True)
class Preset:
    """How big a reproduction is. The paper does not give its number of training steps."""

    name: str
    total_timesteps: int  # per DQN run
    eval_freq: int  # steps between learning-curve points
    n_eval_seeds: int  # evaluation episodes per policy for the tables (the first EVAL_SEEDS)
    n_curve_seeds: int  # evaluation episodes per learning-curve point
    episode_s: int = 1000
    train_seeds: tuple[int, ...] = TRAIN_SEEDS
    purpose: str = ""

    @property
    def episodes(self) -> int:
        """Training episodes per DQN run (decision steps come from the env's default Timing)."""
        return self.total_timesteps // Timing(episode_s=self.episode_s).steps

    @property
    def eval_seeds(self) -> tuple[int, ...]:
        return tuple(EVAL_SEEDS[: self.n_eval_seeds])

    @property
    def curve_seeds(self) -> tuple[int, ...]:
        return tuple(EVAL_SEEDS[: self.n_curve_seeds])


PRESETS = {
    "smoke": Preset("smoke", total_timesteps=600, eval_freq=200, n_eval_seeds=2, n_curve_seeds=1,
                    episode_s=100, train_seeds=(0, 1),
                    purpose="CI: every code path in under a minute on 2 cores; the numbers mean nothing "
                            "(600 steps, 100 s episodes, 2 training seeds)"),
    "class": Preset("class", total_timesteps=12_000, eval_freq=3_000, n_eval_seeds=5, n_curve_seeds=2,
                    purpose="a lecture break: an estimated 10-17 minutes on 2 cores"),
    "paper": Preset("paper", total_timesteps=50_000, eval_freq=10_000, n_eval_seeds=10, n_curve_seeds=3,
                    purpose="the full grid: 39.4 minutes measured on 2 cores"),
}
# Steps: the paper does not say how many. Its reference configuration trains 100,000; here the
# learning curves flatten by about 10,000 steps (50 episodes), so `paper` trains 50,000 (250
# episodes, 5x that) to fit 27 runs into an hour on 2 cores, and `class` 12,000 (60 episodes).
# Measured on the shared 2-core machine: paper 39.4 min; class 20.9 min at 15,000 steps while two
# other processes took a core's worth of CPU, hence 12,000 (benchmarks/bench_training.py).


def get_preset(preset: str | Preset) -> Preset:
    """A preset by name (or a Preset of your own); a clear error for an unknown name."""
    if isinstance(preset, Preset):
        return preset
    if preset not in PRESETS:
        raise ValueError(f"unknown preset {preset!r}; choose one of {list(PRESETS)}.")
    return PRESETS[preset]


# ----------------------------------------------------------------------------- tasks
@dataclass(frozen=True)
class Task:
    """One unit of the grid: train + evaluate one DQN run, or evaluate one controller."""

    traffic: str
    method: str  # "dqn-<reward>" or a controller name
    train_seed: int | None = None  # None for a controller

    @property
    def reward(self) -> str | None:
        return self.method.removeprefix("dqn-") if self.method.startswith("dqn-") else None

    @property
    def label(self) -> str:
        seed = "" if self.train_seed is None else f" seed {self.train_seed}"
        return f"{self.traffic} {self.method}{seed}"


def grid_methods(traffic: str) -> list[str]:
    """The methods of the grid in one traffic mix, in the order of the paper's tables."""
    return [f"dqn-{r}" for r in GRID_REWARDS[traffic]] + list(GRID_CONTROLLERS)


def grid_tasks(preset: str | Preset = "paper", traffics: Sequence[str] | None = None,
               methods: Sequence[str] | None = None) -> list[Task]:
    """The tasks of the grid, DQN runs first (the long ones), optionally only some traffics/methods."""
    preset = get_preset(preset)
    traffics = list(TRAFFICS if traffics is None else traffics)
    for traffic in traffics:
        if traffic not in TRAFFICS:
            raise ValueError(f"unknown traffic {traffic!r}; the grid has {list(TRAFFICS)}.")
    known = list(dict.fromkeys(m for t in traffics for m in grid_methods(t)))
    for method in methods or ():
        if method not in known:
            raise ValueError(f"unknown method {method!r}; the grid has {known}.")
    chosen = lambda m: methods is None or m in methods  # noqa: E731
    dqn = [Task(t, m, s) for t in traffics for m in grid_methods(t) if m.startswith("dqn-") and chosen(m)
           for s in preset.train_seeds]
    controllers = [Task(t, m) for t in traffics for m in GRID_CONTROLLERS if chosen(m)]
    return dqn + controllers


_ONE_SIMULATION = threading.Lock()  # libsumo: one simulation per process, even on a threaded worker


def run_task(task: Task, preset: str | Preset) -> dict:
    """Run one task in this process; a dict of DataFrames (and the model's .zip bytes for DQN)."""
    from .evaluate import evaluate
    from .train import _torch_threads, train_dqn

    preset = get_preset(preset)
    env_options = {"episode_s": preset.episode_s}
    out = {"task": task, "curve": None, "episodes": None, "model": None, "train_s": None}
    with _ONE_SIMULATION, _torch_threads(1), tempfile.TemporaryDirectory(prefix="tsc_kit_task_") as tmp:
        start = time.perf_counter()
        policy = task.method
        if task.reward is not None:
            policy = Path(tmp) / f"{task.method}_seed{task.train_seed}.zip"
            model = train_dqn(task.reward, task.traffic, task.train_seed, preset.total_timesteps,
                              eval_freq=preset.eval_freq, eval_seeds=preset.curve_seeds,
                              save_path=policy, progress_bar=False, env_options=env_options)
            out.update(curve=model.learning_curve, episodes=model.training_episodes,
                       model=policy.read_bytes(), train_s=model.train_seconds)
        # the tables evaluate the saved file, exactly what a user of the checkpoint gets
        rows, series = evaluate(policy, task.traffic, seeds=preset.eval_seeds, series=True,
                                name=task.method, **env_options)
        out["wall_s"] = time.perf_counter() - start
    out["rows"] = rows.assign(train_seed=pd.array([task.train_seed] * len(rows), dtype="Int64"))
    series = series[series["time_s"] % SERIES_EVERY_S == 0].reset_index(drop=True)  # small enough to ship
    out["series"] = series.assign(train_seed=pd.array([task.train_seed] * len(series), dtype="Int64"))
    return out


def run_tasks(fn, tasks: Sequence, preset, jobs: int = 1, scheduler=None) -> Iterator:
    """``fn(task, preset)`` for every task: here (jobs=1), in `jobs` local processes (joblib) or on the
    workers of a Dask cluster (`scheduler`); results come back as they finish."""
    if scheduler is not None:
        from dask.distributed import Client, as_completed

        client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
        try:
            futures = [client.submit(fn, task, preset, pure=False) for task in tasks]
            for future in as_completed(futures):
                yield future.result()
        finally:
            if client is not scheduler:
                client.close()
    elif jobs == 1:
        for task in tasks:
            yield fn(task, preset)
    else:
        from joblib import Parallel, delayed

        yield from Parallel(n_jobs=jobs, backend="loky", return_as="generator_unordered")(
            delayed(fn)(task, preset) for task in tasks)


# ----------------------------------------------------------------------------- the whole grid
def reproduce(preset: str | Preset = "smoke", out: str | Path | None = None, jobs: int = 1,
              scheduler=None, traffics: Sequence[str] | None = None, methods: Sequence[str] | None = None,
              progress: bool = True, force: bool = False) -> dict[str, pd.DataFrame]:
    """Run the grid of `preset` and write its files into `out` (default ``results/<preset>``).

    A folder that already holds a reproduction (its ``run.json``), such as the shipped
    ``results/paper``, is refused before anything runs: ``force=True`` (``--force``) overwrites it.

    ``jobs=N`` runs N tasks at a time in worker processes on this machine (-1: one per core);
    `scheduler`, a Dask scheduler address or a ``dask.distributed.Client``, runs them on that
    cluster's workers instead. Returns the per-episode rows of each traffic, as in the CSVs.
    """
    import os

    preset = get_preset(preset)
    out = Path(out if out is not None else Path("results") / preset.name)
    jobs = (os.cpu_count() or 1) if jobs == -1 else int(jobs)
    if jobs < 1:
        raise ValueError(f"jobs={jobs}: use a positive number of processes (or -1 for every core).")
    tasks = grid_tasks(preset, traffics, methods)
    if (out / "run.json").is_file() and not force:
        what = "the results the kit ships" if out.resolve() == SHIPPED_RESULTS.resolve() else "a reproduction"
        raise FileExistsError(f"{out} already holds {what} (its run.json), which this run would overwrite. "
                              "Choose another --out, or pass --force (force=True) to overwrite it.")
    where = f"the Dask cluster at {scheduler}" if scheduler is not None else f"{jobs} local process(es)"
    if progress:
        print(f"tsc_kit reproduce --preset {preset.name}: {len(tasks)} tasks on {where}, writing {out}",
              flush=True)
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    runs = run_tasks(run_task, tasks, preset, jobs, scheduler)
    results = []
    for k, result in enumerate(runs, 1):
        task = result["task"]
        if result["model"] is not None:
            path = checkpoint_path(out, task.traffic, task.reward, task.train_seed)
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(result["model"])
        results.append(result)
        if progress:
            speed = (f", {preset.total_timesteps / result['train_s']:.0f} training steps/s"
                     if result["train_s"] else "")
            print(f"[{k}/{len(tasks)}] {time.perf_counter() - start:7.1f} s  {task.label}: "
                  f"{result['wall_s']:.1f} s{speed}", flush=True)
    wall_s = time.perf_counter() - start
    tables = write_outputs(results, preset, out, wall_s, where)
    if progress:
        print(f"done in {wall_s / 60:.1f} min; tables in {out / 'tables.md'}", flush=True)
    return tables


def checkpoint_path(out: str | Path, traffic: str, reward: str, seed: int) -> Path:
    """Where a reproduction keeps a trained model: ``out/checkpoints/<traffic>/dqn-<reward>_seed<seed>.zip``."""
    return Path(out) / "checkpoints" / traffic / f"dqn-{reward}_seed{seed}.zip"


def _ordered(df: pd.DataFrame, traffic: str, keys: Iterable[str]) -> pd.DataFrame:
    order = {m: k for k, m in enumerate(grid_methods(traffic))}
    df = df.assign(_order=df["method"].map(order))
    return df.sort_values(["_order", *keys], kind="stable").drop(columns="_order").reset_index(drop=True)


def write_outputs(results: list[dict], preset: Preset, out: Path, wall_s: float = float("nan"),
                  where: str = "") -> dict[str, pd.DataFrame]:
    """Write the CSVs, tables, figures and logs of finished tasks into `out`."""
    figures = out / "figures"
    by_traffic: dict[str, pd.DataFrame] = {}
    notes = [f"# tsc_kit reproduction, preset `{preset.name}`", "",
             f"{preset.purpose}. DQN: {preset.total_timesteps:,} training steps per run "
             f"({preset.episodes:,} episodes of {preset.episode_s} s), "
             f"training seeds {list(preset.train_seeds)}; every policy evaluated greedily on "
             f"{preset.n_eval_seeds} held-out demand seeds ({preset.eval_seeds[0]}...). "
             f"Wall time {wall_s / 60:.1f} min on {where}.", ""]
    for traffic in TRAFFICS:
        mine = [r for r in results if r["task"].traffic == traffic]
        if not mine:
            continue
        rows = _ordered(pd.concat([r["rows"] for r in mine], ignore_index=True), traffic,
                        ["train_seed", "eval_seed"])[list(CSV_COLUMNS)]
        rows.to_csv(out / f"{traffic}.csv", index=False)
        by_traffic[traffic] = rows
        number = "I" if traffic == "homogeneous" else "II"
        notes += [f"## Table {number}: {traffic} traffic", "",
                  "Mean ± std over the training seeds of each seed's mean over the evaluation episodes "
                  "(controllers, which are not trained: over the evaluation episodes). Best per column "
                  "in bold.", "", markdown_table(seed_table(rows)), "",
                  "The same, mean ± std over all evaluation episodes pooled:", "",
                  markdown_table(summary_table(rows)), "",
                  f"The paper's Table {number}:", "", markdown_table(paper_table(traffic)), ""]

        series = _ordered(pd.concat([r["series"] for r in mine], ignore_index=True), traffic,
                          ["train_seed", "eval_seed", "time_s"])
        series.to_csv(out / f"series_{traffic}.csv.gz", index=False)
        learning = [r["curve"] for r in mine if r["curve"] is not None]
        draw_figures(figures, traffic, rows, series, pd.concat(learning, ignore_index=True) if learning else None,
                     preset.n_curve_seeds)

    def frame(key: str, columns: Sequence[str]) -> pd.DataFrame:
        parts = [r[key].assign(traffic=r["task"].traffic, method=r["task"].method)
                 for r in results if r[key] is not None]
        if not parts:
            return pd.DataFrame(columns=["traffic", "method", *columns])
        df = pd.concat(parts, ignore_index=True)[["traffic", "method", *columns]]
        return pd.concat([_ordered(df[df["traffic"] == t], t, columns[:2]) for t in TRAFFICS],
                         ignore_index=True)

    frame("curve", ["train_seed", "timesteps", "eval_seed", *METRICS]).to_csv(out / "learning_curves.csv",
                                                                             index=False)
    frame("episodes", ["train_seed", "timesteps", "episode_seed", "return", *METRICS]).to_csv(
        out / "training_episodes.csv", index=False)
    tasks = pd.DataFrame([{**asdict(r["task"]), "wall_s": round(r["wall_s"], 2),
                           "train_s": None if r["train_s"] is None else round(r["train_s"], 2),
                           "train_steps_per_s": None if r["train_s"] is None else
                           round(preset.total_timesteps / r["train_s"], 1)} for r in results])
    tasks["train_seed"] = tasks["train_seed"].astype("Int64")
    tasks.to_csv(out / "tasks.csv", index=False)
    (out / "tables.md").write_text("\n".join(notes))
    write_intervals(out)
    (out / "run.json").write_text(json.dumps(_run_info(preset, wall_s, where), indent=2) + "\n")
    return by_traffic


def write_intervals(out: str | Path) -> Path:
    """``intervals.md``: Tables I and II with 95 % bootstrap intervals, from the CSVs in `out`."""
    from .tables import interval_table

    out = Path(out)
    notes = ["# 95 % bootstrap intervals of Tables I and II", "",
             "Mean [95 % interval] over the training seeds' means (controllers, which are not trained: over "
             "the evaluation episodes), BCa bootstrap with 2000 resamples (`tsc_kit.tables.interval_table`). "
             "With three training seeds an interval is rough; paired differences between two methods, on the "
             "same evaluation demands, are in the claims (`tsc_kit.claims.check_claims`, column `interval`).", ""]
    for traffic in TRAFFICS:
        if (out / f"{traffic}.csv").is_file():
            rows = pd.read_csv(out / f"{traffic}.csv").astype({"train_seed": "Int64"})
            number = "I" if traffic == "homogeneous" else "II"
            notes += [f"## Table {number}: {traffic} traffic", "", markdown_table(interval_table(rows)), ""]
    (out / "intervals.md").write_text("\n".join(notes))
    return out / "intervals.md"


def draw_figures(figures: Path, traffic: str, rows: pd.DataFrame, series: pd.DataFrame,
                 curves: pd.DataFrame | None, n_curve_seeds: int) -> None:
    """Draw one traffic's figures into the folder `figures`: the paper's Figs. 3-7 (one file each
    and all five), the paired differences to Max Pressure, and the learning curves."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    from .plots import FIGURES, plot_all_series, plot_differences, plot_series
    from .train import plot_learning_curves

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
    from .shipped import load_curves, load_rows, load_series, run_info

    n_curve_seeds = len(run_info(out)["curve_seeds"])
    for traffic in TRAFFICS:
        if (Path(out) / f"{traffic}.csv").is_file():
            curves = load_curves(traffic, out)
            draw_figures(Path(out) / "figures", traffic, load_rows(traffic, out), load_series(traffic, out),
                         curves, n_curve_seeds)


def _run_info(preset: Preset, wall_s: float, where: str) -> dict:
    from importlib.metadata import version

    packages = ("tsc_kit", "stable-baselines3", "torch", "gymnasium", "eclipse-sumo", "libsumo", "numpy")
    return {"preset": asdict(preset), "eval_seeds": list(preset.eval_seeds),
            "curve_seeds": list(preset.curve_seeds), "wall_s": round(wall_s, 1), "ran_on": where,
            "machine": {"python": platform.python_version(), "processor": platform.processor() or platform.machine(),
                        "cpus": __import__("os").cpu_count()},
            "versions": {p: version(p) for p in packages}}


# ----------------------------------------------------------------------------- command line
def add_reproduce(subparsers) -> None:
    """The ``reproduce`` command of ``python -m tsc_kit``."""
    p = subparsers.add_parser(
        "reproduce", help="run the paper's grid (DQN x rewards x seeds x traffic, and the controllers)",
        description="Train and evaluate the grid of the paper's Tables I and II and write the CSVs, "
                    "tables, figures and checkpoints into --out. Presets: " +
                    "; ".join(f"{p.name}: {p.purpose}" for p in PRESETS.values()) + ".")
    p.add_argument("--preset", choices=list(PRESETS), default="smoke", help="how big (default: %(default)s)")
    p.add_argument("--out", metavar="DIR", help="output folder (default: results/<preset>)")
    p.add_argument("--jobs", type=int, default=1,
                   help="tasks run at a time in local worker processes (default: %(default)s; -1: every core)")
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


