"""The methods' vocabulary: the row name of every method in the tables and its colour in every figure.

:data:`LABELS` names each method as the paper's rows do (``"dqn-momentum"`` -> ``"Proposed (MBRF)"``);
:data:`STYLES` gives it one colour and line style in every figure of the kit, in both traffic mixes.
"""

from __future__ import annotations

from collections.abc import Mapping

LABELS = {  # method -> row name in the tables (the paper's, where the paper has the method)
    "dqn-waiting": "DQN-Wait",
    "dqn-queue": "DQN-Queue",
    "dqn-diff-waiting": "DQN-Diff",
    "dqn-speed": "DQN-Speed",
    "dqn-momentum": "Proposed (MBRF)",
    "max-pressure": "Max Pressure",
    "lqf": "Longest Queue",
    "fixed-time": "Fixed time (Webster)",
    "actuated": "SUMO actuated",
    "green-wave": "Green wave (fixed time + offsets)",
    "dqn-co2": "DQN-CO2",
    "ppo-momentum": "PPO-MBRF",
    "ppo-co2": "PPO-CO2",
    "static": "Fixed time (net's program)",
    "idqn-waiting": "IDQN-Wait",  # one DQN per signal (RESCO's IDQN); "dqn-waiting" on a network: one shared
    "dqn-resco-wait": "DQN-RESCO-Wait",  # RESCO's reward (wait_norm); with its recipe, RESCO's IDQN on one signal
    "idqn-resco-wait": "IDQN-RESCO-Wait",  # RESCO's IDQN on a network: its reward, one DQN per signal
    "idqn-momentum": "IDQN-MBRF",
}
STYLES = {  # method -> (colour, line style) in every figure of the kit, in both traffic mixes
    "dqn-waiting": ("#8c564b", "-"),
    "dqn-queue": ("#1f77b4", "-"),
    "dqn-diff-waiting": ("#2ca02c", "-"),
    "dqn-speed": ("#9467bd", "-"),
    "dqn-momentum": ("#d62728", "-"),
    "max-pressure": ("#ff7f0e", "--"),
    "lqf": ("#17becf", "--"),
    "fixed-time": ("#7f7f7f", ":"),
    "actuated": ("#bcbd22", "-."),
    "dqn-co2": ("#e377c2", "-"),
    "ppo-momentum": ("#d62728", ":"),
    "ppo-co2": ("#e377c2", ":"),
    "green-wave": ("#393b79", ":"),
    "static": ("#000000", ":"),
    "idqn-waiting": ("#637939", "--"),  # its own colour beside the shared DQN-Wait
    "dqn-resco-wait": ("#c49c94", "-"),
    "idqn-resco-wait": ("#8c6d31", "--"),
    "idqn-momentum": ("#ff9896", "--"),
}
WAIT, QUEUE, DIFF, SPEED, MBRF, MP, LQF = (LABELS[m] for m in list(LABELS)[:7])
PAPER_METHODS = (WAIT, QUEUE, DIFF, MBRF, MP, LQF)  # the rows of the paper's Tables I and II


VARIANT_LINES = {"norm": "--", "explore": ":"}  # a study's variant of a method ("dqn-co2+norm"): its line style


def style(method: str) -> dict:
    """Matplotlib keywords (color, linestyle) of `method`: fixed for the kit's methods (:data:`STYLES`); a
    study's variant of one of them (``"dqn-co2+norm"``, ``"dqn-co2+explore"``) has its method's colour and a line
    style of its own, so that it never takes another method's colour; matplotlib's next colour for others."""
    colour, linestyle = STYLES.get(method, (None, "-"))
    base, plus, variant = method.partition("+")
    if colour is None and plus and base in STYLES:
        colour, linestyle = STYLES[base][0], VARIANT_LINES.get(variant, "-.")
    return {"linestyle": linestyle} if colour is None else {"color": colour, "linestyle": linestyle}


def label(method: str, labels: Mapping[str, str] | None = None) -> str:
    """The row name of `method`: from `labels`, else :data:`LABELS`, else the method itself."""
    return {**LABELS, **(labels or {})}.get(method, method)
