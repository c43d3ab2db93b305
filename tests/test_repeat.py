"""The same seed gives the same episode, in any process, after anything ran before; envs live side by side.

Each episode's SUMO runs in a clean process forked from the kit's zygote (tsc_kit.sim.worker). Before, libsumo
kept state between simulations of one process: RESCO's cologne1 gave Max Pressure's seed 1000001 an hour
of 574.7 s delay in a fresh process and 25.1 s after an earlier episode (benchmarks/check_repeat.py).
"""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import tsc_kit
from tsc_kit.env_factory import policy_env
from tsc_kit.policies import as_policy
from tsc_kit.sim import sumo
from tsc_kit.sim.paths import SHIPPED_RESCO
from tsc_kit.sim.resco_maps import MAPS

SEED = tsc_kit.EVAL_SEEDS[1]


def _episode(policy, options, seed=SEED):
    """Every metric and per-second curve of one episode, as exact values."""
    pol = as_policy(policy)
    with policy_env(pol, **options) as env:
        info = tsc_kit.run_episode(env, pol, seed=seed)
        series = env.series()
    return {"metrics": {k: repr(float(info[k])) for k in tsc_kit.METRICS},
            "series": {c: [repr(v) for v in series[c]] for c in series.columns}}


_FRESH = """
import json, sys
sys.path.insert(0, {tests!r})
import test_repeat
print(json.dumps(test_repeat._episode({policy!r}, {options!r})))
"""


def _in_a_fresh_process(policy, options, hash_seed="123"):
    code = _FRESH.format(tests=os.path.dirname(__file__), policy=policy, options=options)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=900,
                         env=dict(os.environ, PYTHONHASHSEED=hash_seed))
    assert out.returncode == 0, out.stderr[-3000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


def _resco(name, **extra):
    return {**tsc_kit.resco_scenario(name), **extra}


def test_cologne1_repeats_after_other_episodes_and_in_a_fresh_process():
    """The hour that did not repeat before: Max Pressure, seed 1000001 (it locks up: 574.7 s, 841 never entered)."""
    options = _resco("cologne1")
    first = _episode("max-pressure", options)
    _episode("static", _resco("cologne3", episode_s=300))  # anything in between
    _episode("max-pressure", options, seed=SEED + 1)
    assert _episode("max-pressure", options) == first
    assert _in_a_fresh_process("max-pressure", options) == first
    assert float(first["metrics"]["backlog"]) > 100  # the lock-up itself, the same every time


def test_the_kits_intersection_repeats_under_another_hash_seed():
    options = {"traffic": "heterogeneous", "episode_s": 300}
    assert _in_a_fresh_process("max-pressure", options, hash_seed="7") == _episode("max-pressure", options)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(MAPS))
def test_every_resco_map_repeats_in_one_process_and_in_a_fresh_one(name):
    options = _resco(name, **({} if name in ("cologne1", "ingolstadt1", "cologne3") else {"episode_s": 1200}))
    first = _episode("max-pressure", options)
    _episode("static", _resco("cologne1"))  # the map that kept state in SUMO
    again = _episode("max-pressure", options)
    assert again == first
    assert _in_a_fresh_process("max-pressure", options, hash_seed="99") == first
    static = _episode("static", options)
    assert _episode("static", options) == static


def test_a_saved_agent_repeats_after_other_episodes():
    model = str(SHIPPED_RESCO / "checkpoints/cologne1/dqn-momentum_seed0.zip")
    options = _resco("cologne1", episode_s=1800)
    first = _episode(model, options)
    _episode("max-pressure", _resco("cologne1"))
    assert _episode(model, options) == first


# ----------------------------------------------------------------------------- envs side by side
def test_sb3_eval_callback_with_a_second_env_trains_and_evaluates(tmp_path):
    """SB3's own pattern: a separate evaluation env beside the training env."""
    from stable_baselines3 import DQN
    from stable_baselines3.common.callbacks import EvalCallback
    from stable_baselines3.common.monitor import Monitor

    train_env = Monitor(tsc_kit.make_env(episode_s=100, seed=0))
    eval_env = Monitor(tsc_kit.make_env(episode_s=100, seed=1))
    callback = EvalCallback(eval_env, eval_freq=30, n_eval_episodes=1, log_path=str(tmp_path), verbose=0)
    DQN("MlpPolicy", train_env, learning_starts=10, seed=0).learn(70, callback=callback)
    evaluations = np.load(tmp_path / "evaluations.npz")
    assert list(evaluations["timesteps"]) == [30, 60] and evaluations["results"].shape == (2, 1)
    assert np.all(evaluations["ep_lengths"] == 20)  # whole 100 s evaluation episodes
    train_env.close()
    eval_env.close()


@pytest.mark.parametrize("options", [{"net": "arterial3", "episode_s": 200},
                                     {**tsc_kit.resco_scenario("cologne3"), "episode_s": 300}],
                         ids=["arterial3", "cologne3"])
def test_pettingzoo_parallel_seed_test_passes(options):
    from pettingzoo.test import parallel_seed_test

    parallel_seed_test(lambda: tsc_kit.make_network_env(**options), num_cycles=100)


def test_many_envs_at_once_and_every_process_ends_with_its_env():
    envs = [tsc_kit.make_env(episode_s=50, seed=k) for k in range(4)]
    for env in envs:
        env.reset()
    pids = {env.in_simulation(os.getpid) for env in envs}
    assert len(pids) == 4 and os.getpid() not in pids
    for env in envs:
        env.step(1)
        env.close()
    for pid in pids:  # gone (the zygote reaps its children)
        for _ in range(100):
            if not os.path.exists(f"/proc/{pid}"):
                break
            import time
            time.sleep(0.05)
        assert not os.path.exists(f"/proc/{pid}")
    assert sumo.current() is None or sumo.current().owns()


@pytest.mark.skipif(not hasattr(os, "sched_setaffinity") or len(os.sched_getaffinity(0)) < 2,
                    reason="pinning is Linux's, and needs two CPUs")
def test_a_cell_and_its_sumo_process_share_one_cpu_and_two_cells_take_two():
    """tsc_kit.studies.cpus: a decision hands over on one CPU; the episode is the same as unpinned."""
    from tsc_kit.studies.cpus import one_cpu

    before = os.sched_getaffinity(0)
    holder = subprocess.Popen([sys.executable, "-c", "import time; from tsc_kit.studies.cpus import one_cpu\n"
                               "with one_cpu() as c:\n    print(c, flush=True); time.sleep(30)"],
                              stdout=subprocess.PIPE, text=True)
    try:
        theirs = holder.stdout.readline().strip()
        if theirs == "None":
            pytest.skip("every CPU is held by another study's cell on this machine")
        theirs = int(theirs)
        with one_cpu() as cpu:
            if cpu is None:
                pytest.skip("no second free CPU: another study's cell holds it")
            assert cpu != theirs and os.sched_getaffinity(0) == {cpu}
            env = tsc_kit.make_env(episode_s=100)
            env.reset(seed=tsc_kit.EVAL_SEEDS[0])
            env.step(1)
            assert os.sched_getaffinity(env._run._pid) == {cpu}  # the SUMO process with it
            pinned = [env.step(k % 2)[1] for k in range(19)]
            env.close()
    finally:
        holder.kill()
    assert os.sched_getaffinity(0) == before
    env.reset(seed=tsc_kit.EVAL_SEEDS[0])
    env.step(1)
    assert [env.step(k % 2)[1] for k in range(19)] == pinned
    env.close()


@pytest.mark.skipif(not hasattr(os, "sched_setaffinity") or len(os.sched_getaffinity(0)) < 2,
                    reason="pinning is Linux's, and needs two CPUs")
def test_the_pipes_ends_poll_only_when_free_on_two_cpus_and_the_episode_is_the_same(monkeypatch):
    """tsc_kit.sim.worker polls before sleeping (a sleeping vCPU is slow to wake); it changes no number."""
    from tsc_kit.sim import worker

    def rewards(env):
        env.reset(seed=SEED)
        return [env.step(k % 2)[1] for k in range(20)], env._run._spin_s

    env = tsc_kit.make_env(episode_s=100)
    polled, spin = rewards(env)
    assert spin == worker.PARENT_SPIN_S > 0
    monkeypatch.setattr(worker, "PARENT_SPIN_S", 0.0)
    monkeypatch.setattr(worker, "CHILD_SPIN_S", 0.0)
    slept, spin = rewards(env)
    env.close()
    assert spin == 0.0 and slept == polled
    before = os.sched_getaffinity(0)
    os.sched_setaffinity(0, {min(before)})
    try:
        assert worker._spin_s(0.003) == 0.0  # pinned beside its SUMO process: never poll
    finally:
        os.sched_setaffinity(0, before)
    assert worker._spin_s(0.003) == 0.003


_TRAIN = """
import sys, torch, tsc_kit
r = tsc_kit.train_agent("dqn", "momentum", seed=3, total_timesteps=600, checkpoint_every=1, curve_seeds=(),
                        validation_seeds=(), progress_bar=False, env_options={"episode_s": 300})
torch.save([p.detach() for p in r.model.policy.parameters()], sys.argv[1])
"""


def test_a_training_run_repeats_its_weights_in_one_process_and_in_a_fresh_one(tmp_path):
    """Same seed, same weights on this CPU (torch is deterministic here, every episode repeats); another
    machine's CPU or torch build may round differently, so retrained numbers are not promised elsewhere."""
    import torch

    def weights(result):
        return torch.cat([p.detach().flatten() for p in result.model.policy.parameters()])

    train = lambda: tsc_kit.train_agent("dqn", "momentum", seed=3, total_timesteps=600, checkpoint_every=1,  # noqa: E731
                                        curve_seeds=(), validation_seeds=(), progress_bar=False,
                                        env_options={"episode_s": 300})
    first = weights(train())
    tsc_kit.evaluate("max-pressure", seeds=[5], episode_s=300)  # anything in between
    assert torch.equal(weights(train()), first)
    out = subprocess.run([sys.executable, "-c", _TRAIN, str(tmp_path / "w.pt")], capture_output=True, text=True,
                         timeout=900, env=dict(os.environ, PYTHONHASHSEED="7"))
    assert out.returncode == 0, out.stderr[-3000:]
    assert torch.equal(torch.cat([p.flatten() for p in torch.load(tmp_path / "w.pt")]), first)
