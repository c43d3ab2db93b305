"""The scenario's options as one frozen object, checked once when it is made, the way Timing holds the rules.

:class:`SimOptions` holds what an environment simulates and how its signals sense: the files
(``net_file``, ``route_file``, ``sumocfg``, ``begin_s``), the timing rules (``delta_t`` ...
``episode_s``, checked by :class:`~tsc_kit.timing.Timing`), the kit's demand (``demand_ranges``,
``demand_scale``), who runs the signal (``tls_program``), the sensing (``penetration_rate``,
``sensing_range_m``), extra ``sumo_args`` and what the agent observes (``observation``: the kit's state
or RESCO's, :data:`tsc_kit.state.OBSERVATIONS`). Its fields are the keywords of :func:`tsc_kit.make_env`
and :func:`tsc_kit.make_network_env` after ``reward``, ``traffic`` and ``seed``
(``OPTION_KEYWORDS``), and an unknown keyword's did-you-mean comes from them. What needs
a file read (the .sumocfg, the net, the route files against its edges) is checked by the engine
(:class:`tsc_kit.sim.simulation.SignalSimulation`), still before SUMO starts.

Adding an option touches this one place: a field with its default (and its check in ``__post_init__``
if a value can be wrong). It is then a keyword of both envs, of ``evaluate()`` and of
``train_agent(env_options=)``; the engine reads it as ``self.options.<name>``.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, fields, replace
from pathlib import Path

from .state import OBSERVATIONS
from .timing import Timing

TIMING_FIELDS = tuple(f.name for f in fields(Timing))  # delta_t, yellow_s, min_green_s, max_green_s, episode_s


@dataclass(frozen=True)
class SimOptions:
    """The scenario and sensing options of an environment; a ValueError names an impossible one.

    ``None`` for ``net_file``, ``route_file`` and ``begin_s`` means the ``sumocfg``'s (or the kit's
    intersection, its generated demand and t = 0); ``demand_ranges=None`` the kit's ranges.
    """

    net_file: str | Path | None = None
    route_file: str | Path | Sequence[str | Path] | None = None
    sumocfg: str | Path | None = None
    begin_s: float | None = None
    delta_t: int = 5
    yellow_s: int = 2
    min_green_s: int = 5
    max_green_s: int = 50
    episode_s: int = 1000
    demand_ranges: dict | None = None
    tls_program: str | None = None
    penetration_rate: float = 1.0
    sensing_range_m: float | None = None
    demand_scale: float = 1.0
    sumo_args: tuple[str, ...] = ()
    observation: str = "kit"
    isolated: bool = True  # each episode's SUMO in a clean process of its own (tsc_kit.sim.worker)

    def __post_init__(self):
        timing = Timing(*(getattr(self, name) for name in TIMING_FIELDS))
        object.__setattr__(self, "_timing", timing)
        for name in TIMING_FIELDS:  # whole seconds, as Timing keeps them
            object.__setattr__(self, name, getattr(timing, name))
        if self.begin_s is not None:
            object.__setattr__(self, "begin_s", checked_begin_s(self.begin_s))
        if self.tls_program not in (None, "actuated", "static"):
            raise ValueError(f"tls_program={self.tls_program!r}: use None (the agent controls the signal), "
                             "'actuated' (SUMO's gap-based actuated logic on the net's greens) or 'static' (the "
                             "net's own fixed program); with either of the last two, actions are ignored.")
        if not 0.0 <= self.penetration_rate <= 1.0:
            raise ValueError(f"penetration_rate={self.penetration_rate!r}: the share of vehicles that report to "
                             "the signal is between 0 and 1 (default 1: every vehicle).")
        object.__setattr__(self, "penetration_rate", float(self.penetration_rate))
        if self.sensing_range_m is not None and not self.sensing_range_m > 0:
            raise ValueError(f"sensing_range_m={self.sensing_range_m!r}: give the detectors' reach from the stop "
                             "line in metres (> 0), or None for the whole lane.")
        scale = self.demand_scale
        if isinstance(scale, bool) or not isinstance(scale, (int, float)) or not scale > 0:
            raise ValueError(f"demand_scale={scale!r}: every movement's rate is multiplied by it; give a "
                             "number > 0 (1: the kit's demand, 1.6: 60 % more).")
        object.__setattr__(self, "demand_scale", float(scale))
        object.__setattr__(self, "sumo_args", tuple(self.sumo_args))
        if not isinstance(self.observation, str) or self.observation not in OBSERVATIONS:
            raise ValueError(f"observation={self.observation!r}: choose one of {list(OBSERVATIONS)} ('kit': the "
                             "paper's state, tsc_kit.observe; 'resco': RESCO's drq_norm, tsc_kit.state.observe_resco).")
        if not isinstance(self.isolated, bool):
            raise ValueError(f"isolated={self.isolated!r}: True (the default) runs each episode's SUMO in a clean "
                             "process of its own, so the same seed gives the same episode and envs live side by "
                             "side; False runs libsumo in this process (one env at a time).")

    @property
    def timing(self) -> Timing:
        """The timing rules (``delta_t`` ... ``episode_s``) as a :class:`~tsc_kit.timing.Timing`."""
        return self._timing


OPTION_KEYWORDS = tuple(f.name for f in fields(SimOptions))  # net_file, route_file, ..., sumo_args
ENV_OPTIONS = ("net", *OPTION_KEYWORDS, "shared_spaces")  # what a trainer's env_options= may hold


def checked_begin_s(begin_s) -> float:
    """`begin_s` as a float: a whole second >= 0 of simulation time (the .sumocfg's begin too)."""
    value = float(begin_s)
    if not (value >= 0 and value.is_integer()):
        raise ValueError(f"begin_s={begin_s!r}: the episode starts at a whole second >= 0 of simulation time.")
    return value


def check_keywords(where: str, given: Iterable[str], valid: Sequence[str],
                   elsewhere: Mapping[str, str] | None = None) -> None:
    """A TypeError for keywords of `given` not in `valid`: the closest valid one and the list of all.

    `elsewhere` maps keywords that belong to another place to a hint where they go.
    """
    elsewhere = dict(elsewhere or {})
    unknown = [k for k in given if k not in valid]
    if not unknown:
        return
    notes = []
    for k in unknown:
        close = difflib.get_close_matches(k, [*valid, *elsewhere], n=1, cutoff=0.6)
        if k in elsewhere:
            notes.append(f"{k!r} ({elsewhere[k]})")
        elif close:
            where_it_goes = f" {elsewhere[close[0]]}" if close[0] in elsewhere else ""
            notes.append(f"{k!r} (did you mean {close[0]!r}?{where_it_goes})")
        else:
            notes.append(repr(k))
    raise TypeError(f"{where} got an unexpected keyword {', '.join(notes)}; "
                    f"its keywords are {', '.join(valid)}.")


def sim_options(where: str, options: SimOptions | None, keywords: Mapping, valid: Sequence[str]) -> SimOptions:
    """`options` (default: ``SimOptions()``) with `keywords` replacing its fields; an env's constructor.

    A keyword not in `valid` (the env's keywords) is a TypeError that names the closest one.
    """
    check_keywords(where, keywords, valid)
    if options is None:
        return SimOptions(**keywords)
    if not isinstance(options, SimOptions):
        raise TypeError(f"{where}: options= takes a tsc_kit.SimOptions, got a {type(options).__name__}; "
                        "or pass the options as keywords (e.g. delta_t=10).")
    return replace(options, **keywords) if keywords else options
