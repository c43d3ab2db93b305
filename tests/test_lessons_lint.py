"""Lints over the lessons, so that the defects a class trips over cannot come back.

Static (the inner loop): no unformatted ``{...}`` left in a markdown cell; every method the kit
styles, and every method of the shipped results, has a label in :data:`tsc_kit.LABELS`.

Executed (marked ``slow``: CI runs it, the inner loop does not): every lesson once more in fast mode
(``TSC_KIT_FAST=1``) with nbclient, a first hidden cell recording in the kernel every figure made and
every figure shown, with its titles and legend entries. Then: no numpy repr (``np.float64(...)``) in
printed text; every figure a cell makes is shown (an image in its outputs); no raw column name
(``phase_switches``, ``waiting_time_s``) in a figure's titles; no raw method id in a legend where
the method has a label.
"""

import json
import os
import re
from pathlib import Path

import nbformat
import pandas as pd
import pytest

import tsc_kit
from tsc_kit.reporting import methods

ROOT = Path(__file__).resolve().parent.parent
LESSONS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
SOLUTIONS = sorted((ROOT / "notebooks" / "solutions").glob("*.ipynb"))
NUMPY_REPR = re.compile(r"np\.(float|int|uint|bool|str|complex)\w*\(|np\.(True|False)_")
COLUMN = re.compile(r"\b[a-z][a-z0-9]*_(s|g|kg|m|length|switches|rate|scale|share|trip_g|vehicle_g)\b")


# ----------------------------------------------------------------------------- static
def prose(source: str) -> str:
    """Markdown without what may hold braces: code blocks, code spans, math and HTML comments."""
    source = re.sub(r"```.*?```", "", source, flags=re.DOTALL)
    source = re.sub(r"`[^`]*`", "", source)
    source = re.sub(r"\$\$.*?\$\$|\$[^$\n]*\$", "", source, flags=re.DOTALL)
    return re.sub(r"<!--.*?-->", "", source, flags=re.DOTALL)


def unformatted(source: str) -> list[str]:
    return re.findall(r"\{[^{}\n]*\}", prose(source))


def test_the_lint_finds_a_placeholder():
    assert unformatted("trains for {6000} decisions") == ["{6000}"]
    assert unformatted("a mix `{'car': 0.5}` and $\\frac{1}{M}$") == []


@pytest.mark.parametrize("path", LESSONS + SOLUTIONS, ids=lambda p: p.name)
def test_no_unformatted_braces_in_markdown(path):
    nb = nbformat.read(path, as_version=4)
    found = {k: unformatted(c.source) for k, c in enumerate(nb.cells) if c.cell_type == "markdown"}
    found = {k: v for k, v in found.items() if v}
    assert not found, f"{path.name}: markdown cells with unformatted placeholders {found} (an f-string in prose?)"


def lesson_text(number: str) -> str:
    """Every cell of lesson `number` ("03"), as one text."""
    (path,) = [p for p in LESSONS if p.name.startswith(number + "_")]
    return "\n".join(c.source for c in nbformat.read(path, as_version=4).cells)


TERMS = ("Webster", "Table I", "normalized reward", "survivor")  # what a lesson says another one taught
CITED = re.compile(r"\b[Ll]essons? (\d\d)(?:(?:,| and) (\d\d))?")


def citations(source: str) -> list[tuple[str, str]]:
    """(term, lesson) for every sentence of markdown `source` that names a term of TERMS and cites lessons."""
    found = []
    for sentence in re.split(r"(?<=[.;])\s+|\n- ", source):
        for term in TERMS:  # "the Webster plan of lesson 03": the first citation after the term
            at = sentence.find(term)
            cited = next((m for m in CITED.finditer(sentence) if m.start() > at), None) if at >= 0 else None
            found += [(term, n) for n in (cited.groups() if cited else ()) if n]
    return found


def test_the_cross_reference_lint_finds_a_wrong_lesson():
    assert citations("every signal runs the Webster plan of lesson 03 (computed from the demand);") == \
        [("Webster", "03")]
    assert citations("Train the Table I DQN of lessons 03 and 05.") == [("Table I", "03"), ("Table I", "05")]
    assert citations("the Table I DQN of lesson 03, with the normalized reward of lesson 07") == \
        [("Table I", "03"), ("normalized reward", "07")]


@pytest.mark.parametrize("path", LESSONS, ids=lambda p: p.name)
def test_a_lesson_cites_the_lesson_that_taught_it(path):
    """"the Webster plan of lesson 03" needs a lesson 03 that mentions Webster; an opening that looks back
    ("Lesson 05 ended on ...") names the lesson just before, or says why it skips it."""
    nb = nbformat.read(path, as_version=4)
    wrong = [f"{term!r}, cited from lesson {n}" for c in nb.cells if c.cell_type == "markdown"
             for term, n in citations(c.source) if term not in lesson_text(n)]
    assert not wrong, f"{path.name} cites lessons that never mention what it cites: {wrong}"
    number = int(path.name[:2])
    paragraphs = nb.cells[0].source.split("\n\n")
    opening = paragraphs[1] if len(paragraphs) > 1 else ""
    back = CITED.match(opening)
    if back:  # it opens on an earlier lesson: the one just before must be in its first sentence
        first = re.split(r"(?<=[.:])\s", opening)[0]
        assert f"{number - 1:02d}" in first, \
            f"{path.name} opens on an earlier lesson, not on {number - 1:02d}: {first!r}"


def test_every_styled_method_has_a_label():
    assert set(methods.STYLES) <= set(tsc_kit.LABELS), set(methods.STYLES) - set(tsc_kit.LABELS)


@pytest.mark.parametrize("csv", sorted(ROOT.glob("results/*/*.csv")) + sorted(ROOT.glob("results/networks/*/*.csv")),
                         ids=lambda p: str(p.relative_to(ROOT)))
def test_every_shipped_method_has_a_label(csv):
    """Every method of a results table has a row name: in tsc_kit.LABELS, or in its study's own labels."""
    import json

    columns = pd.read_csv(csv, nrows=0).columns
    if "method" not in columns or csv.name in ("checks.csv", "tasks.csv"):  # the checks' and the cells' logs
        pytest.skip(f"{csv.name} is not a table of methods")
    methods = set(pd.read_csv(csv, usecols=["method"])["method"].dropna())
    assert methods, f"{csv} has no methods"
    run = csv.parent / "run.json"
    own = dict(map(tuple, json.loads(run.read_text()).get("study", {}).get("labels", []))) if run.is_file() else {}
    missing = methods - set(tsc_kit.LABELS) - set(own)
    assert not missing, f"{csv.name}: methods without a label in tsc_kit.LABELS: {sorted(missing)}"


# ----------------------------------------------------------------------------- executed
RECORDER = r'''
import json as _json
import os as _os
import matplotlib.backend_bases as _bases
import matplotlib.figure as _figure

_lint = {"cells": [], "made": [], "shown": {}, "saved": set()}
_figure_init = _figure.Figure.__init__
_print_figure = _bases.FigureCanvasBase.print_figure


def _lint_init(self, *args, **kwargs):
    _figure_init(self, *args, **kwargs)
    _lint["made"].append(self)


def _in_view(axis):
    """The tick labels an axis shows: visible, with text, at a tick inside its view."""
    low, high = sorted(axis.get_view_interval())
    span = (high - low) * 1e-6
    ticks = axis.get_major_ticks(len(axis.get_majorticklocs()))
    return [t.label1 for t, loc in zip(ticks, axis.get_majorticklocs())
            if low - span <= loc <= high + span and t.label1.get_visible() and t.label1.get_text()]


def _layout(fig):
    """What a reader of the drawn figure trips over: tick labels that run together, a text the axes cuts off,
    a log axis with too few labels or a bar too short to see; and the panels' titles."""
    import math

    found = {"overlap": [], "cut": [], "log": [], "panel_titles": []}
    fig.draw_without_rendering()  # as printed (a bare Figure's canvas has no renderer of its own)
    renderer = fig._get_renderer()
    for ax in fig.axes:
        if not ax.get_visible():
            continue
        if ax.get_title():
            found["panel_titles"].append(ax.get_title())
        for name, axis in (("x", ax.xaxis), ("y", ax.yaxis)):
            labels = _in_view(axis)
            boxes = [(t.get_text(), t.get_window_extent(renderer), t) for t in labels]
            for (a, box_a, text), (b, box_b, _) in zip(boxes, boxes[1:]):
                angle = math.radians(text.get_rotation() % 180)
                if min(abs(math.sin(angle)), abs(math.cos(angle))) > 0.1:  # slanted: parallel lines of text
                    gap = abs(box_b.x1 - box_a.x1) if name == "x" else abs(box_b.y1 - box_a.y1)
                    height = text.get_fontsize() * fig.dpi / 72
                    apart = gap * (abs(math.sin(angle)) if name == "x" else abs(math.cos(angle)))
                    if apart < 0.9 * height:
                        found["overlap"].append(f"{name} tick labels {a!r} and {b!r}")
                elif min(box_a.x1, box_b.x1) - max(box_a.x0, box_b.x0) > 0.5 and \
                        min(box_a.y1, box_b.y1) - max(box_a.y0, box_b.y0) > 0.5:
                    found["overlap"].append(f"{name} tick labels {a!r} and {b!r}")
        frame = ax.get_window_extent(renderer)
        for text in ax.texts:
            if text.get_visible() and text.get_text() and text.get_clip_on():
                box = text.get_window_extent(renderer)
                if box.x0 < frame.x0 - 1 or box.x1 > frame.x1 + 1 or box.y0 < frame.y0 - 1 or box.y1 > frame.y1 + 1:
                    found["cut"].append(text.get_text())
        if ax.get_yscale() == "log":
            labelled = [t.get_text() for t in _in_view(ax.yaxis)]
            if len(labelled) < 3:
                found["log"].append(f"a log axis labelled only {labelled}")
            low, high = ax.get_ylim()
            tops = [p.get_y() + p.get_height() for p in ax.patches
                    if hasattr(p, "get_height") and p.get_height() > 0 and math.isfinite(p.get_height())]
            short = [top for top in tops if math.log(max(top, low) / low) < 0.1 * math.log(high / low)]
            if short:
                found["log"].append(f"{len(short)} bar(s) in the bottom tenth of a log axis (top {min(short):g})")
    return found


def _lint_print(self, *args, **kwargs):
    fig = self.figure
    if args and isinstance(args[0], (str, _os.PathLike)):  # savefig to a file: written, not shown here
        _lint["saved"].add(id(fig))
        return _print_figure(self, *args, **kwargs)
    printed = _print_figure(self, *args, **kwargs)  # drawn: the ticks and texts have their places
    titles = [ax.get_title(loc) for ax in fig.axes for loc in ("center", "left", "right")]
    titles += [fig._suptitle.get_text()] if fig._suptitle is not None else []
    legends = list(fig.legends) + [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    try:
        layout = _layout(fig)
    except Exception as error:  # a canvas without a renderer: nothing measured, said so
        layout = {"error": repr(error)}
    _lint["shown"][id(fig)] = {"titles": [t for t in titles if t],
                               "legend": [t.get_text() for legend in legends for t in legend.get_texts()],
                               "layout": layout}
    return printed


def _lint_after(result):
    made = _lint["made"]
    unshown = sum(id(f) not in _lint["shown"] and id(f) not in _lint["saved"] for f in made)
    _lint["cells"].append({"source": result.info.raw_cell, "unshown": unshown,
                           "figures": [_lint["shown"][id(f)] for f in made if id(f) in _lint["shown"]]})
    _lint["made"], _lint["shown"], _lint["saved"] = [], {}, set()


_figure.Figure.__init__ = _lint_init
_bases.FigureCanvasBase.print_figure = _lint_print
get_ipython().events.register("post_run_cell", _lint_after)
'''
REPORT = 'print("LINT" + _json.dumps(_lint["cells"][1:]))'  # the recorder's own cell left out; this one is not in yet


@pytest.fixture(scope="module", params=LESSONS, ids=lambda p: p.name)
def executed(request):
    """(lesson, its cells with outputs, what the kernel recorded for each executed code cell)."""
    from nbclient import NotebookClient

    path = request.param
    nb = nbformat.read(path, as_version=4)
    nb.cells.insert(0, nbformat.v4.new_code_cell(RECORDER))
    nb.cells.append(nbformat.v4.new_code_cell(REPORT))
    os.environ["TSC_KIT_FAST"] = "1"  # the kernel inherits it
    NotebookClient(nb, timeout=900, kernel_name="python3",
                   resources={"metadata": {"path": str(path.parent)}}).execute()
    printed = "".join(o.get("text", "") for o in nb.cells[-1].outputs if o.output_type == "stream")
    records = json.loads(printed.split("LINT", 1)[1])
    cells = [c for c in nb.cells[1:-1] if c.cell_type == "code" and c.source.strip()]
    assert [r["source"] for r in records] == [c.source for c in cells], "a cell was not recorded"
    return path, cells, records


def texts(cell) -> str:
    """What a cell printed or returned as text."""
    out = []
    for o in cell.outputs:
        if o.output_type == "stream":
            out.append(o.text)
        elif o.output_type in ("execute_result", "display_data"):
            out.append(o.get("data", {}).get("text/plain", ""))
        elif o.output_type == "error":
            out.append("\n".join(o.get("traceback", [])))
    return "\n".join(out)


def picture(output) -> bool:
    """An image, or an animation's HTML (its frames are embedded PNGs)."""
    data = output.get("data", {})
    return "image/png" in data or "data:image/png" in data.get("text/html", "")


def where(path, cells, k) -> str:
    return f"{path.name}, code cell {k} ({cells[k].source.splitlines()[0][:60]!r})"


@pytest.mark.slow
def test_no_numpy_reprs_in_printed_text(executed):
    path, cells, _ = executed
    found = [f"{where(path, cells, k)}: {m.group(0)}" for k, c in enumerate(cells)
             for m in [NUMPY_REPR.search(texts(c))] if m]
    assert not found, "numpy reprs in printed text (print float(x), or format with an f-string):\n" + "\n".join(found)


@pytest.mark.slow
def test_every_figure_a_cell_makes_is_shown(executed):
    path, cells, records = executed
    unshown = [where(path, cells, k) for k, r in enumerate(records) if r["unshown"]]
    assert not unshown, "cells that draw a figure and do not show it (make the Figure the cell's last line, or " \
                        "display(fig)):\n" + "\n".join(unshown)
    pictures = [where(path, cells, k) for k, (c, r) in enumerate(zip(cells, records))
                if r["figures"] and not any(picture(o) for o in c.outputs)
                and "widgets" not in c.source]
    assert not pictures, "cells whose figures left no picture in their outputs:\n" + "\n".join(pictures)


@pytest.mark.slow
def test_no_raw_column_names_in_figure_titles(executed):
    path, cells, records = executed
    found = [f"{where(path, cells, k)}: {title!r}" for k, r in enumerate(records) for f in r["figures"]
             for title in f["titles"] if COLUMN.search(title)]
    assert not found, "figure titles with raw column names (give them words):\n" + "\n".join(found)


@pytest.mark.slow
def test_legends_name_methods_by_their_labels(executed):
    path, cells, records = executed
    raw = set(tsc_kit.LABELS) - set(tsc_kit.LABELS.values())
    found = [f"{where(path, cells, k)}: {entry!r}" for k, r in enumerate(records) for f in r["figures"]
             for entry in f["legend"] if entry in raw]
    assert not found, "legend entries that are raw method ids (use tsc_kit.LABELS / methods.label):\n" \
                      + "\n".join(found)


def layouts(records):
    """(cell index, figure's layout record) of every shown figure."""
    return [(k, f.get("layout", {})) for k, r in enumerate(records) for f in r["figures"]]


@pytest.mark.slow
def test_figures_are_measured(executed):
    path, cells, records = executed
    errors = [f"{where(path, cells, k)}: {layout['error']}" for k, layout in layouts(records) if "error" in layout]
    assert not errors, "figures the lint could not measure:\n" + "\n".join(errors)


@pytest.mark.slow
def test_tick_labels_never_run_together(executed):
    path, cells, records = executed
    found = [f"{where(path, cells, k)}: {o}" for k, layout in layouts(records) for o in layout.get("overlap", [])]
    assert not found, "tick labels that overlap (fewer ticks, a formatter, or rotate them):\n" + "\n".join(found)


@pytest.mark.slow
def test_no_text_is_cut_off_by_its_axes(executed):
    path, cells, records = executed
    found = [f"{where(path, cells, k)}: {t!r}" for k, layout in layouts(records) for t in layout.get("cut", [])]
    assert not found, "labels the axes clip (place them inside the map or panel):\n" + "\n".join(found)


@pytest.mark.slow
def test_log_axes_label_enough_ticks_and_show_every_bar(executed):
    path, cells, records = executed
    found = [f"{where(path, cells, k)}: {t}" for k, layout in layouts(records) for t in layout.get("log", [])]
    assert not found, "log axes a reader cannot read (tsc_kit.reporting.plots.log_scale):\n" + "\n".join(found)


@pytest.mark.slow
def test_the_panels_of_a_figure_are_titled_in_one_style(executed):
    path, cells, records = executed
    found = []
    for k, layout in layouts(records):
        words = [t.split()[0] for t in layout.get("panel_titles", []) if t[:1].isalpha()]
        starts = {w[0].isupper() for w in words if not (w.isupper() or any(ch.isdigit() for ch in w))}  # CO2: either
        if len(starts) > 1:
            found.append(f"{where(path, cells, k)}: {layout['panel_titles']}")
    assert not found, "figures whose panel titles mix capitals and lower case:\n" + "\n".join(found)


@pytest.mark.slow
def test_no_nan_in_printed_text(executed):
    """A missing value is a blank in a lesson's tables (as lesson 09's), never NaN or <NA>."""
    path, cells, _ = executed
    found = [f"{where(path, cells, k)}: {m.group(0)}" for k, c in enumerate(cells)
             for m in [re.search(r"\bNaN\b|<NA>", texts(c))] if m]
    assert not found, "NaN in printed text or tables (fillna(''), or format the blanks):\n" + "\n".join(found)


def misnamed(entry: str) -> bool:
    """True when `entry` names a kit method other than by its label: "DQN-co2, Table I" for DQN-CO2,
    "Green wave (Webster + offsets)" for "Green wave (fixed time + offsets)". A label may be extended
    ("DQN-CO2, Table I"); a row name of the lesson's own ("shared DQN, queue") is not the kit's, nor is a
    behaviour in words ("longest queue", lesson 02): a row name starts with a capital."""
    if not entry[:1].isupper():
        return False
    labels = set(tsc_kit.LABELS.values())
    heads = {label.split(" (")[0].lower() for label in labels}
    head = next((h for h in heads if entry.lower().startswith(h)), None)  # "DQN-waiting" starts as DQN-Wait
    return head is not None and not any(entry.startswith(label) for label in labels
                                        if label.split(" (")[0].lower() == head)


def test_the_name_lint_finds_a_second_name():
    assert misnamed("DQN-co2, Table I, training seed 0") and misnamed("Green wave (Webster + offsets)")
    assert misnamed("DQN-waiting, normalized reward")
    assert not misnamed("DQN-CO2, Table I") and not misnamed("Fixed time (net's program)")
    assert not misnamed("Max Pressure = Longest Queue (identical)") and not misnamed("shared DQN, queue")
    assert not misnamed("longest queue")  # lesson 02's behaviour, in words


@pytest.mark.slow
def test_a_method_has_one_name_in_figures(executed):
    path, cells, records = executed
    found = [f"{where(path, cells, k)}: {entry!r}" for k, r in enumerate(records) for f in r["figures"]
             for entry in f["legend"] + f["titles"] if misnamed(entry)]
    assert not found, "a method named other than by its label in tsc_kit.LABELS:\n" + "\n".join(found)


def test_a_studys_variant_of_a_method_keeps_its_colour():
    """Lesson 07's collapse study draws dqn-co2, dqn-co2+norm and dqn-co2+explore: one colour, DQN-CO2's, three
    line styles; never the colour of another method (matplotlib's cycle would give Max Pressure's orange)."""
    base = methods.STYLES["dqn-co2"][0]
    drawn = [methods.style(m) for m in ("dqn-co2", "dqn-co2+norm", "dqn-co2+explore")]
    assert {d["color"] for d in drawn} == {base}
    assert len({d["linestyle"] for d in drawn}) == 3
    assert "color" not in methods.style("someone-elses")  # a method the kit does not know: matplotlib's cycle
