"""The one options object (tsc_kit.SimOptions): frozen, its fields are the envs' keywords, checked once."""

import dataclasses
import importlib.util
import pickle
import tempfile
from pathlib import Path

import gymnasium as gym
import pytest

import tsc_kit
from tsc_kit import SimOptions
from tsc_kit.env import ENV_KEYWORDS, NETWORK_KEYWORDS
from tsc_kit.options import OPTION_KEYWORDS
from tsc_kit.sim import sumo
from tsc_kit.sim.resco_maps import MAPS
from tsc_kit.sim.scenario import NET_FILE

FIELDS = tuple(f.name for f in dataclasses.fields(SimOptions))


def test_the_options_are_frozen_and_normalised_like_timing():
    options = SimOptions(delta_t=10.0, yellow_s=3, episode_s=3600, begin_s=7, penetration_rate=1, sumo_args=["-v"])
    with pytest.raises(dataclasses.FrozenInstanceError):
        options.delta_t = 7
    assert options.delta_t == 10 and type(options.delta_t) is int
    assert options.timing == tsc_kit.Timing(10, 3, 5, 50, 3600)
    assert (options.begin_s, options.penetration_rate, options.sumo_args) == (7.0, 1.0, ("-v",))
    assert options == SimOptions(delta_t=10, yellow_s=3, episode_s=3600, begin_s=7.0, sumo_args=("-v",))
    again = pickle.loads(pickle.dumps(options))
    assert again == options and again.timing == options.timing
    changed = dataclasses.replace(options, delta_t=5)
    assert changed.timing.delta_t == 5 and options.timing.delta_t == 10


def test_every_field_is_a_keyword_of_both_envs_and_nothing_else_is():
    assert OPTION_KEYWORDS == FIELDS
    assert ENV_KEYWORDS == ("reward", "traffic", "seed", *FIELDS)
    assert NETWORK_KEYWORDS == ("shared_spaces",)
    for field in dataclasses.fields(SimOptions):  # each default accepted as a keyword, by name
        assert tsc_kit.make_env(**{field.name: field.default}).options == SimOptions()
        assert tsc_kit.make_network_env("arterial3", **{field.name: field.default}).options.net_file is not None
    with pytest.raises(TypeError) as single:
        tsc_kit.make_env(colour="red")
    assert str(single.value).endswith(f"its keywords are {', '.join(ENV_KEYWORDS)}.")
    with pytest.raises(TypeError) as network:
        tsc_kit.make_network_env("arterial3", colour="red")
    assert str(network.value).endswith(f"its keywords are {', '.join((*ENV_KEYWORDS, *NETWORK_KEYWORDS))}.")


@pytest.mark.parametrize("name", FIELDS)
def test_the_did_you_mean_comes_from_the_fields(name):
    typo = name.replace("_", "") if "_" in name else name + "x"
    for make in (tsc_kit.make_env, lambda **k: tsc_kit.make_network_env("arterial3", **k),
                 tsc_kit.TrafficSignalEnv, lambda **k: tsc_kit.NetworkEnv("arterial3", **k)):
        with pytest.raises(TypeError, match=rf"'{typo}' \(did you mean '{name}'\?"):
            make(**{typo: None})


@pytest.mark.parametrize("kwargs, message", [
    (dict(begin_s=-1), r"begin_s=-1: the episode starts at a whole second >= 0 of simulation time\."),
    (dict(begin_s=2.5), r"begin_s=2\.5: the episode starts at a whole second"),
    (dict(delta_t=2.5), r"delta_t=2\.5: timings are whole seconds"),
    (dict(yellow_s=6), "yellow_s=6 must be between 0 and delta_t=5"),
    (dict(episode_s=1002), "episode_s=1002 is not a multiple of delta_t=5"),
    (dict(tls_program="fixed"), r"tls_program='fixed': use None \(the agent controls the signal\), 'actuated'"),
    (dict(penetration_rate=1.5), r"penetration_rate=1\.5: the share of vehicles that report to the signal is "
                                 r"between 0 and 1 \(default 1: every vehicle\)\."),
    (dict(sensing_range_m=0), r"sensing_range_m=0: give the detectors' reach from the stop line in metres \(> 0\), "
                              r"or None for the whole lane\."),
    (dict(demand_scale=True), r"demand_scale=True: every movement's rate is multiplied by it; give a number > 0 "
                              r"\(1: the kit's demand, 1\.6: 60 % more\)\."),
    (dict(demand_scale="2"), r"demand_scale='2'"),
])
def test_a_bad_value_gives_todays_message_before_sumo_starts(kwargs, message):
    with pytest.raises(ValueError, match=message):
        SimOptions(**kwargs)
    owner_before = sumo._owner
    before = set(Path(tempfile.gettempdir()).glob("tsc_kit_*"))
    for make in (tsc_kit.make_env, lambda **k: tsc_kit.make_network_env("arterial3", **k),
                 lambda **k: tsc_kit.TrafficSignalEnv(options=SimOptions(), **k)):
        with pytest.raises(ValueError, match=message):
            make(**kwargs)
    assert sumo._owner is owner_before, "no simulation was started or closed"
    assert not set(Path(tempfile.gettempdir()).glob("tsc_kit_*")) - before, "nothing was written"


def test_a_sumocfg_begin_is_checked_too(tmp_path):
    config = tmp_path / "c.sumocfg"
    config.write_text(f'<configuration><input><net-file value="{NET_FILE}"/></input>'
                      '<time><begin value="2.5"/></time></configuration>')
    with pytest.raises(ValueError, match=r"begin_s=2\.5: the episode starts at a whole second"):
        tsc_kit.make_env(sumocfg=config)
    assert tsc_kit.make_env(sumocfg=config, begin_s=3).begin_s == 3.0  # a keyword overrides the file's


def test_an_env_from_options_is_the_env_from_keywords():
    keywords = dict(delta_t=10, yellow_s=3, episode_s=100, penetration_rate=0.7, sensing_range_m=60.0,
                    demand_scale=1.3)
    options = SimOptions(**keywords)
    made = tsc_kit.make_env("queue", "heterogeneous", 3, **keywords)
    built = tsc_kit.TrafficSignalEnv("queue", "heterogeneous", 3, options=options)
    registered = gym.make("tsc_kit/Intersection-v0", reward="queue", traffic="heterogeneous", seed=3, **keywords)
    assert made.options == built.options == registered.unwrapped.options == options
    runs = []
    for env in (made, built, registered.unwrapped):
        obs, info = env.reset()
        runs.append([info["episode_seed"], obs.tolist(), *(env.step(a)[0].tolist() for a in (1, 1, 0))])
        env.close()
    assert runs[0] == runs[1] == runs[2]
    assert (built.delta_t, built.yellow_s, built.tls_program, built.penetration_rate, built.sensing_range_m,
            built.demand_scale, built.timing) == (10, 3, None, 0.7, 60.0, 1.3, options.timing)

    network_options = SimOptions(**keywords)
    a = tsc_kit.make_network_env("arterial3", reward="queue", seed=4, **keywords)
    b = tsc_kit.NetworkEnv("arterial3", reward="queue", seed=4, options=network_options)
    assert a.options == b.options == dataclasses.replace(network_options, net_file=tsc_kit.NETWORKS["arterial3"])
    observations = []
    for env in (a, b):
        obs, _ = env.reset()
        observations.append({agent: o.tolist() for agent, o in obs.items()})
        env.close()
    assert observations[0] == observations[1]


def test_keywords_given_with_options_replace_its_fields_and_options_must_be_options():
    env = tsc_kit.TrafficSignalEnv(options=SimOptions(delta_t=10, episode_s=100), episode_s=200)
    assert (env.delta_t, env.episode_s) == (10, 200)
    with pytest.raises(TypeError, match="options= takes a tsc_kit.SimOptions, got a dict"):
        tsc_kit.TrafficSignalEnv(options={"delta_t": 10})
    with pytest.raises(TypeError, match="positional"):
        tsc_kit.TrafficSignalEnv("queue", None, 0, NET_FILE)  # the options are keywords only


def test_the_env_reads_its_options_from_one_place():
    env = tsc_kit.make_env(tls_program="actuated", penetration_rate=0.5, demand_scale=2, episode_s=50)
    assert env.timing is env.options.timing
    for name in ("tls_program", "penetration_rate", "sensing_range_m", "demand_scale", "sumo_args"):
        assert getattr(env, name) == getattr(env.options, name)
    assert all(j.tls_program == "actuated" and j.penetration_rate == 0.5 for j in env.junctions)
    assert env.begin_s == 0.0 and env.route_files == () and env.demand_ranges == tsc_kit.sim.demand.DEMAND_RANGES


@pytest.mark.skipif(importlib.util.find_spec("sumo_rl") is None, reason="RESCO's maps come with the resco extra")
def test_resco_scenarios_are_options():
    for name in MAPS:
        keywords = tsc_kit.resco_scenario(name)
        options = SimOptions(**keywords)
        assert set(keywords) <= set(FIELDS)
        assert options.timing.steps * options.delta_t == 3600 and options.max_green_s == 120
    env = tsc_kit.make_network_env(**tsc_kit.resco_scenario("grid4x4"))
    assert env.begin_s == 0.0 and len(env.possible_agents) == 16 and env.options.yellow_s == 3
