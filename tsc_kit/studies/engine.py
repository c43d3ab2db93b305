"""The study engine: run a study's cells anywhere, resumably, check every agent, write one results layout.

:func:`run_study` runs the cells of a :class:`tsc_kit.studies.study.Study` that a folder does not hold yet, here,
in local processes (joblib) or on a Dask cluster, and keeps each in ``out/cells/<cell>/`` as soon as it
finishes: a rerun after a crash runs only the missing cells. With the constant-action cells and each
agent's untrained self, :func:`learned` tells the agents that learned from those that never left one
constant action or their start. Then :func:`write_results` writes one layout, from the cells:

* ``<study>.csv`` (every evaluation episode; a column ``learned``: False for an agent that did not
  learn, empty for controllers) and ``<scenario>.csv`` per scenario; ``checks.csv`` (the
  constant-action and untrained episodes behind ``learned``); ``agents.csv`` (one row per agent:
  learned, why not, the learning curve's last change);
* ``learning_curves.csv``, ``training_episodes.csv``, ``checkpoints/<scenario>/<method>_seed<s>.zip``
  (per-signal models, ``idqn-...``: a folder ``<method>_seed<s>/`` of one ``.zip`` per signal),
  ``series_<scenario>.csv.gz`` and ``intersections.csv`` when the study asks for them;
* ``tasks.csv`` (time per cell) and ``run.json`` (the declaration, versions, wall time, CPU hours);

and :func:`tsc_kit.studies.report.write_report` the tables, paired comparisons and verdicts (``report.md``).
"""

from __future__ import annotations

import json
import os
import platform
import shutil
import tempfile
import threading
import time
from collections.abc import Iterator, Sequence
from dataclasses import asdict
from importlib.metadata import version
from pathlib import Path

import numpy as np
import pandas as pd

from ..checkpoints import TrainingResult, set_weights
from ..env_factory import scenario_env
from ..evaluate import evaluate
from ..models import torch_threads
from ..sim.metrics import METRICS
from ..sim.paths import PACKAGE
from ..train import train_agent
from .cpus import one_cpu
from .report import write_report
from .study import CONSTANT, KEYS, Cell, ConstantAction, Scenario, Study, checkpoint_path, declaration

SERIES_EVERY_S = 10  # the per-second curves are kept every 10th second


# ----------------------------------------------------------------------------- one cell
_ONE_SIMULATION = threading.Lock()  # libsumo: one simulation per process, even on a threaded worker


def run_cell(cell: Cell, study: Study) -> dict:
    """Run one cell in this process; a dict of what it made (DataFrames, the model's bytes, seconds)."""
    sc, m = cell.scenario, cell.method
    options = sc.env_options
    out: dict = {"cell": cell}
    extra = {"series": study.series, "per_intersection": study.per_intersection and bool(sc.net)}

    def episodes(policy, name):
        result = evaluate(policy, sc.env_traffic, seeds=study.eval_seeds, name=name, **extra, **options)
        return result.rows, result.series, result.by_signal

    start = time.perf_counter()
    with _ONE_SIMULATION, torch_threads(1), one_cpu(), tempfile.TemporaryDirectory(prefix="tsc_kit_cell_") as tmp:
        if m is CONSTANT or m.name == CONSTANT.name:
            n = _actions(sc)
            out["checks"] = pd.concat([evaluate(ConstantAction(k), sc.env_traffic, seeds=study.eval_seeds,
                                                name=f"constant-{k}", **options).rows for k in range(n)],
                                      ignore_index=True)
        elif m.trained:
            steps = sc.train_steps or study.total_timesteps
            result = train_agent(m.algo, m.reward, sc.env_traffic, cell.train_seed, steps, env_options=options,
                                 checkpoint_every=study.checkpoint_every, curve_seeds=study.curve_seeds,
                                 validation_seeds=study.validation_seeds, progress_bar=False,
                                 **study.training_options(m))
            path = TrainingResult.model_path(result.save(tmp), per_signal=m.algo == "idqn")
            out["model"] = {f.relative_to(tmp).as_posix(): f.read_bytes() for f in [path, *sorted(path.glob("*"))]
                            if f.is_file()}
            out.update(curve=result.learning_curve.assign(method=m.name), train_s=result.train_seconds,
                       episodes=result.training_episodes.assign(method=m.name), steps_per_s=result.steps_per_second)
            out["rows"], out["series"], out["signals"] = episodes(path, m.name)  # the saved file, as a user gets it
            set_weights(result.model, result.untrained_weights)
            out["checks"] = evaluate(result.model, sc.env_traffic, seeds=study.eval_seeds,
                                     name=f"untrained {m.name}", **options).rows
        else:
            out["rows"], out["series"], out["signals"] = episodes(m.name, m.name)
    out["wall_s"] = time.perf_counter() - start
    return out


def _actions(sc: Scenario) -> int:
    """The number of greens a signal of `sc` chooses from (every constant action is checked)."""
    env = scenario_env(traffic=sc.env_traffic, **sc.env_options)
    try:
        if not env.is_network:
            return int(env.action_space.n)
        return max(int(env.action_space(a).n) for a in env.possible_agents)  # the signal with the most greens
    finally:
        env.close()


CELL_FILES = ("rows", "checks", "curve", "episodes", "series", "signals")


def save_cell(result: dict, out: Path) -> None:
    """Keep a finished cell in ``out/cells/<key>/`` (written aside, then moved: never half a cell)."""
    cell = result["cell"]
    final = out / "cells" / cell.key
    tmp = out / "cells" / f".{cell.key}.tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    seed = pd.array([cell.train_seed] * 1, dtype="Int64")[0]
    for name in CELL_FILES:
        frame = result.get(name)
        if frame is not None:
            frame = frame.assign(**cell.scenario.columns, train_seed=seed)
            frame.to_csv(tmp / (f"{name}.csv.gz" if name == "series" else f"{name}.csv"), index=False)
    for name, data in (result.get("model") or {}).items():  # model.zip, or models/ (one .zip per signal)
        (tmp / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp / name).write_bytes(data)
    (tmp / "cell.json").write_text(json.dumps({"key": cell.key, "method": cell.method.name,
                                               "train_seed": cell.train_seed, "scenario": asdict(cell.scenario),
                                               "wall_s": round(result["wall_s"], 2),
                                               "train_s": None if result.get("train_s") is None
                                               else round(result["train_s"], 2),
                                               "train_steps_per_s": round(result.get("steps_per_s") or 0, 1) or None,
                                               "finished": round(time.time(), 1)}))  # (Unix time)
    shutil.rmtree(final, ignore_errors=True)
    tmp.rename(final)


def run_tasks(fn, tasks: Sequence, context, jobs: int = 1, scheduler=None) -> Iterator:
    """``fn(task, context)`` for every task: here (jobs=1), in `jobs` local processes (joblib) or on the
    workers of a Dask cluster (`scheduler`); results come back as they finish."""
    if scheduler is not None:
        try:
            from dask.distributed import Client, as_completed
        except ModuleNotFoundError:
            raise ModuleNotFoundError("a Dask scheduler needs the cluster extra: "
                                      "pip install 'tsc_kit[cluster]'") from None
        client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
        try:
            futures = [client.submit(fn, task, context, pure=False) for task in tasks]
            for future in as_completed(futures):
                yield future.result()
        finally:
            if client is not scheduler:
                client.close()
    elif jobs == 1:
        for task in tasks:
            yield fn(task, context)
    else:
        from joblib import Parallel, delayed  # lazy: joblib and tqdm add ~0.1 s each to import tsc_kit

        yield from Parallel(n_jobs=jobs, backend="loky", return_as="generator_unordered")(
            delayed(fn)(task, context) for task in tasks)


# ----------------------------------------------------------------------------- the whole study
def run_study(study: Study, out: str | Path, jobs: int = 1, scheduler=None, progress: bool = True,
              force: bool = False) -> pd.DataFrame:
    """Run the cells of `study` that `out` does not hold yet, then write the results and the report.

    ``jobs=N`` runs N cells at a time in local processes; `scheduler` (a Dask address or Client) on
    a cluster. A folder that holds another study's cells is refused; the kit's shipped ``results/``
    need ``force=True``. Returns the rows of ``<study>.csv``.
    """
    from tqdm.auto import tqdm

    out = Path(out)
    jobs = (os.cpu_count() or 1) if jobs == -1 else int(jobs)
    if jobs < 1:
        raise ValueError(f"jobs={jobs}: use a positive number of processes (or -1 for every core).")
    if scheduler is not None:
        try:
            import distributed  # noqa: F401
        except ModuleNotFoundError:
            raise ValueError("--scheduler needs Dask: pip install 'tsc_kit[cluster]'") from None
    refuse_shipped(out, force)
    previous = out / "run.json"
    if previous.is_file() and json.loads(previous.read_text()).get("study", {}).get("name") not in (None, study.name):
        raise FileExistsError(f"{out} holds another study's results; choose another folder.")
    cells = study.cells()
    todo = [c for c in cells if not (out / "cells" / c.key / "cell.json").is_file()]
    (out / "cells").mkdir(parents=True, exist_ok=True)
    where = f"the Dask cluster at {scheduler}" if scheduler is not None else f"{jobs} local process(es)"
    start, log = time.perf_counter(), []
    bar = tqdm(total=len(todo), desc=f"study {study.name}: {len(todo)} cells to run ({len(cells) - len(todo)} kept "
               "from before)",
               disable=not progress, unit="cell")
    for result in run_tasks(run_cell, todo, study, jobs, scheduler):
        save_cell(result, out)
        log.append({"cell": result["cell"].key, "wall_s": round(result["wall_s"], 1)})
        bar.set_postfix_str(result["cell"].key)
        bar.update()
    bar.close()
    this_run = time.perf_counter() - start
    before = json.loads(previous.read_text()).get("wall_s", 0.0) if previous.is_file() and len(todo) < len(cells) \
        else 0.0  # a resumed study: its earlier runs' time too
    rows = write_results(study, out, before + this_run, where, this_run=this_run)
    write_report(out)
    return rows


def refuse_shipped(out: Path, force: bool) -> None:
    """Writing into the kit's shipped results/ needs ``force``: they are what the lessons read."""
    shipped = (PACKAGE.parent / "results").resolve()
    if not force and out.resolve().is_relative_to(shipped) and out.is_dir() and any(out.iterdir()):
        raise FileExistsError(f"{out} holds shipped results; write elsewhere (e.g. --out runs/mine), or pass "
                              "--force (force=True) to add to them.")


# ----------------------------------------------------------------------------- did it learn?
def same_episodes(a: pd.DataFrame, b: pd.DataFrame) -> bool:
    """True when policy `a`'s episodes agree with `b`'s on every metric, on every demand `a` ran."""
    metrics = [m for m in METRICS if m in a and m in b]  # a run from before a metric existed lacks it
    a, b = a.set_index("eval_seed")[metrics], b.set_index("eval_seed")[metrics]
    if len(a) == 0 or not set(a.index) <= set(b.index):
        return False
    return bool(np.allclose(a.to_numpy(float), b.loc[a.index].to_numpy(float), rtol=1e-9, atol=1e-9))


def learned(rows: pd.DataFrame, constants: pd.DataFrame, untrained: pd.DataFrame) -> tuple[bool, str]:
    """Did one agent learn? (False, why) when its greedy episodes equal, demand by demand, those of one
    constant action or of its untrained self; (True, "") otherwise."""
    for name, group in constants.groupby("method"):
        if same_episodes(rows, group):
            return False, f"plays {name}"
    if len(untrained) and same_episodes(rows, untrained):
        return False, "plays its untrained self"
    return True, ""


def plateau(curve: pd.DataFrame, metric: str = "delay_s") -> float:
    """The learning curve's last change: (last point - the one before) / the one before, on `metric`."""
    if metric not in curve:  # a run from before delay_s existed
        metric = "waiting_time_s"
    points = curve.groupby("timesteps")[metric].mean().sort_index()
    if len(points) < 2 or points.iloc[-2] == 0:
        return float("nan")
    return float((points.iloc[-1] - points.iloc[-2]) / abs(points.iloc[-2]))


# ----------------------------------------------------------------------------- the results layout
def _read(out: Path, cells: Sequence[Cell], name: str) -> pd.DataFrame | None:
    parts = []
    for c in cells:
        path = out / "cells" / c.key / (f"{name}.csv.gz" if name == "series" else f"{name}.csv")
        if path.is_file():
            parts.append(pd.read_csv(path, dtype={"net": str}))
    if not parts:
        return None
    frame = pd.concat(parts, ignore_index=True)
    frame["train_seed"] = frame["train_seed"].astype("Int64")
    return frame


def _first(frame: pd.DataFrame, columns: Sequence[str]) -> pd.DataFrame:
    return frame[[*columns, *[c for c in frame.columns if c not in columns]]]


def write_results(study: Study, out: str | Path, wall_s: float = float("nan"), where: str = "",
                  this_run: float | None = None) -> pd.DataFrame:
    """Write the results layout (module docstring) from the cells `out` holds; the rows."""
    out = Path(out)
    cells = study.cells()
    done = [c for c in cells if (out / "cells" / c.key / "cell.json").is_file()]
    if not done:
        raise FileNotFoundError(f"{out} holds no finished cell of study {study.name!r}; run it first.")
    order = {m.name: k for k, m in enumerate(study.methods)}
    sort = lambda df, *keys: df.sort_values(  # noqa: E731
        ["net", "demand_scale", "traffic", "method", *keys],
        key=lambda c: c.map(order) if c.name == "method" else c, kind="stable").reset_index(drop=True)

    rows = _read(out, [c for c in done if c.method != CONSTANT], "rows")
    checks = _read(out, done, "checks")
    agents = []
    for c in (c for c in done if c.method.trained):
        mine = rows[(rows["method"] == c.method.name) & (rows["train_seed"] == c.train_seed)
                    & _at(rows, c.scenario)]
        theirs = checks[_at(checks, c.scenario)] if checks is not None else pd.DataFrame(columns=["method"])
        constants = theirs[theirs["method"].str.startswith("constant-")]
        untrained = theirs[(theirs["method"] == f"untrained {c.method.name}") & (theirs["train_seed"] == c.train_seed)]
        ok, why = learned(mine, constants, untrained) if len(constants) else (True, "not checked: no constants")
        curve = pd.read_csv(out / "cells" / c.key / "curve.csv") if (out / "cells" / c.key / "curve.csv").is_file() \
            else pd.DataFrame()
        agents.append({**c.scenario.columns, "method": c.method.name, "train_seed": c.train_seed, "learned": ok,
                       "why_not": why, "curve_last_change": plateau(curve) if len(curve) else float("nan")})
    agents = pd.DataFrame(agents, columns=[*KEYS, "method", "train_seed", "learned", "why_not", "curve_last_change"])
    agents["train_seed"] = agents["train_seed"].astype("Int64")
    flags = agents.set_index([*KEYS, "method", "train_seed"])["learned"]
    keys = list(zip(*(rows[k] for k in [*KEYS, "method", "train_seed"])))
    rows["learned"] = pd.array([flags.get(k, pd.NA) if pd.notna(k[-1]) else pd.NA for k in keys], dtype="boolean")
    rows = sort(_first(rows, [*KEYS, "method", "train_seed", "eval_seed"]), "train_seed", "eval_seed")
    rows.to_csv(out / f"{study.name}.csv", index=False)
    for sc in study.scenarios:
        mine = rows[_at(rows, sc)].drop(columns=list(KEYS))
        if len(mine):
            mine.to_csv(out / f"{sc.key}.csv", index=False)
    sort(agents).to_csv(out / "agents.csv", index=False)
    if checks is not None:
        sort(_first(checks, [*KEYS, "method", "train_seed", "eval_seed"]), "train_seed", "eval_seed").to_csv(
            out / "checks.csv", index=False)
    for name, file, keys_ in (("curve", "learning_curves.csv", ("train_seed", "timesteps", "eval_seed")),
                              ("episodes", "training_episodes.csv", ("train_seed", "timesteps")),
                              ("signals", "intersections.csv", ("train_seed", "eval_seed"))):
        frame = _read(out, done, name)
        if frame is not None:
            keys_ = [k for k in keys_ if k in frame]  # a brief run may finish no training episode
            sort(_first(frame, [*KEYS, "method", *keys_]), *keys_).to_csv(out / file, index=False)
    series = _read(out, done, "series")
    if series is not None:
        for sc in study.scenarios:
            mine = series[_at(series, sc) & (series["time_s"] % SERIES_EVERY_S == 0)]
            mine = mine.drop(columns=[k for k in KEYS if k != "traffic"])
            mine = mine.sort_values(["method", "train_seed", "eval_seed", "time_s"],
                                    key=lambda c: c.map(order) if c.name == "method" else c, kind="stable")
            mine.to_csv(out / f"series_{sc.key}.csv.gz", index=False)
    for c in done:
        model, models = out / "cells" / c.key / "model.zip", out / "cells" / c.key / "models"
        target = checkpoint_path(out, c.scenario, c.method.name, c.train_seed) if c.method.trained else None
        if model.is_file():
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(model, target)
        elif models.is_dir():  # one .zip per signal
            shutil.copytree(models, target, dirs_exist_ok=True)
    tasks = [json.loads((out / "cells" / c.key / "cell.json").read_text()) for c in done]
    pd.DataFrame([{"cell": t["key"], "method": t["method"], "train_seed": t["train_seed"], "wall_s": t["wall_s"],
                   "train_s": t["train_s"],
                   "train_steps_per_s": t.get("train_steps_per_s") or _rate(study, t)}
                  for t in tasks]).astype({"train_seed": "Int64"}).to_csv(out / "tasks.csv", index=False)
    missing = [c.key for c in cells if c not in done]
    if np.isnan(wall_s) and (out / "run.json").is_file():  # rewritten from the cells: keep the run's own record
        before = json.loads((out / "run.json").read_text())
        wall_s, where = before.get("wall_s", before.get("wall_s_this_run", wall_s)), before.get("ran_on", where)
        this_run = before.get("wall_s_this_run", wall_s)
    info = run_info(study, wall_s, where, tasks, missing, this_run=this_run)
    (out / "run.json").write_text(json.dumps(info, indent=1) + "\n")
    return rows


def _rate(study: Study, task: dict) -> float | None:  # a cell written before trainers reported their rate
    steps = task.get("scenario", {}).get("train_steps") or study.total_timesteps
    return round(steps / task["train_s"], 1) if task.get("train_s") else None


def _at(frame: pd.DataFrame, sc: Scenario) -> pd.Series:
    cols = sc.columns
    return ((frame["net"].fillna("intersection") == cols["net"]) & (frame["traffic"] == cols["traffic"])
            & np.isclose(frame["demand_scale"].astype(float), cols["demand_scale"]))


def while_cells_ran(tasks: Sequence[dict]) -> dict:
    """The wall time during which at least one cell ran (the union of their spans), over every run of a
    study resumed across sessions, even runs that were stopped; from the cells that record when they finished."""
    spans = sorted((t["finished"] - t["wall_s"], t["finished"]) for t in tasks if t.get("finished") is not None)
    total, end = 0.0, float("-inf")
    for begin, finish in spans:
        total += max(0.0, finish - max(begin, end))
        end = max(end, finish)
    return {"wall_s_while_cells_ran": round(total, 1), "cells_timed": len(spans)}


def run_info(study: Study, wall_s: float, where: str, tasks: Sequence[dict] = (),
             missing: Sequence[str] = (), this_run: float | None = None) -> dict:
    """run.json: the declaration, the preset, the wall time (every run of a resumed study; `this_run`:
    the last one; NaN when rewritten from cells alone: see `wall_s_while_cells_ran`), the cells' CPU hours,
    where it ran, the machine and the versions."""
    packages = ("tsc_kit", "stable-baselines3", "torch", "gymnasium", "eclipse-sumo", "libsumo", "numpy")
    preset = {"name": study.preset or study.name, "total_timesteps": study.total_timesteps,
              "train_seeds": list(study.train_seeds), "n_eval_seeds": len(study.eval_seeds),
              "n_curve_seeds": len(study.curve_seeds), "checkpoint_every": study.checkpoint_every,
              "episode_s": study.scenarios[0].episode_s, "purpose": study.purpose}
    return {"study": declaration(study), "preset": preset, "wall_s": round(wall_s, 1),
            "eval_seeds": list(study.eval_seeds), "curve_seeds": list(study.curve_seeds),
            "wall_s_this_run": round(wall_s if this_run is None else this_run, 1),
            "wall_s_cells": round(sum(t["wall_s"] for t in tasks), 1),
            "cpu_hours": round(sum(t["wall_s"] for t in tasks) / 3600, 2),  # a cell holds one CPU (cpus.one_cpu)
            **while_cells_ran(tasks),
            "ran_on": where, "cells_missing": list(missing),
            "machine": {"python": platform.python_version(), "processor": platform.processor() or platform.machine(),
                        "cpus": os.cpu_count()},
            "versions": {p: version(p) for p in packages}}
