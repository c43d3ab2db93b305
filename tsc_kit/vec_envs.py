"""A network env as stable-baselines3 VecEnvs: one shared policy over all signals, or one signal of a lockstep.

Every sub-env is the one network env (libsumo's one simulation per process; SuperSuit's conversion copies
the env and lags behind stable-baselines3 2.x), so both share :func:`one_simulation_vec_env`.
"""

from __future__ import annotations

import numpy as np


def one_simulation_vec_env(env, n: int, observation_space, action_space, methods: dict):
    """An SB3 VecEnv of `n` sub-envs that are all `env`; `methods` give reset, step_async, step_wait (and close)."""
    from stable_baselines3.common.vec_env import VecEnv  # lazy: SB3 and torch add ~1.4 s to import tsc_kit

    def __init__(self):
        VecEnv.__init__(self, n, observation_space, action_space)
        self.network_env, self.reward_name = env, env.reward_name

    shared = {
        "__init__": __init__,
        "close": lambda self: None,
        "get_attr": lambda self, name, indices=None: [getattr(env, name)] * len(self._get_indices(indices)),
        "set_attr": lambda self, name, value, indices=None: setattr(env, name, value),
        "env_method": lambda self, name, *args, indices=None, **kwargs:
            [getattr(env, name)(*args, **kwargs)] * len(self._get_indices(indices)),
        "env_is_wrapped": lambda self, wrapper_class, indices=None: [False] * len(self._get_indices(indices)),
    }
    return type("OneSimulationVecEnv", (VecEnv,), {**shared, **methods})()


def shared_policy_env(env):
    """The network's signals as one VecEnv, a sub-env per signal: one policy learns from every signal
    (parameter sharing; the same spaces at every signal: ``shared_spaces=True``). At the episode's end the
    env resets (SB3's convention), the last observation in ``infos[i]["terminal_observation"]``. Notebook 08.
    """
    spaces = {(env.observation_space(a).shape, int(env.action_space(a).n)) for a in env.possible_agents}
    if len(spaces) > 1:
        raise ValueError(f"one shared policy needs the same observation and action spaces at every signal; "
                         f"this network has {sorted(spaces)} (observation shape, greens). Make the env with "
                         "shared_spaces=True (padded observations, an action past a signal's greens keeps it).")
    agents = env.possible_agents

    def reset(self):
        obs, infos = env.reset(seed=self._seeds[0])
        self._reset_seeds()
        self.reset_infos = [infos[a] for a in agents]
        return np.stack([obs[a] for a in agents])

    def step_async(self, actions):
        self._actions = {a: int(g) for a, g in zip(agents, np.asarray(actions).reshape(-1))}

    def step_wait(self):
        obs, rewards, _, truncations, infos = env.step(self._actions)
        infos = [dict(infos[a], **{"TimeLimit.truncated": truncations[a]}) for a in agents]
        done = not env.agents
        if done:
            for info, a in zip(infos, agents):
                info["terminal_observation"] = obs[a]
            observation = self.reset()
        else:
            observation = np.stack([obs[a] for a in agents])
        return observation, np.array([rewards[a] for a in agents], np.float32), np.full(len(agents), done), infos

    return one_simulation_vec_env(env, len(agents), env.observation_space(agents[0]), env.action_space(agents[0]),
                                  {"reset": reset, "step_async": step_async, "step_wait": step_wait,
                                   "close": lambda self: env.close()})


def signal_env(lockstep, agent: str):
    """One signal of a lockstep (:class:`tsc_kit.independent.Lockstep`) as a VecEnv of one env: its own
    spaces, the network's steps (the lockstep owns the simulation)."""
    env = lockstep.env

    def step_async(self, actions):
        lockstep.actions[agent] = int(np.asarray(actions).reshape(-1)[0])

    def step_wait(self):  # after lockstep.step()
        info = dict(lockstep.infos[agent])
        if lockstep.done:
            info.update({"terminal_observation": lockstep.terminal[agent], "TimeLimit.truncated": True})
        return (lockstep.obs[agent][None].copy(), np.array([lockstep.rewards[agent]], np.float32),
                np.array([lockstep.done]), [info])

    return one_simulation_vec_env(env, 1, env.observation_space(agent), env.action_space(agent),
                                  {"reset": lambda self: lockstep.obs[agent][None].copy(),
                                   "step_async": step_async, "step_wait": step_wait})
