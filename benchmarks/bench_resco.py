"""Speed on RESCO's maps: the kit's network env, plain libsumo and sumo-rl's multi-agent env, in one run.

    python benchmarks/bench_resco.py [--maps grid4x4 ingolstadt21] [--repeats 3] [--episode-s 1000]

For each map (RESCO's settings from ``tsc_kit.resco_scenario``; an episode of ``--episode-s`` seconds from
the map's begin), prints the median wall time, SUMO's start included, of (a) plain libsumo stepping with
the net's static programs and nothing read, (b) the kit's network env with random actions for every
signal and every metric on, and (c) sumo-rl's PettingZoo parallel env (``sumo_rl.parallel_env``, on
libsumo, its default observation and reward, the same decision step and yellow) with random actions.
The three are interleaved, so they see the same machine load; compare the ratios, not the seconds.
Needs ``pip install 'tsc_kit[resco]'`` (sumo-rl).
"""

from __future__ import annotations

import argparse
import statistics

from bench_env import env_episode, plain_episode
from peer import sumo_rl_episode

import tsc_kit
from tsc_kit.sim.resco_maps import MAPS
from tsc_kit.sim.routes import read_sumocfg


def compare(name: str, repeats: int, episode_s: int) -> None:
    options = {**tsc_kit.resco_scenario(name), "episode_s": episode_s}
    env = tsc_kit.make_network_env(**options, reward="queue")
    seed = tsc_kit.EVAL_SEEDS[0]
    times = {"plain": [], "kit": [], "sumo-rl": []}
    for _ in range(repeats):  # interleaved
        times["kit"].append(env_episode(env, seed))
        times["plain"].append(plain_episode(env, ",".join(map(str, env.route_files)), seed=seed))
        files = read_sumocfg(options["sumocfg"])
        times["sumo-rl"].append(sumo_rl_episode(files["net_file"], files["route_files"], options["begin_s"],
                                                episode_s, options["delta_t"], options["yellow_s"],
                                                options["delta_t"], options["max_green_s"], seed))
    env.close()
    median = {k: statistics.median(v) for k, v in times.items()}
    print(f"{name} ({len(env.possible_agents)} signals, {episode_s} s from t = {options['begin_s']} s, a decision "
          f"every {options['delta_t']} s; median of {repeats})")
    print(f"  plain libsumo, static programs : {median['plain']:.2f} s")
    print(f"  tsc_kit network env, metrics on: {median['kit']:.2f} s  ({median['kit'] / median['plain']:.2f}x plain)")
    print(f"  sumo-rl parallel env (libsumo) : {median['sumo-rl']:.2f} s  "
          f"({median['sumo-rl'] / median['plain']:.2f}x plain)")
    print(f"  kit / sumo-rl                  : {median['kit'] / median['sumo-rl']:.2f}x", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--maps", nargs="+", default=["grid4x4", "ingolstadt21"], choices=list(MAPS))
    parser.add_argument("--repeats", type=int, default=3, help="episodes per variant (median reported)")
    parser.add_argument("--episode-s", type=int, default=1000, help="simulated seconds per episode")
    args = parser.parse_args()
    for name in args.maps:
        compare(name, args.repeats, args.episode_s)


if __name__ == "__main__":
    main()
