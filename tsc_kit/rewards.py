"""The paper's rewards, exactly as written, in SI units and with no hidden scaling.

Every reward is a function ``reward(now, before) -> float`` of two Snapshots: the intersection at
the end of this step and at the end of the previous one. They see only the vehicles on the
incoming lanes of the intersection (the paper's "intersection region"). A custom reward is any
such callable; one with a single required argument (``f(now)``, ``f(now, scale=2.0)``) gets ``now`` only.

A weighted sum is one line: ``combine(momentum=1.0, queue=0.05)``. And since rewards are pure
functions of Snapshots, a recorded rollout (``env.snapshots``) can be re-scored under any reward,
weights or vehicle masses without running SUMO again: :func:`score`, :func:`score_table`,
:func:`combined_scores`, and :func:`class_contributions` (the momentum split by vehicle type).
Introduced in notebook 02.
"""

from __future__ import annotations

import difflib
import inspect
from collections.abc import Callable, Mapping, Sequence

import numpy as np
import pandas as pd

from .state import Snapshot

REFERENCE_MASS_KG = 1500.0  # the passenger car, the momentum reward's unit of mass

Reward = Callable[[Snapshot, Snapshot], float]
Rollouts = Mapping[str, Sequence[Snapshot]]  # rollout name -> its snapshots, the reset one first


def momentum(now: Snapshot, before: Snapshot | None = None) -> float:
    """MBRF: R_t = (1/M) sum_i (m_i / 1500 kg) v_i; 0 when no vehicle is there.

    With cars only (m_i = 1500 kg) this is the mean speed, the paper's homogeneous case (m = 1).
    """
    if len(now.speed) == 0:
        return 0.0
    return float(np.mean(now.mass / REFERENCE_MASS_KG * now.speed))


def speed(now: Snapshot, before: Snapshot | None = None) -> float:
    """Mean speed (1/M) sum_i v_i: the mass-blind ablation of the momentum reward."""
    return float(np.mean(now.speed)) if len(now.speed) else 0.0


def waiting(now: Snapshot, before: Snapshot | None = None) -> float:
    """r_t = -w_t, with w_t the sum of the vehicles' accumulated waiting times (s)."""
    return -now.total_waiting


def queue(now: Snapshot, before: Snapshot | None = None) -> float:
    """r_t = -q_t, with q_t the number of halting vehicles (speed < 0.1 m/s)."""
    return -float(now.halting)


def diff_waiting(now: Snapshot, before: Snapshot) -> float:
    """r_t = w_{t-1} - w_t: positive when the total accumulated waiting time went down."""
    return before.total_waiting - now.total_waiting


def co2(now: Snapshot, before: Snapshot | None = None) -> float:
    """r_t = -(grams of CO2 emitted on the incoming lanes during the step): CO2 itself as the signal.

    Not in the paper: the direct target the momentum reward stands in for. Per 5 s step with the
    kit's defaults; a car accelerating away emits a few grams in that time.
    """
    return -now.co2_g


RESCO_WAIT_SCALE = 224.0  # RESCO's wait_norm: the total wait in s / 224, clipped to [-4, 4]


def resco_wait(now: Snapshot, before: Snapshot | None = None) -> float:
    """RESCO's ``wait_norm`` (its IDQN's and IPPO's reward): r_t = clip(-sum_i wait_i / 224, -4, 4), float32.

    wait_i is the time vehicle i has waited *at this signal* (``now.resco_wait``, RESCO's count): from its
    first stop within 200 m of the stop line on an incoming lane, growing by each step's length while it
    stays there (moving or not), gone when it leaves. Unlike :func:`waiting` (SUMO's accumulated waiting,
    carried from upstream signals), nothing comes from elsewhere, and it saturates at -4 (896 s waited).
    """
    total = float(now.resco_wait.sum())
    return float(np.float32(np.clip(-total / RESCO_WAIT_SCALE, -4.0, 4.0)))  # RESCO casts to float32


def pressure(now: Snapshot, before: Snapshot | None = None) -> float:
    """PressLight: r_t = -abs(vehicles on incoming lanes - vehicles on outgoing lanes)."""
    return -abs(float(len(now.speed)) - float(now.out_vehicles.sum()))


REWARDS: dict[str, Reward] = {
    "momentum": momentum,
    "speed": speed,
    "waiting": waiting,
    "queue": queue,
    "diff-waiting": diff_waiting,
    "pressure": pressure,
    "co2": co2,
    "resco-wait": resco_wait,
}


ALIASES = {"mbrf": "momentum", "wait-norm": "resco-wait"}  # the paper's and RESCO's own names


def reward_key(name: str) -> str:
    """The name of :data:`REWARDS` that `name` means: any case, ``_`` for ``-``, ``"MBRF"`` for the momentum,
    ``"wait_norm"`` (RESCO's name) for ``"resco-wait"``."""
    key = name.strip().lower().replace("_", "-")
    key = ALIASES.get(key, key)
    if key not in REWARDS:
        close = difflib.get_close_matches(key, [*REWARDS, *ALIASES], n=1)
        hint = f"did you mean {ALIASES.get(close[0], close[0])!r}? " if close else ""
        raise ValueError(f"unknown reward {name!r}; {hint}choose one of {sorted(REWARDS)} (or 'MBRF', the "
                         "paper's name of the momentum; 'wait_norm', RESCO's name of resco-wait), or pass a "
                         "function f(now, before) -> float.")
    return key


def get_reward(reward: str | Callable) -> Reward:
    """A reward name (see :func:`reward_key`) or a callable -> a two-argument reward; a clear error otherwise."""
    if isinstance(reward, str):
        return REWARDS[reward_key(reward)]
    if not callable(reward):
        raise TypeError(f"reward must be a name or a callable, got {type(reward).__name__}.")
    return (lambda now, before: reward(now)) if _one_required_argument(reward) else reward


def _one_required_argument(fn: Callable) -> bool:
    """True for ``f(now)`` and ``f(now, scale=2.0)``; False for ``f(now, before)`` and ``f(*args)``."""
    try:
        parameters = list(inspect.signature(fn).parameters.values())
    except (TypeError, ValueError):  # builtins without a signature
        return False
    P = inspect.Parameter
    if any(p.kind is P.VAR_POSITIONAL for p in parameters):
        return False
    required = [p for p in parameters if p.kind in (P.POSITIONAL_ONLY, P.POSITIONAL_OR_KEYWORD)
                and p.default is P.empty]
    return len(required) == 1


def combine(**weights: float) -> Reward:
    """A weighted sum of named rewards, e.g. ``combine(momentum=1.0, queue=0.05)``.

    Names with a dash are written with an underscore: ``combine(diff_waiting=1.0)``.
    """
    terms = [(get_reward(name.replace("_", "-")), w) for name, w in weights.items()]
    return lambda now, before: float(sum(w * f(now, before) for f, w in terms))


# ----------------------------------------------------------------------------- re-scoring rollouts
def score(snapshots: Sequence[Snapshot], reward: str | Callable,
          masses: Mapping[str, float] | None = None) -> np.ndarray:
    """The per-step rewards of a recorded rollout under `reward` (a name or ``f(now, before)``),
    optionally with other masses per vehicle type (notebook 02).

    Step k is scored on (snapshots[k], snapshots[k + 1]), exactly as the env did: with the env's
    own reward, ``score(env.snapshots, env.reward_fn)`` equals ``env.rewards``.
    """
    f = get_reward(reward)
    if masses:
        snapshots = [s.with_masses(dict(masses)) for s in snapshots]
    return np.array([f(now, before) for before, now in zip(snapshots[:-1], snapshots[1:])], dtype=float)


def score_table(rollouts: Rollouts, rewards: Sequence[str] | None = None,
                masses: Mapping[str, float] | None = None) -> pd.DataFrame:
    """Mean per-step reward of every rollout (rows) under every reward (columns) (notebook 02)."""
    rewards = list(rewards or REWARDS)
    return pd.DataFrame({r: [score(s, r, masses).mean() for s in rollouts.values()] for r in rewards},
                        index=pd.Index(list(rollouts), name="rollout"))


def combined_scores(rollouts: Rollouts, weights: Mapping[str, float],
                    masses: Mapping[str, float] | None = None, normalise: bool = True) -> dict[str, np.ndarray]:
    """Per-step rewards of each rollout under the weighted sum of named rewards (notebook 02).

    With `normalise`, every term is first divided by its spread (standard deviation over all steps
    of all rollouts), so that weights compare terms of very different scales: a waiting time in
    thousands of seconds and a speed of a few m/s.
    """
    per_term = []
    for name, weight in weights.items():
        if weight == 0:
            continue
        values = {k: score(s, name, masses) for k, s in rollouts.items()}
        spread = np.concatenate(list(values.values())).std() if normalise else 1.0
        per_term.append((weight / (spread if spread > 0 else 1.0), values))
    return {k: sum((w * v[k] for w, v in per_term), np.zeros(len(s) - 1)) for k, s in rollouts.items()}


def masses_of(rollouts: Rollouts) -> dict[str, float]:
    """The mass (kg) of each vehicle type seen in the rollouts."""
    masses: dict[str, float] = {}
    for snapshots in rollouts.values():
        for s in snapshots:
            for t, m in zip(s.veh_type, s.mass):
                masses.setdefault(t, float(m))
    return masses


def class_contributions(snapshots: Sequence[Snapshot], masses: Mapping[str, float] | None = None,
                        types: Sequence[str] | None = None) -> pd.Series:
    """The mean per-step momentum of a rollout split by vehicle type (notebook 04).

    The part of type c is the momentum reward itself with every other type's mass set to 0: its
    vehicles' (m_i / 1500 kg) v_i, still divided by all M vehicles. So the parts add up to
    ``score(snapshots, "momentum", masses).mean()``; with every mass at 1500 kg they are the parts
    of the mass-blind ``speed`` reward.
    """
    seen = list(dict.fromkeys(t for s in snapshots[1:] for t in s.veh_type))
    types = seen if types is None else list(types)
    parts = {}
    for t in types:
        only_t = {**dict(masses or {}), **{other: 0.0 for other in seen if other != t}}
        parts[t] = score(snapshots, "momentum", only_t).mean() if len(snapshots) > 1 and t in seen else 0.0
    return pd.Series(parts, name="momentum", dtype=float)


def class_shares(rollouts: Rollouts, masses: Mapping[str, float] | None = None,
                 co2_share: Mapping[str, float] | None = None) -> pd.DataFrame:
    """Per vehicle type, pooled over the rollouts: its share of the vehicles on the incoming lanes
    (vehicle-steps), of the momentum with `masses`, of the mass-blind speed and, if given, of the
    CO2 (notebook 04). Each column sums to 1; the heaviest type (as recorded) first."""
    recorded = masses_of(rollouts)
    types = sorted(recorded, key=recorded.get, reverse=True)
    counts = dict.fromkeys(types, 0)
    for snapshots in rollouts.values():
        for s in snapshots[1:]:
            for t in s.veh_type:
                counts[t] += 1
    momentum = sum(class_contributions(s, masses, types) for s in rollouts.values())
    speed = sum(class_contributions(s, dict.fromkeys(types, REFERENCE_MASS_KG), types) for s in rollouts.values())
    table = pd.DataFrame({"vehicles": pd.Series(counts, dtype=float), "momentum": momentum, "speed": speed})
    if co2_share is not None:
        table["CO2"] = pd.Series(dict(co2_share), dtype=float).reindex(types).fillna(0.0)
    table = table / table.sum().where(table.sum() > 0, 1.0)
    table.index.name = "type"
    return table
