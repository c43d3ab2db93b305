"""Does SUMO repeat a RESCO map's hour exactly? Plain libsumo in one process, and in a clean process per start.

    python benchmarks/check_repeat.py [--map cologne1 | --map all] [--starts 8]

Each start runs the map's own files (its .sumocfg, static programs, teleporting off, the kit's first
evaluation seed) for an hour with plain libsumo and no kit code, and prints SUMO's mean time loss of the
completed trips; then the counts of each value. Two ways: (1) every start in this process, one after the
other, as the kit ran episodes before (on cologne1 the value changes now and then: libsumo keeps state
between simulations of one process); (2) every start in a fresh child of the kit's zygote
(tsc_kit.sim.worker), as every env of the kit runs each episode now: every start gives the same value.
"""

from __future__ import annotations

import argparse
from collections import Counter

import tsc_kit
from tsc_kit.sim import sumo
from tsc_kit.sim.resco_maps import MAPS
from tsc_kit.sim.worker import in_clean_process


def hour(sumocfg: str, seed: int) -> str:
    ls = sumo.libsumo()
    ls.start(["sumo", "-c", sumocfg, "--seed", str(seed), "--time-to-teleport", "-1", "--no-step-log",
              "--no-warnings", "--device.tripinfo.probability", "1"])
    for _ in range(3600):
        ls.simulationStep()
    time_loss = ls.simulation.getParameter("", "device.tripinfo.timeLoss")
    ls.close()
    return time_loss


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", default="cologne1", help="a RESCO map, or 'all'")
    parser.add_argument("--starts", type=int, default=8)
    args = parser.parse_args()
    for name in sorted(MAPS) if args.map == "all" else [args.map]:
        sumocfg, seed = str(tsc_kit.resco_scenario(name)["sumocfg"]), tsc_kit.EVAL_SEEDS[0]
        here = [hour(sumocfg, seed) for _ in range(args.starts)]
        clean = [in_clean_process(hour, sumocfg, seed) for _ in range(args.starts)]
        print(f"{name}: mean time loss (s) of {args.starts} starts")
        print(f"  in this process, one after the other: {' '.join(here)}  counts {dict(Counter(here))}")
        print(f"  each in a clean process (the kit's) : {' '.join(clean)}  counts {dict(Counter(clean))}"
              f"  {'every start equal' if len(set(clean)) == 1 else 'NOT ALL EQUAL'}", flush=True)


if __name__ == "__main__":
    main()
