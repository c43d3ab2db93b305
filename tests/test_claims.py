"""tsc_kit.studies.claims: every claim holds on the paper's own tables, and the tests mean what they say."""

import pandas as pd
import pytest

import tsc_kit
from tsc_kit.reporting.paper import paper_stats
from tsc_kit.studies import claims
from tsc_kit.studies.claims import CLAIMS, MBRF, MP, QUEUE, WAIT, check_claims


def stats(values: dict, metric="throughput", std=None) -> pd.DataFrame:
    """A stats table with one metric: method -> mean (std 1 unless given)."""
    cols = pd.MultiIndex.from_tuples([(metric, "mean"), (metric, "std")])
    data = [[v, (std or {}).get(k, 1.0)] for k, v in values.items()]
    return pd.DataFrame(data, index=pd.Index(list(values), name="Method"), columns=cols)


@pytest.mark.parametrize("claim", [c for c in CLAIMS if c.in_paper], ids=lambda c: f"{c.traffic}: {c.text}")
def test_every_claim_holds_on_the_papers_numbers(claim):
    assert claim.test(paper_stats(claim.traffic)) is True


def test_best_and_worst_respect_the_direction_of_each_metric():
    t = stats({MBRF: 664, QUEUE: 654, WAIT: 381})
    assert claims.best("throughput", MBRF)(t) and not claims.best("throughput", QUEUE)(t)
    assert claims.worst("throughput", WAIT)(t)
    q = stats({MBRF: 13.0, QUEUE: 13.6, WAIT: 79.8}, metric="queue_length")
    assert claims.best("queue_length", MBRF)(q) and claims.worst("queue_length", WAIT)(q)
    assert "best other DQN-Queue 13.6" in claims.best("queue_length", MBRF).evidence(q)


def test_rankings_compare_printed_values_and_ties_count_as_best():
    t = stats({MBRF: 13.04, QUEUE: 12.96}, metric="queue_length")  # both print as 13.0
    assert claims.best("queue_length", MBRF)(t) and claims.best("queue_length", QUEUE)(t)
    assert not claims.beats("queue_length", MBRF, QUEUE)(t)


def test_only_the_papers_methods_are_candidates():
    t = stats({MBRF: 664, QUEUE: 654, "DQN-Speed": 700, "SUMO actuated": 710})
    assert claims.best("throughput", MBRF)(t)


def test_beats_less_variable_ratio_and_spread():
    t = stats({MBRF: 10.0, QUEUE: 20.0, MP: 30.0}, metric="co2_g", std={MBRF: 1.0, QUEUE: 2.0, MP: 30.0})
    assert claims.beats("co2_g", MBRF, [QUEUE, MP])(t) and not claims.beats("co2_g", QUEUE, [MBRF, MP])(t)
    assert claims.beats("co2_g", [MBRF, QUEUE], MP)(t)
    assert claims.less_variable("co2_g", MBRF, [QUEUE, MP])(t) and not claims.less_variable("co2_g", QUEUE, MBRF)(t)
    assert claims.ratio_between("co2_g", MBRF, QUEUE, 0.4, 0.6)(t)
    assert not claims.ratio_between("co2_g", MBRF, MP, 0.4, 0.6)(t)
    assert claims.within_spread("co2_g", QUEUE, MP)(t) and not claims.within_spread("co2_g", MBRF, QUEUE)(t)
    evidence = claims.ratio_between("co2_g", MBRF, QUEUE, 0.4, 0.6).evidence(t)
    assert evidence == "CO2 (g): Proposed (MBRF) / DQN-Queue = 0.50"


def rows_of(values: dict[str, list[float]], seeds=(0, 1), eval_seeds=(10, 11)) -> pd.DataFrame:
    """Per-episode rows where every metric of a method takes the given value per training seed."""
    out = []
    for method, per_seed in values.items():
        trained = method.startswith("dqn-")
        for k, seed in enumerate(seeds if trained else [None]):
            for e in eval_seeds:
                value = per_seed[k] if trained else per_seed[0] + e - eval_seeds[0]
                out.append({"method": method, "train_seed": seed, "eval_seed": e,
                            **{m: float(value) for m in tsc_kit.METRICS}})
    rows = pd.DataFrame(out)
    rows["train_seed"] = rows["train_seed"].astype("Int64")
    return rows


def test_check_claims_counts_the_training_seeds_and_marks_what_was_not_run():
    rows = rows_of({"dqn-momentum": [700, 500], "dqn-queue": [600, 600], "max-pressure": [550]})
    mine = [claims.Claim("homogeneous", "MBRF has the highest throughput", "V-A", claims.best("throughput", MBRF)),
            claims.Claim("homogeneous", "MBRF beats DQN-Diff", "x", claims.beats("throughput", MBRF, "DQN-Diff")),
            claims.Claim("heterogeneous", "other traffic", "x", claims.best("throughput", MBRF))]
    table = check_claims({"homogeneous": rows}, mine)
    assert list(table.columns) == ["traffic", "where", "claim", "paper", "here", "seeds", "evidence", "interval"]
    first, missing, other = table.to_dict("records")
    assert first["paper"] is True and first["here"] is True and first["seeds"] == "1/2"  # means 600 vs 600: a tie
    assert missing["here"] is None and missing["evidence"] == "not run: DQN-Diff"
    assert other["here"] is None and other["evidence"] == "not run"


def test_check_claims_on_every_claim_runs_on_partial_results():
    rows = rows_of({"dqn-momentum": [700, 690], "max-pressure": [550], "lqf": [550]})
    table = check_claims({"homogeneous": rows})
    assert len(table) == len(CLAIMS)
    assert table["paper"].dropna().map(lambda v: v is True).all()
    assert set(table["here"].map(repr)) <= {"True", "False", "None"}
    assert table.loc[table.claim == "MBRF has the highest throughput", "here"].iloc[0] is True
    assert table.loc[table.traffic == "heterogeneous", "here"].isna().all()


def test_each_kind_of_test_is_one_class_behind_one_interface():
    made = [claims.best("throughput", MBRF), claims.worst("throughput", WAIT), claims.beats("throughput", MBRF, MP),
            claims.less_variable("co2_g", MBRF, QUEUE), claims.ratio_between("co2_g", MBRF, WAIT, 0.4, 0.6),
            claims.within_spread("co2_g", QUEUE, MP)]
    kinds = [type(t) for t in made]
    assert kinds == [claims.Best, claims.Worst, claims.Beats, claims.LessVariable, claims.Ratio, claims.WithinSpread]
    assert all(isinstance(t, claims.Test) for t in made) and len({t.kind for t in made}) == len(made)
    assert [t.per_seed for t in made] == [True, True, True, False, True, False]  # the spread needs several seeds
    table = paper_stats("homogeneous")
    assert all(isinstance(t(table), bool) and t.evidence(table) for t in made)
    with pytest.raises(AttributeError):  # frozen, as the claims declaring them
        made[0].metrics = ("co2_g",)
