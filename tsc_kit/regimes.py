"""When does the reward matter? The demand-regime sweep, its tables and its regime map. Notebook 07.

At the kit's demand every sensible controller serves the demand; the paper's claims live in congested
traffic. The sweep trains and evaluates every reward at several demand levels (``demand_scale``)
in both mixes, with DQN and PPO, beside the classical controllers:

    python -m tsc_kit sweep --preset full --out runs/regimes --jobs 2

Each *cell* (demand level, traffic, method, training seed) is one task, run here, in local processes
or on a Dask cluster like the reproduction grid (:func:`tsc_kit.experiments.run_tasks`), and kept in
``cells/`` as soon as it finishes: a rerun after a crash runs only what is missing. The outputs:
``regimes.csv`` (one row per evaluation episode: ``demand_scale``, ``traffic``, ``method``,
``train_seed``, ``eval_seed`` and the metrics), ``tables.md`` (per level and mix, mean [95 %
interval]), ``claims.md`` (the paper's claims at each level; momentum against the co2 reward; DQN
against PPO, with paired intervals), ``regime_map.csv``, ``figures/regime_map.png`` and ``run.json``.
"""

from __future__ import annotations

import json
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from .env import EVAL_SEEDS
from .experiments import GRID_CONTROLLERS, TRAFFICS, run_tasks
from .metrics import METRICS
from .paths import PACKAGE, SHIPPED_REGIMES
from .tables import interval_table, label, markdown_table, paired_difference, style

SWEEP_REWARDS = {  # DQN with each of them; "speed", the mass-blind momentum, only where masses differ
    "homogeneous": ("momentum", "queue", "diff-waiting", "waiting", "co2"),
    "heterogeneous": ("momentum", "speed", "queue", "diff-waiting", "waiting", "co2"),
}
PPO_REWARDS = ("momentum", "co2")
CSV_COLUMNS = ("demand_scale", "traffic", "method", "train_seed", "eval_seed", *METRICS)
MAP_METRICS = {  # regime map: metric -> (title, larger is better)
    "co2_per_trip_g": ("CO2 per completed trip (g)", False),
    "delay_s": ("delay per vehicle due (s)", False),
    "throughput": ("throughput (vehicles)", True),
}


@dataclass(frozen=True)
class SweepPreset:
    """How big a sweep is."""

    name: str
    levels: tuple[float, ...]
    total_timesteps: int  # per training run
    train_seeds: tuple[int, ...]
    n_eval_seeds: int
    episode_s: int = 1000
    purpose: str = ""

    @property
    def eval_seeds(self) -> tuple[int, ...]:
        return tuple(EVAL_SEEDS[: self.n_eval_seeds])


SWEEP_PRESETS = {
    "smoke": SweepPreset("smoke", (1.0, 1.6), 200, (0,), 2, 100,
                         "CI: every code path in about a minute; the numbers mean nothing"),
    "class": SweepPreset("class", (1.0, 1.3, 1.6), 1_000, (0, 1, 2), 3, 1000,
                         "a lecture: about 20 minutes on 2 cores"),
    "full": SweepPreset("full", (1.0, 1.3, 1.6), 3_000, (0, 1, 2, 3, 4), 5, 1000,
                        "the shipped results/regimes: 225 agents and 24 controller runs, sized for at most "
                        "90 minutes on 2 cores"),
}


@dataclass(frozen=True)
class Cell:
    """One task of the sweep: train and evaluate one agent, or evaluate one controller."""

    demand_scale: float
    traffic: str
    method: str  # "dqn-<reward>", "ppo-<reward>" or a controller name
    train_seed: int | None = None

    @property
    def key(self) -> str:
        seed = "" if self.train_seed is None else f"_seed{self.train_seed}"
        return f"{self.traffic}_x{self.demand_scale:g}_{self.method}{seed}"


def sweep_methods(traffic: str) -> list[str]:
    return ([f"dqn-{r}" for r in SWEEP_REWARDS[traffic]] + [f"ppo-{r}" for r in PPO_REWARDS]
            + list(GRID_CONTROLLERS))


def sweep_cells(preset: SweepPreset) -> list[Cell]:
    """Every cell of the sweep, the trained ones first (the long ones)."""
    trained = [Cell(level, t, m, s) for level in preset.levels for t in TRAFFICS for m in sweep_methods(t)
               if m not in GRID_CONTROLLERS for s in preset.train_seeds]
    return trained + [Cell(level, t, c) for level in preset.levels for t in TRAFFICS for c in GRID_CONTROLLERS]


def run_cell(cell: Cell, preset: SweepPreset) -> tuple[Cell, pd.DataFrame, float]:
    """Train (if the method learns) and evaluate one cell in this process: (cell, rows, seconds)."""
    from .evaluate import evaluate
    from .train import _torch_threads, train_agent

    start = time.perf_counter()
    options = {"episode_s": preset.episode_s, "demand_scale": cell.demand_scale}
    policy = cell.method
    with _torch_threads(1):
        if cell.train_seed is not None:
            algo, reward = cell.method.split("-", 1)
            policy = train_agent(algo, reward, cell.traffic, cell.train_seed, preset.total_timesteps,
                                 eval_seeds=(), progress_bar=False, env_options=options)
        rows = evaluate(policy, cell.traffic, seeds=preset.eval_seeds, name=cell.method, **options)
    rows = rows.assign(demand_scale=cell.demand_scale,
                       train_seed=pd.array([cell.train_seed] * len(rows), dtype="Int64"))
    return cell, rows[list(CSV_COLUMNS)], time.perf_counter() - start


def refuse_shipped(out: Path, force: bool) -> None:
    """Writing into the kit's shipped results/ needs ``force``: they are what the lessons read."""
    shipped = (PACKAGE.parent / "results").resolve()
    if not force and out.resolve().is_relative_to(shipped) and out.is_dir() and any(out.iterdir()):
        raise ValueError(f"{out} holds shipped results; write elsewhere (e.g. --out runs/regimes), or pass "
                         "--force (force=True) to add to them.")


def sweep(preset: str | SweepPreset = "smoke", out: str | Path = "runs/regimes", jobs: int = 1, scheduler=None,
          force: bool = False, progress: bool = True) -> pd.DataFrame:
    """Run the cells of `preset` that `out` does not hold yet, then write every output; the rows."""
    preset = SWEEP_PRESETS[preset] if isinstance(preset, str) and preset in SWEEP_PRESETS else preset
    if not isinstance(preset, SweepPreset):
        raise ValueError(f"unknown preset {preset!r}; choose one of {list(SWEEP_PRESETS)}.")
    if int(jobs) < 1:
        raise ValueError(f"jobs={jobs}: use a positive number of processes.")
    out = Path(out)
    refuse_shipped(out, force)
    (out / "cells").mkdir(parents=True, exist_ok=True)
    cells = sweep_cells(preset)
    todo = [c for c in cells if not (out / "cells" / f"{c.key}.csv").is_file()]
    if progress:
        print(f"tsc_kit sweep --preset {preset.name}: {len(cells)} cells, {len(cells) - len(todo)} done before, "
              f"{len(todo)} to run, writing {out}", flush=True)
    start, log = time.perf_counter(), []
    for k, (cell, rows, seconds) in enumerate(run_tasks(run_cell, todo, preset, int(jobs), scheduler), 1):
        rows.to_csv(out / "cells" / f"{cell.key}.csv", index=False)  # kept at once: a crash loses one cell
        log.append({**asdict(cell), "wall_s": round(seconds, 1)})
        if progress:
            print(f"[{k}/{len(todo)}] {time.perf_counter() - start:7.1f} s  {cell.key}: {seconds:.1f} s", flush=True)
    return summarize(preset, out, time.perf_counter() - start, log)


def summarize(preset: SweepPreset, out: str | Path, wall_s: float = float("nan"), log: Sequence[dict] = ()):
    """Write the outputs from the cells that `out` holds (``run.json`` lists any still missing); the rows."""
    out = Path(out)
    cells = sweep_cells(preset)
    done = [c for c in cells if (out / "cells" / f"{c.key}.csv").is_file()]
    rows = pd.concat([pd.read_csv(out / "cells" / f"{c.key}.csv") for c in done], ignore_index=True)
    rows["train_seed"] = rows["train_seed"].astype("Int64")
    missing = [c.key for c in cells if c not in done]
    write_outputs(rows, preset, out, wall_s, log, missing)
    return rows


def load_regimes(results: str | Path | None = None) -> pd.DataFrame:
    """The rows of a sweep: `results`, else ``$TSC_KIT_REGIMES``, else the shipped ``results/regimes``."""
    import os

    folder = Path(results or os.environ.get("TSC_KIT_REGIMES") or SHIPPED_REGIMES)
    if not (folder / "regimes.csv").is_file():
        raise FileNotFoundError(f"{folder} holds no sweep (no regimes.csv). Make one with `python -m tsc_kit "
                                f"sweep --preset smoke --out {folder}`, or set TSC_KIT_REGIMES to a sweep's folder.")
    rows = pd.read_csv(folder / "regimes.csv")
    rows["train_seed"] = rows["train_seed"].astype("Int64")
    return rows


# ----------------------------------------------------------------------------- outputs
def with_per_trip(rows: pd.DataFrame) -> pd.DataFrame:
    """Add ``co2_per_trip_g``: under a backlog the total CO2 favours whoever keeps vehicles out."""
    return rows.assign(co2_per_trip_g=rows["co2_g"] / rows["throughput"].where(rows["throughput"] > 0))


def ranking(rows: pd.DataFrame, metric: str, larger_better: bool) -> pd.DataFrame:
    """Methods of one (level, traffic) ordered best first on `metric` (mean over seeds and episodes),
    with the paired 95 % interval of each method's difference to the best."""
    rows = with_per_trip(rows)
    means = rows.groupby("method", sort=False)[metric].mean().sort_values(ascending=not larger_better)
    best = means.index[0]
    out = []
    for method, value in means.items():
        gap = paired_difference(rows, method, best, metric) if method != best else None
        out.append({"method": method, "mean": value, "low": gap["low"] if gap else np.nan,
                    "high": gap["high"] if gap else np.nan})
    return pd.DataFrame(out)


def regime_map(rows: pd.DataFrame) -> pd.DataFrame:
    """Per (traffic, level, metric): the best method, its mean, the runner-up and whether the paired
    95 % interval of their difference excludes 0 (``separated``)."""
    out = []
    for (traffic, level), group in rows.groupby(["traffic", "demand_scale"], sort=False):
        for metric, (_, larger) in MAP_METRICS.items():
            ranked = ranking(group, metric, larger)
            best, second = ranked.iloc[0], ranked.iloc[1]
            out.append({"traffic": traffic, "demand_scale": level, "metric": metric, "best": best["method"],
                        "mean": best["mean"], "runner_up": second["method"], "runner_up_mean": second["mean"],
                        "separated": bool(second["low"] > 0 or second["high"] < 0)})
    return pd.DataFrame(out)


def claims_by_level(rows: pd.DataFrame) -> pd.DataFrame:
    """The paper's claims (:data:`tsc_kit.claims.CLAIMS`) checked at every demand level, with the paired
    95 % intervals of the claims that one method beats another; one row per (level, claim)."""
    from .claims import check_claims

    parts = []
    for level, group in rows.groupby("demand_scale", sort=True):
        by_traffic = {t: g.drop(columns="demand_scale") for t, g in group.groupby("traffic")}
        parts.append(check_claims(by_traffic).assign(demand_scale=level))
    table = pd.concat(parts, ignore_index=True)
    return table[["demand_scale", "traffic", "where", "claim", "paper", "here", "seeds", "evidence", "interval"]]


def reward_pairs(rows: pd.DataFrame, pairs: Sequence[tuple[str, str]],
                 metrics: Sequence[str] = ("co2_per_trip_g", "delay_s", "throughput")) -> pd.DataFrame:
    """Paired differences a - b with 95 % intervals, per demand level and mix, for each (a, b) in `pairs`."""
    out = []
    for (traffic, level), group in rows.groupby(["traffic", "demand_scale"], sort=True):
        group = with_per_trip(group)
        for a, b in pairs:
            for metric in metrics:
                gap = paired_difference(group, a, b, metric)
                out.append({"traffic": traffic, "demand_scale": level, "a": a, "b": b, "metric": metric,
                            "difference": gap["difference"], "low": gap["low"], "high": gap["high"],
                            "separated": bool(gap["low"] > 0 or gap["high"] < 0)})
    return pd.DataFrame(out)


REWARD_PAIRS = (("dqn-momentum", "dqn-co2"), ("ppo-momentum", "ppo-co2"),  # momentum or CO2 as the signal
                ("dqn-momentum", "ppo-momentum"), ("dqn-co2", "ppo-co2"))  # DQN or PPO


def plot_regime_map(table: pd.DataFrame):
    """The regime map: per metric a grid of (mix x demand level) cells naming the best method, in its
    colour; ``*`` where its paired 95 % interval against the runner-up excludes 0."""
    from matplotlib.figure import Figure
    from matplotlib.patches import Rectangle

    levels = sorted(table["demand_scale"].unique())
    traffics = [t for t in TRAFFICS if t in set(table["traffic"])]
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
                mark = "*" if row.separated else ""
                ax.text(j + 0.5, i + 0.5, f"{label(row.best)}{mark}\n{row['mean']:.1f}\n(next: {label(row.runner_up)})",
                        ha="center", va="center", fontsize=6.8)
        ax.set(xlim=(0, len(levels)), ylim=(len(traffics), 0), title=title)
        ax.set_xticks(np.arange(len(levels)) + 0.5, [f"demand x{v:g}" for v in levels])
        ax.set_yticks(np.arange(len(traffics)) + 0.5, traffics)
        ax.tick_params(length=0)
    fig.suptitle("the best method per demand level and mix (* : its paired 95 % interval against the runner-up "
                 "excludes 0)", fontsize=10)
    return fig


def write_outputs(rows: pd.DataFrame, preset: SweepPreset, out: Path, wall_s: float = float("nan"),
                  log: Sequence[dict] = (), missing: Sequence[str] = ()) -> None:
    """``regimes.csv``, ``tables.md``, ``regime_map.csv``, ``figures/regime_map.png``, ``run.json``."""
    rows.to_csv(out / "regimes.csv", index=False)
    table = regime_map(rows)
    table.to_csv(out / "regime_map.csv", index=False)
    (out / "figures").mkdir(exist_ok=True)
    plot_regime_map(table).savefig(out / "figures" / "regime_map.png", dpi=110)
    notes = [f"# tsc_kit demand-regime sweep, preset `{preset.name}`", "",
             f"{preset.purpose}. {preset.total_timesteps:,} training steps per agent, training seeds "
             f"{list(preset.train_seeds)}, {preset.n_eval_seeds} held-out evaluation demands per method, "
             f"{preset.episode_s} s episodes. Cells: mean [95 % bootstrap interval] over the training seeds' "
             "means (controllers: over episodes). CO2 per trip and the backlog sit beside the totals.", ""]
    for (level, traffic), group in rows.groupby(["demand_scale", "traffic"], sort=False):
        shown = interval_table(group)
        per_trip = with_per_trip(group).groupby("method", sort=False)
        shown["CO2 per trip (g)"] = [f"{v:.1f}" for v in per_trip["co2_per_trip_g"].mean()]
        shown["Backlog"] = [f"{v:.1f}" for v in per_trip["backlog"].mean()]
        notes += [f"## demand x{level:g}, {traffic} traffic", "", markdown_table(shown), ""]
    (out / "tables.md").write_text("\n".join(notes))
    verdicts = claims_by_level(rows)
    verdicts.to_csv(out / "claims.csv", index=False)
    pairs = reward_pairs(rows, REWARD_PAIRS)
    pairs.to_csv(out / "pairs.csv", index=False)
    mark = {True: "holds", False: "does not hold", None: "-"}
    lines = ["# The paper's claims at each demand level; momentum against CO2; DQN against PPO", "",
             "| demand | traffic | claim | paper | here | seeds | paired 95 % interval |",
             "|---|---|---|---|---|---|---|"]
    lines += [f"| x{r.demand_scale:g} | {r.traffic} | {r.claim} | {mark[r.paper]} | {mark[r.here]} | {r.seeds} | "
              f"{r.interval} |" for r in verdicts.itertuples()]
    lines += ["", "| demand | traffic | a - b | metric | difference [95 % interval] | separated |",
              "|---|---|---|---|---|---|"]
    lines += [f"| x{r.demand_scale:g} | {r.traffic} | {r.a} - {r.b} | {r.metric} | {r.difference:.2f} "
              f"[{r.low:.2f}, {r.high:.2f}] | {'yes' if r.separated else 'no'} |" for r in pairs.itertuples()]
    (out / "claims.md").write_text("\n".join(lines) + "\n")
    (out / "run.json").write_text(json.dumps({"preset": asdict(preset), "eval_seeds": list(preset.eval_seeds),
                                              "wall_s_this_run": round(wall_s, 1), "cells_run": list(log),
                                              "cells_missing": list(missing)}, indent=1) + "\n")


# ----------------------------------------------------------------------------- command line
def add_sweep(subparsers) -> None:
    """The ``sweep`` command of ``python -m tsc_kit``."""
    p = subparsers.add_parser(
        "sweep", help="demand levels x mixes x rewards x DQN/PPO, beside the controllers (resumable)",
        description="Train and evaluate every reward at several demand levels in both mixes and write "
                    "regimes.csv, tables.md and the regime map into --out; a rerun runs only the missing cells. "
                    "Presets: " + "; ".join(f"{p.name}: {p.purpose}" for p in SWEEP_PRESETS.values()) + ".")
    p.add_argument("--preset", choices=list(SWEEP_PRESETS), default="smoke", help="how big (default: %(default)s)")
    p.add_argument("--out", metavar="DIR", default="runs/regimes", help="output folder (default: %(default)s)")
    p.add_argument("--jobs", type=int, default=1, help="cells run at a time in local processes (default: 1)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="a Dask scheduler, e.g. tcp://host:8786")
    p.add_argument("--force", action="store_true", help="allow writing into the kit's shipped results/ folder")
    p.set_defaults(func=_run_sweep)


def _run_sweep(args) -> int:
    sweep(args.preset, args.out, args.jobs, args.scheduler, args.force)
    return 0
