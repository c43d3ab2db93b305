"""tsc_kit: deep RL for traffic signal control, taught in notebooks.

``import tsc_kit`` starts nothing and needs no SUMO_HOME; SUMO starts at the first ``env.reset()``.
"""

import sys

import gymnasium as gym

from .checkpoints import VALIDATION_SEEDS, TrainingResult
from .controllers import CONTROLLERS, Controller, make_controller
from .env import EVAL_SEEDS, TrafficSignalEnv, make_env
from .episode import run_episode
from .evaluate import Evaluation, evaluate
from .independent import train_independent
from .models import IndependentModels, load_model
from .network import NETWORKS, NetworkEnv, make_network_env
from .options import SimOptions
from .policies import as_policy
from .reporting.methods import LABELS
from .reporting.paper import paper_table
from .reporting.plots import plot_all_series, plot_differences, plot_learning_curves, plot_series
from .reporting.render import FrameRecorder, animate_episode, draw_intersection, draw_network, record_episode
from .reporting.tables import markdown_table, seed_table, summary_stats, summary_table
from .rewards import REWARDS, combine, score, score_table
from .settings import ALGO_DEFAULTS, RESCO_DQN, TABLE_I
from .sim.demand import MIXES
from .sim.metrics import METRICS
from .sim.resco_maps import resco_scenario
from .sim.scenario import Intersection
from .state import Snapshot, observe
from .studies.experiments import PRESETS, reproduce
from .timing import SignalClock, Timing
from .train import train_agent, train_dqn, train_network

__all__ = ["EVAL_SEEDS", "METRICS", "MIXES", "REWARDS", "Intersection", "SignalClock", "SimOptions", "Snapshot",
           "Timing", "TrafficSignalEnv", "combine", "make_env", "observe", "score", "score_table"]
__all__ += ["CONTROLLERS", "Controller", "Evaluation", "as_policy", "evaluate", "make_controller", "run_episode"]
__all__ += ["LABELS", "markdown_table", "paper_table", "plot_all_series", "plot_differences", "plot_series",
            "seed_table", "summary_stats", "summary_table"]
__all__ += ["ALGO_DEFAULTS", "PRESETS", "TABLE_I", "plot_learning_curves", "reproduce", "train_agent", "train_dqn"]
__all__ += ["FrameRecorder", "animate_episode", "draw_intersection", "draw_network", "record_episode"]
__all__ += ["NETWORKS", "NetworkEnv", "make_network_env", "train_network", "resco_scenario"]
__all__ += ["IndependentModels", "RESCO_DQN", "TrainingResult", "VALIDATION_SEEDS", "load_model", "train_independent"]

from .classroom import challenge  # noqa: E402  (tsc_kit.challenge: a class competes, lesson 10)

sys.modules[f"{__name__}.challenge"] = challenge  # import tsc_kit.challenge works too
__all__ += ["challenge"]

ENV_ID = "tsc_kit/Intersection-v0"
if ENV_ID not in gym.registry:
    gym.register(ENV_ID, entry_point="tsc_kit.env:TrafficSignalEnv")
