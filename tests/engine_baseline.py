"""The engine's bit-identical baseline: every metric, curve, snapshot and reward of a set of episodes.

    python tests/engine_baseline.py --write   # record tests/data/engine_baseline.json (once, before a change)
    python tests/engine_baseline.py --add     # record only the cases added to CASES since
    python tests/engine_baseline.py           # compare the engine now with it

Every case is a deterministic episode (controllers, fixed action sequences, saved checkpoints), so it repeats exactly on
any machine: each controller on both mixes, the networks, sensing, RESCO route files, every reward.
A fingerprint holds the episode's metrics as exact floats and a SHA-256 of its per-second series and
of every signal's snapshots, observations and rewards. tests/test_engine_baseline.py keeps it.
RESCO's cologne1 comes last, after every other episode in the same process: libsumo in one process ran it
differently now and then (benchmarks/check_repeat.py); every episode's SUMO now runs in a clean process
(tsc_kit.sim.worker), so it repeats like every other case.
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

import numpy as np

import tsc_kit
from tsc_kit.env_factory import policy_env
from tsc_kit.episode import run_episode
from tsc_kit.policies import as_policy
from tsc_kit.rewards import REWARDS
from tsc_kit.state import observe

BASELINE = Path(__file__).parent / "data" / "engine_baseline.json"
RESULTS = Path(__file__).parent.parent / "results"
SEED = tsc_kit.EVAL_SEEDS[0]


def _flicker(snapshot):
    """A fixed policy that asks for the next green every step (refusals, yellows, max green all show)."""
    return (snapshot.green + 1) % snapshot.n_green


# name -> (policy, traffic, env options); the same cases before and after a change of the engine
CASES = {
    **{f"{c}/{t}": (c, t, {}) for c in ("max-pressure", "lqf", "fixed-time", "actuated", "static")
       for t in ("homogeneous", "heterogeneous")},
    "flicker/heterogeneous": (_flicker, "heterogeneous", {}),
    "flicker/x1.6": (_flicker, "homogeneous", {"demand_scale": 1.6, "episode_s": 600}),
    "max-pressure/sensing": ("max-pressure", "heterogeneous", {"penetration_rate": 0.5, "sensing_range_m": 60}),
    "flicker/timing": (_flicker, "homogeneous", {"delta_t": 7, "yellow_s": 3, "min_green_s": 10,
                                                  "max_green_s": 30, "episode_s": 700}),
    "max-pressure/arterial3": ("max-pressure", "heterogeneous", {"net": "arterial3"}),
    "green-wave/arterial3": ("green-wave", "homogeneous", {"net": "arterial3"}),
    "flicker/grid2x2": (_flicker, "homogeneous", {"net": "grid2x2"}),
    "lqf/grid2x2-sensing": ("lqf", "homogeneous", {"net": "grid2x2", "penetration_rate": 0.7}),
    "max-pressure/ingolstadt1": ("max-pressure", None, {"resco": "ingolstadt1", "episode_s": 600}),
    "max-pressure/ingolstadt7": ("max-pressure", None, {"resco": "ingolstadt7", "episode_s": 600}),
    "flicker/cologne3": (_flicker, None, {"resco": "cologne3", "episode_s": 600}),
    "static/grid4x4": ("static", None, {"resco": "grid4x4", "episode_s": 300}),
    # saved checkpoints evaluated (deterministic on any CPU): the paper's DQN, RESCO's per-signal IDQN
    "checkpoint/dqn-momentum": (RESULTS / "paper/checkpoints/heterogeneous/dqn-momentum_seed0.zip",
                                "heterogeneous", {}),
    "checkpoint/idqn-waiting-grid4x4": (RESULTS / "resco/checkpoints/grid4x4/idqn-waiting_seed0", None,
                                        {"resco": "grid4x4", "episode_s": 300}),
    # last: after every other episode of this process (its SUMO used to keep state between simulations)
    "max-pressure/cologne1": ("max-pressure", None, {"resco": "cologne1"}),
    "static/cologne1": ("static", None, {"resco": "cologne1"}),
    "checkpoint/dqn-momentum-cologne1": (RESULTS / "resco/checkpoints/cologne1/dqn-momentum_seed0.zip", None,
                                         {"resco": "cologne1", "episode_s": 1800}),
}


def _digest(*arrays) -> str:
    h = hashlib.sha256()
    for a in arrays:
        h.update(np.ascontiguousarray(a).tobytes() if isinstance(a, np.ndarray) else repr(a).encode())
    return h.hexdigest()[:24]


# the Snapshot's fields and the rewards the stored baseline was recorded with (later ones, e.g. RESCO's
# resco_seen, resco_wait and resco-wait, have their own tests: tests/test_resco_recipe.py)
RECORDED_FIELDS = ("time_s", "green", "n_green", "green_time_s", "min_green_ok", "lane_capacity", "out_vehicles",
                   "out_halting", "veh_lane", "speed", "mass", "waiting", "veh_type", "veh_id", "out_capacity",
                   "lane_co2_g")
RECORDED_REWARDS = ("momentum", "speed", "waiting", "queue", "diff-waiting", "pressure", "co2")


def _snapshots_digest(snapshots) -> str:
    """Every recorded field of every snapshot, its observation and every recorded reward of the kit on it."""
    parts = []
    for before, now in zip([None, *snapshots[:-1]], snapshots):
        parts += [np.asarray(getattr(now, f)) if isinstance(getattr(now, f), np.ndarray) else getattr(now, f)
                  for f in RECORDED_FIELDS]
        parts.append(observe(now))
        parts += [float(REWARDS[name](now, before)) for name in RECORDED_REWARDS
                  if before is not None or name != "diff-waiting"]
    return _digest(*parts)


def fingerprint(policy, traffic, options: dict) -> dict:
    options = dict(options)
    if "resco" in options:
        options = {**tsc_kit.resco_scenario(options.pop("resco")), **options}
    pol = as_policy(policy)
    with policy_env(pol, traffic=traffic, **options) as env:
        info = run_episode(env, pol, seed=SEED)
        series = env.series()
        snapshots = env.snapshots
        if isinstance(snapshots, dict):
            snap = {a: _snapshots_digest(s) for a, s in snapshots.items()}
            by_signal = env.intersection_metrics().to_dict("list")
        else:
            snap, by_signal = _snapshots_digest(snapshots), None
        metrics = {k: repr(float(info[k])) for k in tsc_kit.METRICS}
        return {"metrics": metrics,
                "series": _digest(*(series[c].to_numpy() for c in series.columns if c != "signal"),
                                  tuple(series["signal"])),
                "snapshots": snap, "by_signal": repr(by_signal)}


def record(names=None) -> dict:
    return {name: fingerprint(*CASES[name]) for name in (names or CASES)}


def main() -> int:
    if "--add" in sys.argv:  # record only the cases the stored baseline lacks (a new case, never a changed one)
        stored = json.loads(BASELINE.read_text())
        stored.update(record([name for name in CASES if name not in stored]))
        BASELINE.write_text(json.dumps(stored, indent=1, sort_keys=True) + "\n")
        print(f"{BASELINE}: {len(stored)} cases")
        return 0
    if "--write" in sys.argv:
        BASELINE.parent.mkdir(exist_ok=True)
        BASELINE.write_text(json.dumps(record(), indent=1, sort_keys=True) + "\n")
        print(f"wrote {BASELINE} ({len(CASES)} cases)")
        return 0
    stored, now = json.loads(BASELINE.read_text()), record()
    changed = [name for name in CASES if stored.get(name) != now[name]]
    for name in changed:
        print(f"CHANGED {name}:\n  was {stored.get(name)}\n  now {now[name]}")
    print(f"{len(CASES) - len(changed)} of {len(CASES)} cases identical")
    return 1 if changed else 0


if __name__ == "__main__":
    raise SystemExit(main())
