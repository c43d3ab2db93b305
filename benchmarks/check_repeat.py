"""Does SUMO repeat a RESCO map's hour exactly? Plain libsumo, repeated starts in one process, no kit code.

    python benchmarks/check_repeat.py [--map cologne1] [--starts 8]

Each start runs the map's own files (its .sumocfg, static programs, teleporting off, the kit's first
evaluation seed) for an hour and prints SUMO's mean time loss of the completed trips; then the counts of
each value. On cologne1 the value changes now and then from one start to the next (SUMO keeps some state,
or its layout in memory, across starts in one process); the first start of a fresh process and the sumo
binary repeat. The kit's own nets and the other maps it tests repeat (tests/engine_baseline.py).
"""

from __future__ import annotations

import argparse
from collections import Counter

import tsc_kit
from tsc_kit.sim import sumo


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
    parser.add_argument("--map", default="cologne1")
    parser.add_argument("--starts", type=int, default=8)
    args = parser.parse_args()
    sumocfg = str(tsc_kit.resco_scenario(args.map)["sumocfg"])
    values = [hour(sumocfg, tsc_kit.EVAL_SEEDS[0]) for _ in range(args.starts)]
    print(f"{args.map}: mean time loss (s) of {args.starts} starts in one process: {' '.join(values)}")
    print("  counts:", dict(Counter(values)))


if __name__ == "__main__":
    main()
