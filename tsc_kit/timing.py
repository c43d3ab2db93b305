"""The signal's timing rules as a pure clock: no SUMO, tested second by second. Notebook 01.

* :class:`Timing` holds the rules, in whole seconds, checked once when it is made: every decision
  lasts ``delta_t``; a change of green shows ``yellow_s`` of yellow first, inside the step; a change
  asked for before the green has run ``min_green_s`` is refused; no green lasts more than
  ``max_green_s`` (the signal then moves on to the next green by itself); an episode is
  ``episode_s``.
* :class:`SignalClock` applies them to one signal with any number of green phases (and the
  program's own yellow states, where it has them): ``request(g)``
  at each decision, then ``second()`` once per simulated second returns the state to show. A
  simulation with several signals has one clock per signal. ``follow(state)`` instead tracks a
  signal that SUMO's own program drives (greens, yellows and switches, for the metrics).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass


def yellow_between(green: str, target: str) -> str:
    """The yellow state between two green states: the links that lose their green show yellow."""
    return "".join("y" if a in "Gg" and b not in "Gg" else a for a, b in zip(green, target))


@dataclass(frozen=True)
class Timing:
    """The timing rules of a signal, in whole seconds; a ValueError names an impossible one."""

    delta_t: int = 5
    yellow_s: int = 2
    min_green_s: int = 5
    max_green_s: int = 50
    episode_s: int = 1000

    def __post_init__(self):
        for name, value in asdict(self).items():
            if isinstance(value, bool) or not float(value).is_integer():
                raise ValueError(f"{name}={value!r}: timings are whole seconds (SUMO steps 1 s at a time).")
            object.__setattr__(self, name, int(value))
        if self.delta_t <= 0 or self.episode_s <= 0:
            raise ValueError(f"delta_t={self.delta_t} and episode_s={self.episode_s} must both be positive.")
        if not 0 <= self.yellow_s <= self.delta_t:
            raise ValueError(f"yellow_s={self.yellow_s} must be between 0 and delta_t={self.delta_t}: "
                             "the yellow is inserted inside one decision step.")
        if self.min_green_s < 0 or self.max_green_s <= 0:
            raise ValueError(f"min_green_s={self.min_green_s} must be >= 0 and max_green_s={self.max_green_s} > 0.")
        if self.min_green_s > self.max_green_s:
            raise ValueError(f"min_green_s={self.min_green_s} is above max_green_s={self.max_green_s}; "
                             "lower the minimum or raise the maximum.")
        if self.yellow_s == self.delta_t and self.min_green_s == 0:
            raise ValueError(f"yellow_s={self.yellow_s} fills the whole step, so min_green_s=0 would let a green "
                             "end before it is ever shown; set min_green_s >= 1 or a shorter yellow.")
        if self.episode_s % self.delta_t:
            raise ValueError(f"episode_s={self.episode_s} is not a multiple of delta_t={self.delta_t}.")

    @property
    def steps(self) -> int:
        """Decision steps in an episode."""
        return self.episode_s // self.delta_t


class SignalClock:
    """One signal's greens and yellows, second by second, under a :class:`Timing`."""

    def __init__(self, greens: Sequence[str], timing: Timing = Timing(),
                 yellows: Mapping[tuple[int, int], str] | None = None):
        if len(greens) < 2:
            raise ValueError(f"a signal needs at least two green phases, got {len(greens)}.")
        self.greens, self.timing = tuple(greens), timing
        self.yellows = dict(yellows or {})  # (green, next green) -> the program's own yellow, where it has one
        self._shown_yellows: dict[tuple[int, int], str] = {}  # the yellow each pair shows (own or worked out)
        self.reset()

    def reset(self, green: int = 0) -> None:
        """Start (again) with `green` just switched on."""
        self.green = self.target = int(green)  # the green shown (or ending), and the one coming next
        self.green_time = 0  # seconds the current green has been shown
        self.yellow_left = 0  # seconds of yellow still to show
        self.switches = 0  # changes of green so far

    _COUNTERS = ("green", "target", "green_time", "yellow_left", "switches")

    def counters(self) -> tuple[int, ...]:
        """What changes second by second (the rest is fixed, or a cache): all a worker's clock sends back."""
        return tuple(getattr(self, name) for name in self._COUNTERS)

    def set_counters(self, counters: tuple[int, ...]) -> None:
        """Take `counters` from :meth:`counters` of this signal's clock in the worker."""
        for name, value in zip(self._COUNTERS, counters):
            setattr(self, name, value)

    # ------------------------------------------------------------------ what a Snapshot reports
    @property
    def next_green(self) -> int:
        """The green being shown, or during a yellow the one coming next."""
        return self.target if self.yellow_left else self.green

    @property
    def green_time_s(self) -> int:
        """Seconds the current green has lasted (0 during a yellow)."""
        return 0 if self.yellow_left else self.green_time

    @property
    def min_green_ok(self) -> bool:
        """True once the current green has run its minimum: a change asked for now goes ahead."""
        return self.yellow_left == 0 and self.green_time >= self.timing.min_green_s

    @property
    def state(self) -> str:
        """The signal state shown now: a green, or the yellow that ends it."""
        if self.yellow_left:
            pair = (self.green, self.target)
            if pair not in self._shown_yellows:  # worked out once per pair of greens
                own = self.yellows.get(pair)
                self._shown_yellows[pair] = own or yellow_between(self.greens[pair[0]], self.greens[pair[1]])
            return self._shown_yellows[pair]
        return self.greens[self.green]

    # ------------------------------------------------------------------ the rules
    def request(self, green: int) -> bool:
        """The green wanted for the next decision step; True if the change is refused (min green).

        During a yellow the change under way goes on and the request is ignored.
        """
        if green == self.green or self.yellow_left:
            return False
        if self.green_time < self.timing.min_green_s:
            return True
        self._change_to(green)
        return False

    def second(self) -> str:
        """The state to show during the coming second; the clock is then at that second's end."""
        if self.yellow_left == 0 and self.green_time >= self.timing.max_green_s:
            self._change_to((self.green + 1) % len(self.greens))  # max green reached: move on
        shown = self.state
        if self.yellow_left:
            self.yellow_left -= 1
            if self.yellow_left == 0:
                self._end_yellow()
        else:
            self.green_time += 1
        return shown

    def follow(self, shown: str) -> None:
        """Track one second of a signal that SUMO's own program drove (it showed `shown`)."""
        if shown in self.greens:
            green = self.greens.index(shown)
            if green != self.green:
                self.green, self.green_time = green, 0
                self.switches += 1
            self.green_time += 1
            self.yellow_left = 0
        else:
            self.yellow_left, self.green_time = 1, 0
            self.target = (self.green + 1) % len(self.greens)

    def _change_to(self, target: int) -> None:
        self.target = int(target)
        self.yellow_left = self.timing.yellow_s
        if self.yellow_left == 0:
            self._end_yellow()

    def _end_yellow(self) -> None:
        self.green, self.green_time = self.target, 0
        self.switches += 1
