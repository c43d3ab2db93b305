"""The engine's episodes are bit-identical to the recorded baseline (tests/engine_baseline.py)."""

import json

import engine_baseline as baseline
import pytest

STORED = json.loads(baseline.BASELINE.read_text())
FAST = ("max-pressure/heterogeneous", "flicker/timing", "max-pressure/sensing", "flicker/grid2x2")


def test_every_case_is_recorded():
    assert set(STORED) == set(baseline.CASES)


@pytest.mark.parametrize("name", FAST)
def test_engine_matches_its_baseline(name):
    assert baseline.record([name])[name] == STORED[name]


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(set(baseline.CASES) - set(FAST)))
def test_engine_matches_its_baseline_everywhere(name):
    assert baseline.record([name])[name] == STORED[name]


def test_a_changed_episode_is_caught():
    """The fingerprint sees a one-second change of the episode (a check that can fail)."""
    policy, traffic, options = baseline.CASES["max-pressure/heterogeneous"]
    assert baseline.fingerprint(policy, traffic, {**options, "yellow_s": 3}) != STORED["max-pressure/heterogeneous"]
