"""Speed of the environment against plain libsumo stepping of the same files, in one run.

    python benchmarks/bench_env.py [--repeats 7]

For the kit's two-green intersection and the four-green protected-left junction (its 7:00 peak from
its .sumocfg), prints the median wall time of a 1000 s episode, SUMO's start included, (a) stepped by plain libsumo
with SUMO's static signal program and nothing read, (a') stepped by plain libsumo replaying the signal
states the env showed (the same traffic, so the same work inside SUMO), and (b) run by the kit's env
(reset: demand file and SUMO start, then 200 random actions) with every metric on. Target: (b) within
1.3x of (a). Random switching makes more stop-and-go than the static program, which SUMO itself pays
for: (b) / (a') is the kit's own overhead. (a'') is (a') plus only the libsumo reads that the kit's
exact per-second metrics need (every edge's halting count and CO2, the signal's incoming lanes' halting
count and CO2, the departed and arrived vehicles), summed in a plain loop with no kit code: the floor
of any env that keeps those metrics exact, second by second.
The machine is shared and noisy: compare the ratio, not seconds.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import tsc_kit
from tsc_kit.sim import sumo
from tsc_kit.sim.scenario import PROTECTED_LEFT


def plain_episode(env, route_file: str, signals: list[str] | None = None, seed: int = 0,
                  reads: bool = False) -> float:
    """Plain libsumo stepping of env's files; with `signals` (one string per second: the states of
    every signal, joined by spaces, as env.series() holds them), those states replayed as they change;
    with `reads`, the per-second reads the kit's exact metrics need, each second (the floor).
    `env` is a single or a network env (bench_network.py uses this too)."""
    import libsumo

    tl_ids = list(env.possible_agents) if env.is_network else [env.intersection.tl_id]
    start = time.perf_counter()
    sumo.start(["-n", str(env.scene.net_file), "-r", route_file, "--begin", f"{env.begin_s:g}",
                "--seed", str(seed), "--no-step-log", "--no-warnings", "--time-to-teleport", "-1"], owner="benchmark")
    shown = [None] * len(tl_ids)
    raw = sumo.fast()
    edges = list(raw.edge_getIDList())
    lanes = [lane for junction in env.junctions for lane in junction.intersection.in_lanes]
    total = 0.0
    for k in range(env.episode_s):
        if signals is not None:
            for i, state in enumerate(signals[k].split(" ")):
                if state != shown[i]:
                    libsumo.trafficlight.setRedYellowGreenState(tl_ids[i], state)
                    shown[i] = state
        libsumo.simulationStep()
        if reads:
            total += len(raw.simulation_getDepartedIDList()) + len(raw.simulation_getArrivedIDList())
            total += sum(map(raw.edge_getLastStepHaltingNumber, edges)) + sum(map(raw.edge_getCO2Emission, edges))
            total += sum(map(raw.lane_getLastStepHaltingNumber, lanes)) + sum(map(raw.lane_getCO2Emission, lanes))
    elapsed = time.perf_counter() - start
    sumo.close()
    return elapsed


def env_episode(env, seed: int) -> float:
    """A whole episode of random actions (every agent's, on a network env)."""
    rng = np.random.default_rng(seed)
    start = time.perf_counter()
    env.reset(seed=seed)
    if env.is_network:
        while env.agents:
            env.step({a: int(rng.integers(env.action_space(a).n)) for a in env.agents})
    else:
        truncated = False
        while not truncated:
            _, _, _, truncated, _ = env.step(int(rng.integers(env.action_space.n)))
    return time.perf_counter() - start


def compare(name: str, env, repeats: int) -> tuple[float, float]:
    """Print the three medians and the two ratios side by side; returns the ratios."""
    seed = tsc_kit.EVAL_SEEDS[0]
    env_times, plain_times, replay_times, floor_times = [], [], [], []
    for _ in range(repeats):  # interleaved, so all three see the same machine load
        env_times.append(env_episode(env, seed))
        route_file = ",".join(map(str, env.route_files)) or str(env._workdir / "demand.rou.xml")  # that episode's
        signals = list(env.series()["signal"])  # what the signals showed, second by second
        plain_times.append(plain_episode(env, route_file, seed=seed))
        replay_times.append(plain_episode(env, route_file, signals, seed=seed))
        floor_times.append(plain_episode(env, route_file, signals, seed=seed, reads=True))
    env.close()
    env_s, plain_s = statistics.median(env_times), statistics.median(plain_times)
    replay_s, floor_s = statistics.median(replay_times), statistics.median(floor_times)
    print(f"{name}")
    print(f"  plain libsumo stepping, static program(s): {plain_s:.3f} s (median of {repeats})")
    print(f"  plain libsumo, the env's signals replayed: {replay_s:.3f} s (same traffic as the env)")
    print(f"  (a') plus the exact metrics' reads only  : {floor_s:.3f} s (the floor: {floor_s / plain_s:.2f}x "
          "of the static program)")
    print(f"  tsc_kit env, random actions, metrics on  : {env_s:.3f} s")
    print(f"  ratio env / plain static program(s)      : {env_s / plain_s:.2f}x (target <= 1.3x)")
    print(f"  ratio env / plain with the same signals  : {env_s / replay_s:.2f}x (the kit's own overhead)",
          flush=True)
    return env_s / plain_s, env_s / replay_s


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=7, help="episodes per variant (median reported)")
    args = parser.parse_args()
    compare("the kit's intersection (2 greens, 8 incoming lanes)", tsc_kit.make_env(traffic="homogeneous"),
            args.repeats)
    compare("protected_left (4 greens, 12 incoming lanes, 7:00 peak)",
            tsc_kit.make_env(sumocfg=PROTECTED_LEFT / "protected_left.sumocfg"), args.repeats)


if __name__ == "__main__":
    main()
