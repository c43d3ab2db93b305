"""The functions behind the widgets (tsc_kit.classroom.widgets): ipywidgets swallows callback errors, tests do not."""

import ipywidgets
import matplotlib
import pytest
from matplotlib.figure import Figure

import tsc_kit
from tsc_kit import rewards
from tsc_kit.classroom import widgets
from tsc_kit.reporting import render

matplotlib.use("Agg")


def test_reward_figure_names_the_preferred_rollout(rollouts):
    fig = widgets.reward_figure(rollouts, {"momentum": 1.0, "queue": 0.0})
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    means = {k: v.mean() for k, v in rewards.combined_scores(rollouts, {"momentum": 1.0}).items()}
    assert fig.get_suptitle() == f"reward = 1·momentum: prefers {max(means, key=means.get)!r}"


def test_reward_explorer_rescores_on_every_change(rollouts, monkeypatch):
    calls = []
    real = widgets.reward_figure
    monkeypatch.setattr(widgets, "reward_figure", lambda *a, **k: calls.append((a, k)) or real(*a, **k))
    box = widgets.reward_explorer(rollouts)
    assert isinstance(box, ipywidgets.VBox) and len(calls) == 1
    sliders = [c for c in box.children[0].children[0].children if isinstance(c, ipywidgets.FloatSlider)]
    mass_sliders = [c for c in box.children[0].children[1].children if isinstance(c, ipywidgets.FloatSlider)]
    assert [s.description for s in sliders] == [f"w {n}" for n in tsc_kit.REWARDS]
    assert len(mass_sliders) == 4
    sliders[3].value = 0.5  # queue
    next(s for s in mass_sliders if s.description == "mass truck (kg)").value = 20000
    (rollouts_arg, weights, masses, normalise), _ = calls[-1]
    assert weights["queue"] == 0.5 and weights["momentum"] == 1.0 and masses["truck"] == 20000 and normalise


# ----------------------------------------------------------------------------- stepping by hand
def test_manual_step_follows_the_timing_rules():
    env = tsc_kit.make_env(seed=3, episode_s=30)
    first = widgets.manual_step(env, 1)  # starts an episode; a change before min green is refused
    assert first["time_s"] == 5 and first["refused"] and first["green"] == 0
    second = widgets.manual_step(env, 1)
    assert not second["refused"] and second["green"] == 1
    signals = list(env.series().signal)
    assert signals[5:7] == [env.intersection.yellow(0, 1)] * 2 and signals[7] == env.intersection.greens[1]
    for _ in range(4):
        last = widgets.manual_step(env, 1)
    assert last["done"] and last["time_s"] == 30
    again = widgets.manual_step(env, 0)  # the episode was over: a new one starts
    assert again["time_s"] == 5
    env.close()


def test_state_figure():
    env = tsc_kit.make_env(seed=3, traffic="heterogeneous", episode_s=100)
    env.reset()
    for _ in range(8):
        env.step(0)
    fig = widgets.state_figure(env, history_s=30)
    drawing, _colorbar, bars, timeline = fig.axes
    assert drawing.get_title().startswith("t = 40 s")
    heights = [p.get_height() for p in bars.patches]
    obs = tsc_kit.observe(env.snapshots[-1])
    assert heights == pytest.approx(list(obs[3:]))  # density of the 8 lanes, then their queue
    assert timeline.get_xlim() == (10.0, 40.0)
    env.close()


def test_phase_stepper_buttons():
    env = tsc_kit.make_env(seed=3, episode_s=100)
    box = widgets.phase_stepper(env)
    _, phase, steps, step_button, reset_button = box.children[0].children
    assert env.snapshots[-1].time_s == 0 and phase.options == (("N-S", 0), ("E-W", 1))
    assert step_button.description == "step: N-S green for 5 s"
    steps.value = 3
    phase.value = 1
    assert step_button.description == "step: E-W green for 15 s"  # the button says what a press does
    step_button.click()
    assert env.snapshots[-1].time_s == 15 and env.actions == [1, 1, 1]
    assert "E-W" in box.children[1].value and "refused" in box.children[1].value
    reset_button.click()
    assert env.snapshots[-1].time_s == 0
    env.close()


# ----------------------------------------------------------------------------- after other cells ran
def takeover(seed=9):
    """What a later notebook cell does: another env starts (and steps) its own simulation; in this
    process (isolated=False), where it replaces the one running."""
    other = tsc_kit.make_env(seed=seed, episode_s=100, isolated=False)
    other.reset()
    other.step(1)
    return other


def test_manual_step_after_a_takeover_goes_on_with_its_own_episode():
    env, alone = tsc_kit.make_env(seed=3, episode_s=100, isolated=False), tsc_kit.make_env(seed=3, episode_s=100)
    for action in (0, 1, 1):
        widgets.manual_step(alone, action)
    expected = list(alone.rewards)
    alone.close()
    widgets.manual_step(env, 0)
    widgets.manual_step(env, 1)
    other = takeover()
    last = widgets.manual_step(env, 1)  # no SimulationTakenOver: the episode is replayed, then stepped
    assert last["time_s"] == 15 and env.actions == [0, 1, 1] and env.rewards == expected
    with pytest.raises(tsc_kit.sim.sumo.SimulationTakenOver):
        other.step(0)  # now the other one was taken over (and may resume in turn)
    env.close()


def test_state_figure_draws_its_own_env_not_the_live_simulation():
    env = tsc_kit.make_env(seed=3, traffic="heterogeneous", episode_s=100, isolated=False)
    env.reset()
    for _ in range(8):
        env.step(0)
    own = render.capture_frame()
    other = takeover()
    fig = widgets.state_figure(env)
    drawing = fig.axes[0]
    assert drawing.get_title().startswith("t = 40 s")  # the other simulation is at t = 5 s
    vehicles = [c for c in drawing.collections if c.get_array() is not None][0]
    assert len(vehicles.get_paths()) == own.n_vehicles > 0
    env.close()
    other.close()


def test_phase_stepper_after_a_takeover(monkeypatch):
    shown = []
    real = widgets.state_figure
    monkeypatch.setattr(widgets, "state_figure", lambda env, **k: shown.append(real(env, **k)) or shown[-1])
    env = tsc_kit.make_env(seed=3, episode_s=100, isolated=False)
    box = widgets.phase_stepper(env)
    (*_, step_button, reset_button), status = box.children[0].children, box.children[1]
    step_button.click()
    step_button.click()
    widgets.manual_step(env, 0)  # a later cell steps the widget's env: t = 15 s
    other = takeover()  # and a cell after it starts another simulation
    step_button.click()  # on the first try: its own episode, from its own time
    assert env.snapshots[-1].time_s == 20 and env.actions == [0, 0, 0, 0]
    assert status.value.startswith("t = 20 s") and "Traceback" not in str(box.children[2].outputs)
    assert shown[-1].axes[0].get_title().startswith("t = 20 s")
    takeover()
    reset_button.click()
    assert env.snapshots[-1].time_s == 0 and status.value == "new episode: t = 0 s"
    assert shown[-1].axes[0].get_title().startswith("t = 0 s")
    env.close()
    other.close()


def test_every_label_fits(rollouts):
    """Descriptions are readable in full: a label column of at least 0.6 em per character."""
    boxes = [widgets.reward_explorer(rollouts), widgets.mass_explorer(rollouts)]
    controls = [c for box in boxes for c in walk(box)]
    sliders = [c for c in controls if isinstance(c, ipywidgets.FloatSlider)]
    assert len(sliders) == len(tsc_kit.REWARDS) + 4 + 4
    for s in sliders:
        assert float(s.style.description_width.removesuffix("em")) >= 0.6 * len(s.description), s.description
    for c in controls:
        if isinstance(c, ipywidgets.Checkbox | ipywidgets.Button):
            assert c.layout.width == "auto", c.description  # as wide as its text


def walk(widget):
    yield widget
    for child in getattr(widget, "children", ()):
        yield from walk(child)


def test_mass_figure_names_the_preferred_rollout(rollouts):
    fig = widgets.mass_figure(rollouts, {"truck": 20000.0})
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    means = {k: rewards.score(s, "momentum", {"truck": 20000.0}).mean() for k, s in rollouts.items()}
    assert fig.get_suptitle().endswith(f"the momentum prefers {max(means, key=means.get)!r}")
    assert "truck 20,000" in fig.get_suptitle()
    bars = fig.axes[0].patches
    assert len(bars) == 4 * len(rollouts)


def test_mass_explorer_rescores_on_every_change(rollouts, monkeypatch):
    calls = []
    real = widgets.mass_figure
    monkeypatch.setattr(widgets, "mass_figure", lambda *a, **k: calls.append(a) or real(*a, **k))
    box = widgets.mass_explorer(rollouts, co2_share={"car": 1.0})
    assert isinstance(box, ipywidgets.VBox) and len(calls) == 1
    sliders, reset = box.children[0].children
    by_name = {s.description: s for s in sliders.children}
    assert set(by_name) == {f"mass {t} (kg)" for t in ("car", "truck", "bus", "motorcycle")}
    by_name["mass bus (kg)"].value = 24000
    _, masses, co2 = calls[-1]
    assert masses["bus"] == 24000 and masses["car"] == 1500 and co2 == {"car": 1.0}
    reset.click()
    assert calls[-1][1]["bus"] == 12000

