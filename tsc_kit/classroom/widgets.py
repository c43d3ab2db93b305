"""ipywidgets for the lessons and their figures: step the intersection by hand, re-score rollouts.

The re-scoring itself lives beside the rewards (:mod:`tsc_kit.rewards`); this module holds only the
widgets and the figures they show. A widget that drives a simulation owns its episode: libsumo runs
one simulation per process, so when a later cell started another one, the widget takes its own
back by itself (``env.resume()``: the same seed, its actions replayed) and goes on where it was.

An exception inside a widget callback does not fail a notebook run (ipywidgets swallows it into
the widget state). So every widget here is a thin shell around plain functions of its inputs that
return a figure or values; the notebooks call those once in a plain cell and tests/ unit-tests
them (tests/test_browser.py also uses every control in a real browser).

* :func:`phase_stepper` (notebook 01): choose the green phase, step ``delta_t`` seconds, watch the
  drawing, the queues and the signal timeline change. Plain functions: :func:`manual_step`,
  :func:`state_figure`.
* :func:`reward_explorer` (notebook 02): sliders for the weights of the reward terms and for the
  vehicle masses re-score recorded rollouts instantly. Plain function: :func:`reward_figure`.
* :func:`mass_explorer` (notebook 04): sliders for the vehicle masses show which vehicle classes the
  momentum reward is made of, beside their share of the vehicles and of the CO2. Plain function:
  :func:`mass_figure`.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from ..reporting.render import capture_frame, draw_intersection, phase_names, plot_signal_timeline
from ..rewards import REWARDS, Rollouts, class_contributions, class_shares, combined_scores, masses_of
from ..state import observe


def _fits(names, description: str) -> dict:
    """Style and layout for sliders described by ``description.format(name)``, one per name, so that
    the longest description is readable in full: a label column that wide (0.6 em per character, a
    little more than a wide font such as DejaVu Sans needs), then the slider and its readout (18 em)."""
    import ipywidgets as w  # lazy: ipywidgets adds ~0.16 s to import tsc_kit, IPython ~0.1 s

    width = 0.6 * max(len(description.format(n)) for n in names) + 0.5
    return dict(style={"description_width": f"{width:.1f}em"}, layout=w.Layout(width=f"{width + 18:.1f}em"))


# ----------------------------------------------------------------------------- notebook 01
def _needs_reset(env) -> bool:
    """True before the first reset and once the episode has reached its end."""
    return not env.snapshots or env.snapshots[-1].time_s >= env.episode_s


def own_episode(env) -> None:
    """Make `env`'s episode the running simulation again: a new episode if it has none (or its last
    one is over), else ``env.resume()``, which replays it to where it was if another simulation
    took libsumo over meanwhile (and does nothing otherwise)."""
    if _needs_reset(env):
        env.reset()
    else:
        env.resume()


def manual_step(env, action: int) -> dict:
    """One ``env.step(action)`` of `env`'s own episode (notebook 01): a new episode first if none is
    running, the episode replayed first if another simulation took over (:func:`own_episode`).

    Returns what the lesson looks at: the action, the reward, whether the change was refused
    (minimum green), the phase shown after the step and the observation.
    """
    own_episode(env)
    obs, reward, terminated, truncated, info = env.step(int(action))
    return dict(time_s=info["time_s"], action=int(action), reward=reward, refused=info["refused"],
                green=info["green"], done=terminated or truncated, obs=obs)


def state_figure(env, *, history_s: int = 120, radius_m: float = 100.0) -> Figure:
    """`env`'s intersection now, the observation per incoming lane and the signal of the last
    `history_s` seconds, in one figure (notebook 01). Needs an episode (``env.reset()``); if another
    simulation took libsumo over, the env's episode is replayed first (``env.resume()``), so the
    drawing is always of this env's own vehicles."""
    frame = capture_frame(env=env)  # resumes the episode if needed, so first
    x, snapshot = env.intersection, env.snapshots[-1]
    fig = Figure(figsize=(12, 6.2), layout="constrained")
    grid = fig.add_gridspec(2, 2, width_ratios=(1.1, 1), height_ratios=(3, 1))
    draw_intersection(frame, intersection=x, ax=fig.add_subplot(grid[:, 0]), radius_m=radius_m)

    ax = fig.add_subplot(grid[0, 1])
    obs = observe(snapshot)
    n_green, n = snapshot.n_green, snapshot.n_lanes
    density, queue = obs[n_green + 1:n_green + 1 + n], obs[n_green + 1 + n:]
    k = np.arange(n)
    ax.bar(k - 0.2, density, 0.4, label="density d (vehicles / capacity)", color="#4c72b0")
    ax.bar(k + 0.2, queue, 0.4, label="queue q (halting / capacity)", color="#dd8452")
    ax.set_xticks(k, x.in_lanes, rotation=45, fontsize=8)
    ax.set_ylim(0, max(0.3, float(obs[n_green + 1:].max()) * 1.15))
    ax.set_ylabel("share of lane capacity")
    names = phase_names(x)
    ax.set_title(f"observation: phase = {names[snapshot.green]}, min green done = "
                 f"{snapshot.min_green_ok}", fontsize=10)
    ax.legend(fontsize=8, loc="upper left")

    series = env.series()
    recent = series[series.time_s > series.time_s.max() - history_s] if len(series) else series
    t0 = float(recent.time_s.iloc[0] - 1) if len(recent) else 0.0
    plot_signal_timeline(list(recent.signal), x, t0=t0, ax=fig.add_subplot(grid[1, 1]))
    return fig


def phase_stepper(env, *, radius_m: float = 100.0):
    """Step the intersection by hand (notebook 01): pick a phase, press "step" (``delta_t`` s each).

    The widget owns `env`'s episode: whatever other cells ran meanwhile, "step" goes on from where
    this episode is (:func:`manual_step`) and the figure shows it (:func:`state_figure`).
    """
    import ipywidgets as w
    from IPython.display import clear_output, display

    names = phase_names(env.intersection)
    phase = w.ToggleButtons(options=[(n, k) for k, n in enumerate(names)], style={"button_width": "auto"})
    steps = w.IntSlider(1, 1, 10, description="steps:")
    step_button = w.Button(icon="play", layout=w.Layout(width="auto"))
    reset_button = w.Button(description="reset", layout=w.Layout(width="auto"))
    status, out = w.HTML(), w.Output()

    def label(_=None):  # the button says what a press does
        step_button.description = f"step: {names[phase.value]} green for {steps.value * env.delta_t} s"

    def show(line: str) -> None:
        with out:
            clear_output(wait=True)
            status.value = line
            display(state_figure(env, radius_m=radius_m))

    def on_step(_=None):
        with out:  # an error shows up in the output area instead of vanishing
            results = [manual_step(env, phase.value) for _ in range(steps.value)]
            last = results[-1]
            refused = sum(r["refused"] for r in results)
            show(f"t = {last['time_s']:.0f} s: asked for <b>{names[phase.value]}</b>, "
                 f"shown <b>{names[last['green']]}</b>, reward {last['reward']:.3f}"
                 + (f", <span style='color:#c00'>{refused} change(s) refused (min green)</span>"
                    if refused else "") + (" &mdash; episode over" if last["done"] else ""))

    def on_reset(_=None):
        with out:
            env.reset()
            show("new episode: t = 0 s")

    phase.observe(label, "value")
    steps.observe(label, "value")
    label()
    step_button.on_click(on_step)
    reset_button.on_click(on_reset)
    if _needs_reset(env):
        env.reset()
    show(f"t = {env.snapshots[-1].time_s:.0f} s")
    return w.VBox([w.HBox([w.Label("green:"), phase, steps, step_button, reset_button]), status, out])


# ----------------------------------------------------------------------------- notebook 02
def reward_figure(rollouts: Rollouts, weights: Mapping[str, float],
                  masses: Mapping[str, float] | None = None, normalise: bool = True,
                  smooth: int = 6) -> Figure:
    """The rollouts re-scored by a weighted reward: the reward over time (left, a rolling mean of
    `smooth` steps) and its mean per step (right, the preferred rollout marked) (notebook 02)."""
    scores = combined_scores(rollouts, weights, masses, normalise)
    fig = Figure(figsize=(11, 3.8), layout="constrained")
    left, right = fig.subplots(1, 2, width_ratios=(2, 1))
    for name, values in scores.items():
        t = [s.time_s for s in rollouts[name][1:]]  # step k ends at snapshot k + 1
        left.plot(t, pd.Series(values).rolling(smooth, min_periods=1).mean(), label=name, lw=1.2)
    left.set_xlabel("time (s)")
    left.set_ylabel(f"reward per step, rolling mean of {smooth}" + (" (normalised)" if normalise else ""))
    left.legend(fontsize=8, ncol=2)
    means = pd.Series({k: v.mean() for k, v in scores.items()})
    best = means.idxmax()
    right.barh(means.index, means.values, color=["#2a9d2a" if k == best else "#9aa5b1" for k in means.index])
    right.invert_yaxis()
    right.axvline(0, color="black", lw=0.6)
    right.set_xlabel("mean reward per step")
    terms = " + ".join(f"{w:g}·{n}" for n, w in weights.items() if w) or "0"
    fig.suptitle(f"reward = {terms}: prefers {best!r}", fontsize=11)
    return fig


def reward_explorer(rollouts: Rollouts, weights: Mapping[str, float] | None = None,
                    normalise: bool = True):
    """Sliders for the weight of every reward term and the mass of every vehicle type; the
    recorded rollouts are re-scored at every change (notebook 02). The figure is
    :func:`reward_figure`."""
    import ipywidgets as w
    from IPython.display import clear_output, display

    weights = {name: 0.0 for name in REWARDS} | dict(weights or {"momentum": 1.0})
    weight_sliders = {n: w.FloatSlider(v, min=0, max=2, step=0.05, description=f"w {n}",
                                       continuous_update=False, **_fits(weights, "w {}"))
                      for n, v in weights.items()}
    masses = masses_of(rollouts)
    mass_sliders = {t: w.FloatSlider(m, min=100, max=30000, step=100, description=f"mass {t} (kg)",
                                     continuous_update=False, readout_format=".0f", **_fits(masses, "mass {} (kg)"))
                    for t, m in masses.items()}
    scale = w.Checkbox(normalise, description="normalise each term by its spread", indent=False,
                       layout=w.Layout(width="auto"))
    out = w.Output()

    def update(_=None):
        with out:
            clear_output(wait=True)
            display(reward_figure(rollouts, {n: s.value for n, s in weight_sliders.items()},
                                  {t: s.value for t, s in mass_sliders.items()}, scale.value))

    for control in [*weight_sliders.values(), *mass_sliders.values(), scale]:
        control.observe(update, "value")
    update()
    controls = w.HBox([w.VBox([w.HTML("<b>weights of the reward terms</b>"), *weight_sliders.values()]),
                       w.VBox([w.HTML("<b>vehicle masses</b>"), *mass_sliders.values(), scale])])
    return w.VBox([controls, out])


# ----------------------------------------------------------------------------- notebook 04
def mass_figure(rollouts: Rollouts, masses: Mapping[str, float] | None = None,
                co2_share: Mapping[str, float] | None = None) -> Figure:
    """Which vehicles the momentum is made of, with these `masses` (notebook 04).

    Left: the mean momentum per step of every rollout, stacked by vehicle type (the preferred
    rollout in bold). Right: each type's share of the vehicles, of the momentum, of the mass-blind
    speed and (if `co2_share` is given) of the CO2.
    """
    recorded = masses_of(rollouts)
    types = sorted(recorded, key=recorded.get, reverse=True)
    masses = {**recorded, **dict(masses or {})}
    parts = pd.DataFrame({name: class_contributions(s, masses, types) for name, s in rollouts.items()}).T
    shares = class_shares(rollouts, masses, co2_share)
    colours = dict(zip(types, ["#4c72b0", "#8c564b", "#dd8452", "#55a868", "#8172b3", "#937860"]))

    fig = Figure(figsize=(11, 3.8), layout="constrained")
    left, right = fig.subplots(1, 2, width_ratios=(1.3, 1))
    start = np.zeros(len(parts))
    for t in types:
        left.barh(parts.index, parts[t], left=start, color=colours.get(t), label=t)
        start += parts[t].to_numpy()
    best = parts.sum(axis=1).idxmax()
    left.invert_yaxis()
    for label in left.get_yticklabels():
        label.set_fontweight("bold" if label.get_text() == best else "normal")
    left.set_xlabel("mean momentum per step (m/s, in units of a 1500 kg car)")

    k, width = np.arange(len(shares.columns)), 0.8 / len(types)
    for j, t in enumerate(types):
        right.bar(k + (j - (len(types) - 1) / 2) * width, shares.loc[t], width, color=colours.get(t), label=t)
    right.set_xticks(k, list(shares.columns))
    right.set_ylim(0, 1)
    right.set_ylabel("share of the total")
    right.legend(fontsize=8, loc="upper right")
    shown = ", ".join(f"{t} {masses[t]:,.0f}" for t in types)
    fig.suptitle(f"masses (kg): {shown}; the momentum prefers {best!r}", fontsize=10)
    return fig


def mass_explorer(rollouts: Rollouts, co2_share: Mapping[str, float] | None = None):
    """A slider for the mass of every vehicle type; the recorded rollouts are re-scored and the
    momentum split by type at every change (notebook 04). The figure is :func:`mass_figure`."""
    import ipywidgets as w
    from IPython.display import clear_output, display

    recorded = masses_of(rollouts)
    sliders = {t: w.FloatSlider(recorded[t], min=100, max=30000, step=100, description=f"mass {t} (kg)",
                                continuous_update=False, readout_format=".0f", **_fits(recorded, "mass {} (kg)"))
               for t in sorted(recorded, key=recorded.get, reverse=True)}
    reset = w.Button(description="masses as recorded", layout=w.Layout(width="auto"))
    out = w.Output()

    def update(_=None):
        with out:
            clear_output(wait=True)
            display(mass_figure(rollouts, {t: s.value for t, s in sliders.items()}, co2_share))

    def on_reset(_=None):
        for t, s in sliders.items():
            s.value = recorded[t]

    for slider in sliders.values():
        slider.observe(update, "value")
    reset.on_click(on_reset)
    update()
    return w.VBox([w.HBox([w.VBox(list(sliders.values())), reset]), out])
