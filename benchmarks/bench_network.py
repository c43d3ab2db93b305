"""Speed of the network environment against plain libsumo stepping of the same files, in one run.

    python benchmarks/bench_network.py [--repeats 5] [--nets arterial3 grid2x2 grid4x4]

For the shipped arterial3 (3 signals) and grid2x2 (4 signals) and a 16-signal 4x4 grid that SUMO's
netgenerate builds at run time in a temp folder (300 m blocks, 2 lanes a direction, every crossing
a traffic light), prints the median wall time of a 1000 s episode, SUMO's start included, (a)
stepped by plain libsumo with SUMO's static signal programs and nothing read, (a') stepped by plain
libsumo replaying the signal states the env showed (the same traffic, so the same work inside
SUMO), and (b) run by the kit's network env (reset: demand file and SUMO start, then 200 steps of
random actions for every agent) with every metric on. Target: (b) within 1.3x of (a); a peer
multi-agent env runs a 16-signal grid in about 2.5x plain stepping. (b) / (a') is the kit's own
overhead. The variants are interleaved, so all three see the same machine load; the machine is
shared and noisy: compare the ratio, not seconds.
"""

from __future__ import annotations

import argparse
import subprocess
import tempfile
from pathlib import Path

from bench_env import compare  # the same three timings and ratios

from tsc_kit import sumo
from tsc_kit.network import make_network_env


def grid4x4(folder: Path) -> Path:
    """A 4x4 grid of signalised crossings (16 signals, two green phases each), written by netgenerate."""
    net_file = folder / "grid4x4.net.xml"
    subprocess.run([str(sumo.binary("netgenerate")), "--grid", "--grid.number", "4", "--grid.length", "300",
                    "--grid.attach-length", "300",  # an approach from outside on every side: 4 arms everywhere
                    "--default.lanenumber", "2", "--tls.guess", "true", "--no-turnarounds",
                    "--no-warnings", "-o", str(net_file)], check=True, capture_output=True)
    return net_file


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5, help="episodes per variant (median reported)")
    parser.add_argument("--nets", nargs="+", default=["arterial3", "grid2x2", "grid4x4"],
                        choices=["arterial3", "grid2x2", "grid4x4"])
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench_network_") as folder:
        for net in args.nets:
            if net == "grid4x4":
                env = make_network_env(net_file=grid4x4(Path(folder)))
                name = "grid4x4 (netgenerate, 16 signals, 2 greens and 8 incoming lanes each)"
            else:
                env = make_network_env(net)
                name = f"{net} ({len(env.possible_agents)} signals)"
            compare(name, env, args.repeats)


if __name__ == "__main__":
    main()
