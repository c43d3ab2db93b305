"""What the single and the network environment share: checked options, SUMO's start, every second.

:class:`SignalSimulation` is the engine under :class:`tsc_kit.TrafficSignalEnv` (one signal) and
:class:`tsc_kit.NetworkEnv` (several): it checks the scenario's keywords before SUMO starts, writes
the episode's demand, starts libsumo, and then runs one simulated second at a time: every
:class:`~tsc_kit.sim.junction.Junction` shows its state, SUMO steps, and the network-wide metrics get
their record (:mod:`tsc_kit.sim.metrics`). Its decision step is both environments': every junction's green
asked for under the timing rules, ``delta_t`` seconds run, then every junction's Snapshot, reward and
observation; the single env is its one-junction case. ``env.is_network`` tells the two apart.
"""

from __future__ import annotations

import shutil
import tempfile
import weakref
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from ..options import SimOptions, checked_begin_s
from ..rewards import get_reward, reward_key
from ..state import Snapshot, observe
from . import sumo, worker
from .demand import DEMAND_RANGES, resolve_mix, write_demand
from .junction import Junction
from .metrics import EpisodeRecorder
from .programs import actuated_program
from .routes import check_route_files, read_sumocfg
from .run import SumoRun
from .scenario import read_net
from .worker import SimulationProcess

TRAIN_SEEDS_BELOW = 1_000_000  # reset() without a seed draws its demand seed from [0, this)


def check_seed(seed, name: str = "seed") -> int | None:
    """`seed` as an int >= 0 (None stays None: a random demand); else an error that names it and the fix.
    numpy, gymnasium and SUMO take no negative seed, and they would say so only once SUMO starts."""
    if seed is None:
        return None
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)):
        raise TypeError(f"{name}={seed!r}: a seed is a whole number >= 0, e.g. {name}=0 (or None: a random demand).")
    if seed < 0:
        raise ValueError(f"{name}={seed}: a seed is a whole number >= 0 (numpy and SUMO take no negative seed); "
                         f"e.g. {name}={-int(seed)}.")
    return int(seed)


class ScenarioOptions:
    """The scenario's options as attributes (``env.delta_t``, ``env.tls_program``, ...), read from
    ``self.options`` (the one source); the timing rules from its Timing."""

    timing = property(lambda self: self.options.timing)
    tls_program = property(lambda self: self.options.tls_program)
    penetration_rate = property(lambda self: self.options.penetration_rate)
    sensing_range_m = property(lambda self: self.options.sensing_range_m)
    demand_scale = property(lambda self: self.options.demand_scale)
    sumo_args = property(lambda self: self.options.sumo_args)
    delta_t = property(lambda self: self.timing.delta_t)
    yellow_s = property(lambda self: self.timing.yellow_s)
    min_green_s = property(lambda self: self.timing.min_green_s)
    max_green_s = property(lambda self: self.timing.max_green_s)
    episode_s = property(lambda self: self.timing.episode_s)


class SignalSimulation(ScenarioOptions):
    """Options, SUMO, the per-second loop and the decision step for one or several signals
    (``self.junctions``); each junction's Snapshots and rewards of the episode, in junction order."""

    is_network = False  # the one way to ask: True for tsc_kit.NetworkEnv (PettingZoo's API, an agent per signal)

    def __init__(self, reward, traffic, seed, options: SimOptions, read_scene: Callable) -> None:
        """Resolve the scenario's files and check what needs them (a ValueError names the problem and
        the fix); nothing starts yet. `options` checked itself when it was made.

        `read_scene(net_file)` returns the scene: an Intersection (one signal) or a Network.
        """
        self.options = options
        self.reward_name = reward_key(reward) if isinstance(reward, str) else getattr(reward, "__name__", "custom")
        self.reward_fn = get_reward(reward)
        config = read_sumocfg(options.sumocfg) if options.sumocfg is not None else {}
        self.scene = read_scene(options.net_file or config.get("net_file"))
        route_file = options.route_file
        if route_file is not None:
            route_files = [route_file] if isinstance(route_file, (str, Path)) else list(route_file)
        else:
            route_files = config.get("route_files", [])
        self.route_files = tuple(Path(f) for f in route_files)
        self.additional_files = tuple(config.get("additional_files", ()))
        self.begin_s = options.begin_s if options.begin_s is not None else checked_begin_s(config.get("begin_s", 0.0))
        if self.route_files and traffic is not None:
            raise ValueError("traffic= sets the mix of the kit's own generated demand; a route file brings its own "
                             "vehicles and types. Leave traffic out, or change the vTypes in the route file.")
        self.mix = resolve_mix(traffic or "homogeneous")
        self.traffic = "route file" if self.route_files else traffic if isinstance(traffic, str) else \
            "homogeneous" if traffic is None else "custom"
        self.streams = None  # the route files' demand, read once (None: the kit's generated demand)
        if self.route_files:
            edges = {e.getID() for e in read_net(self.scene.net_file).getEdges()}
            self.streams = check_route_files(self.route_files, edges, self.begin_s, self.timing.episode_s)
        self.demand_ranges = dict(options.demand_ranges or DEMAND_RANGES)
        missing = {d for _, _, d in self.scene.routes} - set(self.demand_ranges)
        if missing and not self.route_files:
            raise ValueError(f"demand_ranges lacks the directions {sorted(missing)}.")
        self._first_seed = check_seed(seed)
        self.junctions = [Junction(x, self.timing, self.tls_program, self.penetration_rate, self.sensing_range_m)
                          for x in self.scene.intersections]
        if options.isolated:
            worker.warm_up()  # the zygote starts importing the kit while this env is set up
        self._workdir = Path(tempfile.mkdtemp(prefix="tsc_kit_"))
        weakref.finalize(self, shutil.rmtree, self._workdir, True)  # removed with the env
        self._running = False
        self._run: SumoRun | SimulationProcess | None = None  # the episode's simulation, where SUMO runs
        self._record: EpisodeRecorder | None = None  # the finished episode's record, kept here
        self.episode_seed: int | None = None
        self._snapshots: list[list[Snapshot]] = [[] for _ in self.junctions]  # by junction: the reset one first
        self._rewards: list[list[float]] = [[] for _ in self.junctions]
        self.actions: list = []  # the env's actions, one per step (resume() replays them)

    # ------------------------------------------------------------------ the episode's start
    def _take_seed(self, seed: int | None) -> int | None:
        """The seed of this reset: the one given, else (once) the constructor's."""
        if seed is None and self._first_seed is not None:
            seed, self._first_seed = self._first_seed, None
        return check_seed(seed)

    def _start(self, seed: int | None, rng) -> tuple[list[np.ndarray], list[dict]]:
        """Write the episode's files and start SUMO with them (in a clean process of its own unless
        ``isolated=False``); every junction reset. Without a seed, the demand's seed is drawn from `rng`
        (the env's np_random). Returns every junction's first observation and info."""
        self.episode_seed = int(seed) if seed is not None else int(rng.integers(TRAIN_SEEDS_BELOW))
        self._workdir.mkdir(exist_ok=True)  # again, after a close()
        route_files = list(self.route_files)
        if not route_files:
            route_files = [self._workdir / "demand.rou.xml"]
            ranges = {d: (low * self.demand_scale, high * self.demand_scale) for d, (low, high)
                      in self.demand_ranges.items()}
            write_demand(route_files[0], self.episode_seed, self.scene, self.mix, self.episode_s,
                         ranges, self.begin_s)
        additional = list(self.additional_files)
        if self.tls_program == "actuated":
            additional.append(self._workdir / "actuated.add.xml")
            additional[-1].write_text(actuated_program(self.scene.intersections, self.timing))
        args = ["-n", str(self.scene.net_file), "-r", ",".join(map(str, route_files)),
                *(["--additional-files", ",".join(map(str, additional))] if additional else []),
                "--begin", f"{self.begin_s:g}", "--seed", str(self.episode_seed % 2**31), "--step-length", "1",
                "--waiting-time-memory", str(self.episode_s + 1), "--time-to-teleport", "-1",
                "--device.tripinfo.probability", "1",  # SUMO's trip statistics, for delay_s
                *(["--scale", f"{self.demand_scale:g}"] if self.route_files and self.demand_scale != 1 else []),
                "--no-step-log", "--no-warnings", "--duration-log.disable",
                "--xml-validation", "never", *self.sumo_args]
        self._end_run()
        self._record = None
        self._running = False
        run = SumoRun(self.junctions, self.begin_s, self.delta_t, self.episode_s)
        self._run = SimulationProcess(run) if self.options.isolated else run
        firsts = self._run.start(args, self.episode_seed)
        self._running = True
        self._snapshots = [[snapshot] for snapshot in firsts]
        self._rewards = [[] for _ in self.junctions]
        self.actions = []
        observations = [self._observe(k, snapshots[0]) for k, snapshots in enumerate(self._snapshots)]
        return observations, [{"time_s": 0.0, "episode_seed": self.episode_seed} for _ in self.junctions]

    def _end_run(self) -> None:
        """The episode's simulation closed (its process ended, if it has one)."""
        run, self._run = self._run, None
        if run is not None:
            run.close()

    # ------------------------------------------------------------------ one decision
    def _decide(self, greens: Sequence[int]) -> tuple[list[np.ndarray], list[float], list[dict], bool]:
        """One decision step: each junction asked for its green of `greens` (the timing rules decide),
        ``delta_t`` seconds run where SUMO runs, then each junction's Snapshot, reward and observation.
        Returns the observations, rewards and infos, by junction, and whether the episode is over (the
        infos then hold its metrics)."""
        snapshots, refused, metrics, clocks = self._run.decide(greens)
        for junction, counters in zip(self.junctions, clocks):  # (SUMO ran in a worker: its clocks, here)
            junction.clock.set_counters(counters)
        observations, rewards, infos = [], [], []
        for k, now in enumerate(snapshots):
            before = self._snapshots[k][-1]
            self._snapshots[k].append(now)
            rewards.append(float(self.reward_fn(now, before)))
            self._rewards[k].append(rewards[-1])
            observations.append(self._observe(k, now))
            infos.append({"time_s": now.time_s, "green": now.green, "refused": refused[k]})
        done = metrics is not None
        if done:
            self._running = False
            self._record = self._run.recorded(False)  # kept here: the episode's record is final
            for info in infos:
                info.update(metrics)
        return observations, rewards, infos, done

    def _observe(self, k: int, snapshot: Snapshot) -> np.ndarray:
        """Junction k's observation of `snapshot` (a network with shared spaces pads it)."""
        return observe(snapshot)

    def resume(self) -> bool:
        """Take the simulation back after it was lost (another simulation replaced it in this process with
        ``isolated=False``, or its process was interrupted): this episode again (same seed), its actions
        replayed to where it was, so snapshots, rewards and metrics are the same again (the kit's
        episodes are deterministic). True if it had to replay, False if nothing was lost."""
        if self.episode_seed is None or (self._run is not None and self._run.owns()):
            return False
        actions, seed = list(self.actions), self.episode_seed
        self.reset(seed=seed)
        for action in actions:
            self.step(action)
        return True

    def in_simulation(self, function: Callable, *args):
        """``function(*args)`` where this env's SUMO runs (its worker process, or this one), e.g. a function
        that reads libsumo; its result. ``env.in_simulation(lambda: libsumo().vehicle.getIDCount())``."""
        if self._run is None:
            raise RuntimeError("no episode has run yet: call env.reset() first.")
        if not self._run.owns():
            self._lost()
        return self._run.call(function, *args)

    # ------------------------------------------------------------------ results
    def metrics(self) -> dict[str, float]:
        """The metrics of the episode so far (final once the episode is over)."""
        return self._recorded().metrics()

    def series(self):
        """Per-second curves of the episode so far, a pandas DataFrame (see tsc_kit.sim.metrics)."""
        return self._recorded().series()

    @property
    def recorder(self) -> EpisodeRecorder | None:
        """The episode's per-second record (None before the first reset)."""
        return self._recorded() if self._run is not None or self._record is not None else None

    def _recorded(self) -> EpisodeRecorder:
        if self._record is not None:
            return self._record
        if self._run is None:
            raise RuntimeError("no episode has run yet, so there are no metrics: call env.reset() first.")
        if not self._run.owns():
            self._lost()
        return self._run.recorded(self._running)  # so far: the delay over the vehicles due until now

    def close(self):
        self._end_run()
        self._running = False
        shutil.rmtree(self._workdir, ignore_errors=True)  # reset() makes it again if needed

    def _check_running(self) -> None:
        if not self._running:
            raise RuntimeError("the episode is over (or never started); call env.reset() first.")
        if not self._run.owns():
            self._lost()

    def _lost(self):
        self._running = False
        if isinstance(self._run, SumoRun):
            raise sumo.SimulationTakenOver(
                "this environment's SUMO simulation was replaced: another environment (or this one's "
                "evaluation or training) started a simulation in this process, and libsumo runs one per "
                "process (this env has isolated=False). Call env.resume() to replay this episode to where it "
                "was, or env.reset().")
        raise sumo.SimulationGone(
            "this environment's SUMO process has ended (interrupted, or SUMO failed): call env.resume() to "
            "replay the episode to where it was, or env.reset().")
