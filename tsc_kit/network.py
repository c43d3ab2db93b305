"""Many signals: a network of intersections as a PettingZoo ParallelEnv, one agent per signal. Notebook 08.

:func:`make_network_env` takes a shipped network (``net="arterial3"``, ``"grid2x2"``) or a user's
(``net_file=``, ``route_file=``, ``sumocfg=``, ``begin_s=``) with any number of signals. The
agents are the traffic-light ids. Each agent sees, does and earns what the single environment
would on its own intersection: a :class:`~tsc_kit.state.Snapshot` per signal, the same observation
(the kit's or, with ``observation="resco"``, RESCO's),
the same rewards, the same timing rules (one :class:`~tsc_kit.timing.SignalClock` per signal) and
the same options (timings, demand, mixes, ``penetration_rate``, ``sensing_range_m``). Both
environments run on one engine, :class:`tsc_kit.sim.simulation.SignalSimulation`, whose decision step this
env takes for all its signals at once (``env.is_network`` True; the single env takes it for one).

At the last step every agent's info holds the network-wide metrics under the single env's names
(:mod:`tsc_kit.sim.metrics`; ``queue_length`` counts the halting vehicles on the incoming lanes of all
signals), and :meth:`NetworkEnv.intersection_metrics` gives them signal by signal.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path

import gymnasium as gym
import numpy as np
import pandas as pd
from pettingzoo import ParallelEnv

from .env import ENV_KEYWORDS, NETWORK_KEYWORDS
from .options import SimOptions, check_keywords, sim_options
from .sim.scenario import NETS, Network
from .sim.simulation import ScenarioOptions, SignalSimulation
from .state import OBSERVATIONS, Snapshot, observation_space

NETWORKS = {name: NETS[name] / f"{name}.net.xml" for name in ("arterial3", "grid2x2")}  # the shipped networks


def network_file(net: str) -> Path:
    """The net file of a shipped network; an unknown name lists the shipped ones."""
    if net not in NETWORKS:
        close = difflib.get_close_matches(str(net), list(NETWORKS), n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise ValueError(f"unknown network {net!r}{hint}; the shipped networks are {sorted(NETWORKS)}, or pass "
                         "net_file= (or sumocfg=) for your own.")
    return NETWORKS[net]


class NetworkEnv(SignalSimulation, ParallelEnv):
    """Several signalised intersections in one SUMO simulation; a PettingZoo ``ParallelEnv``.

    ``reset(seed=)`` -> ``(observations, infos)``; ``step({agent: green})`` -> ``(observations,
    rewards, terminations, truncations, infos)``, each a dict by agent. Every live agent needs an
    action at every step. After the last step (``episode_s``) every agent is truncated and
    ``env.agents`` is empty. ``env.snapshots[agent]`` holds each signal's Snapshots (the reset one
    first), ``env.series()`` the network's per-second curves.

    ``shared_spaces=True`` gives every signal the same spaces, so that one policy can serve signals
    with different lanes and greens (RESCO's Cologne and Ingolstadt maps): the observation is zero-
    padded to the longest and ends with a one-hot of the signal; the actions go up to the most
    greens of any signal, and one past a signal's own greens keeps its current green.

    The scenario's options are the single env's: keywords or ``options=SimOptions(...)``, kept as
    ``env.options`` (with ``net=``, its ``net_file`` is the shipped network's).
    """

    metadata = {"name": "tsc_kit_network_v0", "render_modes": []}
    is_network = True

    def __init__(self, net: str | None = None, reward: str | Callable = "momentum",
                 traffic: str | dict | None = None, seed: int | None = None, *, options: SimOptions | None = None,
                 shared_spaces: bool = False, **keywords):
        options = sim_options("NetworkEnv()", options, keywords, ("net", *ENV_KEYWORDS, *NETWORK_KEYWORDS, "options"))
        if net is not None and (options.net_file is not None or options.sumocfg is not None):
            raise ValueError("give net= (a shipped network) or net_file=/sumocfg= (your own), not both.")
        if net is None and options.net_file is None and options.sumocfg is None:
            raise ValueError(f"which network? Pass net= (one of {sorted(NETWORKS)}) or net_file=/sumocfg=.")
        self.net = net
        if net:
            options = replace(options, net_file=network_file(net))
        super().__init__(reward, traffic, seed, options, read_scene=Network.from_net)
        self.network: Network = self.scene
        self.possible_agents = list(self.network.tl_ids)
        self.agents: list[str] = []
        self.render_mode = None
        self.by_agent = dict(zip(self.possible_agents, self.junctions))
        self._observation_spaces = {a: observation_space(j.intersection, self.options.observation)
                                    for a, j in self.by_agent.items()}
        self._action_spaces = {a: gym.spaces.Discrete(len(j.intersection.greens)) for a, j in self.by_agent.items()}
        self.greens = {a: s.n for a, s in self._action_spaces.items()}  # each signal's own number of greens
        self.shared_spaces = bool(shared_spaces)
        if self.shared_spaces:  # one space for all: padded observations + the signal's one-hot, the most greens
            size = max(s.shape[0] for s in self._observation_spaces.values()) + len(self.by_agent)
            most, high = max(self.greens.values()), max(s.high.max() for s in self._observation_spaces.values())
            self._observation_spaces = dict.fromkeys(self.by_agent, gym.spaces.Box(0.0, high, (size,), np.float32))
            self._action_spaces = dict.fromkeys(self.by_agent, gym.spaces.Discrete(most))
        self._rng = np.random.default_rng()

    # the episode so far, the engine's records by agent: each signal's Snapshots (the reset one first), rewards
    snapshots = property(lambda self: dict(zip(self.possible_agents, self._snapshots)))
    rewards = property(lambda self: dict(zip(self.possible_agents, self._rewards)))

    def _observe(self, k: int, snapshot: Snapshot) -> np.ndarray:
        """Signal k's observation; with shared spaces zero-padded, ending with the signal's one-hot."""
        obs = OBSERVATIONS[self.options.observation](snapshot)
        if not self.shared_spaces:
            return obs
        shared = np.zeros(self._observation_spaces[self.possible_agents[k]].shape, np.float32)
        shared[:obs.size] = obs
        shared[-len(self.possible_agents) + k] = 1.0
        return shared

    def observation_space(self, agent: str) -> gym.spaces.Box:
        return self._observation_spaces[self._known(agent)]

    def action_space(self, agent: str) -> gym.spaces.Discrete:
        return self._action_spaces[self._known(agent)]

    def _known(self, agent: str) -> str:
        if agent not in self.by_agent:
            raise ValueError(f"no agent {agent!r} in this network; its agents (traffic lights) are "
                             f"{self.possible_agents}.")
        return agent

    # ------------------------------------------------------------------ PettingZoo API
    def reset(self, seed: int | None = None, options: dict | None = None):
        seed = self._take_seed(seed)
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        observations, infos = self._start(seed, self._rng)
        self.agents = list(self.possible_agents)
        return self._by_agent(observations), self._by_agent(infos)

    def step(self, actions: dict):
        if not self.agents:
            raise RuntimeError("the episode is over (or never started); call env.reset() first.")
        self._check_running()
        actions = checked_actions(actions, self.agents, {a: s.n for a, s in self._action_spaces.items()})
        if self.shared_spaces:  # an action past a signal's own greens keeps its green
            snapshots = self.snapshots
            actions = {a: g if g < self.greens[a] else snapshots[a][-1].green for a, g in actions.items()}
        observations, rewards, infos, done = self._decide([actions[a] for a in self.possible_agents])
        self.actions.append(actions)
        if done:
            self.agents = []
        terminations = dict.fromkeys(self.possible_agents, False)
        truncations = dict.fromkeys(self.possible_agents, done)
        return self._by_agent(observations), self._by_agent(rewards), terminations, truncations, self._by_agent(infos)

    def _by_agent(self, values: list) -> dict:
        """The engine's values by junction as a dict by agent."""
        return dict(zip(self.possible_agents, values))

    def render(self):
        raise NotImplementedError("draw a network with tsc_kit.draw_network(env=env) or animate its frames.")

    # ------------------------------------------------------------------ one signal at a time
    def agent_view(self, agent: str) -> AgentView:
        """Signal `agent` seen the way the single env shows its one signal (for controllers and policies)."""
        return AgentView(self, self._known(agent))

    def intersection_metrics(self) -> pd.DataFrame:
        """The episode so far signal by signal: one row per intersection.

        ``queue_length``: mean halting vehicles on its incoming lanes per second; ``halted_veh_s``:
        vehicle-seconds halted there (its share of the network's waiting); ``co2_g``: CO2 emitted on
        its incoming lanes; ``phase_switches``: its changes of green.
        """
        queues = np.array(self._recorded().junction_queues, dtype=float).reshape(-1, len(self.junctions))
        rows = []
        for k, (agent, junction) in enumerate(self.by_agent.items()):
            rows.append({"intersection": agent,
                         "queue_length": float(queues[:, k].mean()) if len(queues) else 0.0,
                         "halted_veh_s": float(queues[:, k].sum()),
                         "co2_g": float(sum(s.co2_g for s in self.snapshots[agent])),
                         "phase_switches": junction.clock.switches})
        return pd.DataFrame(rows)


class AgentView(ScenarioOptions):
    """One signal of a :class:`NetworkEnv` with what a controller or a policy reads from a single env:
    its ``intersection``, ``clock``, ``snapshots`` and spaces, the scenario's options (``delta_t``,
    ``tls_program``, ...), the ``scene`` and demand (``route_files``, ``streams``, ``begin_s``, ``mix``,
    ``demand_ranges``); and, as a signal of a network (``is_network`` True), the ``network`` and
    ``agent_view`` of its other signals."""

    is_network = True

    def __init__(self, env: NetworkEnv, agent: str):
        self.network_env, self.agent = env, agent
        junction = env.by_agent[agent]
        self.intersection, self.clock = junction.intersection, junction.clock
        self.observation_space, self.action_space = env.observation_space(agent), env.action_space(agent)
        self.options, self.scene, self.begin_s = env.options, env.scene, env.begin_s
        self.route_files, self.streams = env.route_files, env.streams
        self.mix, self.demand_ranges = env.mix, env.demand_ranges
        self.network, self.agent_view = env.network, env.agent_view

    @property
    def snapshots(self) -> list[Snapshot]:
        return self.network_env.snapshots[self.agent]


def checked_actions(actions, agents: Sequence[str], n_actions: dict[str, int]) -> dict[str, int]:
    """Every live agent's action, checked: a ValueError names missing or unknown agents and bad actions."""
    if not hasattr(actions, "keys"):
        raise TypeError(f"actions must be a dict agent -> green phase, got a {type(actions).__name__}; "
                        f"e.g. {dict.fromkeys(agents, 0)}.")
    unknown = sorted((a for a in actions if a not in agents), key=str)
    missing = [a for a in agents if a not in actions]
    if unknown or missing:
        problems = ([f"no action for {missing}"] if missing else []) + \
                   ([f"{unknown} are not live agents here"] if unknown else [])
        raise ValueError(f"actions need one green phase per live agent: {'; '.join(problems)}. "
                         f"The agents are {list(agents)}.")
    checked = {}
    for agent in agents:
        action = np.asarray(actions[agent]).reshape(-1)
        n = n_actions[agent]
        if action.size != 1 or action.dtype.kind not in "iu" or not 0 <= int(action[0]) < n:
            raise ValueError(f"action {actions[agent]!r} of agent {agent!r} is not a green phase; "
                             f"choose an integer 0..{n - 1}.")
        checked[agent] = int(action[0])
    return checked


def make_network_env(net: str | None = None, reward: str | Callable = "momentum",
                     traffic: str | dict | None = None, seed: int | None = None, **options) -> NetworkEnv:
    """A network of signals as a PettingZoo ParallelEnv; see :class:`NetworkEnv`. Notebook 08.

    ``make_network_env("arterial3")``, ``make_network_env("grid2x2", reward="queue")`` or your own
    ``make_network_env(net_file="city.net.xml", route_file="city.rou.xml")``. The keywords are the
    single env's (:func:`tsc_kit.make_env`); an unknown one names the closest.
    """
    check_keywords("make_network_env()", options, (*ENV_KEYWORDS, *NETWORK_KEYWORDS))
    shared = {k: options.pop(k) for k in NETWORK_KEYWORDS if k in options}
    return NetworkEnv(net, reward=reward, traffic=traffic, seed=seed, options=SimOptions(**options), **shared)
