"""A class challenge: score a student's submission on demands nobody has seen, beside bars to beat. Lesson 10.

:func:`score` runs what a student submits on a named scenario (:data:`SCENARIOS`): a controller (a function
``snapshot -> green`` or a controller name), a reward (the kit trains a DQN on it with a fixed small budget,
:data:`TRAIN_STEPS`, then evaluates it greedily) or a saved model (``.zip``). The demand seeds come from the
teacher's secret phrase (:func:`secret_seeds`: sha256 of the phrase and the scenario, in a range apart from
the training, validation and evaluation seeds), so nobody can tune to them. The bars to beat (:data:`BARS`:
Webster's fixed time, Max Pressure and the best agent the kit ships for the scenario) run on the same seeds.
The result prints the score (``delay_s``, the delay per vehicle, with the backlog beside it), draws a bar
chart and writes a submission file (JSON) with the phrase's digest (never the phrase), the seeds' digest
(never the seeds), the rows and a digest of its own content.

:func:`leaderboard` ranks a folder of submission files and refuses a file that was edited (its content
digest does not match) or scored with another phrase, other seeds or other settings. The digest shows an
edit; it is not a signature (anyone who has the code can recompute it), which is why the teacher keeps the
phrase until the scoring: see ``notebooks/CHALLENGE_GUIDE.md``.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ..checkpoints import VALIDATION_SEEDS
from ..controllers import CONTROLLERS
from ..env import EVAL_SEEDS
from ..env_factory import scenario_env
from ..evaluate import evaluate
from ..reporting.methods import LABELS, style
from ..rewards import REWARDS, get_reward, reward_key
from ..sim.paths import _installed_or_repository
from ..sim.simulation import TRAIN_SEEDS_BELOW
from ..state import Snapshot
from .fast import pick

FORMAT = "tsc_kit challenge submission v1"
SECRET_SEEDS_FROM = 3 * TRAIN_SEEDS_BELOW  # 3,000,000: above training (< 1e6), evaluation (1e6..), validation (2e6..)
SECRET_SEEDS_SPAN = 1_000_000_000  # seeds in [3e6, 1.003e9): SUMO takes seeds below 2**31
N_SEEDS = 5  # demands per score
FAST_ROUND = (2, 300)  # fast mode's round (TSC_KIT_FAST=1, CI): demands per score, episode length (s)
TRAIN_STEPS = 4_000  # a reward's fixed budget: decisions of training (20 episodes of the intersection's 1000 s)
METRICS_KEPT = ("delay_s", "backlog", "throughput", "waiting_time_s", "travel_time_s", "co2_g")
STUDENT_COLOUR = "#2ca02c"  # every submission's bar
NO_AGENT = ("no shipped agent for this scenario here: its checkpoints are in a clone of the kit (results/); the bars "
            "are Webster and Max Pressure")


def _results_of(study: str):
    """A shipped study's folder: a wheel's, or a clone's results/."""
    return _installed_or_repository("results", study)


@dataclass(frozen=True)
class Scenario:
    """A challenge's scenario: the keywords of :func:`tsc_kit.evaluate` and where its best shipped agent is
    (``agents``: (results folder, its csv, its checkpoints folder, the agents' env options))."""

    title: str
    keywords: dict
    agents: tuple = ()
    resco_map: str | None = None

    def env_keywords(self, episode_s: int | None = None) -> dict:
        """The keywords of evaluate / make_env (a RESCO map's files found now: a missing extra says so)."""
        keywords = dict(self.keywords)
        if self.resco_map is not None:
            from ..sim.resco_maps import resco_scenario

            keywords = {**resco_scenario(self.resco_map), **keywords}
        if episode_s is not None:
            keywords["episode_s"] = int(episode_s)
        return keywords


SCENARIOS = {
    "intersection": Scenario(
        "the paper's intersection, heterogeneous traffic at demand x1.0, 1000 s",
        {"traffic": "heterogeneous", "demand_scale": 1.0, "episode_s": 1000},
        (("regimes", "heterogeneous.csv", "checkpoints/heterogeneous", {}),)),
    "intersection-x1.3": Scenario(
        "the paper's intersection, heterogeneous traffic at demand x1.3, 1000 s",
        {"traffic": "heterogeneous", "demand_scale": 1.3, "episode_s": 1000},
        (("regimes", "heterogeneous_x1.3.csv", "checkpoints/heterogeneous_x1.3", {}),)),
    # RESCO's hour (7:00-8:00) is too long for a class: its first 15 minutes
    "cologne1": Scenario(
        "RESCO's cologne1 (a real signal of Cologne, its own route file), the first 15 minutes of 7:00-8:00",
        {"episode_s": 900},
        (("resco_recipe", "cologne1.csv", "checkpoints/cologne1", {"observation": "resco"}),
         ("resco", "cologne1.csv", "checkpoints/cologne1", {})),
        resco_map="cologne1"),
}
BARS = ("fixed-time", "max-pressure")  # and the scenario's best shipped agent


# ----------------------------------------------------------------------------- checks and digests
def check_scenario(scenario: str) -> Scenario:
    if scenario not in SCENARIOS:
        raise ValueError(f"unknown challenge scenario {scenario!r}; choose one of {list(SCENARIOS)}.")
    return SCENARIOS[scenario]


def check_phrase(phrase) -> str:
    if not isinstance(phrase, str) or not phrase.strip():
        raise ValueError("the challenge needs the teacher's secret phrase (a non-empty text, e.g. "
                         "phrase='blue tram at noon'; on the command line --phrase or TSC_KIT_PHRASE): it "
                         f"chooses the demands, so nobody can tune to them. Got {phrase!r}.")
    return phrase


def round_settings(scenario: str) -> tuple[int, int]:
    """(demands per score, episode length in s) of a round on `scenario`: N_SEEDS and the scenario's own
    episode; in fast mode :data:`FAST_ROUND`. What lesson 10 scores with, and what its check asks for."""
    return pick(fast=FAST_ROUND, full=(N_SEEDS, int(check_scenario(scenario).keywords["episode_s"])))


def off_round(payload: dict, phrase: str) -> str | None:
    """None if a submission (a result's ``payload``) was scored on the round's demands and episode length
    (:func:`round_settings`, the seeds of `phrase`), else what differs and how to score it again."""
    scenario, settings = payload["scenario"], payload.get("settings", {})
    n_seeds, episode_s = round_settings(scenario)
    if settings.get("n_seeds") != n_seeds:
        return (f"scored on {settings.get('n_seeds')} demand(s), the round's are {n_seeds}: score it again "
                f"with seeds={n_seeds} (the lesson's SEEDS)")
    if settings.get("episode_s") != episode_s:
        return (f"scored on episodes of {settings.get('episode_s')} s, the round's are {episode_s} s: score it "
                f"again with episode_s={episode_s} (the lesson's EPISODE_S)")
    if payload.get("seeds_digest") != seeds_digest(secret_seeds(phrase, scenario, n_seeds)):
        return "scored on other demands than the phrase's: score it again with the lesson's PHRASE"
    return None


def sha256(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def phrase_digest(phrase: str) -> str:
    """What a submission file carries instead of the phrase."""
    return sha256(f"tsc_kit challenge phrase|{check_phrase(phrase)}")


def secret_seeds(phrase: str, scenario: str, n: int = N_SEEDS) -> list[int]:
    """`n` distinct demand seeds of `scenario` from the phrase: sha256 of both, read 4 bytes at a time, in
    [SECRET_SEEDS_FROM, SECRET_SEEDS_FROM + SECRET_SEEDS_SPAN), apart from every seed the kit trains,
    validates or evaluates on."""
    check_scenario(scenario)
    if int(n) < 1:
        raise ValueError(f"n={n}: give a number of demands >= 1.")
    seeds, counter = [], 0
    while len(seeds) < n:
        text = f"tsc_kit challenge seeds|{scenario}|{counter}|{check_phrase(phrase)}"
        digest = hashlib.sha256(text.encode("utf-8")).digest()
        for k in range(0, len(digest), 4):
            seed = SECRET_SEEDS_FROM + int.from_bytes(digest[k:k + 4], "big") % SECRET_SEEDS_SPAN
            if seed not in seeds and len(seeds) < n:
                seeds.append(seed)
        counter += 1
    assert not set(seeds) & {*EVAL_SEEDS, *VALIDATION_SEEDS} and min(seeds) >= TRAIN_SEEDS_BELOW
    return seeds


def seeds_digest(seeds) -> str:
    return sha256("tsc_kit challenge seeds|" + ",".join(map(str, seeds)))


def content_digest(payload: dict) -> str:
    """The digest of a submission's content: every field but ``content_digest`` itself, as canonical JSON."""
    body = {k: v for k, v in payload.items() if k != "content_digest"}
    return sha256(json.dumps(body, sort_keys=True, separators=(",", ":")))


# ----------------------------------------------------------------------------- what a student submits
def test_snapshots(env) -> list[Snapshot]:
    """Hand-built snapshots of `env`'s intersection (no SUMO): empty, and busy on every green, for the checks."""
    scene, rng = env.intersection, np.random.default_rng(0)
    n_in, n_out, n_green = len(scene.in_lanes), len(scene.out_lanes), len(scene.greens)
    empty = dict(veh_lane=np.zeros(0, int), speed=np.zeros(0), mass=np.zeros(0), waiting=np.zeros(0))
    snapshots = []
    for vehicles in (0, 3 * n_in):
        lanes = rng.integers(0, n_in, vehicles)
        busy = dict(veh_lane=lanes, speed=np.where(rng.random(vehicles) < 0.5, 0.0, rng.uniform(1, 14, vehicles)),
                    mass=np.full(vehicles, 1500.0), waiting=rng.uniform(0, 60, vehicles))
        for green in range(n_green):
            snapshots.append(Snapshot(
                time_s=100.0, green=green, n_green=n_green, green_time_s=10.0, min_green_ok=True,
                lane_capacity=np.asarray(scene.in_capacity, float), out_vehicles=np.zeros(n_out, int),
                out_halting=np.zeros(n_out, int), **(busy if vehicles else empty),
                veh_type=("passenger",) * vehicles, veh_id=tuple(f"v{k}" for k in range(vehicles)),
                out_capacity=np.asarray(scene.out_capacity, float), lane_co2_g=np.zeros(n_in),
                resco_seen=np.ones(vehicles, bool), resco_wait=np.zeros(vehicles)))
    return snapshots


def describe(snapshot: Snapshot) -> str:
    return f"a test snapshot (green {snapshot.green}, {len(snapshot.speed)} vehicles)"


def check_policy(policy, env) -> None:
    """A function ``snapshot -> green`` checked on hand-built snapshots before SUMO starts: it must return a
    green phase of the scenario, 0..n_green-1."""
    name = getattr(policy, "__name__", "your policy")
    for snapshot in test_snapshots(env):
        try:
            green = policy(snapshot)
        except Exception as error:
            raise ValueError(f"policy {name} raised {type(error).__name__}: {error} on {describe(snapshot)}. "
                             "Make it return a green phase for every snapshot, an empty intersection too.") from error
        value = np.asarray(green)
        whole = value.size == 1 and np.issubdtype(value.dtype, np.integer) and not isinstance(green, bool)
        if not whole or not 0 <= int(value.reshape(-1)[0]) < snapshot.n_green:
            reward = " If it is a reward, say so: kind='reward' (--kind reward)." if not whole else ""
            raise ValueError(f"policy {name} returned {green!r} on {describe(snapshot)}: a green phase here is a "
                             f"whole number in 0..{snapshot.n_green - 1} (snapshot.n_green = {snapshot.n_green})."
                             + reward)


def check_reward(reward, env) -> None:
    """A reward ``f(now, before)`` (or ``f(now)``) checked on hand-built snapshots before training starts: it
    must return a finite number, an empty intersection too."""
    function, name = get_reward(reward), getattr(reward, "__name__", "your reward")
    snapshots = test_snapshots(env)
    for now, before in zip(snapshots, [snapshots[0], *snapshots[:-1]]):
        try:
            value = float(function(now, before))
        except Exception as error:
            raise ValueError(f"reward {name} raised {type(error).__name__}: {error} on {describe(now)}. "
                             "A reward must return a number for every step, an empty intersection too "
                             "(divide by max(n, 1), not n).") from error
        if not math.isfinite(value):
            raise ValueError(f"reward {name} returned {value} on {describe(now)}: give a finite number.")


def kind_of(submission, kind: str | None = None) -> str:
    """``"controller"``, ``"reward"`` or ``"model"``: a controller name or a one-argument function is a
    controller, a reward name or a two-argument ``f(now, before)`` a reward, a .zip or an SB3 model a model
    (``kind=`` says it for a one-argument reward)."""
    kinds = ("controller", "reward", "model")
    if kind is not None:
        if kind not in kinds:
            raise ValueError(f"kind={kind!r}: choose one of {list(kinds)}.")
        return kind
    if isinstance(submission, str) and submission in CONTROLLERS:
        return "controller"
    if isinstance(submission, (str, Path)):
        if str(submission).endswith(".zip") or Path(submission).is_file():
            return "model"
        reward_key(str(submission))  # an unknown name: the rewards' did-you-mean
        return "reward"
    if hasattr(submission, "predict"):
        return "model"
    if callable(submission):
        from ..rewards import _one_required_argument

        if any(submission is reward for reward in REWARDS.values()):  # the kit's own f(now, before=None)
            return "reward"
        return "controller" if _one_required_argument(submission) else "reward"
    raise TypeError(f"cannot score a {type(submission).__name__}: submit a function snapshot -> green (a "
                    "controller), a reward f(now, before), or a saved model (.zip).")


def model_observation(model, keywords: dict) -> str:
    """The observation ("kit" or "resco") whose shape the model was trained on, in this scenario."""
    from ..models import load_model

    model = load_model(model) if isinstance(model, (str, Path)) else model
    shapes = {}
    for observation in ("kit", "resco"):
        env = scenario_env(**{**keywords, "observation": observation})
        shapes[observation] = env.observation_space.shape
        env.close()
        if env.observation_space.shape == model.observation_space.shape:
            return observation
    raise ValueError(f"the model takes observations of shape {model.observation_space.shape}; this scenario's are "
                     f"{shapes['kit']} (the kit's) or {shapes['resco']} (RESCO's): was it trained on another "
                     "intersection?")


# ----------------------------------------------------------------------------- the bars
def best_agent(scenario: str) -> dict | None:
    """The best agent the kit ships for `scenario` (the lowest mean delay_s on the kit's evaluation seeds of
    its study, among the agents that learned and whose checkpoint is here): {method, train_seed, path, options,
    study}, or None."""
    best = None
    for study, csv, folder, options in check_scenario(scenario).agents:
        folder_of = _results_of(study)
        table = folder_of / csv
        if not table.is_file():
            continue
        rows = pd.read_csv(table).dropna(subset=["train_seed"])
        if "learned" in rows:
            rows = rows[rows["learned"].astype(str) == "True"]
        for (method, seed), delay in rows.groupby(["method", "train_seed"])["delay_s"].mean().items():
            path = folder_of / folder / f"{method}_seed{int(seed)}.zip"
            if path.is_file() and (best is None or delay < best["published_delay_s"]):
                best = {"method": method, "train_seed": int(seed), "path": str(path), "options": options,
                        "study": f"results/{study}", "published_delay_s": float(delay)}
    return best


_BARS = {}  # (scenario, seeds, episode_s) -> the bars' rows: deterministic, so computed once per process


def bar_rows(scenario: str, seeds: list[int], keywords: dict) -> pd.DataFrame:
    key = (scenario, tuple(seeds), keywords.get("episode_s"))
    if key not in _BARS:
        parts = [evaluate(bar, seeds=seeds, **keywords).rows.assign(name=LABELS[bar], kind="bar") for bar in BARS]
        agent = best_agent(scenario)
        if agent is not None:
            label = f"best shipped agent: {LABELS.get(agent['method'], agent['method'])}, seed {agent['train_seed']}"
            rows = evaluate(agent["path"], seeds=seeds, name=agent["method"], **keywords, **agent["options"]).rows
            parts.append(rows.assign(name=label, kind="bar"))
        _BARS[key] = pd.concat(parts, ignore_index=True)
    return _BARS[key].copy()


# ----------------------------------------------------------------------------- scoring
@dataclass(eq=False)
class ChallengeResult:
    """What :func:`score` returns: the episodes (``rows``: the submission's and the bars'), the summary
    ``table``, the bar chart ``figure``, the submission file ``path`` and, for a reward, the ``model`` trained on it."""

    name: str
    scenario: str
    rows: pd.DataFrame
    table: pd.DataFrame
    figure: object = None
    path: Path | None = None
    model: object = None
    payload: dict = field(default_factory=dict, repr=False)

    @property
    def delay_s(self) -> float:
        """The score: the submission's mean delay per vehicle (s; lower is better)."""
        return float(self.table.loc[self.name, "delay_s"])

    def summary(self) -> str:
        mine = self.table.loc[self.name]
        bars = self.table[self.table["kind"] == "bar"]
        beaten = [n for n, row in bars.iterrows() if mine["delay_s"] < row["delay_s"]]
        lines = [f"{self.name} on {self.scenario}: delay {mine['delay_s']:.2f} s per vehicle (lower is better), "
                 f"backlog {mine['backlog']:.1f} vehicles, over {len(self.rows['episode'].unique())} secret demands.",
                 f"It beats {len(beaten)} of {len(bars)} bars" + (f": {', '.join(beaten)}." if beaten else "."),
                 "", summary_text(self.table)]
        if not any(n.startswith("best shipped agent") for n in bars.index):
            lines += [NO_AGENT + "."]
        if self.path is not None:
            lines += ["", f"submission file: {self.path}"]
        return "\n".join(lines)

    def __repr__(self) -> str:
        return self.summary()


def summary_text(table: pd.DataFrame) -> str:
    shown = table[["delay_s", "delay_std", "backlog", "throughput"]].rename(columns={
        "delay_s": "delay (s/veh)", "delay_std": "± std", "backlog": "backlog (veh)", "throughput": "throughput (veh)"})
    return shown.to_string(float_format=lambda v: f"{v:.2f}") + \
        "\n± std: over the demands; backlog: vehicles that were due but never entered (keeping them out lowers delay)"


def summarize(rows: pd.DataFrame) -> pd.DataFrame:
    """One row per name (mean over the demands), the lowest delay first."""
    table = rows.groupby("name", sort=False).agg(
        method=("method", "first"), kind=("kind", "first"), delay_s=("delay_s", "mean"),
        delay_std=("delay_s", "std"), backlog=("backlog", "mean"), throughput=("throughput", "mean"))
    return table.fillna({"delay_std": 0.0}).sort_values("delay_s")


def score(submission, scenario: str = "intersection", phrase: str | None = None, *, name: str = "student",
          kind: str | None = None, seeds: int = N_SEEDS, episode_s: int | None = None,
          train_steps: int = TRAIN_STEPS, out: str | Path | None = None, plot: bool = True) -> ChallengeResult:
    """Score `submission` on `scenario` over `seeds` demands chosen by the teacher's `phrase`, beside the bars.

    `submission`: a function ``snapshot -> green`` or a controller name (a controller), a reward ``f(now,
    before)`` or a reward name (the kit trains ``train_agent("dqn", reward, ...)`` for `train_steps` decisions
    on training demands, then runs its chosen checkpoint greedily; ``kind="reward"`` for a one-argument reward),
    or a saved model (the path of a ``.zip``, or an SB3 model). `episode_s` shortens the episodes (a test's).
    Writes the submission file to `out` (default ``<name>_<scenario>.json`` here); ``out=False``: none.
    Every input is checked before SUMO starts.
    """
    spec, phrase = check_scenario(scenario), check_phrase(phrase)
    kind = kind_of(submission, kind)
    if not isinstance(name, str) or not name.strip():
        raise ValueError(f"name={name!r}: give the student's (or team's) name, shown on the leaderboard.")
    if name in {*map(LABELS.get, BARS)} or name.startswith("best shipped agent"):
        raise ValueError(f"name={name!r} is the name of a bar to beat; choose another.")
    if kind == "model" and isinstance(submission, (str, Path)) and not Path(submission).is_file():
        raise FileNotFoundError(f"no saved model at {submission}: give the path of the .zip that model.save() wrote.")
    if int(train_steps) < 1:
        raise ValueError(f"train_steps={train_steps}: give a positive number of training decisions.")
    path = None if out is False else Path(out if out is not None else f"{name}_{scenario}.json".replace(" ", "_"))
    if path is not None and path.suffix != ".json":
        raise ValueError(f"out={str(out)!r}: the submission file is JSON; give a path ending in .json.")
    keywords = spec.env_keywords(episode_s)
    chosen = secret_seeds(phrase, scenario, seeds)
    env = scenario_env(**keywords)  # reads the net; SUMO starts at reset(), never here
    env.close()
    options = {}
    if kind == "controller" and callable(submission) and not hasattr(submission, "act"):
        check_policy(submission, env)
    if kind == "reward":
        check_reward(submission, env)
    if kind == "model":
        options = {"observation": model_observation(submission, keywords)}

    if kind == "reward":
        from ..train import train_agent

        traffic = keywords.pop("traffic", None)
        result = train_agent("dqn", submission, traffic, 0, int(train_steps), env_options=keywords,
                             curve_seeds=(), progress_bar=False)
        keywords["traffic"] = traffic
        policy, method = result.model, result.method
        trained = result.model
    else:
        policy, trained = submission, None
        method = submission if isinstance(submission, str) and submission in CONTROLLERS else "submission"
    mine = evaluate(policy, seeds=chosen, name=method, **keywords, **options).rows.assign(name=name, kind=kind)
    rows = pd.concat([mine, bar_rows(scenario, chosen, keywords)], ignore_index=True)
    rows["episode"] = rows["eval_seed"].map({s: k for k, s in enumerate(chosen)})
    rows = rows.drop(columns="eval_seed")  # the file never shows the secret seeds
    table = summarize(rows)
    payload = submission_payload(name, scenario, kind, phrase, chosen, keywords, int(train_steps), rows)
    result = ChallengeResult(name, scenario, rows, table, model=trained, payload=payload)
    if plot:
        result.figure = plot_result(result)
    if path is not None:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(payload, indent=1, sort_keys=True) + "\n")
        result.path = path
    return result


def submission_payload(name, scenario, kind, phrase, seeds, keywords, train_steps, rows) -> dict:
    settings = {"episode_s": int(keywords["episode_s"]), "n_seeds": len(seeds),
                "train_steps": train_steps if kind == "reward" else None}
    columns = ["name", "kind", "method", "episode", *METRICS_KEPT]
    payload = {"format": FORMAT, "name": name, "scenario": scenario, "kind": kind,
               "phrase_digest": phrase_digest(phrase), "seeds_digest": seeds_digest(seeds), "settings": settings,
               "rows": json.loads(rows[columns].to_json(orient="records", double_precision=15))}
    return {**payload, "content_digest": content_digest(payload)}


def plot_result(result: ChallengeResult):
    """The submission's mean delay beside the bars', one labelled bar each (± std), the backlog written above.
    A matplotlib Figure, not pyplot's: a notebook shows it once, where the cell displays it (``result.figure``)."""
    from matplotlib.figure import Figure

    table = result.table
    fig = Figure(figsize=(1.6 + 1.5 * len(table), 3.6))
    ax = fig.subplots()
    colours = [STUDENT_COLOUR if row["kind"] != "bar" else style(row["method"]).get("color", "#444444")
               for _, row in table.iterrows()]
    x = np.arange(len(table))
    ax.bar(x, table["delay_s"], yerr=table["delay_std"], color=colours, capsize=4)
    for k, (_, row) in enumerate(table.iterrows()):
        ax.annotate(f"{row['delay_s']:.1f} s\nbacklog {row['backlog']:.0f}", (k, row["delay_s"] + row["delay_std"]),
                    textcoords="offset points", xytext=(0, 3), ha="center", va="bottom", fontsize=8)
    ax.set_xticks(x, [n.replace(": ", ":\n").replace(", seed", "\nseed") for n in table.index], fontsize=8)
    ax.set_ylabel("delay per vehicle (s)")
    ax.set_ylim(0, float((table["delay_s"] + table["delay_std"]).max()) * 1.3)
    ax.set_title(f"{result.name} on {result.scenario} (lower is better)", fontsize=10)
    fig.tight_layout()
    return fig


# ----------------------------------------------------------------------------- the leaderboard
@dataclass(eq=False)
class Leaderboard:
    """What :func:`leaderboard` returns: the ranked ``table`` (one row per submission and scenario) and ``figure``."""

    table: pd.DataFrame
    figure: object = None

    def __repr__(self) -> str:
        return self.table.to_string(float_format=lambda v: f"{v:.2f}")


def read_submission(path: Path) -> dict:
    try:
        payload = json.loads(Path(path).read_text())
    except (OSError, ValueError) as error:
        raise ValueError(f"{path}: not a challenge submission ({error}).") from None
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise ValueError(f"{path}: not a challenge submission (no format {FORMAT!r}).")
    if payload.get("content_digest") != content_digest(payload):
        raise ValueError(f"{path}: refused, the file was edited after scoring (its content digest does not match "
                         "its content). Score the submission again with tsc_kit.challenge.score.")
    return payload


def leaderboard(folder: str | Path, phrase: str | None = None, *, digest: str | None = None,
                plot: bool = True) -> Leaderboard:
    """Rank the submission files (``*.json``) in `folder`: by scenario, the lowest mean delay first.

    Pass the teacher's `phrase` (every file's phrase digest and seeds are checked against it), or only its
    digest (``digest=``, from :func:`phrase_digest`: the phrase is checked, and each scenario's files must
    share one set of seeds). A file that was edited, or scored with another phrase, other seeds or other
    settings, is refused with an error naming it and why.
    """
    expected = phrase_digest(phrase) if phrase is not None else digest
    if not expected:
        raise ValueError("leaderboard() needs the teacher's phrase (phrase='...') or its digest (digest='...'), "
                         "to refuse submissions scored on other demands.")
    files = sorted(Path(folder).glob("*.json"))
    if not files:
        raise FileNotFoundError(f"no submission files (*.json) in {folder}: each student's score() writes one.")
    payloads = {path: read_submission(path) for path in files}
    for path, payload in payloads.items():
        if payload["phrase_digest"] != expected:
            raise ValueError(f"{path}: refused, scored with another phrase (its phrase digest is "
                             f"{payload['phrase_digest'][:12]}..., the class's {expected[:12]}...).")
        if payload["scenario"] not in SCENARIOS:
            raise ValueError(f"{path}: refused, unknown scenario {payload['scenario']!r}.")
    for scenario in sorted({p["scenario"] for p in payloads.values()}):
        check_alike(scenario, {path: p for path, p in payloads.items() if p["scenario"] == scenario}, phrase)
    table = pd.concat([ranked(path, p) for path, p in payloads.items()], ignore_index=True)
    bars = pd.concat([summarize(pd.DataFrame(p["rows"])).reset_index().assign(scenario=p["scenario"])
                      for p in payloads.values()]).query("kind == 'bar'").drop_duplicates(["scenario", "name"])
    table["bars beaten"] = [int((bars.loc[bars["scenario"] == row["scenario"], "delay_s"] > row["delay_s"]).sum())
                            for _, row in table.iterrows()]
    table["bars"] = table["scenario"].map(bars.groupby("scenario").size())
    table["rank"] = table.groupby("scenario")["delay_s"].rank(method="min").astype(int)
    table = table.sort_values(["scenario", "rank"]).reset_index(drop=True)
    board = Leaderboard(table[["scenario", "rank", "name", "kind", "delay_s", "delay_std", "backlog",
                               "throughput", "bars beaten", "bars", "file"]])
    if plot:
        board.figure = plot_leaderboard(board.table, bars)
    return board


def check_alike(scenario: str, payloads: dict, phrase: str | None) -> None:
    """The files of one scenario: scored on the phrase's seeds (or, with a digest only, all on one set of
    seeds), with the same episode length and number of demands (the most common ones)."""
    alike = lambda p: json.dumps({**p["settings"], "train_steps": None}, sort_keys=True)  # budget: rewards only
    usual = Counter(alike(p) for p in payloads.values()).most_common(1)[0][0]
    seeds = Counter(p["seeds_digest"] for p in payloads.values()).most_common(1)[0][0]
    for path, p in payloads.items():
        if phrase is not None:
            seeds = seeds_digest(secret_seeds(phrase, scenario, p["settings"]["n_seeds"]))
        if p["seeds_digest"] != seeds:
            raise ValueError(f"{path}: refused, scored on other demands than the class's for {scenario} (its "
                             "seeds digest does not match the seeds of the class's phrase).")
        if alike(p) != usual:
            raise ValueError(f"{path}: refused, scored with settings {p['settings']}; the class's are {usual} "
                             "(everyone scores on the same episode length and number of demands).")


def ranked(path: Path, payload: dict) -> pd.DataFrame:
    """The submission's own line of the leaderboard (its mean over the demands)."""
    table = summarize(pd.DataFrame(payload["rows"])).reset_index()
    return table[table["kind"] != "bar"].assign(scenario=payload["scenario"], file=Path(path).name)


def plot_leaderboard(table: pd.DataFrame, bars: pd.DataFrame):
    """One panel per scenario: the submissions' delays as bars, the bars to beat as vertical lines. A matplotlib
    Figure, not pyplot's: a notebook shows it once, where the cell displays it (``board.figure``)."""
    from matplotlib.figure import Figure

    scenarios = list(dict.fromkeys(table["scenario"]))
    height = 1.8 + 0.4 * table.groupby("scenario").size().max()
    fig = Figure(figsize=(9, height * len(scenarios)))
    axes = fig.subplots(len(scenarios), 1, squeeze=False)
    for ax, scenario in zip(axes[:, 0], scenarios):
        mine = table[table["scenario"] == scenario].iloc[::-1]
        ax.barh(mine["name"], mine["delay_s"], xerr=mine["delay_std"], color=STUDENT_COLOUR, capsize=3)
        for _, bar in bars[bars["scenario"] == scenario].iterrows():
            ax.axvline(bar["delay_s"], label=f"{bar['name']}: {bar['delay_s']:.1f} s", linewidth=2,
                       **style(bar["method"]))
        ax.set_xlabel("delay per vehicle (s), lower is better")
        ax.set_title(f"{scenario}: {len(mine)} submission(s)", fontsize=10)
        ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5), title="bars to beat",
                  title_fontsize=7)
    fig.tight_layout()
    return fig
