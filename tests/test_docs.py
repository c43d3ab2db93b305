"""The documentation: a short README, the teacher's guide's one duration per lesson, the benchmarks
page's figures from the shipped results, and the site (the lessons executed in fast mode and docs/)
built with its one documented command, warnings as errors (the ``site`` fixture of conftest.py;
tests/test_browser.py opens it in a real browser)."""

import json
import re
from pathlib import Path

import pandas as pd
import pytest
from conftest import SITE_COMMAND

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
GUIDE = ROOT / "notebooks" / "README.md"
DOCS = ROOT / "docs"
LESSONS = sorted((ROOT / "notebooks").glob("*.ipynb"))
# measurement history: a figure set beside an earlier one
HISTORY = re.compile(r"\bbefore (it|that)[;,)]|\bbefore the (engine|cut|change|redesign|package|speed)"
                     r"|\bearlier (runs?|versions?|the same)|\bonce before\b|\bmeasured twice\b"
                     r"|\bin the last (two|three|four) runs\b|\bused to\b")


def minutes_column(text: str) -> dict[str, str]:
    """Lesson number -> the last cell of its row, in the table whose rows link the lessons."""
    rows = re.findall(r"^\| \[(\d\d) · [^]]+\]\([^)]*\d\d_\w+\.ipynb\) \|.*\| ([^|]+) \|$", text, re.MULTILINE)
    return {number: cell.strip() for number, cell in rows}


def test_the_readme_is_short():
    assert len(README.read_text().splitlines()) <= 130


def test_the_guide_gives_one_duration_per_lesson_in_one_place():
    guide = GUIDE.read_text()
    minutes = minutes_column(guide)
    assert list(minutes) == [p.name[:2] for p in LESSONS]
    assert all(re.fullmatch(r"\d+\.\d", m) for m in minutes.values()), minutes  # one number each
    per_lesson = guide.split("## Per lesson", 1)[1]
    assert not re.findall(r"\d+(?:\.\d+)?(?:-\d+(?:\.\d+)?)? min(?:utes)?\b", per_lesson), \
        "durations belong in the guide's table only"
    assert guide.count("python benchmarks/time_lessons.py") == 1


def test_the_readme_quotes_the_guide_s_durations():
    assert minutes_column(README.read_text()) == minutes_column(GUIDE.read_text())


@pytest.mark.parametrize("path", [README, GUIDE, *sorted(DOCS.glob("*.md"))], ids=lambda p: str(p.relative_to(ROOT)))
def test_no_measurement_history(path):
    assert not HISTORY.findall(path.read_text()), f"{path.name}: current figures only (benchmarks: docs/benchmarks.md)"


def test_the_benchmarks_page_quotes_the_shipped_paper_run():
    page = (DOCS / "benchmarks.md").read_text()
    run = json.loads((ROOT / "results" / "paper" / "run.json").read_text())
    speeds = pd.read_csv(ROOT / "results" / "paper" / "tasks.csv")["train_steps_per_s"].dropna()  # the agents
    assert f"took {run['wall_s'] / 60:.1f} minutes for {len(speeds)} agents" in page
    assert f"{speeds.min():.1f}-{speeds.max():.1f} steps/s, median {speeds.median():.1f}" in page


def test_one_documented_site_command():
    """The README and the install page give the same one command, which the site test runs."""
    commands = {m for path in (README, DOCS / "install.md") for m in SITE_COMMAND.findall(path.read_text())}
    assert len(commands) == 1, commands


@pytest.mark.slow
def test_the_site_has_the_lessons_executed_and_the_api(site):
    for lesson in LESSONS:
        page = (site / "lessons" / f"{lesson.stem}.html").read_text()
        assert "cell_output" in page, f"{lesson.name}: no outputs in the site"
    lesson00 = (site / "lessons" / "00_welcome.html").read_text()
    assert "<img" in lesson00
    api = (site / "api" / "tsc_kit.html").read_text()
    import tsc_kit

    missing = [name for name in tsc_kit.__all__ if f'id="tsc_kit.{name}"' not in api]
    assert not missing, f"not in the API page: {missing}"
