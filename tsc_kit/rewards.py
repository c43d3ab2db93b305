"""The paper's rewards, exactly as written, in SI units and with no hidden scaling.

Every reward is a function ``reward(now, before) -> float`` of two Snapshots: the intersection at
the end of this step and at the end of the previous one. They see only the vehicles on the
incoming lanes of the intersection (the paper's "intersection region"). A custom reward is any
such callable; one that takes a single argument gets ``now`` only.

A weighted sum is one line: ``combine(momentum=1.0, queue=0.05)``. Introduced in notebook 02.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable

import numpy as np

from .scenario import REFERENCE_MASS_KG
from .state import Snapshot

Reward = Callable[[Snapshot, Snapshot], float]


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


def pressure(now: Snapshot, before: Snapshot | None = None) -> float:
    """PressLight: r_t = -|vehicles on incoming lanes - vehicles on outgoing lanes|."""
    return -abs(float(len(now.speed)) - float(now.out_vehicles.sum()))


REWARDS: dict[str, Reward] = {
    "momentum": momentum,
    "speed": speed,
    "waiting": waiting,
    "queue": queue,
    "diff-waiting": diff_waiting,
    "pressure": pressure,
}


def get_reward(reward: str | Callable) -> Reward:
    """A reward name or a callable -> a two-argument reward; a clear error otherwise."""
    if isinstance(reward, str):
        if reward not in REWARDS:
            raise ValueError(f"unknown reward {reward!r}; choose one of {sorted(REWARDS)} "
                             "or pass a function f(now, before) -> float.")
        return REWARDS[reward]
    if not callable(reward):
        raise TypeError(f"reward must be a name or a callable, got {type(reward).__name__}.")
    try:
        one_argument = len(inspect.signature(reward).parameters) == 1
    except (TypeError, ValueError):  # builtins without a signature
        one_argument = False
    return (lambda now, before: reward(now)) if one_argument else reward


def combine(**weights: float) -> Reward:
    """A weighted sum of named rewards, e.g. ``combine(momentum=1.0, queue=0.05)``.

    Names with a dash are written with an underscore: ``combine(diff_waiting=1.0)``.
    """
    terms = [(get_reward(name.replace("_", "-")), w) for name, w in weights.items()]
    return lambda now, before: float(sum(w * f(now, before) for f, w in terms))
