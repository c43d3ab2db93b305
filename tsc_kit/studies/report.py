"""The report of a study, written from its CSVs only: tables, "k of n learned", paired comparisons, verdicts.

Every sentence that says a method wins, a claim holds or a difference is separated is produced here
from the tables, never typed by hand: :func:`write_report` turns a study's folder
(:mod:`tsc_kit.studies.study`) into ``report.md``, ``pairs.csv`` and, for studies that check the paper,
``claims.csv``; ``tests/test_report.py`` regenerates the shipped reports and compares them.

The rules, in one place:

* only the agents that learned (:func:`tsc_kit.studies.engine.learned`) enter a table or a comparison, and
  every table says how many of how many that is;
* intervals include the variation between training seeds and between demands
  (:func:`tsc_kit.reporting.stats.difference_interval`); "separated" means that interval excludes 0;
* under a backlog, totals and per-trip figures favour a policy that keeps vehicles out of the
  network: when either method left vehicles waiting to enter (:data:`BACKLOG_VEHICLES`), a winner on
  CO2 or throughput (``backlog_blind`` in :mod:`tsc_kit.sim.metrics`) is declared only if it also left
  fewer outside, and the backlog is printed beside it.
"""

from __future__ import annotations

import json
from pathlib import Path

import matplotlib
import numpy as np
import pandas as pd

from ..reporting import stats
from ..reporting.plots import plot_learning_curves
from ..reporting.tables import TABLE_METRICS, markdown_table
from ..sim.metrics import METRIC_INFO, info, with_derived
from .claims import check_claims
from .study import KEYS, Study, from_declaration, learned_counts

BACKLOG_VEHICLES = 1.0  # a mean backlog at or above this many vehicles makes totals unlike
COLUMNS = (*(m.name for m in TABLE_METRICS), "co2_per_trip_g", "backlog")  # the columns of a scenario table


def usable(rows: pd.DataFrame) -> pd.DataFrame:
    """The rows a table may use: controllers, and the agents that learned."""
    return rows[rows["learned"].fillna(True).astype(bool)] if "learned" in rows else rows


FIXED_PROGRAMS = ("static", "fixed-time")  # a scenario's own fixed program: the net's, else the kit's Webster plan


def judged_on(rows: pd.DataFrame) -> str:
    """The metric an agent is judged on against the controllers: delay, else (older studies) waiting time."""
    return "delay_s" if "delay_s" in rows and rows["delay_s"].notna().any() else "waiting_time_s"


def beats(rows: pd.DataFrame, method: str, controller: str, metric: str) -> pd.Series:
    """Per agent (training seed) of `method` in one scenario's rows: is its mean `metric` better than
    `controller`'s on the same demands?"""
    theirs = rows[rows["method"] == controller].set_index("eval_seed")[metric]
    larger = METRIC_INFO[metric].larger_better
    better = lambda d: (d.mean() > theirs.loc[d.index].mean()) == larger  # noqa: E731
    return pd.Series({seed: better(d.set_index("eval_seed")[metric])
                      for seed, d in rows[rows["method"] == method].groupby("train_seed")}, dtype=bool)


def controllers_of(rows: pd.DataFrame) -> tuple[str | None, str | None]:
    """One scenario's own fixed program and its best controller (on :func:`judged_on`), or None."""
    metric = judged_on(rows)
    controls = rows[rows["train_seed"].isna()]
    if not len(controls):
        return None, None
    means = controls.groupby("method")[metric].mean()
    best = means.idxmax() if METRIC_INFO[metric].larger_better else means.idxmin()
    return next((p for p in FIXED_PROGRAMS if p in means.index), None), best


def scenario_name(net: str, traffic: str, level: float) -> str:
    where = "" if net == "intersection" else f"{net}, "
    return f"{where}{traffic}" + ("" if level == 1.0 else f", demand x{level:g}")


def load(out: str | Path) -> tuple[Study, pd.DataFrame, pd.DataFrame]:
    """A study folder's declaration, rows (with ``co2_per_trip_g``) and agents."""
    out = Path(out)
    study = from_declaration(json.loads((out / "run.json").read_text())["study"])
    rows = pd.read_csv(out / f"{study.name}.csv", dtype={"net": str})
    rows = with_derived(rows.astype({"train_seed": "Int64", "learned": "boolean"}))
    agents = pd.read_csv(out / "agents.csv", dtype={"net": str}).astype({"train_seed": "Int64"})
    return study, rows, agents


# ----------------------------------------------------------------------------- tables
def scenario_table(study: Study, rows: pd.DataFrame, agents: pd.DataFrame) -> pd.DataFrame:
    """One scenario: a row per method, "mean [95 % interval]" per metric over the learned agents'
    seeds and the demands (controllers: the demands), with "k of n" agents learned. The interval of a
    metric that is never negative (a backlog, a delay) is clipped at 0, as the curves' bands are."""
    counts = learned_counts(agents).set_index("method")
    table = {}
    for name in dict.fromkeys(rows["method"]):
        mine = usable(rows[rows["method"] == name])
        n = counts.loc[name] if name in counts.index else None
        cells = {"agents learned": "-" if n is None else f"{int(n['learned'])} of {int(n['agents'])}"}
        for column in (m for m in COLUMNS if m in rows):
            about = METRIC_INFO[column]
            if mine[column].isna().all():  # no agent learned, or no trip completed
                cells[about.label] = "-"
                continue
            ci = stats.mean_interval(mine, name, column)
            d = about.decimals
            low = max(ci["low"], 0.0) if (mine[column].dropna() >= 0).all() else ci["low"]  # a backlog is never < 0
            cells[about.label] = f"{ci['mean']:.{d}f} [{low:.{d}f}, {ci['high']:.{d}f}]"
        table[study.label(name)] = cells
    frame = pd.DataFrame.from_dict(table, orient="index")
    frame.index.name = "Method"
    return frame


# ----------------------------------------------------------------------------- comparisons
def compare(rows: pd.DataFrame, a: str, b: str, metric: str) -> dict:
    """One paired comparison a - b on `metric` in one scenario, over learned agents, with the backlogs."""
    every, rows = rows, usable(rows)
    out = {"a": a, "b": b, "metric": metric, "agents_a": _agents(every, a), "agents_b": _agents(every, b),
           "difference": np.nan, "low": np.nan, "high": np.nan,
           "separated": False, "bootstrap_low": np.nan, "bootstrap_high": np.nan,
           "seeds_a": rows.loc[rows["method"] == a, "train_seed"].nunique(),
           "seeds_b": rows.loc[rows["method"] == b, "train_seed"].nunique(),
           "backlog_a": rows.loc[rows["method"] == a, "backlog"].mean(),
           "backlog_b": rows.loc[rows["method"] == b, "backlog"].mean()}
    present = set(rows.dropna(subset=[metric])["method"]) if metric in rows else set()
    if a in present and b in present:
        ci = stats.difference_interval(rows, a, b, metric)
        low, high = stats.two_stage_bootstrap(rows, a, b, metric)
        out.update(difference=ci["difference"], low=ci["low"], high=ci["high"], separated=bool(ci["separated"]),
                   bootstrap_low=low, bootstrap_high=high)
    return out


def _agents(rows: pd.DataFrame, name: str) -> int:
    """How many agents (training seeds) a method has; 0 for a controller."""
    return int(rows.loc[rows["method"] == name, "train_seed"].nunique())


def verdict(p: dict, label=str) -> str:
    """The sentence of one comparison, from its numbers (the only place such sentences are made)."""
    a, b, about = label(p["a"]), label(p["b"]), info(p["metric"])
    what, unit = about.label, about.unit
    if np.isnan(p["difference"]):
        gone = [x for x, n, k in ((a, p["seeds_a"], p["agents_a"]), (b, p["seeds_b"], p["agents_b"])) if k and not n]
        why = f"no agent of {' or '.join(gone)} learned" if gone else f"no {what} to compare"
        return f"{a} vs {b}, {what}: not compared ({why})."
    d = about.decimals + 1
    numbers = f"{p['difference']:+.{d}f}{' ' + unit if unit else ''} [{p['low']:+.{d}f}, {p['high']:+.{d}f}]"
    if not p["separated"]:
        return f"{a} and {b} cannot be told apart on {what}: {a} - {b} = {numbers}."
    better = (p["difference"] > 0) == about.larger_better
    winner, loser = (a, b) if better else (b, a)
    kept_out = {a: p["backlog_a"], b: p["backlog_b"]}
    word = "higher" if about.larger_better else "lower"
    if about.backlog_blind and max(kept_out.values()) >= BACKLOG_VEHICLES:
        if kept_out[winner] > kept_out[loser]:  # the backlog may be what makes it look better
            return (f"{a} - {b} on {what} = {numbers}, but {winner} left more vehicles outside ({a} "
                    f"{p['backlog_a']:.1f}, {b} {p['backlog_b']:.1f} never entered): no like-for-like "
                    "comparison, no winner.")
        return (f"{winner} has {word} {what} than {loser}, separated, and left fewer vehicles outside ({a} "
                f"{p['backlog_a']:.1f}, {b} {p['backlog_b']:.1f} never entered): {a} - {b} = {numbers}.")
    return f"{winner} has {word} {what} than {loser}, separated: {a} - {b} = {numbers}."


def pairs_table(study: Study, rows: pd.DataFrame) -> pd.DataFrame:
    """Every declared pair x metric in every scenario, with its verdict (a pair one of whose methods
    does not run in a scenario, or a metric the rows lack, is left out)."""
    out = []
    for (net, traffic, level), group in rows.groupby(list(KEYS), sort=False):
        for a, b in study.pairs:
            if not {a, b} <= set(group["method"]):
                continue
            for metric in (m for m in study.pair_metrics if m in group):
                p = compare(group, a, b, metric)
                out.append({"net": net, "traffic": traffic, "demand_scale": level, **p,
                            "verdict": verdict(p, study.label)})
    return pd.DataFrame(out)


def claims_table(study: Study, rows: pd.DataFrame) -> pd.DataFrame:
    """The paper's claims (:mod:`tsc_kit.studies.claims`) in every demand level of the kit's intersection,
    on the agents that learned."""
    parts = []
    mine = usable(rows[rows["net"] == "intersection"])
    for level, group in mine.groupby("demand_scale", sort=True):
        by_traffic = {t: g.drop(columns=[*KEYS]) for t, g in group.groupby("traffic")}
        parts.append(check_claims(by_traffic, labels=dict(study.labels)).assign(demand_scale=level))
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()


# ----------------------------------------------------------------------------- the report
def report_lines(out: str | Path) -> list[str]:
    """``report.md`` of a study folder, as lines (also writes ``pairs.csv`` and ``claims.csv``)."""
    out = Path(out)
    study, rows, agents = load(out)
    run = json.loads((out / "run.json").read_text())
    trained = [m for m in study.methods if m.trained]
    options = dict(study.train_options)
    lines = [f"# Study `{study.name}`", "", study.purpose + ("." if study.purpose and not study.purpose.endswith(".")
                                                            else ""), "",
             f"Written by `tsc_kit.studies.report.write_report` from `{study.name}.csv` and `agents.csv`: every number "
             "and verdict below comes from those files. Intervals are 95 % and include the variation between "
             "training seeds and between evaluation demands (`tsc_kit.reporting.stats`); only agents that learned "
             "enter a table.", ""]
    if trained:
        lines += [f"Agents: {study.total_timesteps:,} training steps each, training seeds {list(study.train_seeds)}"
                  + (f", training options {options}" if options else "") + f"; {len(study.eval_seeds)} held-out "
                  f"evaluation demands per policy; episodes of {study.scenarios[0].episode_s} s.", ""]
    if run.get("cells_missing"):
        lines += [f"**Incomplete**: {len(run['cells_missing'])} cells have not run yet.", ""]
    if trained and len(agents):
        counts = learned_counts(agents)
        total = int(counts["learned"].sum()), int(counts["agents"].sum())
        lines += ["## Did the agents learn?", "",
                  f"{total[0]} of {total[1]} agents learned. An agent did not learn when its greedy episodes equal, "
                  "demand by demand, those of a constant action or of its own untrained start "
                  "(`tsc_kit.studies.engine.learned`); `agents.csv` says which and why. Curve change: the median over "
                  "the seeds of the last change of the learning curve's delay (near 0: it had flattened).", "",
                  "The learning curves of the agents that learned: `figures/learning_curves_<scenario>.png`.", "",
                  "Learning is not enough: the last two columns say how many agents beat the scenario's own fixed "
                  "program (the net's, else the kit's Webster plan) and its best controller, on the same held-out "
                  "demands (the mean delay; waiting time where a study has no delay), every agent counted.", "",
                  "| scenario | method | learned | not learned: why | curve change | beat the fixed program | "
                  "beat the best controller |", "|---|---|---|---|---|---|---|"]
        lost, beaten = {}, {}
        for (net, traffic, level, name), group in agents.groupby([*KEYS, "method"], sort=False):
            whys = group.loc[~group["learned"], "why_not"].value_counts()
            why = ", ".join(f"{n} {w}" for w, n in whys.items()) or "-"
            change = group["curve_last_change"].median()
            here = rows[(rows["net"] == net) & (rows["traffic"] == traffic) & np.isclose(rows["demand_scale"], level)]
            where, (own, best), metric = scenario_name(net, traffic, level), controllers_of(here), judged_on(here)
            k_of = lambda c, here=here, name=name, metric=metric, group=group: "-" if c is None else (  # noqa: E731
                f"{int(beats(here, name, c, metric).sum())} of {len(group)} ({study.label(c)})")
            lines.append(f"| {where} | {study.label(name)} | {int(group['learned'].sum())} of {len(group)} | {why} | "
                         f"{'-' if np.isnan(change) else f'{change:+.0%}'} | {k_of(own)} | {k_of(best)} |")
            for c in dict.fromkeys(here.loc[here["train_seed"].isna(), "method"]):
                won, n = beaten.setdefault(where, {}).get(c, (0, 0))
                beaten[where][c] = (won + int(beats(here, name, c, metric).sum()), n + len(group))
            if own is not None:
                learned = group.loc[group["learned"], "train_seed"]
                losers = int((~beats(here, name, own, metric).reindex(learned, fill_value=False)).sum())
                if losers:
                    lost.setdefault(f"{where}, against {study.label(own)}", []).append(
                        f"{study.label(name)} {losers} of {len(group)}")
        lines.append("")
        if beaten:
            lines += ["Trained agents (every method) that beat each controller, on the same demands:", ""]
            lines += [f"- {where}: " + "; ".join(f"{study.label(c)} {k} of {n}" for c, (k, n) in counts.items())
                      for where, counts in beaten.items()]
            lines.append("")
        if lost:
            lines += ["Agents that learned but lose to the scenario's own fixed program:", ""]
            lines += [f"- {where}: " + ", ".join(names) for where, names in lost.items()]
            lines.append("")
    for (net, traffic, level), group in rows.groupby(list(KEYS), sort=False):
        lines += [f"## {scenario_name(net, traffic, level)}", "",
                  markdown_table(scenario_table(study, group, agents[(agents["net"] == net)
                                                                     & (agents["traffic"] == traffic)
                                                                     & np.isclose(agents["demand_scale"], level)])),
                  ""]
    pairs = pairs_table(study, rows) if study.pairs else pd.DataFrame()
    if len(pairs):  # (a study that has not run both methods of any pair yet has none)
        pairs.to_csv(out / "pairs.csv", index=False)
        lines += ["## Paired comparisons", "",
                  "a - b on the same evaluation demands, 95 % interval over training seeds and demands; "
                  f"separated when it excludes 0. Under a backlog (a mean of {BACKLOG_VEHICLES:g} vehicle or more "
                  "never entered) a winner on CO2 or throughput is declared only if it also left fewer vehicles "
                  "outside.", ""]
        for (net, traffic, level), group in pairs.groupby(list(KEYS), sort=False):
            lines += [f"**{scenario_name(net, traffic, level)}**", ""]
            lines += [f"- {v}" for v in group["verdict"]]
            lines.append("")
    if study.claims:
        claims = claims_table(study, rows)
        claims.to_csv(out / "claims.csv", index=False)
        mark = {True: "holds", False: "does not hold", None: "-"}
        lines += ["## The paper's claims", "", "On the agents that learned; `seeds`: for how many training seeds it "
                  "holds.", "", "| demand | traffic | claim | paper | here | seeds |", "|---|---|---|---|---|---|"]
        lines += [f"| x{r.demand_scale:g} | {r.traffic} | {r.claim} | {mark[r.paper]} | {mark[r.here]} | {r.seeds} |"
                  for r in claims.itertuples()]
        lines.append("")
    return lines


def draw_learning_curves(out: str | Path) -> list[Path]:
    """``figures/learning_curves_<scenario>.png``: each trained method's learning curve (delay,
    changes of green, backlog), one line per method, a band over the training seeds that learned."""
    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt  # lazy: pyplot adds ~18 ms to import tsc_kit

    out = Path(out)
    if not (out / "learning_curves.csv").is_file():
        return []
    study, rows, _ = load(out)
    curves = pd.read_csv(out / "learning_curves.csv", dtype={"net": str}).astype({"train_seed": "Int64"})
    kept = usable(rows)[["method", "train_seed", *KEYS]].drop_duplicates()
    curves = curves.merge(kept, on=["method", "train_seed", *KEYS])  # the agents that learned
    drawn = []
    for (net, traffic, level), group in curves.groupby(list(KEYS), sort=False):
        metrics = [m for m in ("delay_s", "waiting_time_s", "phase_switches", "backlog") if m in group][:3]
        fig = plot_learning_curves(group, metrics=metrics, labels=dict(study.labels))
        fig.suptitle(f"{scenario_name(net, traffic, level)}: learning curves of the agents that learned", fontsize=10)
        key = next(s.key for s in study.scenarios if s.columns == {"net": net, "traffic": traffic,
                                                                   "demand_scale": level})
        path = out / "figures" / f"learning_curves_{key}.png"
        path.parent.mkdir(exist_ok=True)
        fig.savefig(path, dpi=100, bbox_inches="tight")
        plt.close(fig)
        drawn.append(path)
    return drawn


def write_report(out: str | Path, figures: bool = True) -> Path:
    """Write ``report.md`` (and ``pairs.csv``, ``claims.csv``) into the study folder `out`; with
    `figures`, the learning curves too (:func:`draw_learning_curves`)."""
    path = Path(out) / "report.md"
    path.write_text("\n".join(report_lines(out)))
    if figures:
        draw_learning_curves(out)
    return path


# ----------------------------------------------------------------------------- the READMEs' findings
BEGIN = "<!-- findings: written by tsc_kit.studies.report.update_readme; do not edit by hand -->"
END = "<!-- end of findings -->"


def findings(out: str | Path, title: str | None = None) -> list[str]:
    """The lines a README quotes for one study: how many agents learned (per method), and every
    comparison of the report that is separated, with its sentence; from the folder's CSVs."""
    out = Path(out)
    study, rows, agents = load(out)
    lines = [f"**{title or study.name}** (`{out.name}/report.md`)", ""]
    if len(agents):
        counts = learned_counts(agents).groupby("method", sort=False)[["learned", "agents"]].sum()
        lines.append("- Agents that learned: " + "; ".join(
            f"{study.label(m)} {int(r.learned)} of {int(r.agents)}" for m, r in counts.iterrows()) + ".")
        beat = {"own": [0, 0], "best": [0, 0]}  # [agents that beat it, agents judged], over every scenario
        for _, here in rows.groupby(list(KEYS), sort=False):
            own, best = controllers_of(here)
            for name in (m for m in dict.fromkeys(here["method"]) if here.loc[here["method"] == m, "train_seed"]
                         .notna().any()):
                for what, controller in (("own", own), ("best", best)):
                    if controller is not None:
                        won = beats(here, name, controller, judged_on(here))
                        beat[what] = [beat[what][0] + int(won.sum()), beat[what][1] + len(won)]
        if beat["own"][1]:
            lines.append(f"- Agents that beat the scenario's own fixed program: {beat['own'][0]} of {beat['own'][1]}; "
                         f"its best controller: {beat['best'][0]} of {beat['best'][1]} (on the same demands).")
    pairs = pairs_table(study, rows) if study.pairs else pd.DataFrame()
    if len(pairs):
        told = pairs[pairs["separated"]]
        lines.append(f"- {len(told)} of {len(pairs)} paired comparisons are separated (interval over training "
                     "seeds and demands excludes 0)" + (":" if len(told) else "."))
        for (net, traffic, level), group in told.groupby(list(KEYS), sort=False):
            lines += [f"  - {scenario_name(net, traffic, level)}: {v}" for v in group["verdict"]]
    if study.claims:
        claims = claims_table(study, rows)
        answered = claims[claims["here"].notna()]
        holding = answered[answered["here"].astype(bool)]
        lines.append(f"- The paper's claims, on the ranking of the means of the agents that learned (the claims that "
                     f"one method beats another have paired intervals in `claims.csv`): {len(holding)} of "
                     f"{len(answered)} hold here"
                     + (": " + "; ".join(f"{r.traffic}: {r.claim}" for r in holding.itertuples()) if len(holding)
                        else "") + ".")
    return lines + [""]


SHIPPED_STUDIES = {  # the findings of results/README.md: title -> folder under results/
    "The paper's grid (Table I settings)": "paper",
    "Demand regimes (normalized rewards)": "regimes",
    "Demand regimes under RESCO's recipe (checkpoints chosen on validation demands)": "regimes_recipe",
    "Why agents collapse": "collapse",
    "Network: arterial3": "networks/arterial3",
    "Network: grid2x2": "networks/grid2x2",
    "RESCO's eight maps": "resco",
    "RESCO's recipe on four maps (100 episodes, checkpoints chosen on validation demands)": "resco_recipe",
}


def update_readme(readme: str | Path, folders: dict[str, str | Path] | None = None) -> str:
    """Replace the findings block of `readme` (between :data:`BEGIN` and :data:`END`) with the
    :func:`findings` of each study folder (title -> folder; default :data:`SHIPPED_STUDIES`, beside
    `readme`); returns the new text (and writes it)."""
    readme = Path(readme)
    folders = folders or {title: readme.parent / sub for title, sub in SHIPPED_STUDIES.items()}
    text = readme.read_text()
    if BEGIN not in text or END not in text:
        raise ValueError(f"{readme} has no findings block: put {BEGIN!r} and {END!r} where it goes.")
    block = [BEGIN, ""]
    for title, folder in folders.items():
        block += findings(folder, title)
    before, rest = text.split(BEGIN, 1)
    new = before + "\n".join(block) + rest[rest.index(END):]
    readme.write_text(new)
    return new
