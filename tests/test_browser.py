"""The lessons' widgets the way students use them: in JupyterLab, in a real browser (headless Chromium).

For every lesson with widgets, a copy of it is opened in a JupyterLab started for this test and run
with Run All; then every control of every widget (toggle buttons, sliders, checkboxes, buttons) is
used, top to bottom, and the animation players are played; then the widgets once more, after later
cells (that start other simulations) ran out of order. Every control must react at the first try,
without a traceback; widgets must render as widgets; no label may be cut; nothing may be fetched from
the network and the browser console must stay free of errors. Screenshots: artifacts/browser/.

The built site (the ``site`` fixture of conftest.py: the lessons executed and docs/, built with the one
documented command) is opened too: a lesson page with its figures, the widgets' note, the API pages.

Needs Debian's chromium (``apt-get install chromium``; Playwright drives it and downloads no browser)
and playwright (environment.txt). Without them the test is skipped, but in CI (``CI`` set) it fails.
"""

import functools
import http.server
import json
import os
import re
import secrets
import shutil
import socket
import subprocess
import sys
import threading
import time
import urllib.request
from pathlib import Path

import nbformat
import pytest

pytestmark = pytest.mark.slow
ROOT = Path(__file__).resolve().parent.parent
SHOTS = ROOT / "artifacts" / "browser"
LESSONS = [p for p in sorted((ROOT / "notebooks").glob("*.ipynb"))
           if any("widgets." in c.source for c in nbformat.read(p, as_version=4).cells if c.cell_type == "code")]
# a cell that starts (or steps) a simulation: what a later cell does to an earlier widget
STARTS_A_SIMULATION = re.compile(r"make_env|run_episode|record_episode|evaluate\(|co2_by_class|manual_step|\.reset\(")
# JupyterLab as a student's, minus what would reach the network (news), keep cells out of the page
# (windowing) or ask which kernel to start (it sometimes asks as a fresh lab opens a lesson)
LAB_SETTINGS = {"apputils-extension/notification": {"fetchNews": "false", "checkForUpdates": False},
                "notebook-extension/tracker": {"windowingMode": "none", "autoStartDefaultKernel": True}}


def unavailable(why: str):
    if os.environ.get("CI"):
        pytest.fail(f"the browser test cannot run in CI: {why}")
    pytest.skip(f"{why}; to run the browser test: apt-get install chromium (Debian's), then "
                "pip install -r environment.txt (playwright; no `playwright install` needed)")


def chromium() -> str:
    path = os.environ.get("TSC_KIT_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
    if not Path(path).is_file():
        unavailable("no chromium found (TSC_KIT_CHROMIUM, `chromium` on the PATH, /usr/bin/chromium)")
    return path


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    """A JupyterLab on a free port serving copies of the lessons, and a headless Chromium."""
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        unavailable("playwright is not installed")
    executable = chromium()
    home = tmp_path_factory.mktemp("lab")
    lessons = home / "lessons"  # copies: the committed lessons must never get outputs saved into them
    lessons.mkdir()
    for lesson in LESSONS:
        shutil.copy(lesson, lessons / lesson.name)
    for name, values in LAB_SETTINGS.items():
        settings = home / "settings" / f"@jupyterlab/{name}.jupyterlab-settings"
        settings.parent.mkdir(parents=True, exist_ok=True)
        settings.write_text(json.dumps(values))
    port, token = free_port(), secrets.token_hex(16)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
           "TSC_KIT_FAST": "1", "JUPYTERLAB_SETTINGS_DIR": str(home / "settings"),
           "JUPYTERLAB_WORKSPACES_DIR": str(home / "workspaces")}
    command = [sys.executable, "-m", "jupyterlab", "--no-browser", f"--port={port}", f"--ServerApp.token={token}",
               "--allow-root", f"--ServerApp.root_dir={lessons}"]
    log = (home / "lab.log").open("w")
    server = subprocess.Popen(command, cwd=lessons, env=env, stdout=log, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    try:
        for _ in range(120):
            try:
                urllib.request.urlopen(f"{url}/api/status?token={token}", timeout=1)
                break
            except OSError:
                assert server.poll() is None, f"JupyterLab did not start: {(home / 'lab.log').read_text()}"
                time.sleep(0.5)
        with sync_playwright() as playwright:
            try:
                browser = playwright.chromium.launch(executable_path=executable, headless=True)
            except Exception as error:
                unavailable(f"chromium at {executable} does not start: {error}")
            yield browser, url, token
            browser.close()
    finally:
        server.terminate()
        try:
            server.wait(timeout=30)
        except subprocess.TimeoutExpired:
            server.kill()
        log.close()


# ----------------------------------------------------------------------------- a lesson in the lab
IDLE = """() => {  // the kernel idle and no cell running or waiting to run
    const kernel = document.querySelector('.jp-Notebook-ExecutionIndicator');
    const prompts = [...document.querySelectorAll('.jp-CodeCell .jp-InputPrompt')];
    return kernel !== null && kernel.dataset.status === 'idle' && !prompts.some(p => p.textContent.includes('*'));
}"""
QUEUED = "() => [...document.querySelectorAll('.jp-CodeCell .jp-InputPrompt')].some(p => /[*\\d]/.test(p.textContent))"
KERNEL_READY = ".jp-StatusBar-TextItem:text-matches('^(?!No Kernel).+ \\| Idle$')"  # started and connected


class Lesson:
    """One lesson open in JupyterLab, and what the browser said meanwhile."""

    def __init__(self, browser, url: str, token: str, path: Path):
        self.name, self.cells = path.stem, nbformat.read(path, as_version=4).cells
        self.problems: list[str] = []  # console errors, page errors, requests that left the machine
        self.page = page = browser.new_page(viewport={"width": 1280, "height": 900})  # a laptop's
        page.on("console", lambda m: m.type == "error" and self.problems.append(f"console error: {m.text}"))
        page.on("pageerror", lambda e: self.problems.append(f"page error: {e}"))
        local = (url, url.replace("http", "ws"), "data:", "blob:", "about:")
        page.on("request", lambda r: r.url.startswith(local) or self.problems.append(f"fetched {r.url}"))
        page.goto(f"{url}/lab/tree/{path.name}?reset&token={token}")
        page.wait_for_selector(KERNEL_READY, timeout=120_000)
        self.wait_idle(120)
        SHOTS.mkdir(parents=True, exist_ok=True)

    def shot(self, locator, label: str) -> None:
        locator.screenshot(path=SHOTS / f"{self.name}-{label}.png")

    def wait_idle(self, timeout_s: float = 300) -> None:
        """Until the kernel has been idle, with no cell running or queued, for a whole second."""
        deadline, idle_since = time.monotonic() + timeout_s, None
        while time.monotonic() < deadline:
            idle_since = (idle_since or time.monotonic()) if self.page.evaluate(IDLE) else None
            if idle_since and time.monotonic() - idle_since > 1:
                return
            time.sleep(0.25)
        raise AssertionError(f"{self.name}: the kernel is still busy after {timeout_s} s")

    def run_all(self) -> None:
        """Run > Run All Cells, from the menu, until every cell has run."""
        self.page.click(".lm-MenuBar-itemLabel:text-is('Run')")
        self.page.click(".lm-Menu-itemLabel:text-is('Run All Cells')")
        self.page.wait_for_function(QUEUED, timeout=20_000)
        self.wait_idle()

    def cell(self, k: int):
        return self.page.locator(".jp-Notebook .jp-Cell").nth(k)

    def run_cell(self, k: int) -> None:
        """Select cell k and run it with Ctrl+Enter, as a student runs one cell out of order."""
        self.cell(k).locator(".jp-InputPrompt").click()
        self.page.keyboard.press("Control+Enter")
        time.sleep(0.5)
        self.wait_idle()
        self.assert_no_error_output(self.cell(k), f"cell {k} run out of order")

    def assert_no_error_output(self, where, when: str) -> None:
        errors = where.locator(".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr']")
        text = "\n".join(errors.all_inner_texts())
        assert "Traceback" not in text and not re.search(r"^\w+Error\b", text, re.M), f"{when}: {text[:3000]}"

    def assert_clean_console(self, when: str) -> None:
        assert not self.problems, f"{self.name}, {when}: " + "\n".join(self.problems)


# ----------------------------------------------------------------------------- the widgets
WIDGET = ".jp-OutputArea-output > .jupyter-widgets"  # the top-level view of a widget output
CONTROLS = ".widget-toggle-button, .widget-slider, .widget-checkbox, button.jupyter-button:not(.widget-toggle-button)"
SEEN = """(view, control) => {  // what a student sees of a widget, but for one control (its readout moves anyway)
    control.setAttribute('data-tested', '1');
    const copy = view.cloneNode(true);
    control.removeAttribute('data-tested');
    copy.querySelectorAll('[data-tested]').forEach(e => e.remove());
    const texts = [], walk = document.createTreeWalker(copy, NodeFilter.SHOW_TEXT);
    while (walk.nextNode()) texts.push(walk.currentNode.textContent);
    return texts.join(' | ') + [...copy.querySelectorAll('img')].map(i => i.src.length + i.src.slice(-200)).join();
}"""
CUT_TEXT = """view => [...view.querySelectorAll('*')]  // text that does not fit where it is clipped
    .filter(e => e.offsetParent !== null && e.textContent.trim() && !e.querySelector('img, .jupyter-widgets')
             && ['hidden', 'clip'].includes(getComputedStyle(e).overflowX) && e.scrollWidth > e.clientWidth + 1)
    .map(e => e.textContent.trim())"""


def time_shown(text: str) -> int | None:
    found = re.search(r"\bt = (\d+) s", text)
    return int(found.group(1)) if found else None


def use_every_control(lesson: Lesson, view, label: str) -> list[str]:
    """Use the controls of one widget top to bottom; each must change what the widget shows (its
    figure, its status or another control's text) at the first try, with no traceback, and a
    stepped time never goes back (but on reset)."""
    used = []
    for k in range(view.locator(CONTROLS).count()):
        control = view.locator(CONTROLS).nth(k)
        classes = control.get_attribute("class")
        kind = next(c for c in ("toggle-button", "slider", "checkbox", "button") if c in classes)
        if kind == "toggle-button" and "mod-active" in classes:
            continue  # choosing the option that is chosen already changes nothing
        control.scroll_into_view_if_needed()
        before, own = view.evaluate(SEEN, control.element_handle()), control.inner_text().strip()
        if kind == "slider":  # one step to the right, with the keyboard
            control.locator(".noUi-handle").focus()
            control.locator(".noUi-handle").press("ArrowRight")
        else:
            (control.locator("input") if kind == "checkbox" else control).click()
        what = f"{label}: {kind} {own!r}"
        deadline = time.monotonic() + 90
        while view.evaluate(SEEN, control.element_handle()) == before:
            assert time.monotonic() < deadline, f"{what} changed nothing"
            time.sleep(0.2)
        lesson.wait_idle(120)  # until the callback is done (clear_output(wait=True), then the figure)
        after = view.evaluate(SEEN, control.element_handle())
        lesson.assert_no_error_output(view, what)
        assert "Traceback" not in after, f"{what}: {after[:2000]}"
        if kind == "toggle-button":
            assert "mod-active" in control.get_attribute("class"), f"{what} was not chosen"
        if kind == "slider":
            assert control.locator(".widget-readout").inner_text() != own.split()[-1], f"{what} did not move"
        t_before, t_after = time_shown(before), time_shown(after)
        if t_before is not None and t_after is not None and own != "reset":
            assert t_after >= t_before, f"{what}: the time went back from {t_before} s to {t_after} s"
        used.append(what + (f" -> t = {t_after} s" if t_after is not None else ""))
        if kind == "button":
            lesson.shot(view, f"{label}-{k}")
    lesson.shot(view, label)
    lesson.assert_clean_console(label)
    return used


def use_players(lesson: Lesson) -> list[str]:
    """The animation players (render.animate_episode): every button shows a symbol, and "Next
    frame" and "Play" move the picture."""
    used = []
    for k, player in enumerate(lesson.page.locator(".jp-OutputArea-output .animation").all()):
        player.scroll_into_view_if_needed()
        symbols = {b.get_attribute("title"): b.inner_text().strip() for b in player.locator("button").all()}
        assert symbols and all(symbols.values()) and not player.locator("i.fa").count(), symbols
        for title in ("Next frame", "Play", "Pause", "First frame"):
            before = player.locator("img").get_attribute("src")
            player.locator(f"button[title='{title}']").click()
            if title != "Pause":
                lesson.page.wait_for_function("([img, src]) => img.src !== src", timeout=10_000,
                                              arg=[player.locator("img").element_handle(), before])
            used.append(f"player{k}: {title} ({symbols[title]})")
        lesson.shot(player, f"player{k}")
    lesson.assert_clean_console("players")
    return used


@pytest.mark.parametrize("path", LESSONS, ids=lambda p: p.stem)
def test_lesson_widgets_in_a_browser(lab, path):
    start = time.monotonic()
    lesson = Lesson(*lab, path)
    try:
        lesson.run_all()
        notebook = lesson.page.locator(".jp-Notebook")
        lesson.assert_no_error_output(notebook, "Run All")
        prompts = notebook.locator(".jp-CodeCell .jp-InputPrompt").all_inner_texts()
        assert all(re.fullmatch(r"\[\d+\]:", p.strip()) for p in prompts), f"not every cell ran: {prompts}"
        outputs = "\n".join(notebook.locator(".jp-OutputArea-output").all_inner_texts())
        for broken in ("Loading widget", "Error displaying widget", "children=(", "Widget Javascript not detected"):
            assert broken not in outputs, f"a widget did not render: {broken!r}"
        code = [k for k, c in enumerate(lesson.cells) if c.cell_type == "code"]
        widget_cells = [k for k in code if lesson.cell(k).locator(WIDGET).count()]
        assert widget_cells, f"{path.name} calls widgets but shows none"
        for k in widget_cells:
            view = lesson.cell(k).locator(WIDGET).first
            assert not view.evaluate(CUT_TEXT), f"cell {k}: cut labels {view.evaluate(CUT_TEXT)}"
            assert view.evaluate("v => v.scrollWidth <= v.closest('.jp-OutputArea').clientWidth + 1"), \
                f"cell {k}: the widget is wider than the notebook"
        lesson.assert_clean_console("after Run All")

        used = use_players(lesson)
        for n, k in enumerate(widget_cells):
            used += use_every_control(lesson, lesson.cell(k).locator(WIDGET).first, f"widget{n}-after-run-all")
        for n, k in enumerate(widget_cells):  # again, after later cells started other simulations
            later = [j for j in code if j > k and STARTS_A_SIMULATION.search(lesson.cells[j].source)]
            earlier = [j for j in code if j < k and STARTS_A_SIMULATION.search(lesson.cells[j].source)]
            for j in later[:3] or earlier[-1:]:
                lesson.run_cell(j)
                used.append(f"ran cell {j}")
            used += use_every_control(lesson, lesson.cell(k).locator(WIDGET).first, f"widget{n}-out-of-order")
        print(f"\n{path.name}: {time.monotonic() - start:.0f} s\n  " + "\n  ".join(used))
    except BaseException:
        lesson.page.screenshot(path=SHOTS / f"{lesson.name}-failure.png")
        raise
    finally:
        lesson.page.close()


# ----------------------------------------------------------------------------- the built site
class QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args) -> None:  # the site's requests are not the test's output
        pass


def test_the_site_in_a_browser(site, lab):
    """A lesson page with its figures, and the API page, in headless Chromium: no console errors,
    nothing fetched from outside the site. (It borrows the lab's browser: Playwright's sync API runs one
    session per process, and the lab fixture holds it for this module.)"""
    browser = lab[0]
    handler = functools.partial(QuietHandler, directory=str(site))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{server.server_port}"
    errors, outside = [], []
    page = browser.new_page()
    try:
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
    finally:
        page.close()
        server.shutdown()
    assert not errors, f"browser console: {errors}"
    assert not outside, f"fetched from outside the site: {outside}"
