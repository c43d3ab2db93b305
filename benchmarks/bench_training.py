"""Training speed of DQN, PPO and A2C side by side, and the wall time of each reproduction preset.

    python benchmarks/bench_training.py [--steps 4000] [--jobs 2] [--run class] [--algos-only] [--peer-only]

Measures (peer) stable-baselines3's DQN with Table I's settings learning on the kit's env and on sumo-rl's
SumoEnvironment over the same intersection, the same net and route file (sumo-rl's own observation and
reward), steps per second side by side, interleaved, the median of --repeats; (0) training steps per second of
DQN (Table I), PPO and A2C (tsc_kit.ALGO_DEFAULTS) on the same 1000 s episodes, one after another in this
process, (1) Table I training steps per second, one run alone and `--jobs` runs at once (one torch thread
each, as the grid runs them), (2) the time of an evaluation episode, (3) the `smoke` preset end to end
(measured). The `class` and `paper` presets are *estimated* from these measurements (each DQN task = its steps
at the parallel speed + its evaluation episodes, tasks scheduled longest first on `--jobs` processes), unless
`--run` names them: then they run for real, into a temporary folder. The machine is shared: other work slows
every figure.
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import tempfile
import time
from dataclasses import replace

import peer
from joblib import Parallel, delayed

import tsc_kit
from tsc_kit.studies.engine import run_cell
from tsc_kit.studies.experiments import PRESETS, reproduce
from tsc_kit.studies.study import Cell, Scenario, method


def timed_tasks(cells: list[Cell], study, jobs: int) -> tuple[list[dict], float]:
    start = time.perf_counter()
    results = Parallel(n_jobs=jobs, backend="loky")(delayed(run_cell)(c, study) for c in cells)
    return results, time.perf_counter() - start


def agent(seed: int) -> Cell:
    return Cell(Scenario("homogeneous"), method("dqn-momentum"), seed)


def estimate_s(preset, jobs: int, steps_per_s: float, episode_s: float, controller_episode_s: float,
               task_overhead_s: float) -> float:
    """Wall time of a preset: its tasks, longest first, each to the process that frees up first."""
    episodes = preset.total_timesteps // (preset.scenarios[0].episode_s // 5)
    curve_points = episodes // preset.checkpoint_every + 1 + bool(episodes % preset.checkpoint_every)
    scale = preset.scenarios[0].episode_s / 1000
    n_eval = len(preset.eval_seeds)
    dqn = (preset.total_timesteps / steps_per_s + task_overhead_s  # + the untrained self's episodes
           + (curve_points * len(preset.curve_seeds) + 2 * n_eval) * episode_s * scale)
    controller = n_eval * controller_episode_s * scale + task_overhead_s
    durations = sorted((dqn if c.train_seed is not None else controller for c in preset.cells()), reverse=True)
    free = [0.0] * jobs
    for d in durations:
        free[free.index(min(free))] += d
    return max(free)


def kit_training_steps_per_s(env, settings, steps: int, seed: int) -> float:
    """As :func:`peer.sumo_rl_training_steps_per_s`, on the kit's env: SB3's learn(), construction and the
    first reset not timed."""
    from tsc_kit.models import torch_threads
    from tsc_kit.sb3_models import sb3_model

    with torch_threads(1):
        model = sb3_model(settings, env, seed)
        model.learn(1)
        start = time.perf_counter()
        model.learn(int(steps), reset_num_timesteps=False)
        return steps / (time.perf_counter() - start)


def peer_rows(steps: int, repeats: int) -> None:
    """The kit's env and sumo-rl's under the same SB3 DQN (Table I), steps per second side by side."""
    if not peer.available():
        print("peer: sumo-rl is not installed (pip install 'tsc_kit[resco]'); no peer row")
        return
    env = tsc_kit.make_env("momentum", "homogeneous")
    env.reset(seed=tsc_kit.EVAL_SEEDS[0])
    with tempfile.TemporaryDirectory(prefix="tsc_kit_peer_") as tmp:
        route = shutil.copy(env.route_files[0] if env.route_files else env._workdir / "demand.rou.xml", tmp)
        timing = (env.episode_s, env.delta_t, env.yellow_s, env.min_green_s, env.max_green_s)
        kit, other = [], []
        for k in range(repeats):
            kit.append(kit_training_steps_per_s(env, tsc_kit.settings.TABLE_I, steps, k))
            other.append(peer.sumo_rl_training_steps_per_s(env.scene.net_file, route, *timing,
                                                           tsc_kit.settings.TABLE_I, steps, k))
    env.close()
    a, b = statistics.median(kit), statistics.median(other)
    print(f"DQN (Table I) learning {steps:,} steps, {env.episode_s} s episodes, {env.delta_t} s decisions, one torch "
          f"thread, median of {repeats}:")
    print(f"  the kit's env (momentum reward)        : {a:6.0f} steps/s")
    print(f"  sumo-rl's SumoEnvironment (its reward) : {b:6.0f} steps/s")
    print(f"  the kit / sumo-rl                      : {a / b:6.2f}x the peer's rate", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=4000, help="training steps of each measured run")
    parser.add_argument("--jobs", type=int, default=2, help="processes, as in reproduce --jobs")
    parser.add_argument("--run", nargs="*", default=[], choices=["class", "paper"],
                        help="presets to run for real instead of estimating them")
    parser.add_argument("--algos-only", action="store_true", help="only the DQN / PPO / A2C comparison")
    parser.add_argument("--peer-only", action="store_true", help="only the kit beside sumo-rl")
    parser.add_argument("--repeats", type=int, default=3, help="runs of each side for the peer rows")
    args = parser.parse_args()

    peer_rows(args.steps, args.repeats)
    if args.peer_only:
        return

    print(f"training steps/s, {args.steps:,} steps, momentum reward, homogeneous traffic, 1000 s episodes, "
          "one torch thread:")
    for algo in tsc_kit.ALGO_DEFAULTS:
        result = tsc_kit.train_agent(algo, "momentum", "homogeneous", seed=0, total_timesteps=args.steps,
                                     curve_seeds=(), validation_seeds=(), progress_bar=False)
        print(f"  {algo.upper():4s}: {result.steps_per_second:6.0f} steps/s")
    if args.algos_only:
        return

    bench = replace(PRESETS["paper"], name="bench", total_timesteps=args.steps,
                    checkpoint_every=max(args.steps // 400, 1),
                    eval_seeds=tsc_kit.EVAL_SEEDS[:3], curve_seeds=tsc_kit.EVAL_SEEDS[:2], series=False)
    episodes = 3 * len(bench.curve_seeds) + 2 * len(bench.eval_seeds)  # curve points, evaluation, untrained self
    alone, _ = timed_tasks([agent(0)], bench, 1)
    together, _ = timed_tasks([agent(s) for s in range(args.jobs)], bench, args.jobs)
    controllers, _ = timed_tasks([Cell(Scenario("homogeneous"), method("max-pressure"))], bench, 1)
    rate1 = args.steps / alone[0]["train_s"]
    rate = sum(args.steps / r["train_s"] for r in together) / len(together)
    episode = sum(r["wall_s"] - r["train_s"] for r in together) / len(together) / episodes
    controller_episode = controllers[0]["wall_s"] / len(bench.eval_seeds)
    print(f"DQN (Table I, train every step), 1000 s episodes, {args.steps:,} steps per run:")
    print(f"  training steps/s, one run alone          : {rate1:6.0f}")
    print(f"  training steps/s, each of {args.jobs} runs at once : {rate:6.0f}")
    print(f"  evaluation episode of 1000 s, DQN        : {episode:6.2f} s")
    print(f"  evaluation episode of 1000 s, controller : {controller_episode:6.2f} s")

    with tempfile.TemporaryDirectory(prefix="tsc_kit_bench_") as tmp:
        start = time.perf_counter()
        reproduce("smoke", f"{tmp}/smoke", jobs=args.jobs, progress=False)
        smoke_s = time.perf_counter() - start
        print(f"preset smoke : {smoke_s:6.0f} s measured ({len(PRESETS['smoke'].cells())} cells, --jobs {args.jobs})")
        for name in ("class", "paper"):
            preset = PRESETS[name]
            runs = sum(c.train_seed is not None for c in preset.cells())
            if name in args.run:
                start = time.perf_counter()
                reproduce(name, f"{tmp}/{name}", jobs=args.jobs, progress=False)
                print(f"preset {name} : {(time.perf_counter() - start) / 60:6.1f} min measured")
                continue
            wall = estimate_s(preset, args.jobs, rate, episode, controller_episode, task_overhead_s=2.0)
            print(f"preset {name} : {wall / 60:6.1f} min ESTIMATED from the runs above ({runs} DQN runs x "
                  f"{preset.total_timesteps:,} steps at {rate:.0f} steps/s + evaluation, --jobs {args.jobs})")


if __name__ == "__main__":
    main()
