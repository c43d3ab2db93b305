"""Networks of signals: the PettingZoo env, its demand, evaluation, the green wave and shared-policy training."""

import shutil
import subprocess
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
from pettingzoo.test import parallel_api_test

import tsc_kit
from tsc_kit.__main__ import main
from tsc_kit.network import NETWORKS, make_network_env
from tsc_kit.policies import as_policy
from tsc_kit.sim import demand, paths, scenario
from tsc_kit.sim.demand import write_demand
from tsc_kit.sim.scenario import NET_FILE, Network
from tsc_kit.sim.sumo import binary
from tsc_kit.studies.engine import run_cell
from tsc_kit.studies.network_study import network_study, run, write_tables
from tsc_kit.studies.study import Cell, load_study
from tsc_kit.vec_envs import shared_policy_env

SEEDS = [1_000_000, 1_000_001]
slow = pytest.mark.slow


@pytest.mark.parametrize("net", sorted(NETWORKS))
def test_passes_the_pettingzoo_parallel_api_test(net):
    env = make_network_env(net, episode_s=60, traffic="heterogeneous")
    parallel_api_test(env, num_cycles=15)
    env.close()


@pytest.mark.parametrize("net, agents", [("arterial3", ["A1", "A2", "A3"]), ("grid2x2", ["G11", "G12", "G21", "G22"])])
def test_agents_are_the_signals_and_the_episode_ends_for_all(net, agents):
    env = make_network_env(net, seed=4, episode_s=50)
    obs, infos = env.reset()
    assert env.possible_agents == env.agents == agents and infos[agents[0]]["episode_seed"] == 4
    for k in range(10):
        obs, rewards, terms, truncs, infos = env.step({a: k % 2 for a in env.agents})
    assert env.agents == [] and all(truncs.values()) and not any(terms.values())
    for agent in agents:  # every agent: the single env's observation of its own signal, and the metrics
        assert np.array_equal(obs[agent], tsc_kit.observe(env.snapshots[agent][-1]))
        assert len(env.snapshots[agent]) == 11 and len(env.rewards[agent]) == 10
        assert set(tsc_kit.METRICS) <= set(infos[agent])
    with pytest.raises(RuntimeError, match="reset"):
        env.step(dict.fromkeys(agents, 0))
    env.close()


def test_each_agent_is_the_single_env_on_its_intersection(tmp_path):
    """A network env on the kit's one intersection, with the same route file, is the single env."""
    x = scenario.Intersection.from_net(NET_FILE)
    routes = tmp_path / "demand.rou.xml"
    write_demand(routes, 7, x, demand.MIXES["heterogeneous"], 300)
    actions = [0, 0, 1, 1, 1, 0, 1, 0, 0, 0, 1] * 6
    single = tsc_kit.make_env("momentum", route_file=routes, episode_s=300, penetration_rate=0.6)
    single.reset(seed=7)
    for a in actions[:60]:
        single.step(a)
    network = make_network_env(net_file=NET_FILE, reward="momentum", route_file=routes, episode_s=300,
                               penetration_rate=0.6)
    network.reset(seed=7)
    for a in actions[:60]:
        network.step({"C": a})
    assert network.rewards["C"] == single.rewards
    for s, n in zip(single.snapshots, network.snapshots["C"]):
        assert np.array_equal(tsc_kit.observe(s), tsc_kit.observe(n)) and np.array_equal(s.speed, n.speed)
    assert network.metrics() == single.metrics()
    single.close()
    network.close()


def test_network_demand_is_seeded_and_runs_from_edge_to_edge(tmp_path):
    network = Network.from_net(NETWORKS["arterial3"])
    assert len(network.routes) == 56  # 8 entries x 7 exits (no U-turns)
    for (a, b), path in network.paths.items():
        assert path[0] == a and path[-1] == b and len(path) >= 2
    first = {}  # every first movement carries the single intersection's demand in all
    for a, b, d in network.routes:
        first.setdefault((a, network.paths[(a, b)][1], d), []).append(network.shares[(a, b)])
    assert all(abs(sum(shares) - 1.0) < 1e-12 for shares in first.values())
    rates = demand.draw_rates(3, network)
    for (a, b), rate in rates.items():
        d = next(d for x, y, d in network.routes if (x, y) == (a, b))
        low, high = demand.DEMAND_RANGES[d]
        assert low * network.shares[(a, b)] <= rate <= high * network.shares[(a, b)]
    one, two, other = (tmp_path / f"{k}.rou.xml" for k in "abc")
    write_demand(one, 3, network, demand.MIXES["heterogeneous"], 1000)
    write_demand(two, 3, network, demand.MIXES["heterogeneous"], 1000)
    write_demand(other, 4, network, demand.MIXES["heterogeneous"], 1000)
    assert one.read_text() == two.read_text() != other.read_text()
    assert 'edges="WA1 A1A2 A2A3 A3E"' in one.read_text()


def test_bad_input_is_a_clear_error_before_sumo_starts(tmp_path):
    with pytest.raises(ValueError, match="arterial3.*grid2x2"):
        make_network_env("arterial")
    with pytest.raises(ValueError, match="make_network_env"):
        tsc_kit.make_env(net_file=NETWORKS["grid2x2"])
    with pytest.raises(ValueError, match="not both"):
        make_network_env("arterial3", net_file=NETWORKS["grid2x2"])
    with pytest.raises(TypeError, match="delta_t"):
        make_network_env("arterial3", delta_time=5)
    nodes = tmp_path / "plain.nod.xml"  # the kit's junction without its signal
    nodes.write_text((scenario.ASSETS / "src" / "intersection.nod.xml").read_text().replace(
        'type="traffic_light" tl="C"', 'type="priority"'))
    plain = tmp_path / "plain.net.xml"
    subprocess.run([str(binary("netconvert")), "-n", str(nodes), "-e", str(scenario.ASSETS / "src" /
                    "intersection.edg.xml"), "-o", str(plain)], check=True, capture_output=True)
    with pytest.raises(ValueError, match="no traffic light"):
        make_network_env(net_file=plain)
    env = make_network_env("arterial3", episode_s=20)
    with pytest.raises(ValueError, match="no agent 'B7'.*A1"):
        env.observation_space("B7")
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"no action for \['A3'\]"):
        env.step({"A1": 0, "A2": 1})
    with pytest.raises(ValueError, match=r"\['B7'\] are not live agents"):
        env.step({"A1": 0, "A2": 1, "A3": 0, "B7": 1})
    with pytest.raises(ValueError, match="agent 'A2' is not a green phase"):
        env.step({"A1": 0, "A2": 2, "A3": 0})
    with pytest.raises(TypeError, match="dict agent"):
        env.step([0, 1, 0])
    env.step({"A1": 0, "A2": 1, "A3": 0})  # the episode goes on after refused input
    assert env.snapshots["A1"][-1].time_s == 5.0
    env.close()


def test_evaluate_runs_a_controller_per_signal_and_shares_functions(tmp_path):
    result = tsc_kit.evaluate("max-pressure", net="arterial3", seeds=SEEDS, per_intersection=True, episode_s=300)
    rows, signals = result.rows, result.by_signal
    assert result.series is None
    assert list(rows.columns[:3]) == ["method", "traffic", "eval_seed"] and len(rows) == 2
    assert list(signals["intersection"]) == ["A1", "A2", "A3"] * 2
    for seed, group in signals.groupby("eval_seed"):  # the network's queue is the sum of the signals'
        row = rows.set_index("eval_seed").loc[seed]
        assert group["queue_length"].sum() == pytest.approx(row["queue_length"])
        assert group["phase_switches"].sum() == row["phase_switches"]
    seen = []
    hold = lambda snapshot: seen.append(snapshot.n_lanes) or 0
    tsc_kit.evaluate(hold, net="grid2x2", seeds=SEEDS[:1], episode_s=20)
    assert len(seen) == 4 * 4  # one shared function, asked by all four signals at each of 4 decisions
    with pytest.raises(ValueError, match="per_intersection"):
        tsc_kit.evaluate("lqf", seeds=SEEDS[:1], episode_s=20, per_intersection=True)


@slow  # worker processes each import torch and SUMO: seconds; CI runs it
def test_parallel_network_evaluation_gives_exactly_the_serial_rows():
    serial = tsc_kit.evaluate("max-pressure", net="arterial3", seeds=SEEDS, episode_s=300).rows
    assert serial.equals(tsc_kit.evaluate("max-pressure", net="arterial3", seeds=SEEDS, jobs=2, episode_s=300).rows)


def test_green_wave_offsets_follow_distance_over_speed():
    env = make_network_env("arterial3", episode_s=20)
    env.reset(seed=1)
    policies = as_policy("green-wave").for_signals(env.possible_agents)
    for agent, policy in policies.items():
        policy.reset(env.agent_view(agent))
    offsets = {a: p.controller.offset_s for a, p in policies.items()}
    assert offsets == {"A1": 0, "A2": 20, "A3": 45}  # 300 m and 600 m at 13.89 m/s, on the 5 s grid
    assert {p.controller.wave_green for p in policies.values()} == {1}  # the east-west green
    env.close()
    green = lambda rows: rows.set_index("eval_seed")
    wave = tsc_kit.evaluate("green-wave", net="arterial3", seeds=SEEDS[:1], episode_s=200).rows
    fixed = tsc_kit.evaluate("fixed-time", net="arterial3", seeds=SEEDS[:1], episode_s=200).rows
    assert not green(wave).drop(columns="method").equals(green(fixed).drop(columns="method"))


def test_an_agent_view_is_one_signal_as_a_single_env_shows_its_own():
    env = make_network_env("grid2x2", episode_s=20, delta_t=10)
    single = tsc_kit.make_env(episode_s=20)
    assert env.is_network and not single.is_network  # the one way to ask
    env.reset(seed=1)
    env.step(dict.fromkeys(env.possible_agents, 1))
    view = env.agent_view("G12")
    assert view.is_network and view.network is env.network and view.agent_view("G21").agent == "G21"
    assert view.intersection is env.by_agent["G12"].intersection and view.snapshots is env.snapshots["G12"]
    assert view.observation_space == env.observation_space("G12") and view.action_space == env.action_space("G12")
    for name in ("options", "timing", "delta_t", "yellow_s", "min_green_s", "max_green_s", "episode_s",
                 "tls_program", "route_files", "begin_s", "mix", "demand_ranges"):
        assert getattr(view, name) == getattr(env, name), name
    with pytest.raises(AttributeError):  # the rest of the network env is not the signal's
        view.step  # noqa: B018
    env.close()
    single.close()


def test_shared_policy_training_runs_and_evaluates_on_the_network():
    result = tsc_kit.train_network("queue", "ppo", "arterial3", total_timesteps=240, checkpoint_every=5,
                                   curve_seeds=SEEDS[:1], validation_seeds=(), env_options={"episode_s": 40},
                                   progress_bar=False, n_steps=8, batch_size=24)
    assert list(result.learning_curve["timesteps"]) == [0, 120, 240]  # 5 episodes of 3 signals x 8 decisions
    assert result.learning_curve["method"].unique().tolist() == ["ppo-queue"]
    assert len(result.training_episodes) == 240 // (3 * 8)
    assert result.steps_per_second == pytest.approx(240 / result.train_seconds)
    rows = tsc_kit.evaluate(result.model, net="arterial3", seeds=SEEDS[:1], episode_s=40).rows
    assert rows["throughput"].iloc[0] > 0
    with pytest.raises(ValueError, match="train_agent"):
        tsc_kit.train_network(net=None, total_timesteps=10)


def test_shared_policy_needs_one_kind_of_signal(tmp_path):
    env = make_network_env("arterial3", episode_s=20)
    vec = shared_policy_env(env)
    assert vec.num_envs == 3 and vec.observation_space == env.observation_space("A1")
    obs = vec.reset()
    assert obs.shape == (3, 19)
    vec.step_async(np.array([0, 1, 0]))
    obs, rewards, dones, infos = vec.step_wait()
    assert obs.shape == (3, 19) and rewards.shape == (3,) and not dones.any()
    vec.close()
    env._observation_spaces["A2"] = tsc_kit.make_env().observation_space  # pretend A2 differed
    env._observation_spaces["A2"] = type(env._observation_spaces["A2"])(0.0, 1.0, (23,), np.float32)
    with pytest.raises(ValueError, match="same observation and action spaces"):
        shared_policy_env(env)


def test_metrics_of_a_network_episode_are_plausible():
    env = make_network_env("grid2x2", seed=3, episode_s=300)
    env.reset()
    while env.agents:
        _, _, _, _, infos = env.step(dict.fromkeys(env.agents, 0))
    metrics = infos["G11"]
    series = env.series()
    assert metrics["throughput"] == series["throughput"].iloc[-1] > 0
    assert pd.Series(series["signal"]).str.split().map(len).eq(4).all()  # every signal's state, every second
    table = env.intersection_metrics()
    assert table["halted_veh_s"].sum() == pytest.approx(metrics["queue_length"] * 300)
    env.close()


def test_command_line_runs_networks_and_studies(capsys, tmp_path):
    assert main(["evaluate", "green-wave", "--net", "arterial3", "--seeds", "1000000", "--episode-s", "20"]) == 0
    assert "network arterial3" in capsys.readouterr().out
    with pytest.raises(SystemExit):
        main(["evaluate", "lqf", "--net", "corridor"])
    assert "arterial3" in capsys.readouterr().err


@pytest.mark.parametrize("jobs", [1, pytest.param(2, marks=slow)])  # 2: worker processes start, seconds
def test_a_network_study_runs_on_the_engine_and_its_tables_come_from_its_csvs(tmp_path, jobs):
    """The inner loop: in this process, with short PPO rollouts; CI: in two worker processes, PPO's own."""
    study = network_study("arterial3", total_timesteps=48, train_seeds=(0,), n_eval=1, rewards=("queue",),
                          controllers=("lqf", "green-wave"), algo="ppo", traffics=("heterogeneous",), episode_s=20)
    if jobs == 1:  # PPO's default rollout: 200 steps per signal, 600 here
        study = replace(study, train_options=(("n_steps", 8), ("batch_size", 24)))
    rows = run(study, tmp_path, jobs=jobs, progress=False)
    assert list(rows["method"]) == ["ppo-queue", "lqf", "green-wave"]
    assert len(pd.read_csv(tmp_path / "intersections.csv")) == 3 * 3
    serial = run_cell(Cell(study.scenarios[0], study.methods[1]), study)["rows"]
    lqf = rows.loc[rows["method"] == "lqf", "delay_s"]
    assert np.array_equal(serial["delay_s"].to_numpy(float), lqf.to_numpy(float))
    written = (tmp_path / "tables.md").read_text()
    assert "backlog" in written and "A3 queue" in written
    assert "shared PPO (queue)" in (tmp_path / "report.md").read_text()
    (tmp_path / "tables.md").unlink()
    assert write_tables(tmp_path).read_text() == written


def test_a_users_network_from_its_sumocfg_with_its_begin_time(tmp_path):
    network = Network.from_net(NETWORKS["grid2x2"])
    write_demand(tmp_path / "city.rou.xml", 5, network, demand.MIXES["homogeneous"], 300, begin_s=7200)
    (tmp_path / "city.sumocfg").write_text(f"""<configuration><input>
        <net-file value="{NETWORKS['grid2x2']}"/><route-files value="city.rou.xml"/></input>
        <time><begin value="7200"/></time></configuration>""")
    env = make_network_env(sumocfg=tmp_path / "city.sumocfg", episode_s=300)
    assert env.begin_s == 7200 and env.traffic == "route file" and env.possible_agents == list(network.tl_ids)
    rows = tsc_kit.evaluate("max-pressure", sumocfg=tmp_path / "city.sumocfg", seeds=SEEDS[:1], episode_s=300).rows
    assert rows["throughput"].iloc[0] > 0 and rows["traffic"].iloc[0] == "route file"
    with pytest.raises(ValueError, match=r"first departs at 72\d\d s. Pass begin_s="):
        make_network_env(net_file=NETWORKS["grid2x2"], route_file=tmp_path / "city.rou.xml", episode_s=300)


# ----------------------------------------------------------------------------- the shipped studies
def shipped(net: str):
    folder = paths.SHIPPED_NETWORKS / net
    return folder, load_study(folder), pd.read_csv(folder / "network.csv").astype({"train_seed": "Int64"})


def same_rows(fresh: pd.DataFrame, shipped_rows: pd.DataFrame) -> None:
    shipped_rows = shipped_rows.reset_index(drop=True)
    assert list(fresh["eval_seed"]) == list(shipped_rows["eval_seed"])
    for metric in tsc_kit.METRICS:
        assert np.array_equal(fresh[metric].to_numpy(float), shipped_rows[metric].to_numpy(float)), metric


@pytest.mark.parametrize("net", sorted(NETWORKS))
def test_shipped_study_tables_are_rebuilt_from_their_csvs(net, tmp_path):
    folder, _, _ = shipped(net)
    for name in ("network.csv", "intersections.csv", "run.json"):
        shutil.copy(folder / name, tmp_path / name)
    assert write_tables(tmp_path).read_text() == (folder / "tables.md").read_text()


@pytest.mark.parametrize("net, episodes", [("arterial3", "first"), *(pytest.param(n, "all", marks=slow) for n in
                                                                      sorted(NETWORKS))])
def test_a_shipped_controller_row_is_regenerated(net, episodes):
    """A controller is deterministic on any CPU: its rows come back exactly (the inner loop: the first
    evaluation demand on the arterial; CI: every demand on every network)."""
    folder, study, rows = shipped(net)
    if episodes == "first":
        study = replace(study, eval_seeds=study.eval_seeds[:1])
    cell = next(c for c in study.cells() if c.method.name == "green-wave" and c.scenario.traffic == "heterogeneous")
    fresh = run_cell(cell, study)["rows"]
    mine = rows[(rows["method"] == "green-wave") & (rows["traffic"] == "heterogeneous")]
    same_rows(fresh, mine[mine["eval_seed"].isin(study.eval_seeds)])


@pytest.mark.parametrize("net", sorted(NETWORKS))
def test_a_shipped_shared_agent_re_evaluates_exactly_or_is_retrained_within_the_shipped_seeds(net):
    """Evaluating a saved agent is exact on any CPU. A study without checkpoints can only be retrained,
    which differs from CPU to CPU: the retrained agent must learn and land within the shipped agents' range."""
    folder, study, rows = shipped(net)
    agent = next(c for c in study.cells() if c.method.name == "dqn-momentum" and c.scenario.traffic == "homogeneous")
    path = tsc_kit.studies.study.checkpoint_path(folder, agent.scenario, agent.method.name, agent.train_seed)
    mine = rows[(rows["method"] == "dqn-momentum") & (rows["traffic"] == "homogeneous")]
    if path.is_file():
        fresh = tsc_kit.evaluate(path, "homogeneous", seeds=list(study.eval_seeds[:2]),
                                 **agent.scenario.env_options).rows
        same_rows(fresh, mine[mine["train_seed"] == agent.train_seed].iloc[:2])
    elif not __import__("os").environ.get("TSC_KIT_RETRAIN"):
        pytest.skip(f"{net}: no shipped checkpoints; TSC_KIT_RETRAIN=1 retrains one agent (slow) and checks its range")
    else:
        fresh = run_cell(agent, study)["rows"]
        per_seed = mine.groupby("train_seed")["waiting_time_s"].mean()
        spread = per_seed.max() - per_seed.min()
        assert per_seed.min() - spread <= fresh["waiting_time_s"].mean() <= per_seed.max() + spread


def test_the_network_recipe_study_trains_with_rescos_recipe():
    from tsc_kit.studies.network_study import network_study

    study = network_study("grid2x2", recipe=True)
    assert dict(study.train_options) == {"normalize_reward": True, "settings": "resco"}
    assert all(dict(sc.options) == {"observation": "resco"} for sc in study.scenarios)
    assert study.validation_seeds and study.checkpoint_every == 5
    assert len(study.train_seeds) == 5 and len(study.eval_seeds) == 10
    assert network_study("grid2x2").train_options == ()  # the first study's settings stay the default
