"""The shipped reproduction (results/paper, or $TSC_KIT_RESULTS) is what the kit makes again, exactly.

Regression checks that used to sit in lessons 03-05: the shipped checkpoints re-evaluate to the
shipped CSVs row for row, their CO2 per vehicle class adds up to the shipped ``co2_g``, and the
shipped ``tables.md`` is the tables made from the CSVs. Seeds, preset and files come from
``run.json`` through :mod:`tsc_kit.studies.shipped`.
"""

import numpy as np
import pandas as pd
import pytest

import tsc_kit
from tsc_kit.reporting import emissions
from tsc_kit.reporting.paper import paper_table
from tsc_kit.reporting.tables import markdown_table, seed_table, summary_table
from tsc_kit.studies import shipped
from tsc_kit.studies.experiments import GRID_CONTROLLERS, TRAFFICS, grid_methods

SHIPPED_COLUMNS = pd.read_csv(shipped.results_dir() / "homogeneous.csv", nrows=0).columns
METRICS = [m for m in tsc_kit.METRICS if m in SHIPPED_COLUMNS]  # the metrics the shipped run recorded
KEY = ["method", "train_seed", "eval_seed"]


@pytest.fixture(scope="module")
def run():
    return shipped.run_info()


@pytest.fixture(scope="module")
def episode(run):
    return {"episode_s": run["preset"]["episode_s"]}


def shipped_rows(traffic, method, train_seed, eval_seeds):
    """The shipped rows of one method (and training seed), one per evaluation seed, in seed order."""
    rows = shipped.load_rows(traffic, learned_only=False)  # every agent re-evaluates, learned or not
    trained = rows["train_seed"].isna() if train_seed is None else rows["train_seed"] == train_seed
    mine = rows[(rows["method"] == method) & trained & rows["eval_seed"].isin(eval_seeds)]
    mine = mine.sort_values("eval_seed").reset_index(drop=True)
    assert list(mine["eval_seed"]) == sorted(eval_seeds), f"the shipped {traffic}.csv lacks episodes of {method}"
    return mine


@pytest.mark.parametrize("episodes", ["last", pytest.param("all", marks=pytest.mark.slow)])
def test_a_shipped_checkpoint_re_evaluates_to_its_shipped_rows(run, episode, episodes):
    """Lesson 03, section 3: evaluation is deterministic and the checkpoint is the model evaluated
    (the inner loop: the last evaluation demand, which no other fast test replays; CI: all of them)."""
    seeds, train_seed = run["eval_seeds"], run["preset"]["train_seeds"][0]
    seeds = seeds[-1:] if episodes == "last" else seeds
    path = shipped.checkpoint("homogeneous", "momentum", train_seed)
    again = tsc_kit.evaluate(path, "homogeneous", seeds=seeds, name="dqn-momentum", **episode).rows
    committed = shipped_rows("homogeneous", "dqn-momentum", train_seed, seeds)
    assert list(again["eval_seed"]) == list(committed["eval_seed"])
    pd.testing.assert_frame_equal(again[METRICS], committed[METRICS], check_dtype=False, check_exact=True)


def sampled_runs(traffic):
    """The inner loop's sample of the grid: half the controllers per mix, so that every controller is
    replayed once over the two mixes. The inner loop replays agents elsewhere: a homogeneous one here
    on the last demand (above), on the first in test_experiments, a heterogeneous one below."""
    k = TRAFFICS.index(traffic)
    return [(c, None) for c in GRID_CONTROLLERS[k::len(TRAFFICS)]]


@pytest.mark.parametrize("runs", ["controllers", pytest.param("all", marks=pytest.mark.slow)])
@pytest.mark.parametrize("traffic", TRAFFICS)
def test_every_method_of_the_grid_re_evaluates_to_the_shipped_csv(run, episode, traffic, runs):
    """Lesson 03, section 4, on the whole grid: every DQN run (every reward and training seed) and
    every controller gives the shipped CSV's row of the first evaluation seed, exactly. The inner
    loop replays the controllers (:func:`sampled_runs`); CI the whole grid."""
    seeds = run["eval_seeds"][:1]
    train_seeds = run["preset"]["train_seeds"]
    every = [(m, s) for m in grid_methods(traffic) for s in (train_seeds if m.startswith("dqn-") else [None])]
    runs = every if runs == "all" else sampled_runs(traffic)
    assert any(s is not None for _, s in every) and ("max-pressure", None) in every
    assert runs and set(runs) <= set(every)
    mine, theirs = [], []
    for method, train_seed in runs:
        policy = method if train_seed is None else shipped.checkpoint(traffic, method.removeprefix("dqn-"), train_seed)
        mine.append(tsc_kit.evaluate(policy, traffic, seeds=seeds, name=method, **episode).rows
                    .assign(train_seed=train_seed))
        theirs.append(shipped_rows(traffic, method, train_seed, seeds))
    mine = pd.concat(mine, ignore_index=True).astype({"train_seed": "Int64"}).set_index(KEY)[METRICS]
    theirs = pd.concat(theirs, ignore_index=True).set_index(KEY)[METRICS]
    assert len(mine) == len(runs) * len(seeds)
    pd.testing.assert_frame_equal(mine, theirs, check_dtype=False, check_exact=True)


def test_the_sample_replays_every_controller_once_over_the_two_mixes():
    sample = [m for traffic in TRAFFICS for m, _ in sampled_runs(traffic)]
    assert sorted(sample) == sorted(GRID_CONTROLLERS)


def test_the_co2_per_vehicle_class_adds_up_to_the_shipped_co2(run, episode):
    """Lesson 04, section 4: the per-vehicle recorder sees the episode the shipped CSV holds."""
    seed, train_seed = run["eval_seeds"][0], run["preset"]["train_seeds"][0]
    committed = shipped_rows("heterogeneous", "dqn-momentum", train_seed, [seed]).iloc[0]
    path = shipped.checkpoint("heterogeneous", "momentum", train_seed)
    metrics, vehicles = emissions.record_vehicles(path, "heterogeneous", seed, **episode)
    assert all(metrics[m] == committed[m] for m in METRICS), {m: (metrics[m], committed[m]) for m in METRICS}
    assert np.isclose(vehicles["co2_g"].sum(), committed["co2_g"], rtol=1e-9, atol=0)


@pytest.mark.parametrize("traffic", TRAFFICS)
def test_the_shipped_tables_are_made_from_the_shipped_csvs(traffic):
    """Lesson 05, section 2: tables.md holds the tables made from the CSVs, and the paper's beside them."""
    written = (shipped.results_dir() / "tables.md").read_text()
    rows = shipped.load_rows(traffic)
    for table in (seed_table(rows), summary_table(rows), paper_table(traffic)):
        assert markdown_table(table) in written, f"{traffic}: tables.md differs from\n{markdown_table(table)}"


def test_the_shipped_intervals_are_made_from_the_shipped_csvs(tmp_path):
    """results/paper/intervals.md: Tables I and II with 95 % intervals, regenerated from the CSVs."""
    import shutil

    from tsc_kit.studies.experiments import write_intervals

    for traffic in TRAFFICS:
        shutil.copy(shipped.results_dir() / f"{traffic}.csv", tmp_path)
    assert write_intervals(tmp_path).read_text() == (shipped.results_dir() / "intervals.md").read_text()
