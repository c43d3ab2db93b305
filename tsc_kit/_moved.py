"""The kit's old module names (``tsc_kit.tables``, ``tsc_kit.report``...), kept for one release.

The modules moved into folders that show the layers (``tsc_kit.sim``, ``tsc_kit.reporting``,
``tsc_kit.studies``, ``tsc_kit.classroom``). ``import tsc_kit.tables`` still works: it is the moved
module itself (the same object, so patching either name patches both), with a DeprecationWarning.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys
import warnings

MOVED = {  # old name under tsc_kit -> where it lives now
    "sumo": "sim.sumo",
    "paths": "sim.paths",
    "scenario": "sim.scenario",
    "routes": "sim.routes",
    "programs": "sim.programs",
    "metrics": "sim.metrics",
    "resco_maps": "sim.resco_maps",
    "junction": "sim.junction",
    "simulation": "sim.simulation",
    "tables": "reporting.tables",
    "stats": "reporting.stats",
    "plots": "reporting.plots",
    "render": "reporting.render",
    "emissions": "reporting.emissions",
    "study": "studies.study",
    "engine": "studies.engine",
    "report": "studies.report",
    "experiments": "studies.experiments",
    "network_study": "studies.network_study",
    "regimes": "studies.regimes",
    "resco": "studies.resco",
    "shipped": "studies.shipped",
    "claims": "studies.claims",
    "widgets": "classroom.widgets",
    "exercises": "classroom.exercises",
    "fast": "classroom.fast",
}


class _OldName(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Finds ``tsc_kit.<old name>`` and hands out the moved module under it."""

    def find_spec(self, fullname, path=None, target=None):
        old = fullname.removeprefix("tsc_kit.")
        return importlib.util.spec_from_loader(fullname, self) if old in MOVED and old != fullname else None

    def create_module(self, spec):
        old = spec.name.removeprefix("tsc_kit.")
        warnings.warn(f"tsc_kit.{old} moved to tsc_kit.{MOVED[old]}; the old name goes in the next release.",
                      DeprecationWarning, stacklevel=3)
        module = importlib.import_module(f"tsc_kit.{MOVED[old]}")
        self._spec = module.__spec__  # the import system overwrites it on the way out: put it back
        return module

    def exec_module(self, module):
        module.__spec__ = self._spec


if not any(isinstance(finder, _OldName) for finder in sys.meta_path):
    sys.meta_path.insert(0, _OldName())  # before an editable install's finder, which knows the old files
