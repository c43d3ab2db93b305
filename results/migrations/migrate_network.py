# ruff: noqa: B023, E501  (a one-off script, kept as the provenance of the results it converted)
"""One-off: bring a shipped network study (3 training seeds, 5 demands, made before the study engine) into
the engine's layout as cells, with the checks behind `learned` (constant actions shared by every signal;
each agent's untrained self, rebuilt from its seed). No agent is retrained; every row stays as shipped.
The shipped study kept no checkpoints, so its cells have none."""
import json
import sys
from pathlib import Path

import pandas as pd

from tsc_kit.evaluate import evaluate
from tsc_kit.models import torch_threads
from tsc_kit.studies.engine import _actions, save_cell
from tsc_kit.studies.network_study import network_study
from tsc_kit.studies.study import CONSTANT, ConstantAction
from tsc_kit.train import train_agent

src, out = Path(sys.argv[1]), Path(sys.argv[2])
given = json.loads((src / "study.json").read_text())
study = network_study(given["net"], given["total_timesteps"], given["train_seeds"], len(given["eval_seeds"]))
assert list(study.eval_seeds) == given["eval_seeds"]
rows = pd.read_csv(src / "network.csv").astype({"train_seed": "Int64"})
signals = pd.read_csv(src / "intersections.csv").astype({"train_seed": "Int64"})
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
            pick = lambda df: df[(df["method"] == m.name) & (df["traffic"] == sc.traffic) &
                                 ((df["train_seed"] == seed) if seed is not None else df["train_seed"].isna())]
            result["rows"] = pick(rows).drop(columns="train_seed")
            result["signals"] = pick(signals).drop(columns="train_seed")
            assert len(result["rows"]) == len(study.eval_seeds), c.key
            if m.trained:
                start = train_agent(m.algo, m.reward, sc.traffic, seed, 1, curve_seeds=(), validation_seeds=(),
                                    progress_bar=False,
                                    env_options={"episode_s": sc.episode_s, "net": sc.net})
                start.model.policy.load_state_dict(start.untrained_weights)
                result["checks"] = evaluate(start.model, sc.traffic, seeds=study.eval_seeds, name=f"untrained {m.name}",
                                            **sc.env_options)
    save_cell(result, out)
    print(c.key, flush=True)
(out / "run.json").write_text(json.dumps({"wall_s": float("nan"), "ran_on": "2 local process(es)"}))
