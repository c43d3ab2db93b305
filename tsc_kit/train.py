"""Training: DQN with the paper's Table I hyperparameters (and PPO, A2C), learning curves, checkpoints.

:func:`train_dqn` returns a stable-baselines3 ``DQN``; :func:`train_agent` trains ``"dqn"``,
``"ppo"`` or ``"a2c"`` the same way (defaults in :data:`ALGO_DEFAULTS`). Its defaults are Table I of the paper as the
public reference configuration it follows (sumo-rl's ``experiments/dqn_2way-single-intersection.py``)
spells it in stable-baselines3's names; everything the paper and the reference leave out is
stable-baselines3's default, written down in :data:`TABLE_I`:

| Table I                         | stable-baselines3                                                  |
|---------------------------------|--------------------------------------------------------------------|
| learning rate 0.001             | ``learning_rate=1e-3`` (Adam)                                      |
| discount factor 0.99            | ``gamma=0.99``                                                     |
| target network every 500 steps  | ``target_update_interval=500`` (a hard copy, ``tau=1``)            |
| epsilon-greedy 0.05 -> 0.01     | ``exploration_initial_eps=0.05``, ``exploration_final_eps=0.01``,  |
|                                 | linear over the first ``exploration_fraction=0.1`` of the steps    |
| replay buffer                   | ``buffer_size=1_000_000`` (holds every step), ``batch_size=32``    |
| (reference) learn from step 0   | ``learning_starts=0``, ``train_freq=1``, ``gradient_steps=1``      |
| MLP 2 x 64, ReLU                | ``net_arch=[64, 64]``, ``activation_fn=ReLU``                      |
| episodes of 1000 s              | ``make_env(episode_s=1000)``: 200 decisions of 5 s                 |
| evaluation every 10,000 steps   | ``eval_freq=10_000`` on held-out seeds -> ``model.learning_curve`` |

Adam runs as PyTorch's fused kernel (``fused=True``): the same algorithm; it made whole training
steps about 15 % faster on the development machine. Training uses one torch thread
(``torch_threads=1``), so parallel runs do not fight over the cores, and ``seed`` fixes
everything: the same seed gives the same weights.

**How the learning curve is measured.** libsumo runs one simulation per process, so an evaluation
episode cannot run beside the training episode in the same process. Instead the policy's weights
are copied every ``eval_freq`` steps (and at steps 0 and the last) and, once training is over,
each copy is evaluated greedily on the held-out ``eval_seeds``: the same numbers an evaluation
during training would give, without a second process. Introduced in notebook 03.
"""

from __future__ import annotations

import inspect
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import pandas as pd

from .env import EPISODE_KEYWORDS, EVAL_SEEDS, NETWORK_KEYWORDS, check_keywords, make_env
from .episode import is_network
from .evaluate import evaluate
from .models import NOT_SAVED
from .models import torch_threads as _torch_threads  # (independent and engine import it from here)
from .network import make_network_env, shared_policy_env
from .reporting.plots import draw_lines, figure_legend
from .reporting.tables import TABLE_COLUMNS
from .sim.metrics import METRICS

TABLE_I = {
    "learning_rate": 1e-3,
    "gamma": 0.99,
    "target_update_interval": 500,
    "exploration_initial_eps": 0.05,
    "exploration_final_eps": 0.01,
    "exploration_fraction": 0.1,  # not in the paper: stable-baselines3's default, as in the reference
    "learning_starts": 0,
    "train_freq": 1,
    "gradient_steps": 1,
    "buffer_size": 1_000_000,  # stable-baselines3's default: every step of a 100,000-step run fits
    "batch_size": 32,  # stable-baselines3's default
}
PPO_DEFAULTS = {  # not in the paper: stable-baselines3's PPO defaults, with a rollout of one 1000 s episode
    "learning_rate": 3e-4,
    "n_steps": 200,  # one episode of 200 decisions per update
    "batch_size": 50,
    "n_epochs": 10,
    "gamma": 0.99,
    "gae_lambda": 0.95,
    "clip_range": 0.2,
    "ent_coef": 0.0,
}
A2C_DEFAULTS = {  # not in the paper: stable-baselines3's A2C defaults (RMSprop, 5-step rollouts)
    "learning_rate": 7e-4,
    "n_steps": 5,
    "gamma": 0.99,
    "gae_lambda": 1.0,
    "ent_coef": 0.0,
}
ALGO_DEFAULTS = {"dqn": TABLE_I, "ppo": PPO_DEFAULTS, "a2c": A2C_DEFAULTS}
NET_ARCH = (64, 64)  # every algorithm: two hidden layers of 64, ReLU (PPO and A2C: for the policy and the value)
EVAL_FREQ = 10_000  # Table I: evaluation every 10,000 steps
CURVE_SEEDS = EVAL_SEEDS[:3]  # held-out demand seeds of the learning curve
_SET_BY_TRAIN_DQN = ("self", "policy", "env", "device", "_init_setup_model", "env_options", "algo_options", "algo")


def _recorder(eval_freq: int, checkpoint_dir: Path | None, name: str):
    """The callback that copies the weights every `eval_freq` steps and logs the training episodes."""
    from stable_baselines3.common.callbacks import BaseCallback

    class Recorder(BaseCallback):
        def __init__(self):
            super().__init__()
            self.snapshots: list[tuple[int, dict]] = []  # (timesteps, policy state_dict)
            self.episodes: list[dict] = []
            self._seed = None

        def _snapshot(self) -> None:
            steps = int(self.num_timesteps)
            if self.snapshots and self.snapshots[-1][0] == steps:
                return
            state = {k: v.detach().clone() for k, v in self.model.policy.state_dict().items()}
            self.snapshots.append((steps, state))
            if checkpoint_dir is not None:
                self.model.save(checkpoint_dir / f"{name}_{steps}_steps.zip", exclude=NOT_SAVED)

        def _episode_seed(self):
            return (self.training_env.unwrapped.reset_infos[0] or {}).get("episode_seed")

        def _on_training_start(self) -> None:
            self._seed = self._episode_seed()
            self._evaluated = 0  # evaluation points passed (a network's vector env steps by its signals)
            self._snapshot()

        def _on_step(self) -> bool:
            infos = self.locals["infos"]
            if "episode" in infos[0]:  # Monitor's end-of-episode record; the env already reset
                returns = [float(info["episode"]["r"]) for info in infos if "episode" in info]
                self.episodes.append({"timesteps": int(self.num_timesteps), "episode_seed": self._seed,
                                      "return": sum(returns) / len(returns),  # a network's: mean over signals
                                      **{k: infos[0][k] for k in METRICS if k in infos[0]}})
                self._seed = self._episode_seed()
            if self.num_timesteps // eval_freq > self._evaluated:
                self._evaluated = self.num_timesteps // eval_freq
                self._snapshot()
            return True

        def _on_training_end(self) -> None:
            self._snapshot()

    return Recorder()


def _normalized(env, gamma: float):
    """`env` (a gymnasium env or an SB3 VecEnv) with its rewards scaled by a running return std."""
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv, VecEnv, VecNormalize

    venv = env if isinstance(env, VecEnv) else DummyVecEnv([lambda: Monitor(env)])
    return VecNormalize(venv, norm_obs=False, norm_reward=True, gamma=gamma)


def forget_last_observation(model) -> None:
    """Make the model's next ``learn()`` start with ``env.reset()``: its simulation is gone.

    stable-baselines3 keeps the last observation in a private attribute and resets the env only
    when it is None; this is the one place the kit touches SB3's private state, and
    tests/test_train.py fails loudly if SB3 renames it.
    """
    if not hasattr(model, "_last_obs"):
        raise RuntimeError("stable-baselines3 no longer has model._last_obs; update "
                           "tsc_kit.train.forget_last_observation for this version.")
    model._last_obs = None


def train_dqn(reward: str | Callable = "momentum", traffic: str | dict | None = None, seed: int = 0,
              total_timesteps: int = 100_000, **options):
    """Train a DQN agent with the paper's Table I settings; returns the stable-baselines3 ``DQN``.

    The paper's entry point: ``train_agent("dqn", ...)``, whose keywords it takes. Notebook 03.
    """
    return train_agent("dqn", reward, traffic, seed, total_timesteps, **options)


def train_agent(algo: str = "dqn", reward: str | Callable = "momentum", traffic: str | dict | None = None,
                seed: int = 0, total_timesteps: int = 100_000, *, eval_freq: int = EVAL_FREQ,
                eval_seeds: Sequence[int] = CURVE_SEEDS, checkpoint_dir: str | Path | None = None,
                save_path: str | Path | None = None, progress_bar: bool = True,
                torch_threads: int | None = 1, verbose: int = 0, env_options: dict | None = None,
                normalize_reward: bool = False, **algo_options):
    """Train a stable-baselines3 agent (``"dqn"``, ``"ppo"`` or ``"a2c"``) on the kit's env; the model.

    Defaults: :data:`ALGO_DEFAULTS` (DQN: the paper's Table I; PPO and A2C: written down there).
    `reward` is a name of :data:`tsc_kit.REWARDS` or your own ``f(now, before)``; `traffic` a mix
    name or a mix. Every training episode draws a new demand seed (below 1,000,000; the first one
    is `seed`). Every `eval_freq` steps the weights are kept and, after training, evaluated
    greedily on `eval_seeds` (held out, >= 1,000,000): ``model.learning_curve`` holds one row per
    (timesteps, eval_seed) with the metric columns, ``model.training_episodes`` one row per training
    episode (its demand seed, return and metrics). ``eval_seeds=()`` skips the evaluation.
    ``model.untrained_weights`` is the policy's state before the first step (its untrained self).

    `checkpoint_dir` keeps a ``.zip`` of the model at every evaluation point, `save_path` the
    final model (pass either to :func:`tsc_kit.evaluate`, which finds the algorithm in the file).
    `env_options` go to :func:`tsc_kit.make_env` for training and evaluation alike (e.g.
    ``{"episode_s": 200}``); other keywords override the defaults or go to the algorithm itself
    (an unknown one is a TypeError naming the closest, before SUMO starts).

    ``normalize_reward=True`` trains on the reward divided by a running estimate of the standard
    deviation of the discounted return (stable-baselines3's ``VecNormalize``, rewards only: the
    observations, the policy and the reported returns stay as they are). Not in the paper: rewards
    of a few hundred per step (``co2``, ``waiting``) otherwise leave DQN's Q-values far from the
    Huber loss's linear zone, and the agents often never leave one constant action (results/collapse).
    Training starts SUMO in this process, replacing any simulation open here.
    """
    import stable_baselines3  # lazy: SB3 and torch add ~1.4 s to import tsc_kit, pyplot ~18 ms
    import torch

    algo = str(algo).lower()
    if algo not in ALGO_DEFAULTS:
        raise ValueError(f"unknown algo {algo!r}; choose one of {list(ALGO_DEFAULTS)}.")
    if int(total_timesteps) < 1 or int(eval_freq) < 1:
        raise ValueError(f"total_timesteps={total_timesteps} and eval_freq={eval_freq} must be positive.")
    env_options = dict(env_options or {})
    algo_class = getattr(stable_baselines3, algo.upper())
    check_keywords(f"train_agent({algo!r}, env_options=...)", env_options,
                   ("net", *EPISODE_KEYWORDS, *NETWORK_KEYWORDS))
    algo_keywords = list(dict.fromkeys(k for f in (train_agent, algo_class.__init__)
                                       for k in inspect.signature(f).parameters if k not in _SET_BY_TRAIN_DQN))
    check_keywords(f"train_agent({algo!r})", algo_options, algo_keywords,
                   {k: f"an environment keyword: pass env_options={{{k!r}: ...}}" for k in EPISODE_KEYWORDS})
    if is_network(env_options):  # one policy shared by every signal
        from stable_baselines3.common.vec_env import VecMonitor

        network_env = make_network_env(reward=reward, traffic=traffic, **env_options)
        env, reward_name = VecMonitor(shared_policy_env(network_env)), network_env.reward_name
    else:
        env = make_env(reward, traffic, **env_options)  # unknown reward / traffic names fail here
        reward_name = env.reward_name
    method = f"{algo}-{reward_name}"
    options = {**ALGO_DEFAULTS[algo], **algo_options}
    if normalize_reward:
        env = _normalized(env, options["gamma"])
    optimizer = {"fused": True} if algo != "a2c" else {}  # Adam's fused kernel; A2C runs RMSprop
    policy_kwargs = {"net_arch": list(NET_ARCH), "activation_fn": torch.nn.ReLU,
                     "optimizer_kwargs": optimizer, **options.pop("policy_kwargs", {})}
    if checkpoint_dir is not None:
        checkpoint_dir = Path(checkpoint_dir)
        checkpoint_dir.mkdir(parents=True, exist_ok=True)

    with _torch_threads(torch_threads):
        model = algo_class("MlpPolicy", env, seed=seed, device="cpu", verbose=verbose,
                           policy_kwargs=policy_kwargs, **options)
        recorder = _recorder(int(eval_freq), checkpoint_dir, f"{method}_seed{seed}")
        start = time.perf_counter()
        model.learn(int(total_timesteps), callback=recorder, progress_bar=progress_bar)
        model.train_seconds = time.perf_counter() - start
        model.untrained_weights = recorder.snapshots[0][1]  # its start: "did it learn?" compares with it
        env.close()
        forget_last_observation(model)  # the evaluation below replaces the simulation

        curves = []
        if len(eval_seeds):
            final = model.policy.state_dict()
            for steps, state in recorder.snapshots:
                model.policy.load_state_dict(state)
                rows = evaluate(model, traffic, seeds=eval_seeds, name=method, **env_options).rows
                curves.append(rows.assign(timesteps=steps))
            model.policy.load_state_dict(final)
    model.learning_curve = _tidy(curves, seed)
    model.training_episodes = episodes_frame(recorder.episodes, seed)
    if save_path is not None:
        save_path = Path(save_path)
        save_path.parent.mkdir(parents=True, exist_ok=True)
        model.save(save_path, exclude=NOT_SAVED)
    return model


def train_network(reward: str | Callable = "momentum", algo: str = "dqn", net: str | None = "arterial3",
                  traffic: str | dict | None = None, seed: int = 0, total_timesteps: int = 100_000, *,
                  env_options: dict | None = None, **options):
    """Train one policy shared by every signal of a network (parameter sharing); the model. Notebook 08.

    :func:`train_agent` on :func:`tsc_kit.make_network_env`: `net` names a shipped network (or pass
    ``net=None, env_options={"net_file": ...}``). Every signal's experience trains the same network of
    weights (:func:`tsc_kit.network.shared_policy_env`), so ``total_timesteps`` counts decisions of
    all signals: 100,000 on the three-signal arterial is about 33,000 per signal. Progress bar,
    checkpoints, learning curve (evaluated on the network with :func:`tsc_kit.evaluate`) and the
    other keywords as in :func:`train_agent`. The model then runs every signal of the network:
    ``evaluate(model, net="arterial3")``.
    """
    env_options = dict(env_options or {})
    if net is not None:
        env_options["net"] = net
    if not is_network(env_options):
        raise ValueError("train_network() trains on a network of signals: pass net= (one of "
                         "tsc_kit.network.NETWORKS) or env_options={'net_file': <a net with several signals>}; "
                         "for one intersection use train_agent().")
    return train_agent(algo, reward, traffic, seed, total_timesteps, env_options=env_options, **options)


def episodes_frame(episodes: list[dict], seed: int) -> pd.DataFrame:
    """The training episodes as a table, with its columns even when no episode finished (a brief run)."""
    return pd.DataFrame(episodes, columns=["timesteps", "episode_seed", "return", *METRICS]).assign(train_seed=seed)


def _tidy(curves: list[pd.DataFrame], seed: int) -> pd.DataFrame:
    columns = ["method", "traffic", "train_seed", "timesteps", "eval_seed", *METRICS]
    if not curves:
        return pd.DataFrame(columns=columns)
    return pd.concat(curves, ignore_index=True).assign(train_seed=seed)[columns]


CURVE_LABELS = {  # metric -> y label of a learning curve, with its unit
    "waiting_time_s": "waiting time per vehicle (s)",
    "queue_length": "queue (halting vehicles)",
    "throughput": "throughput (vehicles per episode)",
    "travel_time_s": "travel time per vehicle (s)",
    "co2_g": "CO2 per episode (g)",
    "phase_switches": "phase switches per episode",
    "backlog": "backlog (vehicles not yet entered)",
    "delay_s": "delay per vehicle due (s)",
}


def plot_learning_curves(curves: pd.DataFrame, metrics: Sequence[str] | None = None,
                         labels: dict | None = None, band: bool = True):
    """Learning curves: each metric against training steps, one line per method, one legend; the Figure.

    `curves` is ``model.learning_curve`` (several concatenated, or the ``learning_curves.csv`` of
    a reproduction). The line is the mean over evaluation episodes (and training seeds); the band
    +- one standard deviation over training seeds (of each seed's mean), or over evaluation
    episodes for a method with a single training seed, clipped at 0; the legend says which.
    Colours and identical curves as in :mod:`tsc_kit.reporting.plots`.
    """
    import matplotlib.pyplot as plt

    headers = {column: header for column, header, *_ in TABLE_COLUMNS}
    metrics = [m for m in headers if m in curves] if metrics is None else list(metrics)
    unknown = [m for m in metrics if m not in METRICS]
    if unknown:
        raise ValueError(f"unknown metrics {unknown}; choose from {list(METRICS)}.")
    columns = min(len(metrics), 3)
    rows = -(-len(metrics) // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(5 * columns + 2, 3.5 * rows), squeeze=False,
                             layout="constrained")
    over = set()
    for ax, metric in zip(axes.flat, metrics):
        means, stds = {}, {}
        for method, df in curves.groupby("method", sort=False):
            per_seed = df.groupby(["timesteps", "train_seed"])[metric].mean().unstack()
            if per_seed.shape[1] > 1:
                means[method], stds[method] = per_seed.mean(axis=1), per_seed.std(axis=1, ddof=1)
                over.add(f"{per_seed.shape[1]} training seeds")
            else:
                by_step = df.groupby("timesteps")[metric]
                means[method], stds[method] = by_step.mean(), by_step.std(ddof=1).fillna(0.0)
                if df["eval_seed"].nunique() > 1:
                    over.add(f"{df['eval_seed'].nunique()} evaluation episodes")
        draw_lines(ax, means, stds if band else None, labels, marker=".")
        ax.set_xlabel("training steps")
        ax.set_ylabel(CURVE_LABELS.get(metric, metric))
        ax.set_title(headers.get(metric) or CURVE_LABELS.get(metric, metric).split(" (")[0], fontsize=10)
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(metrics):]:
        ax.set_visible(False)
    note = "greedy policy on held-out demand; line: mean"
    if band and over:
        note += f"\nband: ±1 std over {' or '.join(sorted(over))}, clipped at 0"
    figure_legend(fig, axes.flat, note)
    return fig
