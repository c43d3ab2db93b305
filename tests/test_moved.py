"""The old flat module names (tsc_kit.tables, tsc_kit.report, ...) still import for one release: each is
the moved module itself, with a DeprecationWarning that names the new place."""

import importlib
import sys
import warnings

import pytest

from tsc_kit import _moved
from tsc_kit.sim import demand, scenario


@pytest.mark.parametrize("old", sorted(_moved.MOVED))
def test_an_old_module_name_is_the_moved_module(old):
    sys.modules.pop(f"tsc_kit.{old}", None)
    with pytest.warns(DeprecationWarning, match=f"tsc_kit.{old} moved to tsc_kit.{_moved.MOVED[old]}"):
        module = importlib.import_module(f"tsc_kit.{old}")
    assert module is importlib.import_module(f"tsc_kit.{_moved.MOVED[old]}")
    assert module.__spec__.name == f"tsc_kit.{_moved.MOVED[old]}"  # the module's own spec, not the alias's


def test_from_tsc_kit_import_an_old_name_and_a_new_one_give_one_module():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        from tsc_kit import report as old
    from tsc_kit.studies import report as new
    assert old is new


def test_an_unknown_name_is_still_unknown():
    with pytest.raises(ModuleNotFoundError):
        importlib.import_module("tsc_kit.no_such_module")


def test_the_demand_s_names_are_still_found_on_the_scenario_module():
    assert scenario.MIXES is demand.MIXES and scenario.write_demand is demand.write_demand
    with pytest.raises(AttributeError, match="no attribute 'MIXTURES'"):
        getattr(scenario, "MIXTURES")  # noqa: B009
