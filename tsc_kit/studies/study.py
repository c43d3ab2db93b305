"""What a study is: its declaration (scenarios, methods, seeds, demands, budget) and its cells. Lessons 05, 07, 08.

A :class:`Study` says what runs: scenarios (the kit's intersection or a network, a traffic mix, a
demand level), methods (controllers, or an algorithm trained on a reward), training seeds,
evaluation demands and the training budget. The paper grid (:mod:`tsc_kit.studies.experiments`), the
regime study (:mod:`tsc_kit.studies.regimes`) and the network studies (:mod:`tsc_kit.studies.network_study`) are
declarations of it; so is your own::

    study = Study("mine", scenarios=grid(traffics=["heterogeneous"], levels=[1.0, 1.3]),
                  methods=["max-pressure", "dqn-momentum", "dqn-queue"], train_seeds=(0, 1, 2))
    tsc_kit.studies.engine.run_study(study, "runs/mine", jobs=2)

Every (scenario, method, training seed) is a :class:`Cell`; each scenario also gets one cell of
constant-action policies, against which every agent is checked. :mod:`tsc_kit.studies.engine` runs the cells
and writes the results; :mod:`tsc_kit.studies.report` writes the report. ``run.json`` of a results folder
holds the declaration (:func:`declaration`), from which :func:`load_study` rebuilds it.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import pandas as pd

from ..checkpoints import CHECKPOINT_EVERY
from ..controllers import CONTROLLERS
from ..env import EVAL_SEEDS
from ..independent import IDQN
from ..reporting.methods import label
from ..settings import ALGO_DEFAULTS
from ..sim.resco_maps import MAPS as RESCO_MAPS
from ..sim.resco_maps import resco_scenario

TRAFFICS = ("homogeneous", "heterogeneous")
KEYS = ("net", "traffic", "demand_scale")  # the columns that name a scenario in every table


# ----------------------------------------------------------------------------- the declaration
ROUTE_FILE = "route-file"  # the traffic of a scenario whose files bring their own demand (RESCO's maps)


@dataclass(frozen=True)
class Scenario:
    """Where policies run: the kit's intersection (``net=None``) or a network, a mix, a demand level.

    `options` are more keywords of make_env / make_network_env (a map's files and timings, e.g.
    :func:`tsc_kit.resco_scenario`, which a RESCO map's name in `net` brings by itself); with files of
    its own, `net` is only the scenario's name and ``traffic=ROUTE_FILE`` runs the route file's
    vehicles. ``agents=False``: controllers only here; a tuple of method names: only those agents.
    """

    traffic: str = "homogeneous"
    demand_scale: float = 1.0
    net: str | None = None
    episode_s: int = 1000
    options: tuple[tuple[str, object], ...] = ()
    agents: bool | tuple[str, ...] = True  # False: controllers only; a tuple: only these trained methods
    train_steps: int | None = None  # the training budget here, if not the study's total_timesteps

    @property
    def key(self) -> str:
        """Its name in files: ``heterogeneous``, ``heterogeneous_x1.3``, ``arterial3_homogeneous``, ``cologne3``."""
        level = "" if self.demand_scale == 1.0 else f"_x{self.demand_scale:g}"
        traffic = "" if self.traffic == ROUTE_FILE else self.traffic
        return "_".join(p for p in (self.net, traffic) if p) + level

    @property
    def env_traffic(self) -> str | None:
        """The traffic= of the environment (None: the route file's own vehicles)."""
        return None if self.traffic == ROUTE_FILE else self.traffic

    @property
    def env_options(self) -> dict:
        options = {"episode_s": self.episode_s, **dict(self.options)}
        if self.net in RESCO_MAPS:  # a RESCO map: its files and settings, found on this machine
            options = {**resco_scenario(self.net), **options}
        if self.demand_scale != 1.0:
            options["demand_scale"] = self.demand_scale
        if self.net and not {"net_file", "sumocfg"} & set(options):
            options["net"] = self.net
        return options

    @property
    def columns(self) -> dict:
        return {"net": self.net or "intersection", "traffic": self.traffic, "demand_scale": self.demand_scale}

    @property
    def one_signal(self) -> bool:
        """True when the scenario is known to have one signal (the kit's intersection, a one-signal RESCO map)."""
        return self.net is None or (self.net in RESCO_MAPS and RESCO_MAPS[self.net][3] == 1)


def grid(traffics: Sequence[str] = TRAFFICS, levels: Sequence[float] = (1.0,), nets: Sequence[str | None] = (None,),
         episode_s: int = 1000) -> tuple[Scenario, ...]:
    """Every (net, traffic, demand level) as a Scenario."""
    return tuple(Scenario(t, float(level), net, episode_s) for net in nets for level in levels for t in traffics)


@dataclass(frozen=True)
class Method:
    """A controller (``algo=None``) or an algorithm trained on a reward, with its training options.

    ``algo="idqn"`` (``"idqn-waiting"``) trains one DQN per signal of a network
    (:func:`tsc_kit.independent.train_independent`, RESCO's IDQN); ``"dqn"`` on a network trains one
    policy shared by every signal.
    """

    name: str
    algo: str | None = None
    reward: str | None = None
    options: tuple[tuple[str, object], ...] = ()  # keywords of train_agent, e.g. (("normalize_reward", True),)

    @property
    def trained(self) -> bool:
        return self.algo is not None

    def applies(self, scenario: Scenario) -> bool:
        """The mass-blind ``speed`` reward *is* the momentum with cars only: it runs where masses differ."""
        if self.trained and (not scenario.agents or (isinstance(scenario.agents, tuple)
                                                    and self.name not in scenario.agents)):
            return False
        return not (self.reward == "speed" and scenario.traffic in ("homogeneous", ROUTE_FILE))


def method(spec: str | Method, **options) -> Method:
    """``"max-pressure"`` -> a controller; ``"dqn-momentum"`` / ``"ppo-co2"`` / ``"idqn-waiting"`` (one DQN
    per signal) -> an algorithm and a reward; `options` go to :func:`tsc_kit.train_agent` or
    :func:`tsc_kit.independent.train_independent` (``normalize_reward=True``...)."""
    if isinstance(spec, Method):
        return spec
    if spec in CONTROLLERS:
        return Method(spec)
    algo, _, reward = spec.partition("-")
    if algo not in (*ALGO_DEFAULTS, IDQN) or not reward:
        raise ValueError(f"unknown method {spec!r}: a controller ({', '.join(CONTROLLERS)}) or "
                         f"<algo>-<reward> with algo one of {[*ALGO_DEFAULTS, IDQN]}, e.g. 'dqn-momentum' "
                         f"('{IDQN}-waiting': one DQN per signal of a network).")
    return Method(spec, algo, reward, tuple(sorted(options.items())))


@dataclass(frozen=True)
class Study:
    """What a study runs. Every trained method trains `total_timesteps` per training seed and is
    evaluated greedily on `eval_seeds`; `train_options` go to every trained method (a Method's own
    options override them)."""

    name: str
    scenarios: tuple[Scenario, ...]
    methods: tuple[Method, ...]
    train_seeds: tuple[int, ...] = (0, 1, 2, 3, 4)
    eval_seeds: tuple[int, ...] = EVAL_SEEDS
    total_timesteps: int = 20_000
    checkpoint_every: int = CHECKPOINT_EVERY  # training episodes between checkpoints (learning-curve points)
    curve_seeds: tuple[int, ...] = EVAL_SEEDS[:2]
    train_options: tuple[tuple[str, object], ...] = ()
    validation_seeds: tuple[int, ...] = ()  # () keeps each agent's final weights (tsc_kit.checkpoints)
    series: bool = False  # keep the per-second curves of the evaluation episodes
    per_intersection: bool = False  # keep each signal's metrics (networks)
    pairs: tuple[tuple[str, str], ...] = ()  # the paired comparisons of the report
    pair_metrics: tuple[str, ...] = ("delay_s", "co2_per_trip_g", "throughput")
    claims: bool = False  # check the paper's claims (lesson 05) in each scenario
    purpose: str = ""
    labels: tuple[tuple[str, str], ...] = ()  # method -> row name, beside tsc_kit.LABELS
    preset: str = ""  # the name of its size (smoke, class, full...), if it has one

    def __post_init__(self):
        object.__setattr__(self, "methods", tuple(method(m) for m in self.methods))
        for name in ("scenarios", "train_seeds", "eval_seeds", "curve_seeds", "validation_seeds", "pairs",
                     "pair_metrics"):
            object.__setattr__(self, name, tuple(getattr(self, name)))
        names = [m.name for m in self.methods]
        if len(set(names)) != len(names):
            raise ValueError(f"study {self.name!r} names a method twice: {names}.")
        for a, b in self.pairs:
            for m in (a, b):
                if m not in names:
                    raise ValueError(f"pair ({a!r}, {b!r}) names {m!r}, which study {self.name!r} does not run "
                                     f"(its methods: {names}).")
        if not self.scenarios or not self.methods or not self.eval_seeds:
            raise ValueError(f"study {self.name!r} needs at least one scenario, method and evaluation seed.")
        if any(m.trained for m in self.methods) and not self.train_seeds:
            raise ValueError(f"study {self.name!r} trains agents but has no train_seeds.")
        for m in (m for m in self.methods if m.algo == "idqn"):
            single = [sc.key or "intersection" for sc in self.scenarios if m.applies(sc) and sc.one_signal]
            if single:
                raise ValueError(f"{m.name!r} trains one DQN per signal of a network, and scenarios {single} have one "
                                 f"signal: there it is 'dqn-{m.reward}'. Leave it out there with "
                                 "Scenario(agents=(...)), the methods trained in each scenario.")

    @property
    def episode_s(self) -> int:
        return self.scenarios[0].episode_s

    @property
    def n_eval_seeds(self) -> int:
        return len(self.eval_seeds)

    @property
    def episodes(self) -> int:
        """Training episodes per agent (decisions of 5 s, the env's default step)."""
        return self.total_timesteps // (self.episode_s // 5)

    def cells(self) -> list[Cell]:
        """Every cell: the agents first (the long ones), then the controllers and the constant actions."""
        agents = [Cell(sc, m, s) for sc in self.scenarios for m in self.methods if m.trained and m.applies(sc)
                  for s in self.train_seeds]
        controllers = [Cell(sc, m) for sc in self.scenarios for m in self.methods if not m.trained]
        constants = [Cell(sc, CONSTANT) for sc in self.scenarios
                     if any(m.trained and m.applies(sc) for m in self.methods)]
        return agents + controllers + constants

    def training_options(self, m: Method) -> dict:
        return {**dict(self.train_options), **dict(m.options)}

    def label(self, name: str) -> str:
        return label(name, dict(self.labels))


CONSTANT = Method("constant")  # the cell of a scenario's constant-action policies


@dataclass(frozen=True)
class Cell:
    """One task: train and evaluate one agent, evaluate one controller, or the constant actions."""

    scenario: Scenario
    method: Method
    train_seed: int | None = None

    @property
    def key(self) -> str:
        seed = "" if self.train_seed is None else f"_seed{self.train_seed}"
        return f"{self.scenario.key}__{self.method.name}{seed}"


class ConstantAction:
    """The policy that always asks for green `action` (shared by every signal of a network). A signal
    with fewer greens keeps its current one, as ``shared_spaces=True`` does with an action past its greens,
    so every constant runs on a network whose signals have different numbers of greens."""

    def __init__(self, action: int):
        self.action = int(action)
        self.__name__ = f"constant-{self.action}"

    def __call__(self, snapshot) -> int:
        return self.action if self.action < snapshot.n_green else snapshot.green


def checkpoint_path(out: str | Path, scenario: Scenario, method_name: str, seed: int) -> Path:
    """Where a study keeps a trained model: ``out/checkpoints/<scenario>/<method>_seed<seed>.zip``; per-signal
    models (``idqn-...``) a folder ``<method>_seed<seed>/`` with one ``.zip`` per signal."""
    per_signal = method_name.startswith("idqn-")
    return Path(out) / "checkpoints" / scenario.key / f"{method_name}_seed{seed}{'' if per_signal else '.zip'}"


def declaration(study: Study) -> dict:
    """The study as plain JSON (``run.json``'s ``study``), from which :func:`from_declaration` rebuilds it."""
    return json.loads(json.dumps(asdict(study), default=str))


def from_declaration(data: Mapping) -> Study:
    data = dict(data)
    data["scenarios"] = tuple(Scenario(**{**s, "options": tuple(tuple(o) for o in s.get("options", ())),
                                          "agents": s.get("agents", True) if isinstance(s.get("agents", True), bool)
                                          else tuple(s["agents"])}) for s in data["scenarios"])
    data["methods"] = tuple(Method(m["name"], m["algo"], m["reward"], tuple(tuple(o) for o in m["options"]))
                            for m in data["methods"])
    for key in ("train_options", "labels", "pairs"):
        data[key] = tuple(tuple(x) for x in data.get(key, ()))
    data.pop("curve_every", None)  # studies run before checkpoints were counted in episodes (their run.json says so)
    return Study(**data)


def load_study(out: str | Path) -> Study:
    """The Study that wrote the folder `out` (its ``run.json``)."""
    path = Path(out) / "run.json"
    if not path.is_file():
        raise FileNotFoundError(f"{path} does not exist: {out} holds no study's results.")
    return from_declaration(json.loads(path.read_text())["study"])


def learned_counts(agents: pd.DataFrame) -> pd.DataFrame:
    """Per scenario and method: how many agents learned, of how many."""
    return agents.groupby([*KEYS, "method"], sort=False)["learned"].agg(learned="sum", agents="size").reset_index()
