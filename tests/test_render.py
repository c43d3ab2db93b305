"""The drawing, the frame recorder, the animation and the signal timeline (tsc_kit.reporting.render)."""

import re

import matplotlib
import numpy as np
import pytest
from matplotlib.animation import FuncAnimation
from matplotlib.collections import PolyCollection
from matplotlib.colors import to_hex
from matplotlib.figure import Figure

import tsc_kit
from tsc_kit.network import make_network_env, network_file
from tsc_kit.reporting import render
from tsc_kit.sim.scenario import Intersection

matplotlib.use("Agg")
X = Intersection.from_net()
NS, EW = X.greens
YELLOW_NS = X.yellow(0, 1)


def collections(fig: Figure) -> list[PolyCollection]:
    return [c for c in fig.axes[0].collections if isinstance(c, PolyCollection)]


def short_env(**options):
    return tsc_kit.make_env(seed=7, traffic="heterogeneous", episode_s=60, **options)


# ----------------------------------------------------------------------------- without SUMO
def test_vehicle_polygon_points_where_the_vehicle_heads():
    east = render.vehicle_polygon(10.0, 0.0, 90.0, 5.0, 1.8)  # heading east, front bumper at x = 10
    assert east[:, 0].max() == pytest.approx(10.0) and east[:, 0].min() == pytest.approx(5.0)
    assert np.abs(east[:, 1]).max() == pytest.approx(0.9)
    north = render.vehicle_polygon(0.0, 0.0, 0.0, 12.0, 2.5, "bus")
    assert north[:, 1].min() == pytest.approx(-12.0) and north[:, 1].max() == pytest.approx(0.0)


def test_vehicle_shapes_differ_by_class():
    shapes = {c: len(render.vehicle_polygon(0, 0, 0, 5, 2, c)) for c in ("passenger", "truck", "bus", "motorcycle")}
    assert len(set(shapes.values())) == 4, shapes


def test_compass_and_phase_names():
    assert [render.compass(v) for v in [(0, 1), (1, 0), (0, -1), (-1, 0)]] == list("NESW")
    assert render.phase_names(X) == ["N-S", "E-W"]
    assert render.describe_signal(NS, X) == "N-S green"
    assert render.describe_signal(YELLOW_NS, X) == "yellow: N-S ends"


def test_frame_queues_count_halting_vehicles_per_lane():
    frame = render.make_frame([dict(lane="N2C_0", speed=0.0), dict(lane="N2C_0", speed=5.0),
                               dict(lane="E2C_1", speed=0.05)])
    assert list(frame.queues(["N2C_0", "N2C_1", "E2C_1"])) == [1, 0, 1]


def test_draw_a_hand_made_frame():
    frame = render.make_frame([dict(x=198.4, y=230.0, angle=180.0, speed=0.0, lane="N2C_1"),
                               dict(x=230.0, y=201.6, angle=270.0, speed=12.0, vclass="bus", lane="E2C_1")],
                              time_s=42, signal=NS)
    fig = render.draw_intersection(frame, intersection=X)
    bars, vehicles = collections(fig)
    assert len(vehicles.get_paths()) == 2
    assert list(vehicles.get_array()) == [0.0, 12.0]
    colours = [to_hex(c) for c in bars.get_facecolor()]
    assert len(colours) == len(NS)  # one bar per signalled link
    links = [link for link, _ in render._geometry(str(X.net_file)).signal_bars]
    for link, colour in zip(links, colours):
        assert colour == render.SIGNAL_COLOURS[NS[link]]
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert "N: 1 queued" in texts and "E: 0 queued" in texts
    assert fig.axes[0].get_title() == "t = 42 s   N-S green"


def test_draw_the_empty_roads_when_no_frame_and_no_sumo(monkeypatch):
    monkeypatch.setattr(render, "sumo_running", lambda: False)
    fig = render.draw_intersection(radius_m=50)
    assert len(collections(fig)[1].get_paths()) == 0
    assert fig.axes[0].get_xlim() == pytest.approx((150.0, 250.0), abs=1.0)


def test_signal_runs_cut_greens_and_yellows():
    signals = [NS] * 10 + [YELLOW_NS] * 2 + [EW] * 5
    runs = render.signal_runs(signals, X, t0=100)
    assert list(runs.kind) == ["green", "yellow", "green"]
    assert list(runs.duration_s) == [10, 2, 5]
    assert list(runs.phase) == [0, 0, 1]
    assert list(runs.start_s) == [100, 110, 112]
    assert runs.end_s.iloc[-1] == 117
    assert render.signal_runs([], X).empty


def test_signal_timeline_draws_one_row_per_phase():
    fig = render.plot_signal_timeline([NS] * 10 + [YELLOW_NS] * 2 + [EW] * 5, X)
    ax = fig.axes[0]
    assert [t.get_text() for t in ax.get_yticklabels()] == ["N-S", "E-W"]
    assert len(ax.collections) == 2 * 3  # every run drawn in both rows
    assert ax.get_xlim() == (0.0, 17.0)


def test_animation_needs_frames():
    with pytest.raises(ValueError, match="no frames"):
        render.animate_episode([])


def test_recorder_rejects_fractional_periods():
    with pytest.raises(ValueError, match="whole seconds"):
        render.FrameRecorder(every_s=0.5)
    with pytest.raises(ValueError, match="whole seconds"):
        render.record_episode(short_env(), lambda s: 0, every_s=None)


# ----------------------------------------------------------------------------- with SUMO
def test_record_episode_captures_every_second_and_matches_the_env():
    env = short_env()
    frames = render.record_episode(env, lambda s: int(s.time_s // 20) % 2)
    assert [f.time_s for f in frames] == list(range(61))
    series = env.series()
    assert [f.signal for f in frames[1:]] == list(series.signal)  # the state shown in that second
    last, snapshot = frames[-1], env.snapshots[-1]
    on_incoming = {v for v, lane in zip(last.veh_id, last.lane) if lane in X.in_lanes}
    assert on_incoming == set(snapshot.veh_id)
    speeds = dict(zip(last.veh_id, last.speed))
    assert [speeds[v] for v in snapshot.veh_id] == pytest.approx(list(snapshot.speed))
    import libsumo

    assert last.n_vehicles == env.in_simulation(libsumo.vehicle.getIDCount)
    sizes = dict(zip(last.veh_class, last.length))
    assert sizes.get("bus", 12.0) == 12.0 and sizes.get("passenger", 5.0) == 5.0
    env.close()


def test_recorder_every_few_seconds_and_detaches_on_exit():
    env = short_env()
    env.reset()
    with render.FrameRecorder(every_s=5) as recorder:
        for _ in range(4):
            env.step(0)
    assert [f.time_s for f in recorder.frames] == [0, 5, 10, 15, 20]
    env.step(0)
    assert len(recorder.frames) == 5  # no longer listening
    env.close()


def test_record_episode_with_a_model_and_a_step_budget():
    class Model:  # what stable-baselines3 offers: predict(obs) -> (action, state)
        def predict(self, obs, deterministic=True):
            assert obs.shape == (19,)
            return np.int64(1), None

    env = short_env()
    frames = render.record_episode(env, Model(), seed=1, steps=3)
    assert frames[-1].time_s == 15 and env.actions == [1, 1, 1]
    env.close()


def test_draw_live_simulation_and_animate():
    env = short_env()
    frames = render.record_episode(env, lambda s: 0, steps=6)
    fig = render.draw_intersection()  # live: the simulation is still loaded at t = 30
    assert len(collections(fig)[1].get_paths()) == frames[-1].n_vehicles
    assert fig.axes[0].get_title().startswith("t = 30 s")
    animation = render.animate_episode(frames, every=15, html=False)
    assert isinstance(animation, FuncAnimation)
    assert animation.to_jshtml().count("data:image/png;base64") == 3  # frames 0, 15, 30
    html = render.animate_episode(frames, every=10, max_frames=2)
    assert html.data.count("data:image/png;base64") == 2
    env.close()


def test_capture_an_envs_own_episode_after_another_took_over():
    env = short_env(begin_s=30)
    own = render.record_episode(env, lambda s: 0, steps=4)[-1]  # SUMO's clock: 30 + 20 s
    other = short_env()
    other.reset(seed=2)
    frame = render.capture_frame(env=env)  # env's episode replayed, not the other one drawn
    assert frame.time_s == 20 and own.time_s == 50 and frame.veh_id == own.veh_id and frame.n_vehicles > 0
    assert np.allclose(frame.x, own.x) and frame.signal == own.signal
    other.reset(seed=2)
    assert render.draw_intersection(env=env).axes[0].get_title().startswith("t = 20 s")
    with pytest.raises(RuntimeError, match="no episode"):
        render.capture_frame(env=short_env())
    env.close()
    other.close()


def test_the_animation_player_fetches_nothing():
    """matplotlib's player asks a CDN for Font Awesome; the kit's uses plain symbols (lessons work offline)."""
    html = render.animate_episode([render.empty_frame(t) for t in range(3)]).data
    assert "http" not in html and "font-awesome" not in html and 'class="fa' not in html
    assert not re.search(r'(src|href)="(?!data:)', html)  # nothing loaded but the frames themselves
    for title in ("Play", "Pause", "First frame", "Next frame", "Increase speed"):
        button = re.search(rf'<button title="{title}"[^>]*>\s*([^<]+?)\s*</button>', html)
        assert button and button.group(1) != "\u2022", title  # every button has its own symbol


def test_capture_needs_a_running_simulation():
    env = short_env()
    env.reset()
    env.close()
    with pytest.raises(RuntimeError, match="no SUMO simulation"):
        render.capture_frame()


# ----------------------------------------------------------------------------- networks
ARTERIAL = network_file("arterial3")


def bar_colours(fig: Figure) -> list[str]:
    return [to_hex(c) for c in collections(fig)[0].get_facecolor()]


def test_draw_a_hand_made_network_frame():
    xs = render._signals(str(ARTERIAL))
    states = {"A1": xs[0].greens[0], "A2": xs[1].greens[1], "A3": xs[2].yellow(0, 1)}
    lane = xs[1].in_lanes[0]
    frame = render.make_frame([dict(lane=lane, speed=0.0), dict(lane=lane, speed=0.0, vclass="bus"),
                               dict(lane=xs[0].out_lanes[0], speed=10.0)], time_s=42, signals=states)
    fig = tsc_kit.draw_network(frame, net_file=ARTERIAL)
    ax = fig.axes[0]
    assert len(collections(fig)[1].get_paths()) == 3
    expected = [render.SIGNAL_COLOURS[states[x.tl_id][link]]
                for x in xs for link, _ in render._geometry(str(ARTERIAL), x.tl_id, -6.0).signal_bars]
    assert bar_colours(fig) == expected and len(expected) == sum(len(s) for s in states.values())
    assert sorted(t.get_text() for t in ax.texts) == ["A1: 0 queued", "A2: 2 queued", "A3: 0 queued"]
    assert ax.get_title() == "t = 42 s"
    assert ax.get_xlabel() == "x (m)" and ax.get_ylabel() == "y (m)"
    assert len(fig.legends) == 1 and ax.get_legend() is None  # one legend, below the map
    width, height = fig.get_size_inches()
    assert width > 1.5 * height  # a west-east corridor: wide


def test_draw_the_empty_network_at_first_greens(monkeypatch):
    monkeypatch.setattr(render, "sumo_running", lambda: False)
    fig = tsc_kit.draw_network(net_file=network_file("grid2x2"), queues=False)
    xs = render._signals(str(network_file("grid2x2")))
    assert [t.get_text() for t in fig.axes[0].texts] == ["G11", "G12", "G21", "G22"]
    assert set(bar_colours(fig)) == {render.SIGNAL_COLOURS[s] for x in xs for s in x.greens[0]}
    assert len(collections(fig)[1].get_paths()) == 0
    with pytest.raises(ValueError, match="which network"):
        tsc_kit.draw_network()


def test_network_frames_hold_every_signal_and_animate():
    env = make_network_env("arterial3", seed=3, traffic="heterogeneous", episode_s=20)
    env.reset(seed=1)
    with render.FrameRecorder() as recorder:
        while env.agents:
            env.step({a: k % 2 for k, a in enumerate(env.agents)})
    frames = recorder.frames
    assert [f.time_s for f in frames] == list(range(21))
    assert all(list(f.signals) == env.possible_agents and f.signal == f.signals["A1"] for f in frames)
    shown = [" ".join(f.signals[a] for a in env.possible_agents) for f in frames[1:]]
    assert shown == list(env.series()["signal"])  # the states shown in each second, every signal
    fig = tsc_kit.draw_network(env=env)  # the env's state now
    assert len(collections(fig)[1].get_paths()) == frames[-1].n_vehicles > 0
    assert fig.axes[0].get_title() == "t = 20 s"
    other = short_env()
    other.reset(seed=2)
    frame = render.capture_frame(env=env)  # the network's episode replayed
    assert frame.time_s == 20 and frame.veh_id == frames[-1].veh_id and frame.signals == frames[-1].signals
    html = tsc_kit.animate_episode(frames, net_file=env.network.net_file, every=10)
    assert html.data.count("data:image/png;base64") == 3  # seconds 0, 10, 20
    assert "http" not in html.data
    other.close()
    env.close()


def test_record_a_network_episode():
    env = make_network_env("grid2x2", seed=3, episode_s=20)
    frames = render.record_episode(env, lambda snapshot: 1, seed=1, every_s=5)
    assert [f.time_s for f in frames] == [0, 5, 10, 15, 20]
    assert set(frames[-1].signals) == set(env.possible_agents)
    assert env.actions[-1] == dict.fromkeys(env.possible_agents, 1)
    env.close()
