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
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

import tsc_kit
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


def plain_episode(env, route_file: str, signals: list[str] | None = None, seed: int = 0) -> float:
    """Plain libsumo stepping of env's files; with `signals` (one string per second, the states of
    env.possible_agents joined by spaces), the signal states replayed whenever one changes."""
    import libsumo

    tl_ids = list(env.possible_agents)
    start = time.perf_counter()
    sumo.start(["-n", str(env.network.net_file), "-r", route_file, "--begin", f"{env.begin_s:g}",
                "--seed", str(seed), "--no-step-log", "--no-warnings", "--time-to-teleport", "-1"], owner="benchmark")
    shown = [None] * len(tl_ids)
    for k in range(env.episode_s):
        if signals is not None:
            for i, state in enumerate(signals[k].split(" ")):
                if state != shown[i]:
                    libsumo.trafficlight.setRedYellowGreenState(tl_ids[i], state)
                    shown[i] = state
        libsumo.simulationStep()
    elapsed = time.perf_counter() - start
    sumo.close()
    return elapsed


def env_episode(env, seed: int) -> float:
    rng = np.random.default_rng(seed)
    start = time.perf_counter()
    env.reset(seed=seed)
    while env.agents:
        env.step({a: int(rng.integers(env.action_space(a).n)) for a in env.agents})
    return time.perf_counter() - start


def compare(name: str, env, repeats: int) -> tuple[float, float]:
    seed = tsc_kit.EVAL_SEEDS[0]
    env_times, plain_times, replay_times = [], [], []
    for _ in range(repeats):  # interleaved, so all three see the same machine load
        env_times.append(env_episode(env, seed))
        route_file = ",".join(map(str, env.route_files)) or str(env._workdir / "demand.rou.xml")  # that episode's
        signals = list(env.series()["signal"])  # what the signals showed, second by second
        plain_times.append(plain_episode(env, route_file, seed=seed))
        replay_times.append(plain_episode(env, route_file, signals, seed=seed))
    env.close()
    env_s, plain_s = statistics.median(env_times), statistics.median(plain_times)
    replay_s = statistics.median(replay_times)
    print(f"{name}")
    print(f"  plain libsumo stepping, static programs : {plain_s:.3f} s (median of {repeats})")
    print(f"  plain libsumo, the env's signals replayed: {replay_s:.3f} s (same traffic as the env)")
    print(f"  tsc_kit network env, random, metrics on : {env_s:.3f} s")
    print(f"  ratio env / plain static programs       : {env_s / plain_s:.2f}x (target <= 1.3x)")
    print(f"  ratio env / plain with the same signals : {env_s / replay_s:.2f}x (the kit's own overhead)",
          flush=True)
    return env_s / plain_s, env_s / replay_s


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
