"""Where one IDQN training hour goes: the env, action selection, replay storage, train(), the loop, evaluation.

    python benchmarks/profile_training.py [--maps grid4x4 cologne3] [--settings resco] [--hours 1]

Trains one DQN per signal (:func:`tsc_kit.independent.train_independent`) for `--hours` simulated hours of
a RESCO map with RESCO's state and reward (``observation="resco"``, ``resco-wait``), as the recipe campaign
does, and times, with wrappers (no profiler: its overhead would be counted), the parts of the lockstep
loop (:func:`tsc_kit.independent.run_lockstep`): the network env's step, every model's action selection
(SB3's ``_sample_action``), its replay storage (``_store_transition``) and its ``train()``; the rest of
the loop is what remains. Then a greedy evaluation of the trained models as long as the training
(``tsc_kit.evaluate``), per hour: its time depends on the policy (one that locks the junctions fills the
network, and SUMO's step slows).
The split is for this machine at its load (printed): compare shares, and seconds only on a quiet machine.
"""

from __future__ import annotations

import argparse
import os
import time
from collections import defaultdict

import tsc_kit
from tsc_kit import independent
from tsc_kit.sim.resco_maps import MAPS

PARTS = ("env step", "action selection", "replay storage", "train()")


def timed(owner, name: str, part: str, spent: dict):
    """Wrap `owner.name` so that its time adds up in `spent[part]`; the function that undoes it."""
    inner = getattr(owner, name)

    def wrapper(*args, **kwargs):
        start = time.perf_counter()
        try:
            return inner(*args, **kwargs)
        finally:
            spent[part] += time.perf_counter() - start

    setattr(owner, name, wrapper)
    return lambda: setattr(owner, name, inner)


def profile(map_name: str, settings: str, hours: float) -> None:
    from stable_baselines3 import DQN

    spent = defaultdict(float)
    undo = [timed(owner, name, part, spent) for owner, name, part in (
        (independent.Lockstep, "step", "env step"), (DQN, "_sample_action", "action selection"),
        (DQN, "_store_transition", "replay storage"), (DQN, "train", "train()"))]
    options = {**tsc_kit.resco_scenario(map_name), "observation": "resco"}
    signals = len(tsc_kit.make_network_env(reward="resco-wait", **options).possible_agents)
    decisions = int(hours * 3600 // options["delta_t"])
    per_hour = 3600 // options["delta_t"]
    result = independent.train_independent("resco-wait", env_options=options, seed=0, settings=settings,
                                           total_timesteps=signals * decisions, curve_seeds=(), validation_seeds=(),
                                           checkpoint_every=10**6, progress_bar=False)
    loop = result.train_seconds
    for restore in undo:
        restore()
    start = time.perf_counter()
    episode_s = decisions * options["delta_t"]
    tsc_kit.evaluate(result.model, seeds=tsc_kit.EVAL_SEEDS[:1], **{**options, "episode_s": episode_s})
    evaluation = (time.perf_counter() - start) * 3600 / episode_s
    print(f"RESCO {map_name}: {signals} signals, {per_hour} decisions of {options['delta_t']} s per hour, settings "
          f"{settings!r}; load {os.getloadavg()[0]:.1f}")
    print(f"  one training hour                : {loop / hours:7.2f} s")
    for part in PARTS:
        print(f"  {part:33s}: {spent[part] / hours:7.2f} s  ({spent[part] / loop:5.1%})")
    rest = loop - sum(spent[p] for p in PARTS)
    print(f"  {'the rest of the lockstep loop':33s}: {rest / hours:7.2f} s  ({rest / loop:5.1%})")
    print(f"  one greedy evaluation hour       : {evaluation:7.2f} s (not in the training hour)", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--maps", nargs="+", default=["grid4x4", "cologne3"], choices=list(MAPS))
    parser.add_argument("--settings", default="resco", choices=["resco", "table-i"])
    parser.add_argument("--hours", type=float, default=1.0, help="simulated hours of training per map")
    args = parser.parse_args()
    for map_name in args.maps:
        profile(map_name, args.settings, args.hours)


if __name__ == "__main__":
    main()
