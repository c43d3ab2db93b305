"""What a clean SUMO process per episode costs: the kit's env isolated (the default) beside isolated=False and sumo-rl.

    python benchmarks/bench_isolation.py [--repeats 5] [--rows intersection cologne1 grid4x4]

Each env runs each episode's SUMO in a process forked from the kit's zygote (tsc_kit.sim.worker); only
decisions and Snapshots cross the pipe. Before, libsumo ran in this process (``isolated=False``, still an
option): faster per decision, but an episode could differ after earlier ones (cologne1) and two envs
could not live side by side. Per row, interleaved so that all variants see the same load, the median of:
a whole episode of random actions (reset included), the reset alone (demand, SUMO's start, and for the
isolated env taking the child forked ahead), and sumo-rl's episode on the same files (the peer). The cost
per decision is (isolated - in this process) / decisions. Run it on a quiet machine; compare ratios.
"""

from __future__ import annotations

import argparse
import statistics
import time

import peer
from bench_env import env_episode

import tsc_kit
from tsc_kit.sim import worker

ROWS = {
    "intersection": ("the kit's intersection, 1000 s, 5 s decisions", {"traffic": "homogeneous"}, False),
    "cologne1": ("RESCO cologne1, 1 signal, 3600 s, 10 s decisions", {"resco": "cologne1"}, False),
    "grid4x4": ("RESCO grid4x4, 16 signals, 3600 s, 10 s decisions", {"resco": "grid4x4"}, True),
}


def make(options: dict, network: bool, isolated: bool):
    options = dict(options)
    if "resco" in options:
        options = {**tsc_kit.resco_scenario(options.pop("resco")), **options}
    return (tsc_kit.make_network_env if network else tsc_kit.make_env)(isolated=isolated, **options)


def reset_s(env, seed: int) -> float:
    start = time.perf_counter()
    env.reset(seed=seed)
    return time.perf_counter() - start


def row(name: str, options: dict, network: bool, repeats: int) -> None:
    seed = tsc_kit.EVAL_SEEDS[0]
    isolated, inline = make(options, network, True), make(options, network, False)
    env_episode(isolated, seed)  # the zygote started, the first child forked
    times = {"isolated": [], "not polling": [], "in this process": [], "reset isolated": [],
             "reset in this process": [], "sumo-rl": []}
    spins = worker.PARENT_SPIN_S, worker.CHILD_SPIN_S
    for _ in range(repeats):
        times["isolated"].append(env_episode(isolated, seed))
        worker.PARENT_SPIN_S = worker.CHILD_SPIN_S = 0.0  # each reset forks a child with today's settings
        times["not polling"].append(env_episode(isolated, seed))
        worker.PARENT_SPIN_S, worker.CHILD_SPIN_S = spins
        times["in this process"].append(env_episode(inline, seed))
        times["reset isolated"].append(reset_s(isolated, seed))
        times["reset in this process"].append(reset_s(inline, seed))
        if peer.available():
            times["sumo-rl"].append(peer.sumo_rl_episode(
                isolated.scene.net_file, isolated.route_files or [isolated._workdir / "demand.rou.xml"],
                isolated.begin_s, isolated.episode_s, isolated.delta_t, isolated.yellow_s, isolated.min_green_s,
                isolated.max_green_s, seed))
    decisions = isolated.episode_s // isolated.delta_t
    isolated.close()
    inline.close()
    m = {k: statistics.median(v) if v else float("nan") for k, v in times.items()}
    print(name)
    print(f"  episode, isolated (the default)  : {m['isolated']:.3f} s (median of {repeats})")
    print(f"  episode, in this process         : {m['in this process']:.3f} s")
    print(f"  episode, isolated, not polling   : {m['not polling']:.3f} s (ends sleep at once while waiting)")
    print(f"  isolated / in this process       : {m['isolated'] / m['in this process']:.2f}x "
          f"(not polling {m['not polling'] / m['in this process']:.2f}x)")
    print(f"  per decision, isolation's cost   : {(m['isolated'] - m['in this process']) / decisions * 1e6:.0f} us "
          f"({decisions} decisions)")
    print(f"  reset, isolated / in this process: {m['reset isolated'] * 1e3:.1f} ms / "
          f"{m['reset in this process'] * 1e3:.1f} ms")
    print(f"  sumo-rl (the peer), same files   : {m['sumo-rl']:.3f} s; isolated kit / sumo-rl "
          f"{m['isolated'] / m['sumo-rl']:.2f}x", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--rows", nargs="+", default=list(ROWS), choices=list(ROWS))
    args = parser.parse_args()
    for key in args.rows:
        row(*ROWS[key], args.repeats)


if __name__ == "__main__":
    main()
