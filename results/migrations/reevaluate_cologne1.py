"""Re-evaluate results/resco's cologne1 rows with every episode's SUMO in a clean process (tsc_kit.sim.worker).

    python results/migrations/reevaluate_cologne1.py [--check ingolstadt1]

The shipped RESCO study ran several episodes per worker process, and libsumo kept state between them: on
cologne1 (only there: every other map repeated exactly in one process, tests/test_repeat.py) the same seed
gave another hour. This re-runs every cologne1 evaluation episode the study made, with the shipped policies
and nothing retrained: the controllers, each shipped checkpoint, the constant actions and the untrained
selves of the "learned" check (an untrained self is the checkpoint's network re-initialised from its
training seed, as stable-baselines3 built it; ``--check ingolstadt1`` shows that this reproduces the shipped
untrained rows of a map that always repeated). It rewrites the cologne1 rows of resco.csv, cologne1.csv and
checks.csv, the learned flags, then summary.csv, README.md and the report from the CSVs, and prints every
changed delay.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd
from stable_baselines3 import DQN

import tsc_kit
from tsc_kit.studies import resco
from tsc_kit.studies.engine import learned
from tsc_kit.studies.report import write_report
from tsc_kit.studies.study import ConstantAction

OUT = Path(__file__).resolve().parents[1] / "resco"
KEYS = ["method", "train_seed", "eval_seed"]
METRICS = list(tsc_kit.METRICS)


def untrained(path: Path, seed: int):
    """The checkpoint's network as stable-baselines3 built it before training (seeded from `seed`)."""
    model = DQN.load(path, device="cpu")
    model.seed = seed
    model._setup_model()  # the same construction, the same seeded initialisation
    return model


def episodes(policy, name: str, seeds, options) -> pd.DataFrame:
    return tsc_kit.evaluate(policy, seeds=list(seeds), name=name, **options).rows


def rerun(net: str, rows: pd.DataFrame, checks: pd.DataFrame) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Every evaluation episode of `net` again: the rows and checks with their metrics replaced."""
    options = tsc_kit.resco_scenario(net)
    new_rows, new_checks = [], []
    for (method, train_seed), df in rows.groupby(["method", "train_seed"], dropna=False, sort=False):
        seeds = df["eval_seed"].astype(int).tolist()
        if pd.isna(train_seed):
            policy = method
        else:
            policy = OUT / "checkpoints" / net / f"{method}_seed{int(train_seed)}.zip"
        got = episodes(policy, method, seeds, options)
        new_rows.append(got.assign(train_seed=train_seed))
        print(f"  {method} {'' if pd.isna(train_seed) else int(train_seed)}: "
              f"{[round(v, 2) for v in df['delay_s']]} -> {[round(v, 2) for v in got['delay_s']]}", flush=True)
    for (method, train_seed), df in checks.groupby(["method", "train_seed"], dropna=False, sort=False):
        seeds = df["eval_seed"].astype(int).tolist()
        if method.startswith("constant-"):
            policy = ConstantAction(int(method.split("-")[1]))
        else:
            trained = method.removeprefix("untrained ")
            policy = untrained(OUT / "checkpoints" / net / f"{trained}_seed{int(train_seed)}.zip", int(train_seed))
        got = episodes(policy, method, seeds, options)
        new_checks.append(got.assign(train_seed=train_seed))
        print(f"  check {method} {'' if pd.isna(train_seed) else int(train_seed)}: "
              f"{[round(v, 2) for v in df['delay_s']]} -> {[round(v, 2) for v in got['delay_s']]}", flush=True)
    return _replace(rows, pd.concat(new_rows)), _replace(checks, pd.concat(new_checks))


def _replace(old: pd.DataFrame, new: pd.DataFrame) -> pd.DataFrame:
    """`old` with its metric columns from `new`, matched on (method, train_seed, eval_seed)."""
    key = lambda df: list(zip(df["method"], df["train_seed"].astype("Int64").astype(str), df["eval_seed"]))  # noqa: E731
    values = dict(zip(key(new), new[METRICS].to_dict("records")))
    out = old.copy()
    for i, k in zip(out.index, key(out)):
        for metric, value in values[k].items():
            out.loc[i, metric] = value
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", help="re-run a map that always repeated and compare (nothing written)")
    args = parser.parse_args()
    net = args.check or "cologne1"
    all_rows = pd.read_csv(OUT / "resco.csv").astype({"train_seed": "Int64"})
    all_checks = pd.read_csv(OUT / "checks.csv").astype({"train_seed": "Int64"})
    at = lambda df: df["net"] == net  # noqa: E731
    print(net)
    rows, checks = rerun(net, all_rows[at(all_rows)], all_checks[at(all_checks)])
    if args.check:
        same = rows[METRICS].equals(all_rows[at(all_rows)][METRICS]) and \
            checks[METRICS].equals(all_checks[at(all_checks)][METRICS])
        print("every row and check identical" if same else "DIFFERENT")
        return 0 if same else 1
    agents = pd.read_csv(OUT / "agents.csv").astype({"train_seed": "Int64"})
    for i, agent in agents[agents["net"] == net].iterrows():
        mine = rows[(rows["method"] == agent["method"]) & (rows["train_seed"] == agent["train_seed"])]
        constants = checks[checks["method"].str.startswith("constant-")]
        self_ = checks[(checks["method"] == f"untrained {agent['method']}")
                       & (checks["train_seed"] == agent["train_seed"])]
        ok, why = learned(mine, constants, self_)
        agents.loc[i, ["learned", "why_not"]] = [ok, why or None]
        rows.loc[mine.index, "learned"] = ok
    all_rows.loc[rows.index, [*METRICS, "learned"]] = rows[[*METRICS, "learned"]]
    all_checks.loc[checks.index, METRICS] = checks[METRICS]
    all_rows.to_csv(OUT / "resco.csv", index=False)
    all_rows[at(all_rows)].drop(columns=["net", "traffic", "demand_scale"]).to_csv(OUT / f"{net}.csv", index=False)
    all_checks.to_csv(OUT / "checks.csv", index=False)
    agents.to_csv(OUT / "agents.csv", index=False)
    resco.write_summary(OUT)
    resco.write_readme(OUT)
    write_report(OUT)
    print("rewrote", net, "rows, checks, agents, summary.csv, README.md, report.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
