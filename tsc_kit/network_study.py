"""A study on a network: every controller and shared agents, on the grid's task path. Notebook 08.

    python -m tsc_kit network --net arterial3 --out results/networks [--jobs 2] [--scheduler ADDR]

A :class:`Study` says what runs: controllers (one per signal), shared-policy agents trained with
:func:`tsc_kit.train_network` on each reward, the traffic mixes and the seeds. Each (method,
traffic, train seed) is one task of :func:`tsc_kit.experiments.run_tasks`, so a study runs here,
in local processes (joblib) or on a Dask cluster, like the reproduction grid. The output folder
gets ``network.csv`` (one row per episode, the network's metrics), ``intersections.csv`` (one row
per episode and signal) and ``tables.md``, the summary rebuilt from the CSVs.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

import pandas as pd

from .env import EVAL_SEEDS
from .evaluate import evaluate
from .experiments import run_tasks
from .tables import label, markdown_table, paired_difference, summary_table


@dataclass(frozen=True)
class Study:
    """What a network study runs (the defaults: the shipped ``results/networks``)."""

    net: str = "arterial3"
    traffics: tuple[str, ...] = ("homogeneous", "heterogeneous")
    controllers: tuple[str, ...] = ("max-pressure", "lqf", "fixed-time", "green-wave", "actuated")
    rewards: tuple[str, ...] = ("momentum", "queue")
    algo: str = "dqn"
    total_timesteps: int = 30_000  # decisions of all signals: 10,000 per signal on the arterial
    train_seeds: tuple[int, ...] = (0, 1, 2)
    eval_seeds: tuple[int, ...] = EVAL_SEEDS[:5]
    episode_s: int = 1000

    def tasks(self) -> list[tuple[str, str, int | None]]:
        """(method, traffic, train seed or None) of every task; agents first (they take longest)."""
        agents = [(f"{self.algo}-{r}", t, s) for t in self.traffics for r in self.rewards for s in self.train_seeds]
        return agents + [(c, t, None) for t in self.traffics for c in self.controllers]


def run_study_task(task: tuple[str, str, int | None], study: Study) -> dict[str, pd.DataFrame]:
    """One task: evaluate a controller, or train a shared agent and evaluate it, on the study's network."""
    from .train import train_network

    method, traffic, train_seed = task
    options = {"net": study.net, "episode_s": study.episode_s}
    policy = method
    if train_seed is not None:
        reward = method.split("-", 1)[1]
        policy = train_network(reward, study.algo, study.net, traffic, train_seed, study.total_timesteps,
                               eval_seeds=(), env_options={"episode_s": study.episode_s}, progress_bar=False)
    rows, signals = evaluate(policy, traffic, seeds=study.eval_seeds, name=method, per_intersection=True, **options)
    seed = {"train_seed": train_seed if train_seed is not None else pd.NA}
    return {"rows": rows.assign(**seed), "signals": signals.assign(**seed)}


def run_study(study: Study = Study(), out: str | Path | None = None, jobs: int = 1, scheduler=None,
              progress: bool = True) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Run every task of `study` (``jobs`` processes, or a Dask `scheduler`); the network's and the
    signals' rows. With `out`, writes network.csv, intersections.csv, study.json and tables.md."""
    from tqdm.auto import tqdm

    tasks = study.tasks()
    done = list(tqdm(run_tasks(run_study_task, tasks, study, jobs, scheduler), total=len(tasks),
                     desc=f"network study on {study.net}", disable=not progress))
    order = {task[0]: k for k, task in enumerate(tasks)}
    sort = lambda df: df.sort_values(["traffic", "method", "eval_seed"], key=lambda c: c.map(order)
                                     if c.name == "method" else c, kind="stable").reset_index(drop=True)
    rows = sort(pd.concat([d["rows"] for d in done], ignore_index=True))
    signals = sort(pd.concat([d["signals"] for d in done], ignore_index=True))
    if out is not None:
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        rows.to_csv(out / "network.csv", index=False)
        signals.to_csv(out / "intersections.csv", index=False)
        (out / "study.json").write_text(json.dumps(asdict(study), indent=2) + "\n")
        write_tables(out)
    return rows, signals


def write_tables(out: str | Path) -> Path:
    """tables.md of a study folder, from its CSVs only: per traffic, the network's summary (mean over
    episodes) and each signal's queue and CO2."""
    out = Path(out)
    rows, signals = pd.read_csv(out / "network.csv"), pd.read_csv(out / "intersections.csv")
    study = json.loads((out / "study.json").read_text())
    lines = [f"# Network study: {study['net']}", "",
             f"Written by `tsc_kit.network_study.write_tables` from `network.csv` and `intersections.csv`; "
             f"{len(study['eval_seeds'])} evaluation episodes of {study['episode_s']} s per method, agents: "
             f"{study['algo']} shared by every signal, {study['total_timesteps']} training decisions.", ""]
    labels = {f"{study['algo']}-{r}": f"shared {study['algo'].upper()} ({r})" for r in study["rewards"]}
    for traffic, df in rows.groupby("traffic", sort=False):
        lines += [f"## {traffic}: the network", "", markdown_table(summary_table(df, labels)), ""]
        fair = df.assign(co2_per_trip=df["co2_g"] / df["throughput"]).groupby("method", sort=False)[
            ["co2_per_trip", "backlog"]].mean().round(1)
        fair.index = pd.Index([label(m, labels) for m in fair.index], name="Method")
        fair.columns = ["CO2 per completed trip (g)", "backlog (vehicles not yet entered)"]
        lines += ["Beside the totals: per trip, and the vehicles a policy kept out of the network.", "",
                  markdown_table(fair), ""]
        per = signals[signals["traffic"] == traffic].pivot_table(
            index="method", columns="intersection", values=["queue_length", "co2_g"], sort=False)
        per.columns = [f"{signal} {'queue' if metric == 'queue_length' else 'CO2 (kg)'}"
                       for metric, signal in per.columns]
        per = per.apply(lambda c: c / 1000.0 if "CO2" in c.name else c).round(2)
        per.index = pd.Index([label(m, labels) for m in per.index], name="Method")
        lines += [f"## {traffic}: signal by signal (mean over episodes)", "", markdown_table(per), ""]
    lines += ["## Paired differences", "",
              "Mean of the first minus the second, paired on the evaluation demands (each agent averaged over its "
              "training seeds), with the 95 % bootstrap interval (`tsc_kit.tables.paired_difference`); an interval "
              "that excludes 0 is a difference beyond the demand's own variation.", "",
              "| traffic | first | second | metric | difference [95 % interval] |", "|---|---|---|---|:---:|"]
    algo = study["algo"]
    pairs = [(f"{algo}-momentum", f"{algo}-queue"), (f"{algo}-momentum", "max-pressure"),
             ("green-wave", "fixed-time")]
    per_trip = rows.assign(co2_per_trip_g=rows["co2_g"] / rows["throughput"])
    for traffic, df in per_trip.groupby("traffic", sort=False):
        for a, b in pairs:
            if not {a, b} <= set(df["method"]):
                continue
            for metric in ("waiting_time_s", "delay_s", "co2_per_trip_g"):
                d = paired_difference(df, a, b, metric)
                lines.append(f"| {traffic} | {label(a, labels)} | {label(b, labels)} | {metric} | "
                             f"{d['difference']:+.2f} [{d['low']:+.2f}, {d['high']:+.2f}] |")
    lines.append("")
    path = out / "tables.md"
    path.write_text("\n".join(lines))
    return path


def add_network(subparsers) -> None:
    parser = subparsers.add_parser("network", help="controllers and shared agents on a network (a study)",
                                   description=__doc__.splitlines()[0])
    parser.add_argument("--net", default="arterial3", help="a shipped network (default arterial3)")
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--steps", type=int, default=Study.total_timesteps, help="training decisions per agent")
    parser.add_argument("--jobs", type=int, default=1, help="tasks at a time on this machine")
    parser.add_argument("--scheduler", default=None, help="a Dask scheduler address")
    parser.set_defaults(func=_run_network)


def _run_network(args) -> int:
    run_study(Study(net=args.net, total_timesteps=args.steps), args.out, args.jobs, args.scheduler)
    print(Path(args.out, "tables.md").read_text())
    return 0
