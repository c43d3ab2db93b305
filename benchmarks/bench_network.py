"""Speed of the kit's envs against plain libsumo stepping and against sumo-rl, side by side in one run.

    python benchmarks/bench_network.py [--repeats 5] [--rows intersection arterial3 grid2x2 netgrid4x4 grid4x4 ...]

For each scenario, the median wall time of a 1000 s episode, SUMO's start included, of (a) plain libsumo
stepping of the same files with SUMO's static signal programs and nothing read, (a') the floor: plain libsumo
replaying the kit's episode's signals with only the reads its exact metrics need (bench_env.py), (b) the kit's
env with random actions and every metric on (the single env on the kit's intersection, the network env
elsewhere), and (c) sumo-rl's multi-agent env (``SumoEnvironment(single_agent=False)``: same files, same
decision step, yellow, minimum and maximum green) with random actions, if sumo-rl is installed. The rows: the
kit's intersection, the shipped arterial3 (3 signals) and grid2x2 (4), a 16-signal 4x4 grid that SUMO's
netgenerate builds at run time (300 m blocks, few vehicles), RESCO's grid4x4 (16 signals, its settings: a
decision every 10 s, 3 s yellow) and at 5 s decisions, and RESCO's ingolstadt21 (21 signals). The floor reads
every edge and incoming lane each second; on a big net the kit reads only the occupied ones, and can be below
it. Targets: the single env within 1.3x of (a); the network env on grid4x4 at or below sumo-rl and within 2x
of (a). The variants are interleaved, so they see the same machine load; the machine is shared and noisy:
compare the ratios, not the seconds.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import tempfile
from pathlib import Path

from bench_env import env_episode, plain_episode
from peer import available, sumo_rl_episode

import tsc_kit
from tsc_kit.sim import sumo

ROWS = ("intersection", "arterial3", "grid2x2", "netgrid4x4", "grid4x4", "grid4x4-5s", "ingolstadt21")


def netgrid4x4(folder: Path) -> Path:
    """A 4x4 grid of signalised crossings (16 signals, two green phases each), written by netgenerate."""
    net_file = folder / "netgrid4x4.net.xml"
    subprocess.run([str(sumo.binary("netgenerate")), "--grid", "--grid.number", "4", "--grid.length", "300",
                    "--grid.attach-length", "300",  # an approach from outside on every side: 4 arms everywhere
                    "--default.lanenumber", "2", "--tls.guess", "true", "--no-turnarounds",
                    "--no-warnings", "-o", str(net_file)], check=True, capture_output=True)
    return net_file


def make(row: str, folder: Path):
    """The kit's env of a row and its description."""
    if row == "intersection":
        return tsc_kit.make_env(traffic="homogeneous", reward="queue"), "the kit's intersection (1 signal)"
    if row == "netgrid4x4":
        env = tsc_kit.make_network_env(net_file=netgrid4x4(folder), reward="queue")
        return env, "netgenerate 4x4 grid (16 signals, the kit's demand)"
    if row in ("grid4x4", "grid4x4-5s", "ingolstadt21"):
        name, fast = row.split("-")[0], row.endswith("-5s")
        options = {**tsc_kit.resco_scenario(name), "episode_s": 1000, **({"delta_t": 5} if fast else {})}
        env = tsc_kit.make_network_env(**options, reward="queue")
        return env, f"RESCO {name} ({len(env.possible_agents)} signals, {options['delta_t']} s decisions)"
    env = tsc_kit.make_network_env(row, reward="queue")
    return env, f"{row} ({len(env.possible_agents)} signals)"


def run_row(row: str, repeats: int, folder: Path, peer: bool) -> dict:
    env, name = make(row, folder)
    seed = tsc_kit.EVAL_SEEDS[0]
    times = {"plain": [], "floor": [], "kit": [], "sumo-rl": []}
    env_episode(env, seed)  # not timed: the zygote's start (the first env of a process) and the first fork
    for _ in range(repeats):  # interleaved
        times["kit"].append(env_episode(env, seed))
        routes = [str(f) for f in env.route_files] or [str(env._workdir / "demand.rou.xml")]  # that episode's
        signals = list(env.series()["signal"])  # what the signals showed, second by second
        times["plain"].append(plain_episode(env, ",".join(routes), seed=seed))
        times["floor"].append(plain_episode(env, ",".join(routes), signals, seed=seed, reads=True))
        if peer:
            times["sumo-rl"].append(sumo_rl_episode(env.scene.net_file, routes, env.begin_s, env.episode_s,
                                                    env.delta_t, env.yellow_s, env.min_green_s, env.max_green_s,
                                                    seed))
    env.close()
    return {"name": name, **{k: statistics.median(v) if v else float("nan") for k, v in times.items()}}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5, help="episodes per variant (median reported)")
    parser.add_argument("--rows", nargs="+", default=list(ROWS), choices=ROWS)
    args = parser.parse_args()
    peer = available()
    print(f"median of {args.repeats} episodes of 1000 s, random actions; "
          f"{'sumo-rl ' + __import__('importlib.metadata').metadata.version('sumo-rl') if peer else 'no sumo-rl'}")
    print(f"{'scenario':55s} {'plain':>7s} {'floor':>16s} {'tsc_kit':>16s} {'sumo-rl':>16s} {'kit/peer':>8s}")
    with tempfile.TemporaryDirectory(prefix="bench_network_") as folder:
        for row in args.rows:
            r = run_row(row, args.repeats, Path(folder), peer)
            kit, rl, plain, floor = r["kit"], r["sumo-rl"], r["plain"], r["floor"]
            print(f"{r['name']:55s} {plain:6.2f}s {floor:6.2f}s ({floor / plain:4.2f}x) "
                  f"{kit:6.2f}s ({kit / plain:4.2f}x) "
                  f"{rl:6.2f}s ({rl / plain:4.2f}x) {kit / rl:7.2f}x", flush=True)
    print("targets: intersection <= 1.3x plain; RESCO grid4x4 <= sumo-rl and <= 2x plain")


if __name__ == "__main__":
    main()
