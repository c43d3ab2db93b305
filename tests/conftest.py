import os

import matplotlib
import pytest

matplotlib.use("Agg")
os.environ.setdefault("TSC_KIT_FAST", "1")


@pytest.fixture(scope="module")
def rollouts():
    """Two short heterogeneous rollouts on the same demand, recorded once for the module."""
    import tsc_kit

    env = tsc_kit.make_env(seed=5, traffic="heterogeneous", episode_s=200)
    recorded = {}
    for name, policy in {"flicker": lambda s: 1 - s.green, "hold": lambda s: s.green}.items():
        tsc_kit.run_episode(env, policy)
        recorded[name] = env.snapshots
    env.close()
    return recorded
