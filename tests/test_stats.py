"""tsc_kit.reporting.stats: intervals over training seeds and demands, and that they cover at the kit's sizes."""

import numpy as np
import pandas as pd
import pytest

from tsc_kit.reporting.stats import (
    _random_effects,
    difference_interval,
    mean_interval,
    two_stage_bootstrap,
)

DEMANDS = 10
MIXES = {  # standard deviations of the simulated effects
    "seed-dominated": {"seed": 1.0, "demand": 0.3, "interaction": 0.2, "noise": 0.3},
    "demand-dominated": {"seed": 0.2, "demand": 1.0, "interaction": 1.0, "noise": 0.3},
}


def simulate(rng: np.random.Generator, seeds: tuple[int, ...], mix: dict, mus: tuple[float, ...]) -> list:
    """One seeds x demands table per method (0 seeds: a controller, one row, no seed effect).

    y[s, d] = mu + seed effect (per method and seed) + demand effect (shared by every method and
    seed) + method-by-demand interaction + noise.
    """
    demand = rng.normal(0, mix["demand"], DEMANDS)
    tables = []
    for n, mu in zip(seeds, mus):
        seed_effect = rng.normal(0, mix["seed"], (n, 1)) if n else 0.0
        interaction = rng.normal(0, mix["interaction"], DEMANDS)
        tables.append(mu + seed_effect + demand + interaction + rng.normal(0, mix["noise"], (max(n, 1), DEMANDS)))
    return tables


def to_rows(method: str, table: np.ndarray, trained: bool = True, eval_seeds=None) -> pd.DataFrame:
    """The kit's rows of a seeds x demands table (train_seed <NA> if not trained)."""
    eval_seeds = range(table.shape[1]) if eval_seeds is None else eval_seeds
    rows = [(method, s if trained else pd.NA, e, value)
            for s, line in enumerate(table) for e, value in zip(eval_seeds, line)]
    rows = pd.DataFrame(rows, columns=["method", "train_seed", "eval_seed", "waiting_time_s"])
    return rows.astype({"train_seed": "Int64"})


CASES = {  # name -> training seeds per method (a mean if one method, else a - b)
    "5 vs 5 seeds": (5, 5),
    "3 vs 3 seeds": (3, 3),
    "5 seeds vs controller": (5, 0),
    "mean, 5 seeds": (5,),
}


INNER_LOOP = {("3 vs 3 seeds", "seed-dominated"), ("5 seeds vs controller", "demand-dominated")}  # the rest: CI


@pytest.mark.parametrize("case, mix", [(c, m) if (c, m) in INNER_LOOP else pytest.param(c, m, marks=pytest.mark.slow)
                                       for c in CASES for m in MIXES])
def test_coverage(case, mix):
    """The 95 % interval holds the true difference (or mean) 92-98.5 % of the time."""
    seeds = CASES[case]
    mus = (1.0, 0.0)[: len(seeds)]
    signs = [1.0, -1.0][: len(seeds)]
    true = mus[0] - mus[1] if len(seeds) == 2 else mus[0]
    rng = np.random.default_rng(12345)
    replications, hits = 1000, 0
    for _ in range(replications):
        _, low, high = _random_effects(simulate(rng, seeds, MIXES[mix], mus), signs)
        hits += low <= true <= high
    coverage = hits / replications
    print(f"{case}, {mix}: coverage {coverage:.3f}")
    assert 0.92 <= coverage <= 0.985


def test_demands_only_bootstrap_under_covers():
    """The old interval, a bootstrap over the demands of the per-demand differences, misses the seeds."""
    rng = np.random.default_rng(7)
    replications, hits = 500, 0
    for _ in range(replications):
        a, b = simulate(rng, (5, 5), MIXES["seed-dominated"], (1.0, 0.0))
        per_demand = a.mean(axis=0) - b.mean(axis=0)
        draws = rng.integers(DEMANDS, size=(2000, DEMANDS))
        low, high = np.percentile(per_demand[draws].mean(axis=1), [2.5, 97.5])
        hits += low <= 1.0 <= high
    print(f"demands-only bootstrap, 5 vs 5 seeds, seed-dominated: coverage {hits / replications:.3f}")
    assert hits / replications < 0.9


def test_public_functions_use_the_tables():
    """difference_interval and mean_interval on rows give the simulated tables' interval."""
    a, b = simulate(np.random.default_rng(1), (5, 0), MIXES["seed-dominated"], (1.0, 0.0))
    rows = pd.concat([to_rows("dqn", a), to_rows("max-pressure", b, trained=False)])
    result = difference_interval(rows, "dqn", "max-pressure", "waiting_time_s")
    assert (result["difference"], result["low"], result["high"]) == pytest.approx(_random_effects([a, b], [1, -1]))
    assert (result["seeds_a"], result["seeds_b"], result["demands"]) == (5, 0, DEMANDS)
    mean = mean_interval(rows, "dqn", "waiting_time_s")
    assert (mean["mean"], mean["low"], mean["high"]) == pytest.approx(_random_effects([a], [1]))
    assert (mean["seeds"], mean["demands"]) == (5, DEMANDS)


def test_hand_computed():
    """2 seeds x 2 demands [[1, 3], [3, 5]]: seed means 2, 4 and demand means 2, 4, each var 2 / 2 = 1,
    SE = sqrt(2), df = (1 + 1)^2 / (1/1 + 1/1) = 2, t(0.975, df=2) = 0.95 / sqrt(2 * 0.975 * 0.025)."""
    rows = to_rows("dqn", np.array([[1.0, 3.0], [3.0, 5.0]]))
    half = 0.95 / np.sqrt(2 * 0.975 * 0.025) * np.sqrt(2)  # 6.085
    result = mean_interval(rows, "dqn", "waiting_time_s")
    assert result == pytest.approx({"mean": 3.0, "low": 3 - half, "high": 3 + half, "seeds": 2, "demands": 2})
    # minus a controller at 1 on both demands: per-demand differences 1, 3; same components
    rows = pd.concat([rows, to_rows("fixed-time", np.array([[1.0, 1.0]]), trained=False)])
    result = difference_interval(rows, "dqn", "fixed-time", "waiting_time_s")
    assert result == pytest.approx({"difference": 2.0, "low": 2 - half, "high": 2 + half, "seeds_a": 2,
                                    "seeds_b": 0, "demands": 2, "separated": False})


def test_errors():
    rows = pd.concat([to_rows("dqn", np.ones((3, 4))),
                      to_rows("lqf", np.ones((1, 4)), trained=False, eval_seeds=range(10, 14))])
    with pytest.raises(ValueError, match=r"'ppo'.*methods present: \['dqn', 'lqf'\]"):
        mean_interval(rows, "ppo", "waiting_time_s")
    with pytest.raises(ValueError, match="'ppo'"):
        difference_interval(rows, "dqn", "ppo", "waiting_time_s")
    with pytest.raises(ValueError, match="'dqn' and 'lqf' share no evaluation demand"):
        difference_interval(rows, "dqn", "lqf", "waiting_time_s")


def test_identical_values_give_a_zero_width_interval():
    rows = pd.concat([to_rows("dqn", np.full((3, 10), 0.1)), to_rows("lqf", np.full((1, 10), 0.1), trained=False)])
    assert mean_interval(rows, "dqn", "waiting_time_s") == pytest.approx(
        {"mean": 0.1, "low": 0.1, "high": 0.1, "seeds": 3, "demands": 10})
    result = difference_interval(rows, "dqn", "lqf", "waiting_time_s")
    assert (result["difference"], result["low"], result["high"], result["separated"]) == (0.0, 0.0, 0.0, False)
    rows = pd.concat([to_rows("dqn", np.full((3, 10), 2.0)), to_rows("lqf", np.full((1, 10), 1.0), trained=False)])
    result = difference_interval(rows, "dqn", "lqf", "waiting_time_s")
    assert (result["low"], result["high"], result["separated"]) == (1.0, 1.0, True)


def test_two_stage_bootstrap():
    a, b = simulate(np.random.default_rng(2), (5, 3), MIXES["seed-dominated"], (1.0, 0.0))
    rows = pd.concat([to_rows("dqn", a), to_rows("ppo", b)])
    low, high = two_stage_bootstrap(rows, "dqn", "ppo", "waiting_time_s", seed=3)
    assert (low, high) == two_stage_bootstrap(rows, "dqn", "ppo", "waiting_time_s", seed=3)
    assert (low, high) != two_stage_bootstrap(rows, "dqn", "ppo", "waiting_time_s", seed=4)
    assert low < a.mean() - b.mean() < high


def test_clear_difference_is_separated_by_both():
    a, b = simulate(np.random.default_rng(3), (5, 0), MIXES["seed-dominated"], (20.0, 0.0))
    rows = pd.concat([to_rows("dqn", a), to_rows("max-pressure", b, trained=False)])
    assert difference_interval(rows, "dqn", "max-pressure", "waiting_time_s")["separated"]
    assert difference_interval(rows, "max-pressure", "dqn", "waiting_time_s")["separated"]
    assert two_stage_bootstrap(rows, "dqn", "max-pressure", "waiting_time_s")[0] > 0


def test_rows_with_other_controllers_and_partial_overlap():
    """Other methods' rows (controllers' <NA> train_seed) are ignored; only the shared demands count."""
    rng = np.random.default_rng(4)
    rows = pd.concat([to_rows("dqn", rng.normal(size=(3, 10))),
                      to_rows("lqf", rng.normal(size=(1, 10)), trained=False, eval_seeds=range(5, 15)),
                      to_rows("fixed-time", rng.normal(size=(1, 10)), trained=False)])
    result = difference_interval(rows, "dqn", "lqf", "waiting_time_s")
    assert (result["seeds_a"], result["seeds_b"], result["demands"]) == (3, 0, 5)
    assert np.isfinite([result["low"], result["high"]]).all()
    assert mean_interval(rows, "lqf", "waiting_time_s")["seeds"] == 0
    assert all(np.isfinite(two_stage_bootstrap(rows, "lqf", "fixed-time", "waiting_time_s")))
