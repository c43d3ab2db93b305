"""The documentation: a short README, the teacher's guide's one duration per lesson, the benchmarks
page's figures from the shipped results, and the site (the lessons executed in fast mode and docs/)
built with its one documented command, warnings as errors, then opened in a real browser.

The browser part needs Debian's chromium and playwright, as tests/test_browser.py does (skipped
without them, failing in CI)."""

import functools
import http.server
import json
import re
import shlex
import subprocess
import sys
import threading
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"
GUIDE = ROOT / "notebooks" / "README.md"
DOCS = ROOT / "docs"
LESSONS = sorted((ROOT / "notebooks").glob("*.ipynb"))
SITE_COMMAND = re.compile(r"^python -m sphinx .* docs build/site$", re.MULTILINE)
# measurement history: a figure set beside what it was before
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
    assert f"{speeds.min():.0f}-{speeds.max():.0f} steps/s, median {speeds.median():.0f}" in page


def test_one_documented_site_command():
    """The README and the install page give the same one command, which the site test runs."""
    commands = {m for path in (README, DOCS / "install.md") for m in SITE_COMMAND.findall(path.read_text())}
    assert len(commands) == 1, commands


@pytest.fixture(scope="session")
def site(tmp_path_factory) -> Path:
    """The site, built with the documented command into a temporary folder (warnings are errors)."""
    command = SITE_COMMAND.search((DOCS / "install.md").read_text()).group(0)
    out = tmp_path_factory.mktemp("site")
    committed = {path: path.read_bytes() for path in (ROOT / "notebooks").rglob("*.ipynb")}
    argv = [sys.executable if a == "python" else a for a in shlex.split(command)]
    argv[-1] = str(out)
    done = subprocess.run(argv, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, f"the site's build failed:\n{done.stderr[-6000:]}"
    changed = [p.name for p, data in committed.items() if p.read_bytes() != data]
    assert not changed, f"the build wrote into the committed notebooks: {changed}"
    return out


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


@pytest.mark.slow
def test_the_site_in_a_browser(site):
    """A lesson page with its figures, and the API page, in headless Chromium: no console errors,
    nothing fetched from outside the site."""
    from test_browser import chromium, unavailable

    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        unavailable("playwright is not installed")
    handler = functools.partial(http.server.SimpleHTTPRequestHandler, directory=str(site))
    handler.log_message = lambda *args: None
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{server.server_port}"
    errors, outside = [], []
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=chromium(), headless=True)
            page = browser.new_page()
            page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.on("request", lambda r: None if r.url.startswith((base, "data:")) else outside.append(r.url))
            page.goto(f"{base}/lessons/00_welcome.html", wait_until="load")
            figures = page.eval_on_selector_all(
                ".cell_output img", "imgs => imgs.map(i => i.complete && i.naturalWidth > 0)")
            assert figures and all(figures), f"lesson 00's figures: {figures}"
            page.goto(f"{base}/lessons/01_mdp_design.html", wait_until="load")
            assert page.locator(".widget-note").count() > 0, "lesson 01's widgets: no note that they need a kernel"
            page.goto(f"{base}/api/tsc_kit.html", wait_until="load")
            assert page.locator('[id="tsc_kit.make_env"]').count() == 1
            assert page.locator('[id="tsc_kit.train_dqn"]').count() == 1
            page.goto(f"{base}/api/index.html", wait_until="load")
            assert page.locator("table a").count() >= 40
            browser.close()
    finally:
        server.shutdown()
    assert not errors, f"browser console: {errors}"
    assert not outside, f"fetched from outside the site: {outside}"
