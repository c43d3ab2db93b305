# ruff: noqa: B023, E501  (a one-off script, kept as the provenance of the results it converted)
"""One-off: bring the shipped results/paper (made by the grid runner before the study engine) into the
engine's layout as cells, and add the checks behind `learned` (constant actions; each agent's untrained
self, rebuilt from its seed: the same initial weights). No agent is retrained; every row stays as shipped."""
import json
import sys
from pathlib import Path

import pandas as pd

from tsc_kit.evaluate import evaluate
from tsc_kit.models import torch_threads
from tsc_kit.studies.engine import _actions, save_cell
from tsc_kit.studies.experiments import PRESETS
from tsc_kit.studies.study import CONSTANT, ConstantAction
from tsc_kit.train import train_agent

src, out = Path(sys.argv[1]), Path(sys.argv[2])
study = PRESETS["paper"]
run = json.loads((src / "run.json").read_text())
assert run["preset"]["name"] == "paper"
tasks = pd.read_csv(src / "tasks.csv").astype({"train_seed": "Int64"})
curves = pd.read_csv(src / "learning_curves.csv").astype({"train_seed": "Int64"})
episodes = pd.read_csv(src / "training_episodes.csv").astype({"train_seed": "Int64"})
for c in study.cells():
    sc, m, seed = c.scenario, c.method, c.train_seed
    if (out / "cells" / c.key / "cell.json").is_file():
        continue
    result = {"cell": c, "wall_s": float("nan")}
    with torch_threads(1):
        if m == CONSTANT:
            result["checks"] = pd.concat([evaluate(ConstantAction(k), sc.traffic, seeds=study.eval_seeds,
                                                   name=f"constant-{k}", **sc.env_options) for k in range(_actions(sc))])
        else:
            rows = pd.read_csv(src / f"{sc.traffic}.csv").astype({"train_seed": "Int64"})
            series = pd.read_csv(src / f"series_{sc.traffic}.csv.gz").astype({"train_seed": "Int64"})
            pick = lambda df: df[(df["method"] == m.name) & ((df["train_seed"] == seed) if seed is not None else df["train_seed"].isna())]
            result["rows"] = pick(rows).assign(traffic=sc.traffic).drop(columns="train_seed")
            result["series"] = pick(series).drop(columns="train_seed")
            task = tasks[(tasks["traffic"] == sc.traffic) & (tasks["method"] == m.name) &
                         ((tasks["train_seed"] == seed) if seed is not None else tasks["train_seed"].isna())].iloc[0]
            result["wall_s"] = float(task["wall_s"])
            if m.trained:
                result["train_s"] = float(task["train_s"])
                ckpt = src / "checkpoints" / sc.traffic / f"{m.name}_seed{seed}.zip"
                result["model"] = {"model.zip": ckpt.read_bytes()}
                pc = lambda df: df[(df["traffic"] == sc.traffic) & (df["method"] == m.name) & (df["train_seed"] == seed)]
                result["curve"] = pc(curves).drop(columns=["traffic", "train_seed"]).assign(traffic=sc.traffic)
                result["episodes"] = pc(episodes).drop(columns=["traffic", "train_seed"])
                start = train_agent(m.algo, m.reward, sc.traffic, seed, 1, curve_seeds=(), validation_seeds=(),
                                    progress_bar=False,
                                    env_options=sc.env_options)
                start.model.policy.load_state_dict(start.untrained_weights)
                result["checks"] = evaluate(start.model, sc.traffic, seeds=study.eval_seeds, name=f"untrained {m.name}",
                                            **sc.env_options)
    save_cell(result, out)
    print(c.key, flush=True)
