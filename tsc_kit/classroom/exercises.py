"""Exercises that check themselves: one check per exercise of the lessons, called in its cell.

Every check prints ``correct`` (with what it found) or ``not yet`` (with a hint) and returns True or
False; it never raises, so a lesson runs as shipped, its TODO lines untouched. The worked solutions
in ``notebooks/solutions/`` assert that every check returns True. Checks are named
``lessonNN_topic``, in the order of the lessons' exercises.
"""

from __future__ import annotations

import functools
from collections import Counter
from pathlib import Path

import numpy as np
import pandas as pd

from ..controllers import CONTROLLERS, GreenWave
from ..evaluate import Evaluation
from ..network import NETWORKS
from ..reporting.methods import LABELS, MBRF, WAIT
from ..reporting.render import signal_runs
from ..reporting.tables import paired_difference
from ..rewards import score, score_table
from ..sim import paths  # paths.PACKAGE read at each call: the tests move the kit's root
from ..sim.demand import DEMAND_RANGES, resolve_mix
from ..sim.metrics import METRIC_INFO, PAPER_METRICS, with_derived
from ..sim.resco_maps import MAPS as RESCO_MAPS
from ..sim.scenario import PROTECTED_LEFT
from ..state import empty_snapshot
from ..studies.report import usable
from ..studies.resco import CONTROLLERS as RESCO_CONTROLLERS


def report(ok: bool, found: str, hint: str) -> bool:
    """Print "correct: `found`" or "not yet: `hint`"; return `ok` as a bool."""
    print(f"correct: {found}" if ok else f"not yet: {hint}")
    return bool(ok)


def _check(fn):
    """A check that never raises: an error in the student's answer is a "not yet" that names it."""
    @functools.wraps(fn)
    def checked(*args, **kwargs) -> bool:
        try:
            return fn(*args, **kwargs)
        except Exception as error:  # an unfinished answer must not stop the lesson
            return report(False, "", f"checking your answer raised {type(error).__name__}: {error}")
    return checked


def _worse(metric: str, mine: float, other: float) -> bool:
    """True if `mine` is worse than `other` on a Table I metric (throughput: larger is better)."""
    return mine < other if METRIC_INFO[metric].larger_better else mine > other


def _is_number(value) -> bool:
    """A real number (int, float, numpy scalar), not a bool or a string."""
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, (bool, np.bool_))


def _shown(value) -> str:
    """`value` for a one-line hint: its repr if short and on one line, else what it is (a Series of 3 values)."""
    text = repr(value)
    if "\n" not in text and len(text) <= 60:
        return text
    size = getattr(value, "size", None) or (len(value) if hasattr(value, "__len__") else None)
    return f"a {type(value).__name__}" + (f" of {size} value{'s' if size != 1 else ''}" if size is not None else "")


def _number(value, name: str, *, low: float | None = None, high: float | None = None,
            low_open: bool = False) -> str | None:
    """None if `value` is a number in its range, else the problem, for a hint."""
    if not _is_number(value):
        if getattr(value, "size", None) is not None and not isinstance(value, str):  # a Series, an array
            return (f"{name} is {_shown(value)}: give one number (a column's .mean(), or float(...) of a "
                    "single value)")
        return f"{name} = {_shown(value)}: give a number" + ("" if value is None else f", not a {type(value).__name__}")
    if not np.isfinite(float(value)):
        return f"{name} = {value!r}: give a finite number"
    below = low is not None and (float(value) <= low if low_open else float(value) < low)
    if below or (high is not None and float(value) > high):
        bracket = "(" if low_open else "["
        return f"{name} = {value!r} is outside {bracket}{low if low is not None else '-inf'}, " \
               f"{high if high is not None else 'inf'}]"
    return None


def _rounding_hint(answer: float, slips, slip: float, given: float) -> str:
    """For a figure within rounding of both the answer and the `slip` (one of `slips`), nearer the slip: the
    decimals that tell the answer from every slip (rounded, it is nearer the answer and reads otherwise than each),
    and the slip shown with at least as many, enough to read otherwise than `given`. Empty if `given` has those
    decimals already: then it is a slip, not a rounding."""
    typed = repr(float(given))
    places = len(typed.partition(".")[2]) if "e" not in typed else 9  # the decimals the student gave

    def apart(d: int) -> bool:  # rounded to d decimals, the answer is nearer itself than each slip, and reads otherwise
        r = round(answer, d)
        return all(abs(r - answer) < abs(r - v) and round(v, d) != r for v in slips)

    ask = next((d for d in range(2, 10) if apart(d)), 9)
    shown = next((d for d in range(max(ask, places), 10) if round(slip, d) != float(given)), None)
    if places >= ask or shown is None:
        return ""
    return f" (your {typed} is nearer {slip:.{shown}f} than the answer; give {ask} decimals)"


def _choice(value, choices, name: str) -> tuple[str | None, str | None]:
    """(the choice `value` names, in any case, None) or (None, the problem listing the choices)."""
    if isinstance(value, str):
        for choice in choices:
            if value.strip().lower() == choice.lower():
                return choice, None
    return None, f"{name} = {value!r}: choose one of {list(choices)}"


def kit_path(folder) -> Path:
    """`folder` as the kit's command line sees it: absolute as given; relative first to where the kernel
    runs, then to the kit's root (where ``python -m tsc_kit ... --out runs/...`` is run from), the first
    that exists (else the kit's root's)."""
    path = Path(folder).expanduser()
    if path.is_absolute():
        return path
    for base in (Path.cwd(), paths.PACKAGE.parent):
        if (base / path).exists():
            return (base / path).resolve()
    return (paths.PACKAGE.parent / path).resolve()


# ----------------------------------------------------------------------------- lesson 00
@_check
def lesson00_other_traffic(traffic, radius_m, frames) -> bool:
    """00.1: other traffic than the lesson's heterogeneous mix, drawn closer than 100 m."""
    types = set(frames[-1].veh_type)
    ok = traffic != "heterogeneous" and radius_m < 100 and types <= set(resolve_mix(traffic))
    return report(ok, f"{sorted(types)} drawn within {radius_m} m",
                  'set traffic to "homogeneous" or a mix such as {"car": 0.5, "bus": 0.5}, and radius_m '
                  "below 100 to zoom in")


@_check
def lesson00_halting_by_type(halting, frames) -> bool:
    """00.2: halting vehicles counted per type over all the frames."""
    expected = Counter()
    for f in frames:
        expected.update(np.array(f.veh_type)[np.asarray(f.speed) < 0.1].tolist())
    given = {k: v for k, v in dict(halting).items() if v}
    ok = given == dict(expected)
    top = expected.most_common(1)[0][0] if expected else "none"
    return report(ok, f"{dict(expected)}; most often stopped: {top}",
                  "count every type, not only cars: loop over set(f.veh_type), or add "
                  "np.array(f.veh_type)[f.speed < 0.1] to the Counter")


@_check
def lesson00_compare(cycle_metrics, random_metrics, better) -> bool:
    """00.3: the metrics on which switching every 20 s beats random actions."""
    if not cycle_metrics:
        return report(False, "", "run the episode: cycle_metrics = tsc_kit.run_episode(cycle_env, every_20_s)")
    expected = {m for m in PAPER_METRICS if _worse(m, random_metrics[m], cycle_metrics[m])}
    ok = set(better) == expected
    return report(ok, f"every_20_s is better on {sorted(expected)}",
                  "compare the two dicts metric by metric (throughput: more is better; the others: less)")


# ----------------------------------------------------------------------------- lesson 01
@_check
def lesson01_policy(policy, intersection) -> bool:
    """01.1: a policy that serves the phase with more halting vehicles, tried on hand-made states."""
    lanes = [sorted({m.in_lane for m in intersection.served(g)}) for g in range(len(intersection.greens))]
    wrong = []
    for want, queued in ((0, lanes[0]), (1, lanes[1])):
        veh_lane = np.repeat(queued, 3)  # three halting vehicles on every lane of one phase
        for green in (0, 1):
            s = empty_snapshot(n_lanes=len(intersection.in_lanes), green=green, veh_lane=veh_lane,
                               speed=np.zeros(len(veh_lane)), mass=np.full(len(veh_lane), 1500.0),
                               waiting=np.zeros(len(veh_lane)), veh_type=("car",) * len(veh_lane))
            if int(policy(s)) != want:
                wrong.append(f"queues on phase {want}'s lanes, green {green}: it returned {policy(s)}")
    return report(not wrong, "it serves the longer queue",
                  "; ".join(wrong) + ". Compare snapshot.lane_halting[ns_lanes].sum() with the E-W lanes'")


@_check
def lesson01_shortest_green(predicted, env) -> bool:
    """01.2: the prediction of the shortest green that flicker gets under env's timing rules (the
    episode's first green, which starts without a yellow, and its last, cut by the end, left out)."""
    runs = signal_runs(env.series()["signal"], env.intersection)
    shortest = int(runs[runs.kind == "green"].duration_s.iloc[1:-1].min())
    t = env.timing
    ok = predicted is not None and int(predicted) == shortest
    return report(ok, f"{shortest} s with delta_t={t.delta_t}, yellow_s={t.yellow_s}, min_green_s={t.min_green_s}",
                  "a change is granted only at the start of a step, once the green has run min_green_s; "
                  "the yellow takes the first yellow_s seconds of the step it starts in")


@_check
def lesson01_queue_entry(q_by_hand, snapshot, lane) -> bool:
    """01.3: the queue entry of one lane, by hand."""
    expected = min(snapshot.lane_halting[lane] / snapshot.lane_capacity[lane], 1.0)
    ok = np.isclose(q_by_hand, expected)
    halting, capacity = snapshot.lane_halting[lane], snapshot.lane_capacity[lane]
    return report(ok, f"q = {halting} halting / {capacity:.2f} = {expected:.3f}",
                  "count the vehicles of last.veh_lane == lane with speed < 0.1, divide by last.lane_capacity[lane]")


# ----------------------------------------------------------------------------- lesson 02
@_check
def lesson02_own_reward(scores) -> bool:
    """02.1: a reward whose mean per step is highest for `longest queue`."""
    ok = scores.idxmax() == "longest queue"
    gap = scores["longest queue"] - scores.drop("longest queue").max()
    return report(ok, f"longest queue leads by {gap:.3f} per step",
                  f"it prefers {scores.idxmax()!r}. Flicker scores about as high as longest queue under "
                  "every level reward, but switches a little more often: subtract a switching penalty "
                  "(section 6), e.g. momentum_with_switch_penalty(now, before, c=2.0)")


def truck_mass_change(rollouts, masses, max_kg: float = 100_000) -> tuple[float | None, str, str]:
    """The truck mass (kg, to 0.1 %) at which the momentum's preferred rollout changes, or None in
    [0, max_kg]; with the preferred rollouts below and above it."""
    def preferred(kg):
        return score_table(rollouts, ["momentum"], masses={**masses, "truck": float(kg)}).momentum.idxmax()

    grid = np.linspace(0, max_kg, 21)
    prefs = [preferred(kg) for kg in grid]
    change = next((k for k in range(1, len(grid)) if prefs[k] != prefs[0]), None)
    if change is None:
        return None, prefs[0], prefs[0]
    low, high = grid[change - 1], grid[change]
    while high - low > 1e-3 * high:  # bisect to where it changes
        mid = (low + high) / 2
        low, high = (mid, high) if preferred(mid) == prefs[0] else (low, mid)
    return float(high), prefs[0], preferred(high)


@_check
def lesson02_truck_mass(answer, rollouts, masses) -> bool:
    """02.2: the truck mass (kg) at which the momentum's preferred behaviour changes, or "never" (0-100 t)."""
    kg, below, above = truck_mass_change(rollouts, masses)
    if kg is None:
        ok = isinstance(answer, str) and answer.strip().lower() == "never"
        return report(ok, f"from 0 to 100 t the momentum always prefers {below!r}",
                      'try the masses from 0 to 100,000 kg; if the preference never changes, answer "never"')
    ok = not isinstance(answer, str) and abs(float(answer) - kg) <= 0.1 * kg
    return report(ok, f"at about {kg:,.0f} kg the preference changes from {below!r} to {above!r}",
                  "refine the grid where the preferred behaviour changes")


@_check
def lesson02_switch_penalty(c, rollouts) -> bool:
    """02.3: the smallest switching penalty c for which `hold` scores above `flicker` (within 5 %)."""
    def per_step(s):
        return score(s, "momentum").mean(), np.mean([a.green != b.green for a, b in zip(s[1:], s[:-1])])

    (m_flicker, s_flicker), (m_hold, s_hold) = per_step(rollouts["flicker"]), per_step(rollouts["hold"])
    threshold = (m_flicker - m_hold) / (s_flicker - s_hold)
    ok = threshold <= c <= 1.05 * threshold
    hint = ("hold still scores below flicker: c must be larger" if c < threshold else
            "hold wins, but a smaller c already does it: find the threshold")
    return report(ok, f"c > {threshold:.2f}: the momentum gap {m_flicker - m_hold:.2f} over the gap in switches "
                      f"per step {s_flicker - s_hold:.3f}", hint + " (the table of section 6 has both gaps)")


# ----------------------------------------------------------------------------- lesson 03
@_check
def lesson03_another_reward(curve) -> bool:
    """03.1: a learning curve of an agent trained on another reward than the momentum."""
    methods = set(curve["method"])
    ok = len(curve) > 0 and "dqn-momentum" not in methods
    return report(ok, f"trained {sorted(methods)}", 'set my_reward to another reward, e.g. "queue" or "diff-waiting"')


@_check
def lesson03_training_seeds(table, train_seeds) -> bool:
    """03.2: every shipped training seed's momentum agent evaluated."""
    expected = {f"seed {s}" for s in train_seeds}
    ok = set(table["method"]) == expected
    spread = table.groupby("method")["throughput"].mean()
    return report(ok, f"throughput from {spread.min():.0f} to {spread.max():.0f} vehicles across {len(spread)} seeds",
                  f"evaluate the agents of all training seeds {list(train_seeds)}: train_seeds = PRESET['train_seeds']")


@_check
def lesson03_generalisation(compared, behind) -> bool:
    """03.3: the homogeneous agent in heterogeneous traffic; the metrics where it is behind Max Pressure."""
    if not (compared["traffic"] == "heterogeneous").all():
        return report(False, "", 'evaluate on traffic = "heterogeneous"')
    means = compared.groupby("method")[list(PAPER_METRICS)].mean()
    agent = next(m for m in means.index if m != "max-pressure")
    expected = {m for m in means.columns if _worse(m, means.loc[agent, m], means.loc["max-pressure", m])}
    ok = set(behind) == expected
    return report(ok, f"behind Max Pressure on {sorted(expected) or 'no metric'}",
                  "list the metric columns on which the agent's mean is worse (throughput: lower; others: higher)")


# ----------------------------------------------------------------------------- lesson 04
@_check
def lesson04_bus_share(my_mix, bus_co2_share, summary) -> bool:
    """04.1: a mix with 40 % buses, and the buses' share of the CO2 read from its summary."""
    share = resolve_mix(my_mix).get("bus", (0.0, 0.0))[0]
    if not np.isclose(share, 0.4):
        return report(False, "", f"the buses are {share:.0%} of your mix: make them 40 %, "
                                 "e.g. {'car': 0.6, 'bus': 0.4}")
    expected = float(summary.xs("bus", level="type")["co2_share"].iloc[0])
    ok = bus_co2_share is not None and abs(bus_co2_share - expected) < 0.01
    return report(ok, f"buses, 40 % of the vehicles, emit {expected:.0%} of the CO2",
                  "read the bus row's co2_share in the summary table")


@_check
def lesson04_matched_masses(matched, tolerance: float = 0.02) -> bool:
    """04.2: masses for which every class's share of the momentum is within 2 points of its CO2 share."""
    gap = float((matched["momentum"] - matched["CO2"]).abs().max())
    return report(gap <= tolerance, f"largest gap {gap:.3f}",
                  f"the largest gap is {gap:.3f} (aim for {tolerance}); a class's momentum share grows with its "
                  "mass: raise the masses of classes whose momentum share is below their CO2 share")


@_check
def lesson04_co2_weights(weights, per_vehicle, rollouts, agrees) -> bool:
    """04.3: CO2-weighted "masses", and whether that reward prefers the same episode as the momentum."""
    expected = {t: 1500.0 * per_vehicle[t] / per_vehicle["car"] for t in per_vehicle.index}
    if not all(np.isclose(weights.get(t, np.nan), w) for t, w in expected.items()):
        return report(False, "", "weight each type by 1500 kg x its CO2 per vehicle / a car's")
    best = [max(rollouts, key=lambda n: score(rollouts[n], "momentum", m).mean()) for m in (None, weights)]
    ok = agrees is not None and bool(agrees) == (best[0] == best[1])
    return report(ok, f"momentum prefers {best[0]!r}, the CO2-weighted reward {best[1]!r}",
                  "agrees = True if both columns have their largest value in the same row")


# ----------------------------------------------------------------------------- lesson 05
@_check
def lesson05_own_claim(verdict, result) -> bool:
    """05.1: the verdict of your claim on the shipped results."""
    here = result["here"].iloc[0]
    ok = verdict is not None and verdict == here
    return report(ok, f"{result['claim'].iloc[0]!r}: {'holds' if here else 'does not hold'} here",
                  "verdict = True if the claim holds here (the 'here' column), False if it does not")


@_check
def lesson05_ratio(ratio, stats) -> bool:
    """05.2: the MBRF / DQN-Wait CO2 ratio this reproduction finds (homogeneous)."""
    co2 = stats[("co2_g", "mean")]
    expected = co2[MBRF] / co2[WAIT]
    ok = ratio is not None and abs(ratio - expected) < 0.005
    return report(ok, f"{expected:.3f}: MBRF emits {1 - expected:.1%} less than DQN-Wait (the paper: about half)",
                  "divide MBRF's mean co2_g by DQN-Wait's, in stats['homogeneous']")


@_check
def lesson05_pooled(changes, test, stats, pooled) -> bool:
    """05.3: whether a test's verdict changes from the seeds' means to the pooled episodes."""
    expected = test(stats) != test(pooled)
    ok = changes is not None and bool(changes) == expected
    return report(ok, f"seeds' means {test(stats)}, pooled {test(pooled)}: the verdict "
                      f"{'changes' if expected else 'stays'}", "changes = True if the two verdicts differ")


# ----------------------------------------------------------------------------- lesson 06
@_check
def lesson06_low_penetration(p_low, low) -> bool:
    """06.1: one vehicle in twenty reports; both controllers evaluated at that penetration rate."""
    problem = _number(p_low, "p_low", low=0.0, high=1.0, low_open=True)
    if problem:
        return report(False, "", problem)
    methods = set(low["method"]) if "method" in getattr(low, "columns", ()) else set()
    if methods != {"dqn-momentum", "max-pressure"}:
        return report(False, "", f"the table holds {sorted(methods)}: run the cell as it is, it evaluates both "
                                 "'dqn-momentum' and 'max-pressure'")
    if not np.isclose(float(p_low), 0.05):
        more = "more" if float(p_low) > 0.05 else "fewer"
        return report(False, "", f"p_low = {float(p_low):g} lets {more} vehicles report than one in twenty: "
                                 "p_low is the share of vehicles that report, a number between 0 and 1")
    waits = ", ".join(f"{r.method} {float(r.waiting_time_s):.1f} s" for r in low.itertuples())
    return report(True, f"waiting at penetration {float(p_low):g}: {waits}", "")


@_check
def lesson06_heavier_demand(heavy, table, matters) -> bool:
    """06.2: heavier demand than the kit's, and whether a 50 m detector range changes Max Pressure."""
    kit = {d: f"{lo:.0f}-{hi:.0f}" for d, (lo, hi) in DEMAND_RANGES.items()}
    if not isinstance(heavy, dict) or set(heavy) != set(DEMAND_RANGES):
        return report(False, "", f"heavy must be a dict with the keys {sorted(DEMAND_RANGES)} (through, left, right), "
                                 f"each a (low, high) range in veh/h; the kit's are {kit}")
    for d, pair in heavy.items():
        if not (isinstance(pair, (tuple, list)) and len(pair) == 2 and all(_is_number(v) for v in pair)
                and 0 <= pair[0] <= pair[1]):
            return report(False, "", f"heavy[{d!r}] = {pair!r}: give a (low, high) pair of rates in veh/h with "
                                     "0 <= low <= high")
    lower = [d for d, (lo, hi) in DEMAND_RANGES.items() if heavy[d][0] < lo or heavy[d][1] < hi]
    if lower or all(tuple(heavy[d]) == tuple(r) for d, r in DEMAND_RANGES.items()):
        return report(False, "", f"that is not heavier than the kit's demand {kit}"
                                 + (f" (lower for {lower})" if lower else " (it is the same)")
                                 + ": raise the ranges, as the exercise's text suggests")
    sensing = {str(v) for v in table["sensing"]} if "sensing" in getattr(table, "columns", ()) else set()
    if sensing != {"whole lane", "50"}:
        return report(False, "", f"the table's sensing column holds {sorted(sensing)}: run the cell as it is, it "
                                 "evaluates the whole lane and a 50 m range")
    if not isinstance(matters, (bool, np.bool_)):
        return report(False, "", f"matters = {matters!r}: answer True or False (a bool, not a string or None)")
    waits = table.groupby(table["sensing"].astype(str), sort=False)["waiting_time_s"].mean()
    expected = not np.isclose(waits["whole lane"], waits["50"], rtol=0, atol=1e-9)
    if bool(matters) != expected:
        return report(False, "", "compare the waiting_time_s of the two rows of the table: does the detector "
                                 "range change it at all?")
    shown = ", ".join(f"{k if k == 'whole lane' else k + ' m'} {float(v):.2f} s" for k, v in waits.items())
    return report(True, f"waiting {shown}: the range {'matters' if expected else 'does not matter'}", "")


@_check
def lesson06_own_config(my_config, env) -> bool:
    """06.3: an environment made from a .sumocfg other than the shipped one."""
    if not isinstance(my_config, (str, Path)) or not str(my_config).endswith(".sumocfg"):
        return report(False, "", f"my_config = {my_config!r}: give the path of a SUMO configuration (.sumocfg)")
    ok = Path(my_config).resolve() != (PROTECTED_LEFT / "protected_left.sumocfg").resolve()
    return report(ok, f"{Path(my_config).name}: signal {env.intersection.tl_id}, {len(env.intersection.greens)} greens",
                  "that is the kit's own configuration: write a .sumocfg of your own (one signal), "
                  "e.g. for a junction of your city, and point my_config at it")


# ----------------------------------------------------------------------------- lesson 07
@_check
def lesson07_homogeneous_backlog(traffic, mine, first_level=None) -> bool:
    """07.1: the live comparison in cars-only traffic, and the first demand level with a backlog."""
    if not isinstance(traffic, str) or traffic.strip().lower() != "homogeneous":
        return report(False, "", 'set traffic = "homogeneous" (cars only) and run the cell again')
    if "traffic" in mine and not mine["traffic"].eq("homogeneous").all():
        return report(False, "", "the table holds other traffic than cars only: run the cell again after "
                                 'setting traffic = "homogeneous"')
    backlog = mine.groupby("demand_scale")["backlog"].mean()
    if len(backlog) < 3:
        return report(False, "", "run at least three demand levels (the cell's list of scales), or the start "
                                 "of the backlog cannot be seen")
    levels = [float(v) for v in backlog.index]
    if isinstance(first_level, bool) or not isinstance(first_level, (int, float, np.floating, np.integer)):
        return report(False, "", f"first_level = {first_level!r}: give one of the levels you ran, {levels}")
    if float(first_level) not in levels:
        return report(False, "", f"{float(first_level):g} is not a level you ran: choose from {levels}")
    over = [v for v, b in zip(levels, backlog) if b >= 1.0]
    if not over:
        return report(False, "", f"no level you ran leaves a vehicle outside: add a higher one than x{max(levels):g}")
    if over[0] == levels[0]:  # a backlog at the lowest level run: it may start below it
        return report(False, "", f"your lowest level, x{levels[0]:g}, already leaves vehicles outside: the backlog "
                                 "starts there or below; run the cell's levels from x1 (the kit's own demand)")
    shown = {f"x{v:g}": round(float(b), 1) for v, b in zip(levels, backlog)}
    ok = float(first_level) == over[0]
    return report(ok, f"the backlog starts at x{over[0]:g} (mean backlog by level: {shown})",
                  "look at the backlog column: the first level where at least one vehicle on average is still "
                  "waiting to enter")


def _level(value) -> float:
    """A demand level as a number, or as the lessons print it ("x1.3"); a ValueError otherwise."""
    if isinstance(value, str):
        return float(value.strip().lower().removeprefix("x"))
    if not _is_number(value):
        raise TypeError(value)
    return float(value)


@_check
def lesson07_pair(a, b, rows, separated_at=None) -> bool:
    """07.2: a paired difference of two methods of one's own choice at every demand level, and the
    levels where it is separated. `rows`: the study's rows (the check computes the answer from them)."""
    valid = sorted(rows["method"].unique())
    names = []
    for x in (a, b):
        if not isinstance(x, str):
            return report(False, "", f"{x!r}: give a method's id as a string, one of {valid}")
        names.append(x.strip().lower())
    unknown = [x for x in names if x not in valid]
    if unknown:
        return report(False, "", f"{unknown[0]!r} is not a method of the study; choose from {valid} "
                                 "(ids, not the labels of the tables)")
    if names[0] == names[1]:
        return report(False, "", "a method against itself differs by nothing: pick two different methods")
    if set(names) == {"dqn-queue", "max-pressure"}:
        return report(False, "", "that is the cell's example: pick two methods of your own")
    truth = []
    for level, group in usable(rows).groupby("demand_scale"):
        gap = paired_difference(group, names[0], names[1], "throughput")
        if gap["separated"]:
            truth.append(float(level))
    if separated_at is None or isinstance(separated_at, (str, bool)):
        return report(False, "", "set separated_at to the list of demand levels where the interval excludes 0 "
                                 "(the rows of your table whose low and high have the same sign; [] if none)")
    try:
        given = sorted(_level(v) for v in separated_at)
    except (TypeError, ValueError):
        return report(False, "", f"separated_at = {_shown(separated_at)}: give a list of demand levels, e.g. [1.3] "
                                 "or [\"x1.3\"]")
    if given != truth:
        return report(False, "", "compare low and high of each level in your table: separated means both on "
                                 "the same side of 0")
    shown = ", ".join(f"x{v:g}" for v in truth) or "no level"
    return report(True, f"{names[0]} - {names[1]} on throughput: separated at {shown}", "")


@_check
def lesson07_own_sweep(folder, rows=None) -> bool:
    """07.3: a sweep of one's own, read back from its folder (relative paths: from where the kernel runs,
    else from the kit's root, where the sweep command was run). `rows`: its rows, if already read."""
    command = "python -m tsc_kit sweep --preset smoke --out runs/my_sweep"
    if folder is None:
        return report(False, "", f"run a sweep of your own ({command}, in a terminal), then give its --out folder")
    if not isinstance(folder, (str, Path)):
        return report(False, "", f"my_sweep = {folder!r}: give the sweep's folder as a string or a Path")
    path = kit_path(folder)
    if path.resolve() == paths.SHIPPED_REGIMES.resolve():
        return report(False, "", "that is the sweep the kit ships: give the --out folder of a sweep you ran")
    if not (path / "regimes.csv").is_file():
        looked = [str(path)] if Path(folder).expanduser().is_absolute() else \
            [str((Path.cwd() / folder).resolve()), str((paths.PACKAGE.parent / folder).resolve())]
        state = "exists but holds no regimes.csv (is the sweep still running, or did it stop?)" if path.is_dir() \
            else "does not exist"
        return report(False, "", f"{folder} {state}; looked in {' and '.join(dict.fromkeys(looked))}. Give the "
                                 "exact --out folder of your sweep, or its absolute path")
    shipped = paths.SHIPPED_REGIMES / "regimes.csv"
    if shipped.is_file() and (path / "regimes.csv").read_bytes() == shipped.read_bytes():
        return report(False, "", f"{path / 'regimes.csv'} is a copy of the sweep the kit ships: run one of your own "
                                 f"({command}) and give its --out folder")
    if rows is None or len(rows) == 0:
        rows = pd.read_csv(path / "regimes.csv")
    if len(rows) == 0:
        return report(False, "", f"{path / 'regimes.csv'} holds no episode yet: let the sweep finish")
    levels = ", ".join(f"x{float(v):g}" for v in sorted(rows["demand_scale"].unique()))
    return report(True, f"{len(rows)} episodes in {path}, demand levels {levels}", "")


# ----------------------------------------------------------------------------- lesson 08
@_check
def lesson08_offset(offset_a3_s, env) -> bool:
    """08.1: the green-wave offset of A3, computed by hand from the corridor's geometry."""
    wave = GreenWave()
    wave.reset(env.agent_view("A3"))
    expected = wave.offset_s
    cycle = sum(wave.slots())
    if offset_a3_s is None:
        return report(False, "", "divide A3's distance east of A1 (m) by the speed limit (m/s), then round to "
                                 "whole decisions of 5 s")
    problem = _number(offset_a3_s, "offset_a3_s", low=0.0, high=600.0)
    if problem:
        return report(False, "", problem + " (seconds after A1 starts its plan)")
    given = float(offset_a3_s)
    if not np.isclose(given, expected):
        if given == 0:
            hint = "0 s is A1's offset, the first signal's; A3 starts later by the travel time from A1"
        elif 40 <= given < expected and not given % 5:
            hint = ("round the whole travel time from A1, not each leg: the whole distance / the speed first, "
                    "then to 5 s")
        elif round(given, 1) == round(600 / 13.89, 1) or (given == int(given) and int(given) == int(600 / 13.89)):
            hint = (f"{given:g} s is the travel time from A1 (600 m / 13.89 m/s = 43.2 s); a signal changes only at "
                    "a decision: round it to a multiple of 5 s")
        elif given % 5:
            hint = "a signal changes only at a decision: the offset is a multiple of 5 s"
        else:
            hint = "A3 stands where['A3'][0] - where['A1'][0] metres east of A1; divide by speed, round to 5 s"
        return report(False, "", hint)
    return report(True, f"A3 starts its plan {expected:g} s after A1 (600 m at 13.89 m/s = 43.2 s; its plan's "
                        f"cycle is {cycle:g} s)", "")


@_check
def lesson08_busiest(controller, by_signal, busiest) -> bool:
    """08.2: another controller per intersection, and its busiest signal (ids in any case)."""
    name, problem = _choice(controller, list(CONTROLLERS), "controller")
    if problem:
        return report(False, "", problem)
    if name == "max-pressure":
        others = [c for c in CONTROLLERS if c != "max-pressure"]
        return report(False, "", f"the lesson ran max-pressure already: pick another controller, one of {others}")
    methods = set(by_signal["method"])
    if methods != {name}:
        return report(False, "", f"the table holds {sorted(methods)}: evaluate {name!r} with "
                                 "per_intersection=True and run the cell again")
    signals = sorted(set(by_signal["intersection"]))
    signal, problem = _choice(busiest, signals, "busiest")
    if problem:
        return report(False, "", problem)
    queues = by_signal.groupby("intersection")["queue_length"].mean()
    expected = queues.idxmax()
    if signal != expected:
        return report(False, "", f"{signal} is not the signal with the longest mean queue_length: average each "
                                 "signal's rows over the seeds (groupby) and take the largest")
    return report(True, f"{name}: the longest mean queue is at {expected} ({float(queues.max()):.2f} vehicles)", "")


@_check
def lesson08_grid_agent(net, results, by_signal, beats) -> bool:
    """08.3: a shared agent trained and evaluated on the 2 x 2 grid, against Max Pressure."""
    name, problem = _choice(net, sorted(NETWORKS), "grid")
    if problem:
        return report(False, "", problem)
    if name != "grid2x2":
        return report(False, "", f"{name!r} is the corridor of the lesson: set grid to the 2 x 2 grid's name and "
                                 "run the cell again")
    signals = sorted(set(by_signal["intersection"]))
    if signals != ["G11", "G12", "G21", "G22"]:
        return report(False, "", f"the evaluation ran on {signals}: evaluate with net=grid")
    waiting = results.groupby("method")["waiting_time_s"].mean()
    if "max-pressure" not in waiting.index or len(waiting) != 2:
        return report(False, "", f"the table holds {sorted(waiting.index)}: run the cell as it is, it evaluates "
                                 "the agent and max-pressure")
    if not isinstance(beats, (bool, np.bool_)):
        return report(False, "", f"beats = {beats!r}: answer True or False (a bool, not a string or None)")
    agent = next(m for m in waiting.index if m != "max-pressure")
    expected = bool(waiting[agent] < waiting["max-pressure"])
    if bool(beats) != expected:
        return report(False, "", "compare the two methods' mean waiting_time_s in the table below the cell")
    return report(True, f"on 4 signals: {agent} waits {float(waiting[agent]):.1f} s, Max Pressure "
                        f"{float(waiting['max-pressure']):.1f} s", "")


# ----------------------------------------------------------------------------- lesson 09
def _resco_maps(table, name: str):
    """(the map `name` names, in any case, None) or (None, the problem); the table's maps in RESCO's order."""
    maps = [m for m in RESCO_MAPS if m in set(table["map"])]
    return _choice(name, maps, "the_map")


@_check
def lesson09_lowest_delay(map_name, lowest, table) -> bool:
    """09.1: the controller with the lowest delay (RESCO's metric) on a map, read from the shipped summary
    (`table`: ``summary.csv``). Among the four controllers, by id in any case."""
    name, problem = _resco_maps(table, map_name)
    if problem:
        return report(False, "", problem)
    rows = table[(table["map"] == name) & table["method"].isin(RESCO_CONTROLLERS)].set_index("method")
    if len(rows) < 2:
        return report(False, "", f"the table holds {len(rows)} controller(s) on {name}: pass the shipped summary "
                                 "(summary.csv), which has every controller on every map")
    controllers = [c for c in RESCO_CONTROLLERS if c in rows.index]
    if lowest is None:
        return report(False, "", f"read the {name} rows of the summary: which of {controllers} has the smallest "
                                 "delay_s?")
    labels = {LABELS.get(c, c).lower(): c for c in controllers}
    if isinstance(lowest, str) and lowest.strip().lower() in labels:
        return report(False, "", f"{lowest!r} is a label of the tables: give the method's id, one of {controllers}")
    method, problem = _choice(lowest, controllers, "lowest")
    if problem:
        agents = set(table["method"].str.lower()) - {c.lower() for c in controllers}
        if isinstance(lowest, str) and lowest.strip().lower() in agents:
            return report(False, "", f"{lowest.strip()!r} is a trained agent: the question asks among the four "
                                     f"controllers, {controllers}")
        return report(False, "", problem)
    delays = rows["delay_s"].astype(float)
    expected = delays.idxmin()
    if method != expected:
        if method == rows["waiting_time_s"].astype(float).idxmin():
            hint = (f"{method} has the lowest waiting_time_s on {name}; RESCO's metric is delay_s, which also "
                    "counts the vehicles that never entered")
        elif method == delays.idxmax():
            hint = f"{method} has the highest delay on {name}: the smallest delay_s wins"
        else:
            hint = f"sort the {name} rows of the four controllers by delay_s and take the smallest"
        return report(False, "", hint)
    second = delays.drop(expected).idxmin()
    return report(True, f"on {name}, {LABELS.get(expected, expected)} ({expected}) has the lowest delay, "
                        f"{float(delays[expected]):.1f} s per vehicle (next: {LABELS.get(second, second)}, "
                        f"{float(delays[second]):.1f} s)", "")


@_check
def lesson09_co2_per_trip(co2_per_trip, result) -> bool:
    """09.2: CO2 per completed trip (g) of a run of one's own, from its total CO2 (co2_g) and its throughput;
    over several episodes the mean of the episodes' ratios (as summary.csv)."""
    if isinstance(result, Evaluation):
        return report(False, "", "pass the evaluation's table, `mine.rows` (tsc_kit.evaluate returns an Evaluation)")
    if result is None or len(result) == 0:
        return report(False, "", "run the cell as it is: it evaluates your controller on your map into `mine`")
    if "co2_g" not in result or "throughput" not in result:
        return report(False, "", "`mine` must be the rows of an evaluation (`.rows`, with co2_g and throughput)")
    if (result["throughput"] <= 0).any():
        return report(False, "", "an episode completed no trip: run a longer episode (episode_s)")
    co2, trips, backlog = (result[c].astype(float) for c in ("co2_g", "throughput", "backlog"))
    expected = float(with_derived(result)["co2_per_trip_g"].mean())  # as summary.csv derives it
    if co2_per_trip is None:
        return report(False, "", "divide the run's total CO2 (the co2_g column, in grams) by its completed trips")
    problem = _number(co2_per_trip, "co2_per_trip", low=0.0, low_open=True, high=1e6)
    if problem:
        return report(False, "", problem + " (grams per completed trip)")
    given = float(co2_per_trip)
    wrong = {  # the answers of a known slip, and the hint for each
        "that is in kilograms: co2_g is in grams, give grams per trip": expected / 1000,
        "you divided by every vehicle due (throughput + backlog); per completed trip divides by the throughput "
        "only, and the backlog stands beside it": float((co2 / (trips + backlog)).mean()) if backlog.sum() else None,
        "that is the total CO2 of the run: divide it by the completed trips (throughput)": float(co2.mean()),
        "per episode first (co2_g / throughput of each row), then the mean over the episodes":
            float(co2.mean() / trips.mean()) if len(result) > 1 else None}
    wrong = {hint: v for hint, v in wrong.items() if v is not None and not np.isclose(v, expected, rtol=1e-9)}
    nearest = min(wrong, key=lambda h: abs(given - wrong[h]), default=None)
    off = lambda v: abs(given - v) / abs(v)  # noqa: E731
    if off(expected) <= 0.005 and (nearest is None or abs(given - expected) < abs(given - wrong[nearest])):
        return report(True, f"{expected:.2f} g per completed trip: {float(co2.mean()) / 1000:.1f} kg over "
                            f"{float(trips.mean()):.0f} trips, with {float(backlog.mean()):.0f} vehicles never "
                            "entered beside it", "")
    if nearest is not None and off(wrong[nearest]) <= 0.005:
        close_call = off(expected) <= 0.005  # both within rounding: the digits decide
        return report(False, "", nearest + (_rounding_hint(expected, wrong.values(), wrong[nearest], given)
                                             if close_call else ""))
    return report(False, "", "CO2 per completed trip = co2_g / throughput, in grams, episode by episode")


def _opposite_pairs(rows) -> list[tuple[str, str]]:
    """The pairs (a, b) of a map's methods (`rows`, indexed by method) where a has the lower total CO2 and b
    the lower CO2 per completed trip: the two columns rank them in opposite order."""
    total, trip = rows["co2_g"].astype(float), rows["co2_per_trip_g"].astype(float)
    return [(a, b) for a in rows.index for b in rows.index if total[a] < total[b] and trip[a] > trip[b]]


@_check
def lesson09_co2_rankings(maps, table) -> bool:
    """09.3: the maps where total CO2 and CO2 per completed trip rank some pair of methods in opposite order
    (one has the lower total, the other the lower per-trip figure; `table`: ``summary.csv``, every method in
    it). A list of map names, in any case."""
    names = [m for m in RESCO_MAPS if m in set(table["map"])]
    pairs = {m: _opposite_pairs(table[table["map"] == m].set_index("method")) for m in names}
    truth = [m for m in names if pairs[m]]
    if maps is None:
        return report(False, "", "for each map, compare every two methods: list the maps where one has the smaller "
                                 "co2_g and the other the smaller co2_per_trip_g")
    if isinstance(maps, str) or not hasattr(maps, "__iter__"):
        return report(False, "", f"maps = {maps!r}: give a list of map names, e.g. ['cologne1'] ([] if none)")
    given = []
    for value in maps:
        name, problem = _choice(value, names, "a map")
        if problem:
            return report(False, "", problem)
        given.append(name)
    given = set(given)
    if not given and truth:
        return report(False, "", "there is at least one such map: the pair need not hold the lowest of either "
                                 "column; on each map, sort the methods by co2_g and by co2_per_trip_g and look for "
                                 "two that change places")
    if given == set(names) and set(truth) != given:
        return report(False, "", "not every map: on most of them the two columns rank every pair the same way; "
                                 "compare them map by map")
    if given != set(truth):
        missing, extra = len(set(truth) - given), len(given - set(truth))
        parts = ([f"{missing} map(s) missing"] if missing else []) + \
                ([f"{extra} map(s) where the two columns rank every pair the same way"] if extra else [])
        return report(False, "", "; ".join(parts) + ": on each map, look for two methods where one has the "
                                                    "smaller co2_g and the other the smaller co2_per_trip_g")
    found = []
    for m in truth:
        rows = table[table["map"] == m].set_index("method")
        (a, b), more = pairs[m][0], len(pairs[m]) - 1
        total, trip, backlog = (rows[c].astype(float) for c in ("co2_g", "co2_per_trip_g", "backlog"))
        found.append(f"{m}: {LABELS.get(a, a)} has the lower total ({total[a] / 1000:.1f} kg against "
                     f"{total[b] / 1000:.1f}), {LABELS.get(b, b)} the lower per trip ({trip[b]:.1f} g against "
                     f"{trip[a]:.1f}), backlogs {backlog[a]:.0f} and {backlog[b]:.0f}"
                     + (f" (and {more} more pair(s))" if more else ""))
    return report(True, "; ".join(found) if found else "none: on every map the two columns rank every pair of "
                                                        "methods the same way", "")


@_check
def lesson09_same_footing(map_name, method, same_footing_s, ahead, table) -> bool:
    """09.4: RESCO's published delay is a best training episode. From the fair table (`table`:
    ``beside_resco.csv``), the kit's figure for `method` on `map_name` on that footing (its training episodes
    RESCO's way: the mean over seeds per episode, then the minimum), and whether it is below RESCO's (`ahead`)."""
    if table is None or "kit_best_training_s" not in table:
        return report(False, "", "pass the fair table: pd.read_csv(SHIPPED_RESCO / 'beside_resco.csv')")
    rows = table[(table["map"] == map_name) & (table["method"] == method)]
    if not len(rows) or pd.isna(rows["kit_best_training_s"].iloc[0]):
        trained = sorted(set(table.loc[table["kit_best_training_s"].notna(), "method"]))
        return report(False, "", f"the table has no trained {method!r} on {map_name!r}: choose a map and one of "
                                 f"the trained methods, {trained}")
    if len(rows) > 1:
        return report(False, "", f"the table has {method!r} on {map_name!r} under {len(rows)} DQN settings "
                                 f"({', '.join(map(str, rows['settings']))}): pass one, e.g. "
                                 "fair[fair['settings'] == 'table-i']")
    row = rows.iloc[0]
    if same_footing_s is None:
        return report(False, "", "find the column that is computed the way RESCO computes its figure")
    problem = _number(same_footing_s, "same_footing_s", low=0.0, low_open=True)
    if problem:
        return report(False, "", problem + " (seconds of delay per vehicle)")
    given = float(same_footing_s)
    close = lambda column: bool(np.isclose(given, float(row[column]), atol=0.05))  # noqa: E731
    hints = {"kit_heldout_mean_s": "that is the held-out mean: greedy, on demands nothing was tuned to, not "
                                   "RESCO's footing",
             "kit_heldout_median_s": "that is the held-out median, not RESCO's footing",
             "kit_last10_training_s": "that is the mean of the last 10 training episodes; RESCO publishes the "
                                      "best one",
             "resco_best_s": "that is RESCO's own figure: give the kit's beside it",
             "resco_last10_s": "that is RESCO's last-10 mean: give the kit's figure on RESCO's footing"}
    # two columns can agree within the tolerance (a held-out mean 0.03 s from the training best): the nearest
    # column decides, so that another column's exact figure is never taken for the answer
    distance = {c: abs(given - float(row[c])) for c in ["kit_best_training_s", *hints] if pd.notna(row[c])}
    nearest = min(distance, key=distance.get)
    if not close("kit_best_training_s") or nearest != "kit_best_training_s":
        hint = hints[nearest] if nearest != "kit_best_training_s" and close(nearest) else \
            "read the kit's training columns of that row: which one is a minimum over episodes?"
        if close("kit_best_training_s"):  # both within rounding: the digits decide
            hint += f" (your {given:g} is nearer it than the answer; give two decimals)"
        return report(False, "", hint)
    truth = bool(row["kit_best_training_s"] < row["resco_best_s"])
    if not isinstance(ahead, (bool, np.bool_)):
        return report(False, "", f"ahead = {ahead!r}: True or False, is the kit's figure below RESCO's best?")
    if bool(ahead) != truth:
        return report(False, "", f"compare {given:.2f} s with resco_best_s, {row['resco_best_s']:.2f} s")
    return report(True, f"on RESCO's footing {LABELS.get(method, method)} reached {row['kit_best_training_s']:.1f} s "
                        f"on {map_name} against RESCO's {row['resco_best_s']:.2f} s; held out, it is "
                        f"{row['kit_heldout_mean_s']:.1f} s (median {row['kit_heldout_median_s']:.1f})", "")


# ----------------------------------------------------------------------------- lesson 10
@_check
def lesson10_beat_webster(result, phrase: str) -> bool:
    """10.1: a controller of your own (a function of the Snapshot), scored on the intersection with the lesson's
    phrase on the round's demands and episode length (:func:`tsc_kit.classroom.challenge.round_settings`),
    below Webster's delay on the same secret demands."""
    from . import challenge

    if not isinstance(result, challenge.ChallengeResult):
        return report(False, "", f"result = {_shown(result)}: score your controller first, result = "
                                 "tsc_kit.challenge.score(my_controller, \"intersection\", PHRASE, ...)")
    if result.payload.get("phrase_digest") != challenge.phrase_digest(phrase):
        return report(False, "", "result was scored with another phrase: score it with the lesson's PHRASE")
    if result.scenario != "intersection":
        return report(False, "", f"result is on {result.scenario!r}: score it on 'intersection'")
    problem = challenge.off_round(result.payload, phrase)  # a score on one demand or a short episode does not count
    if problem:
        return report(False, "", f"result was {problem}")
    method = result.table.loc[result.name, "method"]
    if result.payload.get("kind") != "controller" or method in CONTROLLERS:
        what = f"the kit's {method!r}" if method in CONTROLLERS else f"a {result.payload.get('kind')}"
        return report(False, "", f"result scores {what}: submit a function of your own, snapshot -> green")
    webster = float(result.table.loc[LABELS["fixed-time"], "delay_s"])
    if not result.delay_s < webster:
        return report(False, "", f"{result.delay_s:.2f} s per vehicle is not below Webster's {webster:.2f} s: serve "
                                 "the phase whose lanes hold more halting vehicles (lesson 01's first policy)")
    return report(True, f"{result.delay_s:.2f} s per vehicle against Webster's {webster:.2f} s, on demands you "
                        "never saw", "")


@_check
def lesson10_beat_every_bar(names, table) -> bool:
    """10.2: the submissions of a leaderboard's `table` that beat every bar of their scenario, as a list of names."""
    expected = sorted(table.loc[table["bars beaten"] == table["bars"], "name"])
    if names is None:
        return report(False, "", "compare each row's 'bars beaten' with its 'bars': which names beat them all?")
    if isinstance(names, str) or not all(isinstance(n, str) for n in names):
        return report(False, "", f"names = {_shown(names)}: give a list of names, e.g. ['ada', 'max'] (or [])")
    given = sorted(set(names))
    unknown = [n for n in given if n not in set(table["name"])]
    if unknown:
        return report(False, "", f"{unknown} are not on the leaderboard; its names are {sorted(table['name'])}")
    if given != expected:
        extra, missing = sorted(set(given) - set(expected)), sorted(set(expected) - set(given))
        hint = [f"{extra} beat only some bars" if extra else "", f"{missing} beat every bar too" if missing else ""]
        return report(False, "", "; ".join(h for h in hint if h) + " (beating a bar: a lower mean delay_s)")
    return report(True, f"{expected} beat every bar" if expected else "nobody beat every bar", "")


CHECKS = {name: fn for name, fn in globals().items() if name.startswith("lesson")}
__all__ = ["CHECKS", "report", *CHECKS]
