"""Every lesson in notebooks/ is committed clean (no outputs) and has the parts a lesson needs."""

import re
from pathlib import Path

import nbformat
import pytest

NOTEBOOKS = sorted((Path(__file__).resolve().parent.parent / "notebooks").glob("*.ipynb"))
SECTIONS = ("objectives", "prerequisites", "summary", "exercises")


def test_there_are_lessons():
    assert len(NOTEBOOKS) >= 3
    assert [p.name[:2] for p in NOTEBOOKS[:3]] == ["00", "01", "02"]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_committed_without_outputs(path):
    nb = nbformat.read(path, as_version=4)
    nbformat.validate(nb)
    dirty = [k for k, cell in enumerate(nb.cells) if cell.cell_type == "code"
             and (cell.outputs or cell.execution_count is not None)]
    assert not dirty, f"{path.name}: cells {dirty} have outputs or execution counts; clear them before committing"
    assert "widgets" not in nb.metadata, f"{path.name}: saved widget state in the metadata"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_lesson_structure(path):
    nb = nbformat.read(path, as_version=4)
    text = "\n".join(cell.source for cell in nb.cells if cell.cell_type == "markdown")
    assert re.search(r"^# ", text, re.MULTILINE), f"{path.name}: no title"
    missing = [s for s in SECTIONS if s not in text.lower()]
    assert not missing, f"{path.name}: no {missing}"
    assert re.match(r"\d\d_\w+\.ipynb$", path.name), f"{path.name}: lessons are named NN_topic.ipynb"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_links_between_lessons_exist(path):
    nb = nbformat.read(path, as_version=4)
    text = "\n".join(cell.source for cell in nb.cells if cell.cell_type == "markdown")
    targets = set(re.findall(r"\]\(([^)#\s]+\.ipynb)", text))
    missing = [t for t in targets if not (path.parent / t).is_file()]
    assert not missing, f"{path.name} links to {missing}"
    k = NOTEBOOKS.index(path)
    neighbours = [p.name for p in NOTEBOOKS[max(k - 1, 0):k + 2] if p != path]
    assert all(name in targets for name in neighbours), f"{path.name}: link the previous and next lessons {neighbours}"
