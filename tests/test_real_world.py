"""Bring your own intersection: .sumocfg and begin_s, route files of every kind, four greens, SUMO's own
programs on any net, vType masses, and what the signal can sense (penetration rate, detector range)."""

import numpy as np
import pytest

import tsc_kit
from tsc_kit.sim import sumo
from tsc_kit.sim.routes import Stream, read_streams, stream_rates
from tsc_kit.sim.scenario import NET_FILE, PROTECTED_LEFT

CFG = PROTECTED_LEFT / "protected_left.sumocfg"
ROUTES = PROTECTED_LEFT / "protected_left.rou.xml"
NET = PROTECTED_LEFT / "protected_left.net.xml"
SHORT = {"episode_s": 200}


@pytest.fixture()
def no_sumo(monkeypatch):
    """Bad input must be refused before SUMO starts."""
    monkeypatch.setattr(sumo, "start", lambda *a, **k: pytest.fail("SUMO started"))


def routes(tmp_path, body: str):
    path = tmp_path / "r.rou.xml"
    path.write_text(f"<routes>{body}</routes>")
    return path


# ----------------------------------------------------------------------------- a real scenario
def test_a_sumocfg_brings_net_routes_and_begin():
    env = tsc_kit.make_env(sumocfg=CFG, **SHORT)
    assert env.intersection.net_file == NET and env.route_files == (ROUTES,) and env.begin_s == 25200
    assert env.traffic == "route file" and env.action_space.n == 4
    assert env.observation_space.shape == (4 + 1 + 2 * 12,)
    info = tsc_kit.run_episode(env, "max-pressure", seed=1)
    assert info["time_s"] == 200 and env.snapshots[0].time_s == 0  # times count from the episode's start
    assert info["throughput"] > 50 and info["co2_g"] > 0
    series = env.series()
    assert series["time_s"].iloc[0] == 1 and series["time_s"].iloc[-1] == 200
    env.close()


def test_explicit_keywords_override_the_config(tmp_path):
    later = tsc_kit.make_env(sumocfg=CFG, begin_s=27000, **SHORT)
    assert later.begin_s == 27000
    info = tsc_kit.run_episode(later, "fixed-time", seed=1)
    assert info["throughput"] > 50
    later.close()
    mine = routes(tmp_path, '<flow id="f" from="N2J" to="J2S" begin="25200" end="25400" period="4"/>')
    own = tsc_kit.make_env(sumocfg=CFG, route_file=mine, **SHORT)
    assert own.route_files == (mine,) and own.begin_s == 25200
    info = tsc_kit.run_episode(own, "lqf", seed=0)
    assert info["throughput"] > 30 and info["backlog"] == 0
    own.close()


def test_every_controller_runs_on_four_greens_and_the_actuated_one_uses_them_all():
    rows = {c: tsc_kit.evaluate(c, sumocfg=CFG, seeds=[1_000_000], episode_s=600).rows.iloc[0]
            for c in tsc_kit.CONTROLLERS}
    for name, row in rows.items():
        assert row["throughput"] > 250 and row["backlog"] < 20, name
    env = tsc_kit.make_env(sumocfg=CFG, tls_program="actuated", episode_s=600)
    tsc_kit.run_episode(env, "actuated", seed=1_000_000)
    shown = set(env.series()["signal"])
    assert set(env.intersection.greens) <= shown  # every green of the net ran
    assert set(env.intersection.yellows.values()) <= shown  # with the program's own yellows
    env.close()


def test_the_static_program_is_the_nets_own():
    env = tsc_kit.make_env(sumocfg=CFG, tls_program="static", **SHORT)
    tsc_kit.run_episode(env, lambda s: 0, seed=0)  # actions are ignored
    runs = [s for k, s in enumerate(env.series()["signal"]) if k == 0 or s != env.series()["signal"].iloc[k - 1]]
    x = env.intersection
    assert runs[:6] == [x.greens[0], x.yellows[(0, 1)], x.greens[1], x.yellows[(1, 2)], "r" * 16, x.greens[2]]
    assert env.metrics()["phase_switches"] >= 3
    env.close()


def test_an_agent_changing_greens_shows_the_programs_own_yellow():
    env = tsc_kit.make_env(sumocfg=CFG, **SHORT)
    env.reset(seed=0)
    env.step(0)
    env.step(1)  # green 0 -> green 1: the program's yellow between them
    assert list(env.series()["signal"])[5:7] == [env.intersection.yellows[(0, 1)]] * 2
    env.step(3)  # 1 -> 3 is not a transition of the program: the derived yellow
    env.close()


def test_vehicles_of_a_route_file_carry_their_vtype_mass():
    env = tsc_kit.make_env(sumocfg=CFG, **SHORT)
    tsc_kit.run_episode(env, "max-pressure", seed=0)
    import libsumo

    masses = {(t, m) for s in env.snapshots for t, m in zip(s.veh_type, s.mass)}
    assert {t for t, _ in masses} == {"commuter", "delivery", "citybus"}
    sumo_mass = env.in_simulation(lambda types: {t: libsumo.vehicletype.getMass(t) for t in types},
                                  {t for t, _ in masses})
    assert all(m == sumo_mass[t] for t, m in masses)  # SUMO's default for the vClass
    assert dict(masses)["citybus"] > dict(masses)["delivery"] > dict(masses)["commuter"] == 1500
    env.close()


# ----------------------------------------------------------------------------- route files
def test_every_kind_of_departure_is_understood(tmp_path):
    path = routes(tmp_path, '<route id="r" edges="N2C C2S"/>'
                  '<vehicle id="v" depart="10" route="r"/><trip id="t" depart="20" from="E2C" to="C2W"/>'
                  '<flow id="a" from="S2C" to="C2N" begin="100" end="200" period="10"/>'
                  '<flow id="b" from="S2C" to="C2N" begin="0" end="3600" vehsPerHour="360"/>'
                  '<flow id="c" from="W2C" to="C2E" begin="50" end="150" probability="0.2"/>'
                  '<flow id="d" from="W2C" to="C2E" begin="300" number="5" period="4"/>'
                  '<vehicle id="w" depart="triggered" route="r"/>')
    streams = read_streams([path])
    assert streams[:2] == [Stream(("N2C", "C2S"), 10, 10, 1), Stream(("E2C", "C2W"), 20, 20, 1)]
    a, b, c, d = streams[2:]
    assert (a.begin, a.end, a.vehicles) == (100, 200, 10) and b.vehicles == pytest.approx(360)
    assert c.vehicles == pytest.approx(20) and (d.begin, d.end, d.vehicles) == (300, 320, 5)
    assert a.within(0, 150) == 5 and d.within(0, 300) == 0 and streams[0].within(10, 11) == 1
    rates = stream_rates(streams, [("S2C", "C2N")], 0, 3600)
    assert rates[("S2C", "C2N")] == pytest.approx(370)


def test_a_route_file_outside_the_episode_is_refused_with_the_fix(tmp_path, no_sumo):
    with pytest.raises(ValueError, match=r"first departs at 25200 s. Pass begin_s=25200"):
        tsc_kit.make_env(net_file=NET, route_file=ROUTES)  # the 7:00 peak, but the episode starts at 0
    late = routes(tmp_path, '<flow id="f" from="N2C" to="C2S" begin="5000" end="6000" period="5"/>')
    with pytest.raises(ValueError, match="first departs at 5000 s"):
        tsc_kit.make_env(route_file=late)
    assert tsc_kit.make_env(route_file=late, begin_s=4500).begin_s == 4500  # overlaps: fine


@pytest.mark.parametrize("bad, message", [
    (dict(sumocfg="nowhere.sumocfg"), "does not exist"),
    (dict(begin_s=-5), "begin_s=-5"),
    (dict(begin_s=2.5), "whole second"),
    (dict(penetration_rate=1.5), "between 0 and 1"),
    (dict(penetration_rate=-0.1), "between 0 and 1"),
    (dict(sensing_range_m=0), r"> 0"),
    (dict(tls_program="fixed"), "'static'"),
    (dict(route_file=ROUTES, traffic="heterogeneous", begin_s=25200), "route file brings its own"),
])
def test_bad_input_names_the_problem_before_sumo_starts(bad, message, no_sumo):
    with pytest.raises((ValueError, FileNotFoundError), match=message):
        tsc_kit.make_env(**bad)


def test_bad_configurations_and_signals(tmp_path, no_sumo):
    broken = tmp_path / "broken.sumocfg"
    broken.write_text("<configuration><input>")
    with pytest.raises(ValueError, match="not valid XML"):
        tsc_kit.make_env(sumocfg=broken)
    netless = tmp_path / "netless.sumocfg"
    netless.write_text('<configuration><input><route-files value="x.rou.xml"/></input></configuration>')
    with pytest.raises(ValueError, match="names no network"):
        tsc_kit.make_env(sumocfg=netless)
    one_green = tmp_path / "one.net.xml"
    text = NET_FILE.read_text()
    one_green.write_text(text.replace('state="rrrrGGGgrrrrGGGg"', 'state="rrrrrrrrrrrrrrrr"'))
    with pytest.raises(ValueError, match="1 green phase.*at least two"):
        tsc_kit.make_env(net_file=one_green)


# ----------------------------------------------------------------------------- what the signal can see
def snapshots_with(seed=3, **sensing):
    env = tsc_kit.make_env(traffic="heterogeneous", episode_s=300, **sensing)
    tsc_kit.run_episode(env, lambda s: int(s.time_s // 30) % 2, seed=seed)
    out = env.snapshots, env.metrics(), env.intersection
    env.close()
    return out


def test_penetration_rate_shows_a_seeded_share_and_never_touches_the_metrics():
    full, metrics, _ = snapshots_with()
    half, half_metrics, _ = snapshots_with(penetration_rate=0.5)
    again, _, _ = snapshots_with(penetration_rate=0.5)
    none, _, _ = snapshots_with(penetration_rate=0.0)
    assert half_metrics == metrics  # the same traffic: sensing shapes the Snapshot, not the metrics
    seen = [set(s.veh_id) for s in half]
    assert seen == [set(s.veh_id) for s in again]  # same seed, same equipped vehicles
    assert all(h <= set(f.veh_id) for h, f in zip(seen, full))
    share = sum(map(len, seen)) / sum(len(s.veh_id) for s in full)
    assert 0.35 < share < 0.65
    assert all(len(s.veh_id) == 0 and s.out_vehicles.sum() == 0 for s in none)
    other_seed, _, _ = snapshots_with(seed=4, penetration_rate=0.5)
    assert [set(s.veh_id) for s in other_seed] != seen


def test_a_detector_range_sees_only_the_last_metres_before_the_stop_line():
    import libsumo

    env = tsc_kit.make_env(traffic="homogeneous", episode_s=300, sensing_range_m=50)
    env.reset(seed=3)
    for _ in range(30):
        env.step(0)  # East-West waits: long queues
    s = env.snapshots[-1]
    x = env.intersection
    distances, everyone = env.in_simulation(lambda: (  # where the env's SUMO runs
        [libsumo.lane.getLength(x.in_lanes[lane]) - libsumo.vehicle.getLanePosition(vid)
         for vid, lane in zip(s.veh_id, s.veh_lane)],
        sum(libsumo.lane.getLastStepVehicleNumber(lane) for lane in x.in_lanes)))
    assert all(distance <= 50 for distance in distances)
    assert 0 < len(s.veh_id) < everyone
    assert np.allclose(s.lane_capacity, 50 / 7.5)  # density is over the covered stretch
    assert tsc_kit.observe(s).max() <= 1.0
    env.close()
