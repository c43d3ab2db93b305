"""The benchmarks still run and print their figures side by side (short runs; the figures are not checked:
speed is measured in the benchmarks, never asserted in tests)."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

BENCH = Path(__file__).parent.parent / "benchmarks"


def run(*args: str) -> str:
    done = subprocess.run([sys.executable, *args], cwd=BENCH, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout


@pytest.mark.slow
def test_bench_network_prints_the_kit_beside_plain_stepping_and_the_peer():
    out = run("bench_network.py", "--repeats", "1", "--rows", "intersection", "grid4x4-5s")
    rows = [line for line in out.splitlines() if re.search(r"\d+\.\d+s\s+\d+\.\d+s \(\d+\.\d+x\)", line)]
    assert len(rows) == 2 and "RESCO grid4x4 (16 signals, 5 s decisions)" in rows[1], out
    assert all(len(re.findall(r"\(\d+\.\d+x\)", row)) == 3 for row in rows), "the floor, the kit and the peer"
    assert all("nan" not in row for row in rows), "sumo-rl (the peer) did not run"


@pytest.mark.slow
def test_profile_engine_splits_an_episode():
    out = run("profile_engine.py", "--scenario", "arterial3", "--episode-s", "200")
    shares = [float(s) for s in re.findall(r"(\d+\.\d) %", out)]
    assert "SUMO step" in out and len(shares) == 7 and sum(shares) == pytest.approx(100, abs=0.5), out
    assert shares[0] > 5, "SUMO's step is missing: the profile saw another process's work (isolated=False?)"


@pytest.mark.slow
def test_check_repeat_counts_the_outcomes():
    out = run("check_repeat.py", "--map", "cologne1", "--starts", "3")
    assert "counts" in out and "cologne1" in out and "every start equal" in out, out


@pytest.mark.slow
def test_bench_isolation_prints_both_ways_and_the_peer():
    out = run("bench_isolation.py", "--repeats", "1", "--rows", "intersection")
    assert "isolated / in this process" in out and "per decision" in out and "nan" not in out, out


@pytest.mark.slow
def test_bench_env_prints_the_floor_of_exact_metrics_beside_the_env():
    out = run("bench_env.py", "--repeats", "1")
    floors = [float(x) for x in re.findall(r"the floor: (\d+\.\d+)x", out)]
    ratios = [float(x) for x in re.findall(r"env / plain static program\(s\)\s+: (\d+\.\d+)x", out)]
    assert len(floors) == 2 and len(ratios) == 2 and all(f > 0 for f in floors), out


@pytest.mark.slow
def test_bench_training_prints_the_kit_beside_sb3_on_sumo_rl():
    out = run("bench_training.py", "--steps", "60", "--repeats", "1", "--peer-only")
    rates = [float(x) for x in re.findall(r":\s+(\d+) steps/s", out)]
    assert len(rates) == 2 and all(r > 0 for r in rates) and "x the peer's rate" in out, out


@pytest.mark.slow
def test_profile_training_splits_an_idqn_training_hour():
    out = run("profile_training.py", "--maps", "cologne3", "--hours", "0.02")
    shares = [float(s) for s in re.findall(r"\(\s*(\d+\.\d)%\)", out)]
    assert "one training hour" in out and "train()" in out and "evaluation" in out, out
    assert len(shares) == 5 and sum(shares) == pytest.approx(100, abs=0.5), out
