"""The kit's site: the lessons (executed in fast mode) and these reference pages.

Build it with the one command of docs/index.md: ``python -m sphinx -W --keep-going docs build/site``.
The lessons are copied into docs/lessons/ and executed there while the site builds; their outputs go
into the site only, never into notebooks/. docs/api/ is written from the package's modules.
"""

import os
import re
import shutil
import sys
from pathlib import Path

from docutils import nodes

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path.insert(0, str(ROOT))
os.environ["TSC_KIT_FAST"] = "1"  # the lessons' small budgets; the kernels inherit it

project = "tsc_kit"
author = "the tsc_kit authors"
extensions = ["myst_nb", "sphinx.ext.autodoc", "sphinx-mathjax-offline"]  # MathJax from the site itself
exclude_patterns = ["_build", "**/.ipynb_checkpoints", "api/commands.md",  # commands: included in cli.md
                    "lessons/runs/**"]  # what the lessons write while they run
html_theme = "furo"
html_title = "tsc_kit"
html_static_path = ["_static"]
html_favicon = "_static/favicon.svg"

# warnings are errors (-W on the command line); nitpicky: every reference of ours must resolve.
nitpicky = True
# what the kit's signatures name from other libraries (no intersphinx: the build needs no network)
nitpick_ignore_regex = [(r"py:.*", r"(?!tsc_kit\.).*"), (r"py:.*", r".*\._\w+")]  # and private bases
suppress_warnings = ["myst.header"]  # the lessons' headings skip levels for layout

myst_enable_extensions = ["colon_fence", "dollarmath", "amsmath"]  # the lessons' $...$
myst_heading_anchors = 3
nb_execution_mode = "force"  # every lesson runs as the site builds (Sphinx re-reads only changed pages)
nb_execution_timeout = 900
nb_execution_raise_on_error = True
nb_execution_show_tb = True
nb_execution_excludepatterns = ["lessons/solutions/*"]  # worked solutions are shown, not run
nb_ipywidgets_js = {}  # no widget JavaScript from a CDN: widgets need a live kernel (see below)
nb_merge_streams = True

autodoc_member_order = "bysource"
autodoc_default_options = {"members": True, "undoc-members": True, "show-inheritance": True, "no-value": True}
autodoc_typehints = "signature"
autodoc_preserve_defaults = True  # defaults as written, not this machine's paths
autodoc_inherit_docstrings = False  # gymnasium's and SB3's docstrings are theirs

WIDGET_NOTE = ("Interactive widget: it needs a live kernel. Run this lesson in JupyterLab "
               "(python -m tsc_kit lab) to use it; the figure it starts with is drawn above or below.")


def copy_lessons() -> None:
    """notebooks/ -> docs/lessons/: the lessons, their solutions and the teacher's guide (copies only)."""
    target = DOCS / "lessons"
    shutil.copytree(ROOT / "notebooks", target, dirs_exist_ok=True,
                    ignore=shutil.ignore_patterns(".ipynb_checkpoints", "*.zip", "runs"))


def write_api_pages() -> None:
    """docs/api/: one page per module, each object documented where it is defined, and an index of
    what ``import tsc_kit`` gives, each name linked to its definition."""
    import importlib
    import inspect
    import pkgutil

    import tsc_kit

    folder = DOCS / "api"
    folder.mkdir(exist_ok=True)
    exported = {n: getattr(tsc_kit, n) for n in tsc_kit.__all__}  # documented once, as tsc_kit.<name>
    modules = sorted(m.name for m in pkgutil.walk_packages(tsc_kit.__path__, "tsc_kit."))
    for name in ["tsc_kit"] + modules:
        module = importlib.import_module(name)
        shown = [n for n, obj in vars(module).items() if n in exported and exported[n] is obj]
        options = f"   :exclude-members: {', '.join(shown)}\n" if shown and name != "tsc_kit" else ""
        if name == "tsc_kit.evaluate":  # the module's name is the function's, tsc_kit.evaluate
            options += "   :no-index:\n"
        constants = DATA if name == "tsc_kit" else module_constants(module)
        options += "```\n\n```{eval-rst}\n" + "".join(
            f".. py:data:: {n}\n   :module: {name}\n\n   {doc}\n\n" for n, doc in constants.items()
            if name != "tsc_kit" or n in exported)
        title = name.replace("_", "\\_")  # __main__ is not bold
        write_if_changed(folder / f"{name}.md", f"# {title}\n\n```{{eval-rst}}\n.. automodule:: {name}\n{options}```\n")
    rows = []
    for name in sorted(tsc_kit.__all__, key=str.lower):
        obj = getattr(tsc_kit, name)
        if inspect.isclass(obj) or inspect.isfunction(obj):
            kind = "class" if inspect.isclass(obj) else "function"
            summary = (inspect.getdoc(obj) or "").split("\n\n")[0].replace("\n", " ").replace("|", "\\|")
            summary = re.sub(r":\w+:`~?([^`]+)`", r"`\1`", summary).replace("``", "`")  # RST -> markdown
            rows.append(f"| {{py:obj}}`tsc_kit.{name} <{obj.__module__}.{name}>` | {kind} | {summary} |")
        elif inspect.ismodule(obj):  # a module re-exported by name (tsc_kit.challenge)
            summary = (obj.__doc__ or "").strip().split("\n\n")[0].replace("\n", " ").replace("|", "\\|")
            summary = re.sub(r":\w+:`~?([^`]+)`", r"`\1`", summary).replace("``", "`")
            rows.append(f"| {{py:mod}}`tsc_kit.{name} <{obj.__name__}>` | module | {summary} |")
        else:
            rows.append(f"| {{py:data}}`tsc_kit.{name}` | {type(obj).__name__} | {DATA[name]} |")
    toc = "\n".join(["tsc_kit"] + modules)
    write_if_changed(folder / "index.md", API_INDEX.format(rows="\n".join(rows), toc=toc))


DATA = {  # what import tsc_kit gives beside functions and classes (data carries no docstring)
    "ALGO_DEFAULTS": "each algorithm's default settings (name -> frozen dataclass of :mod:`tsc_kit.settings`)",
    "CONTROLLERS": "the classical controllers by name (``max-pressure``, ``lqf``, ``fixed-time``, ...)",
    "EVAL_SEEDS": "the evaluation demands' seeds (all >= 1,000,000, never drawn in training)",
    "LABELS": "each method's row name in tables and figures, as the paper's rows name them",
    "METRICS": "the episode metrics' names, in the tables' order (definitions: :mod:`tsc_kit.sim.metrics`)",
    "MIXES": "the vehicle mixes by name: ``homogeneous`` and ``heterogeneous``",
    "NETWORKS": "the shipped networks by name (``arterial3``, ``grid2x2``) -> their net files",
    "PRESETS": "the reproduction's presets by name (``smoke``, ``class``, ``paper``)",
    "RESCO_DQN": "RESCO's DQN settings (``settings='resco'``)",
    "REWARDS": "the rewards by name (``momentum``, ``waiting``, ``queue``, ...): each a function f(now, before)",
    "TABLE_I": "the paper's Table I DQN settings",
    "VALIDATION_SEEDS": "the validation demands' seeds, apart from training and evaluation",
    "challenge": "the class challenge, a module: score a submission on secret demands, rank a class "
                 "(:mod:`tsc_kit.classroom.challenge`, lesson 10)",
}


API_INDEX = """# API reference

Written from the docstrings. `import tsc_kit` gives the names below (each links to where it is
defined); every module of the package has a page of its own, listed after the table.

| name | kind | what it is |
|---|---|---|
{rows}

```{{toctree}}
:maxdepth: 1
:caption: Every module

{toc}
```
"""


def module_constants(module) -> dict[str, str]:
    """A module's public constants (UPPER_CASE names assigned at the top) and the comment that says
    what each is (on its line, or the lines just above): autodoc leaves module data out."""
    import ast
    import inspect

    lines = inspect.getsource(module).splitlines()
    found = {}
    for node in ast.parse("\n".join(lines)).body:
        targets = node.targets if isinstance(node, ast.Assign) else [getattr(node, "target", None)]
        for target in targets:
            if isinstance(target, ast.Name) and target.id.isupper() and not target.id.startswith("_"):
                comment = lines[node.lineno - 1].partition("  # ")[2]
                k = node.lineno - 2
                while not comment and k >= 0 and lines[k].startswith("# "):
                    comment, k = lines[k][2:] + " " + comment, k - 1
                found[target.id] = comment.strip() or "(a constant of this module)"
    return found


def write_if_changed(path: Path, text: str) -> None:
    if not path.is_file() or path.read_text() != text:  # unchanged pages are not read again
        path.write_text(text)


def resolve_reexports(app, env, node, contnode):
    """``tsc_kit.env.make_env`` is documented once, as ``tsc_kit.make_env``: references to either resolve."""
    import importlib

    import tsc_kit

    target = node.get("reftarget", "")
    module, _, name = target.rpartition(".")
    if node.get("refdomain") != "py" or not module.startswith("tsc_kit.") or name not in tsc_kit.__all__:
        return None
    try:
        if getattr(importlib.import_module(module), name) is not getattr(tsc_kit, name):
            return None
    except (ImportError, AttributeError):
        return None
    return env.get_domain("py").resolve_xref(env, node["refdoc"], app.builder, node["reftype"],
                                             f"tsc_kit.{name}", node, contnode)


def write_command_help() -> None:
    """docs/api/commands.md: every command's --help, as the command line prints it (cli.md includes it)."""
    from tsc_kit.__main__ import build_parser

    os.environ["COLUMNS"] = "100"
    parser = build_parser()
    commands = next(a for a in parser._actions if a.dest == "command").choices
    text = "".join(f"### {name}\n\n```text\n{sub.format_help()}```\n\n" for name, sub in commands.items())
    write_if_changed(DOCS / "api" / "commands.md", text)


def widgets_need_a_kernel(app, doctree) -> None:
    """A widget's output is a view of a live kernel's state: the site says so instead."""
    for raw in list(doctree.findall(nodes.raw)):
        if "application/vnd.jupyter.widget-view+json" in raw.astext():
            raw.replace_self(nodes.note("", nodes.paragraph(text=WIDGET_NOTE), classes=["widget-note"]))


def setup(app):
    copy_lessons()
    write_api_pages()
    write_command_help()
    app.connect("doctree-read", widgets_need_a_kernel)
    app.connect("missing-reference", resolve_reexports)
