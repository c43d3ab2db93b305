"""The signal clock's timing rules, second by second, without SUMO (tsc_kit.timing).

The signal states are made-up strings, one letter per link: "G"/"g" green, "y" yellow, "r" red.
The helpers drive a clock the way TrafficSignalEnv does: ``request(action)`` once per decision,
then ``second()`` ``delta_t`` times, keeping the state shown each second.
"""

import itertools

import numpy as np
import pytest

from tsc_kit.timing import SignalClock, Timing, yellow_between

TWO = ("GGrr", "rrGG")
THREE = ("GrrGrr", "rGrrGr", "rrGrrG")
FOUR = ("GGrrrrrr", "rrGGrrrr", "rrrrGGrr", "rrrrrrGG")


# ---------------------------------------------------------------------------------------- helpers
def step(clock, action):
    """One decision step as the env runs it: (refused, [the state shown in each second])."""
    refused = clock.request(action)
    return refused, [clock.second() for _ in range(clock.timing.delta_t)]


def run(clock, actions):
    """The state shown each second over several decision steps."""
    return [state for action in actions for state in step(clock, action)[1]]


def hold(clock, steps):
    """Ask for the green shown (never for a change) `steps` times: only max green changes it."""
    return [state for _ in range(steps) for state in step(clock, clock.next_green)[1]]


def runs(states):
    """(state, seconds) for each run of equal consecutive states."""
    return [(state, len(list(group))) for state, group in itertools.groupby(states)]


def Y(greens, a, b):
    """The yellow between green a and green b."""
    return yellow_between(greens[a], greens[b])


# ---------------------------------------------------------------------------------------- Timing
def test_timing_defaults():
    t = Timing()
    assert (t.delta_t, t.yellow_s, t.min_green_s, t.max_green_s, t.episode_s) == (5, 2, 5, 50, 1000)
    assert t.steps == 200
    assert Timing(delta_t=10, episode_s=300).steps == 30


def test_whole_float_seconds_are_stored_as_ints():
    t = Timing(delta_t=5.0, yellow_s=2.0, episode_s=100.0)
    assert t.delta_t == 5 and type(t.delta_t) is int
    assert type(t.yellow_s) is int and type(t.episode_s) is int
    assert t.steps == 20 and type(t.steps) is int
    assert Timing(delta_t=np.int64(5)).delta_t == 5 and type(Timing(delta_t=np.int64(5)).delta_t) is int


def test_timing_is_frozen():
    with pytest.raises(AttributeError):
        Timing().delta_t = 10


@pytest.mark.parametrize("kwargs, message", [
    ({"delta_t": 2.5}, r"delta_t=2\.5: timings are whole seconds"),
    ({"yellow_s": 1.5}, r"yellow_s=1\.5: timings are whole seconds"),
    ({"min_green_s": True}, r"min_green_s=True: timings are whole seconds"),
    ({"episode_s": False}, r"episode_s=False: timings are whole seconds"),
    ({"delta_t": 0}, r"delta_t=0 and episode_s=1000 must both be positive"),
    ({"delta_t": -5}, r"delta_t=-5 and episode_s=1000 must both be positive"),
    ({"episode_s": 0}, r"delta_t=5 and episode_s=0 must both be positive"),
    ({"yellow_s": 6}, r"yellow_s=6 must be between 0 and delta_t=5"),
    ({"yellow_s": -1}, r"yellow_s=-1 must be between 0 and delta_t=5"),
    ({"min_green_s": -1}, r"min_green_s=-1 must be >= 0 and max_green_s=50 > 0"),
    ({"max_green_s": 0, "min_green_s": 0}, r"min_green_s=0 must be >= 0 and max_green_s=0 > 0"),
    ({"min_green_s": 60}, r"min_green_s=60 is above max_green_s=50"),
    ({"min_green_s": 20, "max_green_s": 10}, r"min_green_s=20 is above max_green_s=10"),
    ({"episode_s": 1001}, r"episode_s=1001 is not a multiple of delta_t=5"),
    ({"delta_t": 7, "episode_s": 100}, r"episode_s=100 is not a multiple of delta_t=7"),
])
def test_impossible_timings_are_a_value_error_naming_the_rule(kwargs, message):
    with pytest.raises(ValueError, match=message):
        Timing(**kwargs)


@pytest.mark.parametrize("kwargs", [
    {"yellow_s": 0}, {"yellow_s": 5}, {"min_green_s": 0}, {"min_green_s": 50},
    {"delta_t": 1, "yellow_s": 1, "episode_s": 7},
])
def test_limit_timings_are_allowed(kwargs):
    Timing(**kwargs)


# ---------------------------------------------------------------------------------------- yellow
def test_yellow_between_turns_only_the_links_that_lose_green_yellow():
    assert yellow_between("GGrr", "rrGG") == "yyrr"
    assert yellow_between("rrGG", "GGrr") == "rryy"
    assert yellow_between("GgrG", "rrGG") == "yyrG"  # 'g' (permissive green) loses green too; G->G stays
    assert yellow_between("GrrGrr", "rGrrGr") == "yrryrr"
    assert yellow_between("GGrr", "GGrr") == "GGrr"  # no change, nothing to turn yellow


# ---------------------------------------------------------------------------------------- clock
def test_signal_clock_needs_at_least_two_greens():
    with pytest.raises(ValueError, match="at least two green phases, got 1"):
        SignalClock(["GGrr"])
    with pytest.raises(ValueError, match="at least two green phases, got 0"):
        SignalClock([])


def test_a_new_clock_shows_green_0_just_switched_on():
    clock = SignalClock(TWO)
    assert clock.greens == TWO and clock.timing == Timing()
    assert clock.state == "GGrr"
    assert (clock.green, clock.next_green, clock.green_time_s, clock.switches) == (0, 0, 0, 0)
    assert not clock.min_green_ok


def test_green_time_counts_the_seconds_shown():
    clock = SignalClock(TWO)
    for t in range(1, 8):
        assert clock.second() == "GGrr"
        assert clock.green_time_s == t
        assert clock.min_green_ok == (t >= 5)


def test_change_before_min_green_is_refused_and_the_green_goes_on():
    clock = SignalClock(TWO, Timing(delta_t=2, yellow_s=1, min_green_s=5))
    for _ in range(3):  # green 0 has run 0, 2, 4 s: all below 5 s
        refused, shown = step(clock, 1)
        assert refused and shown == ["GGrr", "GGrr"]
        assert clock.green == clock.next_green == 0 and clock.switches == 0
    refused, shown = step(clock, 1)  # 6 s: the change goes ahead
    assert not refused and shown == ["yyrr", "rrGG"]
    assert clock.switches == 1


def test_change_after_min_green_shows_exactly_yellow_s_then_the_new_green():
    clock = SignalClock(TWO)  # delta_t 5, yellow 2, min green 5
    assert step(clock, 1) == (True, ["GGrr"] * 5)  # t=0: refused
    assert clock.min_green_ok and clock.green_time_s == 5

    assert clock.request(1) is False  # t=5: green 0 has run 5 s, the change goes ahead
    assert clock.state == "yyrr"
    for _ in range(2):  # two seconds of yellow: the target is announced, the green time is 0
        assert (clock.next_green, clock.green_time_s, clock.min_green_ok) == (1, 0, False)
        assert clock.switches == 0
        assert clock.second() == "yyrr"
    assert clock.switches == 1 and clock.green == clock.next_green == 1
    assert [clock.second() for _ in range(3)] == ["rrGG"] * 3
    assert clock.green_time_s == 3  # as in test_env: 3 s of the new green at the end of the step
    assert not clock.min_green_ok

    assert step(clock, 0) == (True, ["rrGG"] * 5)  # green 1 has run 3 s: refused
    assert step(clock, 0) == (False, ["rryy"] * 2 + ["GGrr"] * 3)  # 8 s: goes ahead
    assert clock.switches == 2


def test_change_sequence_second_by_second():
    clock = SignalClock(THREE, Timing(delta_t=4, yellow_s=3, min_green_s=4, max_green_s=40, episode_s=40))
    g, y = THREE, lambda a, b: Y(THREE, a, b)
    shown = run(clock, [2, 2, 1, 1, 0])
    assert shown == ([g[0]] * 4  # refused: 0 s < 4 s
                     + [y(0, 2)] * 3 + [g[2]]  # 4 s: change to green 2 (not cyclic: any green can be asked)
                     + [g[2]] * 4  # 1 s of green 2 < 4 s: the request for green 1 is refused
                     + [y(2, 1)] * 3 + [g[1]]  # 5 s: change to green 1
                     + [g[1]] * 4)  # 1 s < 4 s: refused
    assert clock.switches == 2


def test_asking_for_the_green_shown_is_never_refused():
    clock = SignalClock(TWO, Timing(min_green_s=20))
    for _ in range(3):  # green 0 has run 0, 5, 10 s, far below min green
        refused, shown = step(clock, 0)
        assert not refused and shown == ["GGrr"] * 5
    assert clock.switches == 0


def test_requests_during_a_yellow_are_ignored_not_refused():
    # max green 9 s: green 0 shows seconds 0-8; its yellow (seconds 9, 10) straddles the decision at t=10
    clock = SignalClock(THREE, Timing(delta_t=5, yellow_s=2, min_green_s=5, max_green_s=9))
    hold(clock, 2)
    assert clock.state == Y(THREE, 0, 1)
    assert (clock.next_green, clock.green_time_s, clock.min_green_ok) == (1, 0, False)
    refused, shown = step(clock, 2)  # ask for green 2 during the yellow to green 1
    assert refused is False
    assert shown == [Y(THREE, 0, 1)] + [THREE[1]] * 4  # the change under way goes on
    assert clock.green == 1 and clock.switches == 1
    for action in range(3):  # and any request during the yellow: not refused, no effect
        clock.reset()
        hold(clock, 2)
        assert clock.request(action) is False
        assert clock.state == Y(THREE, 0, 1) and clock.next_green == 1


# ---------------------------------------------------------------------------------------- max green
def test_max_green_ends_a_green_by_itself():
    clock = SignalClock(TWO)  # max green 50 s
    shown = run(clock, [0] * 12)  # the agent insists on green 0 for 60 s
    assert shown == ["GGrr"] * 50 + ["yyrr"] * 2 + ["rrGG"] * 8
    assert clock.switches == 1 and clock.green == 1 and clock.green_time_s == 8


@pytest.mark.parametrize("greens", [TWO, THREE, FOUR], ids=["2 greens", "3 greens", "4 greens"])
def test_max_green_moves_on_in_cyclic_order(greens):
    n = len(greens)
    clock = SignalClock(greens, Timing(delta_t=5, yellow_s=2, min_green_s=5, max_green_s=8, episode_s=200))
    shown = hold(clock, 41)  # 205 s: 20 cycles of 8 s green + 2 s yellow, then 5 s of green
    greens_shown = [greens.index(s) for s, _ in runs(shown) if s in greens]
    assert greens_shown == [k % n for k in range(len(greens_shown))]  # 0 -> 1 -> ... -> n-1 -> 0
    assert len(greens_shown) > 2 * n
    for k, (state, seconds) in enumerate(runs(shown)[:-1]):
        g = greens_shown[k // 2]
        if k % 2 == 0:
            assert (state, seconds) == (greens[g], 8)
        else:
            assert (state, seconds) == (Y(greens, g, (g + 1) % n), 2)
    assert clock.switches == len(greens_shown) - 1 == 20


def test_max_green_from_a_reset_green_wraps_round():
    clock = SignalClock(THREE, Timing(delta_t=5, yellow_s=0, min_green_s=0, max_green_s=5))
    clock.reset(green=2)
    assert hold(clock, 4) == [THREE[2]] * 5 + [THREE[0]] * 5 + [THREE[1]] * 5 + [THREE[2]] * 5


def test_a_max_green_yellow_carries_over_into_the_next_step():
    # delta_t 5, max green 7: 7 s of green and 2 s of yellow, a 9 s cycle that drifts against the 5 s steps
    timing = Timing(delta_t=5, yellow_s=2, min_green_s=5, max_green_s=7, episode_s=100)
    clock = SignalClock(TWO, timing)
    shown = hold(clock, 20)
    expected = []
    for k in range(12):
        expected += [TWO[k % 2]] * 7 + [Y(TWO, k % 2, (k + 1) % 2)] * 2
    assert shown == expected[:100]
    # green 1 shows seconds 27-33, its yellow 34-35: the last second of step 6 and the first of step 7
    assert shown[27:34] == ["rrGG"] * 7 and shown[34:36] == ["rryy"] * 2 and shown[36] == "GGrr"
    assert runs(shown)[-1] == ("rrGG", 1)  # second 99 starts the 12th green

    clock.reset()
    hold(clock, 7)  # the decision at t=35, in the middle of that yellow
    assert clock.state == "rryy"
    assert (clock.next_green, clock.green_time_s, clock.min_green_ok) == (0, 0, False)
    assert step(clock, 1) == (False, ["rryy"] + ["GGrr"] * 4)  # ignored: the yellow ends, then green 0
    assert clock.switches == 4 and clock.green_time_s == 4


def test_max_green_changes_within_a_long_step():
    # delta_t 10 with max green 3: several changes inside one decision step
    clock = SignalClock(TWO, Timing(delta_t=10, yellow_s=2, min_green_s=1, max_green_s=3, episode_s=100))
    assert hold(clock, 2) == (["GGrr"] * 3 + ["yyrr"] * 2 + ["rrGG"] * 3 + ["rryy"] * 2) * 2
    assert clock.switches == 4


# ---------------------------------------------------------------------------------------- no yellow
def test_zero_yellow_changes_at_once():
    clock = SignalClock(TWO, Timing(yellow_s=0))
    assert step(clock, 1) == (True, ["GGrr"] * 5)
    assert clock.request(1) is False
    assert clock.green == clock.next_green == 1 and clock.switches == 1 and clock.state == "rrGG"
    assert [clock.second() for _ in range(5)] == ["rrGG"] * 5
    assert clock.green_time_s == 5 and clock.min_green_ok


def test_zero_yellow_max_green():
    clock = SignalClock(THREE, Timing(delta_t=5, yellow_s=0, min_green_s=5, max_green_s=7, episode_s=100))
    shown = hold(clock, 6)
    assert runs(shown) == [(THREE[0], 7), (THREE[1], 7), (THREE[2], 7), (THREE[0], 7), (THREE[1], 2)]
    assert not any("y" in s for s in shown)
    assert clock.switches == 4


# ---------------------------------------------------------------------------------------- random agent
TIMINGS = [
    Timing(),
    Timing(delta_t=10, yellow_s=3, min_green_s=10, max_green_s=30, episode_s=300),
    Timing(delta_t=5, yellow_s=2, min_green_s=5, max_green_s=7, episode_s=500),
    Timing(delta_t=10, yellow_s=2, min_green_s=1, max_green_s=3, episode_s=300),
    Timing(delta_t=1, yellow_s=1, min_green_s=3, max_green_s=12, episode_s=600),
    Timing(delta_t=3, yellow_s=3, min_green_s=4, max_green_s=20, episode_s=600),
    Timing(delta_t=5, yellow_s=0, min_green_s=0, max_green_s=15, episode_s=500),
    Timing(delta_t=5, yellow_s=0, min_green_s=10, max_green_s=10, episode_s=500),
]


def timing_id(t):
    return f"dt{t.delta_t}-y{t.yellow_s}-min{t.min_green_s}-max{t.max_green_s}"


@pytest.mark.parametrize("timing", TIMINGS, ids=timing_id)
@pytest.mark.parametrize("greens", [TWO, THREE, FOUR], ids=["2 greens", "3 greens", "4 greens"])
@pytest.mark.parametrize("seed", [0, 1])
def test_random_agent_over_an_episode_keeps_every_rule(timing, greens, seed):
    rng = np.random.default_rng(seed)
    clock = SignalClock(greens, timing)
    shown = []
    for _ in range(timing.steps):
        # what the agent sees (the Snapshot) before it acts
        green, in_yellow, ok = clock.next_green, clock.state not in greens, clock.min_green_ok
        action = int(rng.integers(len(greens)))
        refused, seconds = step(clock, action)
        assert refused == (action != green and not in_yellow and not ok)
        if action != green and not in_yellow and ok:  # accepted: the change starts at once
            assert seconds[0] == (Y(greens, green, action) if timing.yellow_s else greens[action])
        shown += seconds

    assert len(shown) == timing.episode_s
    r = runs(shown)
    assert sum(n for _, n in r) == timing.episode_s
    # the clock starts on green 0; only with min_green_s == 0 may the agent leave it at t=0, before it shows
    skipped_first = r[0][0] != greens[0]
    assert not skipped_first or timing.min_green_s == 0
    for k, (state, n) in enumerate(r):
        last = k == len(r) - 1  # the last run may be cut by the end of the episode
        if state in greens:
            assert n <= timing.max_green_s, "no green lasts more than max green"
            if not last:  # the first green too: the clock starts with green 0 just switched on
                assert n >= max(timing.min_green_s, 1), "a green is never cut before min green"
        else:
            assert timing.yellow_s > 0, "no yellow when yellow_s is 0"
            assert n == timing.yellow_s or (last and n < timing.yellow_s), "every yellow lasts yellow_s"
            before = r[k - 1][0] if k else greens[0]  # (k == 0: green 0 left at t=0, min green 0)
            assert before in greens, "a yellow ends a green"
            if not last:
                after = r[k + 1][0]
                assert after in greens and after != before, "a yellow separates two different greens"
                assert state == yellow_between(before, after)
    green_runs = [s for s, _ in r if s in greens]
    if timing.yellow_s:
        yellows = len(r) - len(green_runs)
        still_yellow = clock.state not in greens  # a yellow still under way has not switched yet
        assert clock.switches == yellows - still_yellow
    else:
        assert clock.switches == len(green_runs) - 1 + skipped_first
    assert clock.switches > 0


# ---------------------------------------------------------------------------------------- follow
def test_follow_tracks_a_recorded_program():
    g = THREE
    y01, y12, y20 = Y(g, 0, 1), Y(g, 1, 2), Y(g, 2, 0)
    recorded = [g[0]] * 3 + [y01] * 2 + [g[1]] * 4 + [y12] * 3 + [g[2]] * 2 + [y20] + [g[0]] * 2 + [g[1]] * 2
    clock = SignalClock(g, Timing(min_green_s=3))
    seen = []
    for state in recorded:
        clock.follow(state)
        seen.append((clock.green, clock.next_green, clock.green_time_s, clock.min_green_ok, clock.switches))
    assert seen == [
        (0, 0, 1, False, 0), (0, 0, 2, False, 0), (0, 0, 3, True, 0),
        (0, 1, 0, False, 0), (0, 1, 0, False, 0),  # yellow: the next green is announced
        (1, 1, 1, False, 1), (1, 1, 2, False, 1), (1, 1, 3, True, 1), (1, 1, 4, True, 1),
        (1, 2, 0, False, 1), (1, 2, 0, False, 1), (1, 2, 0, False, 1),
        (2, 2, 1, False, 2), (2, 2, 2, False, 2),
        (2, 0, 0, False, 2),
        (0, 0, 1, False, 3), (0, 0, 2, False, 3),
        (1, 1, 1, False, 4), (1, 1, 2, False, 4),  # a change without yellow counts once too
    ]
    assert clock.switches == 4 == len([s for s, _ in runs(recorded) if s in g]) - 1


def test_follow_agrees_with_the_clock_it_replays():
    timing = Timing(delta_t=5, yellow_s=2, min_green_s=5, max_green_s=12, episode_s=400)
    rng = np.random.default_rng(3)
    driver, follower = SignalClock(FOUR, timing), SignalClock(FOUR, timing)
    for _ in range(timing.steps):
        driver.request(int(rng.integers(4)))
        for _ in range(timing.delta_t):
            shown = driver.second()
            follower.follow(shown)
            if shown in FOUR:
                assert (follower.green, follower.green_time_s, follower.switches) == \
                    (driver.green, driver.green_time_s, driver.switches)
            else:
                assert follower.green_time_s == 0 and not follower.min_green_ok
    assert follower.switches == driver.switches > 10


# ---------------------------------------------------------------------------------------- several signals
def test_two_clocks_side_by_side_do_not_affect_each_other():
    a_timing = Timing(delta_t=5, yellow_s=2, min_green_s=5, max_green_s=20, episode_s=300)
    b_timing = Timing(delta_t=10, yellow_s=4, min_green_s=12, max_green_s=25, episode_s=300)

    def alone(greens, timing, seed):
        rng = np.random.default_rng(seed)
        clock = SignalClock(greens, timing)
        return run(clock, [int(rng.integers(len(greens))) for _ in range(timing.steps)]), clock.switches

    # side by side, second by second, each signal deciding on its own delta_t
    a, b = SignalClock(TWO, a_timing), SignalClock(FOUR, b_timing)
    rng_a, rng_b = np.random.default_rng(7), np.random.default_rng(8)
    shown_a, shown_b = [], []
    for t in range(300):
        for clock, rng, shown in ((a, rng_a, shown_a), (b, rng_b, shown_b)):
            if t % clock.timing.delta_t == 0:
                clock.request(int(rng.integers(len(clock.greens))))
            shown.append(clock.second())
    assert (shown_a, a.switches) == alone(TWO, a_timing, 7)
    assert (shown_b, b.switches) == alone(FOUR, b_timing, 8)
    assert a.switches > 0 and b.switches > 0


# ---------------------------------------------------------------------------------------- reset
def test_reset_starts_over():
    clock = SignalClock(THREE, Timing(delta_t=5, yellow_s=2, min_green_s=5, max_green_s=9))
    first = run(clock, [1, 2, 2, 0, 1, 1, 2])
    assert clock.switches > 0
    hold(clock, 2)  # stop in the middle of something
    clock.reset()
    assert (clock.green, clock.next_green, clock.green_time_s, clock.switches) == (0, 0, 0, 0)
    assert clock.state == THREE[0] and not clock.min_green_ok
    assert run(clock, [1, 2, 2, 0, 1, 1, 2]) == first  # the same actions show the same states

    clock.reset(green=2)
    assert (clock.green, clock.next_green, clock.green_time_s, clock.switches) == (2, 2, 0, 0)
    assert clock.state == THREE[2]
    assert step(clock, 0) == (True, [THREE[2]] * 5)
    assert step(clock, 0) == (False, [Y(THREE, 2, 0)] * 2 + [THREE[0]] * 3)
    assert clock.switches == 1


# ---------------------------------------------------------------------------------------- suspected bug
def test_a_yellow_that_fills_the_step_needs_a_minimum_green():
    # With yellow_s == delta_t a change fills its whole step; at the next decision the new green has run 0 s,
    # so min_green_s = 0 would let it end before it was ever shown (yellow after yellow). Timing refuses that.
    with pytest.raises(ValueError, match="min_green_s >= 1"):
        Timing(delta_t=2, yellow_s=2, min_green_s=0, max_green_s=10, episode_s=10)
    clock = SignalClock(TWO, Timing(delta_t=2, yellow_s=2, min_green_s=1, max_green_s=10, episode_s=10))
    states = [s for s, _ in runs(run(clock, [1, 0, 1, 0, 1]))]
    assert all(a in TWO or b in TWO for a, b in zip(states, states[1:])), "two yellows in a row"
    assert set(TWO) <= set(states)
