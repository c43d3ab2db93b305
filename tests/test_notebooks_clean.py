"""Every notebook is committed clean (no outputs); lessons have the parts a lesson needs, and every
lesson with exercises has a worked solution notebook in notebooks/solutions/ that links back to it."""

import re
from pathlib import Path

import nbformat
import pytest

FOLDER = Path(__file__).resolve().parent.parent / "notebooks"
NOTEBOOKS = sorted(FOLDER.glob("*.ipynb"))  # the lessons
SOLUTIONS = sorted((FOLDER / "solutions").glob("*.ipynb"))
SECTIONS = ("objectives", "prerequisites", "summary", "exercises")


def markdown(path: Path) -> str:
    nb = nbformat.read(path, as_version=4)
    return "\n".join(cell.source for cell in nb.cells if cell.cell_type == "markdown")


def links(path: Path) -> set[str]:
    return set(re.findall(r"\]\(([^)#\s]+\.ipynb)", markdown(path)))


def test_there_are_lessons():
    assert len(NOTEBOOKS) >= 3
    assert [p.name[:2] for p in NOTEBOOKS[:3]] == ["00", "01", "02"]


@pytest.mark.parametrize("path", NOTEBOOKS + SOLUTIONS, ids=lambda p: str(p.relative_to(FOLDER)))
def test_committed_without_outputs(path):
    nb = nbformat.read(path, as_version=4)
    nbformat.validate(nb)
    dirty = [k for k, cell in enumerate(nb.cells) if cell.cell_type == "code"
             and (cell.outputs or cell.execution_count is not None)]
    assert not dirty, f"{path.name}: cells {dirty} have outputs or execution counts; clear them before committing"
    assert "widgets" not in nb.metadata, f"{path.name}: saved widget state in the metadata"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_lesson_structure(path):
    text = markdown(path)
    assert re.search(r"^# ", text, re.MULTILINE), f"{path.name}: no title"
    missing = [s for s in SECTIONS if s not in text.lower()]
    assert not missing, f"{path.name}: no {missing}"
    assert re.match(r"\d\d_\w+\.ipynb$", path.name), f"{path.name}: lessons are named NN_topic.ipynb"


@pytest.mark.parametrize("path", NOTEBOOKS + SOLUTIONS, ids=lambda p: str(p.relative_to(FOLDER)))
def test_links_between_notebooks_exist(path):
    missing = [t for t in links(path) if not (path.parent / t).is_file()]
    assert not missing, f"{path.name} links to {missing}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_lessons_link_their_neighbours(path):
    k = NOTEBOOKS.index(path)
    neighbours = [p.name for p in NOTEBOOKS[max(k - 1, 0):k + 2] if p != path]
    assert all(name in links(path) for name in neighbours), \
        f"{path.name}: link the previous and next lessons {neighbours}"


def test_every_lesson_with_exercises_has_a_solution_notebook():
    with_exercises = [p for p in NOTEBOOKS if "exercises" in markdown(p).lower()]
    expected = [f"{p.stem}_solutions.ipynb" for p in with_exercises]
    assert [p.name for p in SOLUTIONS] == expected


@pytest.mark.parametrize("path", SOLUTIONS, ids=lambda p: p.name)
def test_a_solution_notebook_has_a_title_links_its_lesson_and_asserts_its_checks(path):
    lesson = path.name.removesuffix("_solutions.ipynb") + ".ipynb"
    assert re.search(r"^# ", markdown(path), re.MULTILINE), f"{path.name}: no title"
    assert f"../{lesson}" in links(path), f"{path.name}: link back to its lesson ../{lesson}"
    code = "\n".join(c.source for c in nbformat.read(path, as_version=4).cells if c.cell_type == "code")
    lesson_code = "\n".join(c.source for c in nbformat.read(FOLDER / lesson, as_version=4).cells
                            if c.cell_type == "code")
    checks = sorted(set(re.findall(r"exercises\.(lesson\d\d_\w+)\(", lesson_code)))
    assert checks, f"{lesson}: its exercise cells call no check of tsc_kit.classroom.exercises"
    asserted = set(re.findall(r"assert exercises\.(lesson\d\d_\w+)\(", code))
    assert asserted == set(checks), f"{path.name}: assert every check of its lesson: {checks}"
