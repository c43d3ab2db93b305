"""SUMO signal programs the engine writes for an episode (an additional file per run).

Part of the simulation layer: :class:`~tsc_kit.sim.simulation.SignalSimulation` writes
:func:`actuated_program` when an env is made with ``tls_program="actuated"``; the policy layer
(:class:`tsc_kit.controllers.Actuated`) only asks for it.
"""

from __future__ import annotations

from collections.abc import Sequence

from .scenario import Intersection


def actuated_program(intersections: Intersection | Sequence[Intersection], timing) -> str:
    """SUMO's gap-based actuated logic on the greens of every signal of a net, as an additional file.

    Every green in turn lasts ``min_green_s``-``max_green_s`` and is extended while the detectors
    SUMO places on the incoming lanes see vehicles less than 3 s apart; between two greens the
    program's own yellow (or the derived one) for ``yellow_s``.
    """
    if isinstance(intersections, Intersection):
        intersections = [intersections]
    lines = ["<additional>"]
    for x in intersections:
        n = len(x.greens)
        lines += [f'    <tlLogic id="{x.tl_id}" type="actuated" programID="actuated" offset="0">',
                  '        <param key="max-gap" value="3.0"/>', '        <param key="detector-gap" value="2.0"/>',
                  '        <param key="passing-time" value="2.0"/>']
        for g, state in enumerate(x.greens):
            lines.append(f'        <phase duration="30" minDur="{timing.min_green_s}" '
                         f'maxDur="{timing.max_green_s}" state="{state}"/>')
            if timing.yellow_s:
                lines.append(f'        <phase duration="{timing.yellow_s}" state="{x.yellow(g, (g + 1) % n)}"/>')
        lines.append("    </tlLogic>")
    return "\n".join([*lines, "</additional>", ""])
