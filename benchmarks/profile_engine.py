"""Where an episode's time goes: SUMO's step, lane, edge and vehicle reads, and the kit's Python.

    python benchmarks/profile_engine.py [--scenario grid4x4] [--episode-s 1000]

Runs one episode of random actions under cProfile (``intersection``: the kit's single env; a shipped network
or a RESCO map: the network env), with SUMO in this process (``isolated=False``: the profiler sees one
process; the default env does the same work in a worker process), and adds up the time inside libsumo's
functions by what they read: ``simulation_step`` (SUMO's own step), ``lane_*``, ``edge_*``, ``vehicle_*``, the
other libsumo calls, and everything else (the kit's Python and numpy). cProfile slows Python more than C, so
the Python share comes out larger than in a plain run; compare profiles with each other, not with the
benchmarks. A libsumo call made from inside C (``sum(map(f, ...))``) is counted with its caller.
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import sys

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from bench_env import env_episode  # noqa: E402

import tsc_kit  # noqa: E402


def make(scenario: str, episode_s: int):
    """The env, with SUMO in this process (``isolated=False``): cProfile sees only its own process."""
    if scenario == "intersection":
        return tsc_kit.make_env(traffic="homogeneous", reward="queue", episode_s=episode_s, isolated=False)
    if scenario in tsc_kit.NETWORKS:
        return tsc_kit.make_network_env(scenario, reward="queue", episode_s=episode_s, isolated=False)
    return tsc_kit.make_network_env(**{**tsc_kit.resco_scenario(scenario), "episode_s": episode_s}, reward="queue",
                                    isolated=False)


def split(stats: pstats.Stats) -> dict[str, float]:
    """Seconds of own time by group."""
    groups = dict.fromkeys(["SUMO step", "lane reads", "edge reads", "vehicle reads", "other libsumo",
                            "sums over C maps", "Python (kit, numpy)"], 0.0)
    for (_, _, name), (_, _, own, _, _) in stats.stats.items():
        if "simulation_step" in name:
            groups["SUMO step"] += own
        elif "_libsumo.lane_" in name:
            groups["lane reads"] += own
        elif "_libsumo.edge_" in name:
            groups["edge reads"] += own
        elif "_libsumo.vehicle_" in name:
            groups["vehicle reads"] += own
        elif "_libsumo." in name:
            groups["other libsumo"] += own
        elif name == "<built-in method builtins.sum>":
            groups["sums over C maps"] += own
        else:
            groups["Python (kit, numpy)"] += own
    return groups


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="grid4x4", help="intersection, arterial3, grid2x2 or a RESCO map")
    parser.add_argument("--episode-s", type=int, default=1000)
    args = parser.parse_args()
    env = make(args.scenario, args.episode_s)
    env_episode(env, tsc_kit.EVAL_SEEDS[1])  # warm: files read, SUMO loaded once
    profile = cProfile.Profile()
    profile.runcall(env_episode, env, tsc_kit.EVAL_SEEDS[0])
    env.close()
    groups = split(pstats.Stats(profile))
    total = sum(groups.values())
    print(f"{args.scenario}, one {args.episode_s} s episode of random actions under cProfile: {total:.3f} s")
    for name, seconds in groups.items():
        print(f"  {name:22s} {seconds:7.3f} s  {100 * seconds / total:5.1f} %")


if __name__ == "__main__":
    main()
