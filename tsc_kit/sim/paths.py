"""Where the kit's files are: the SUMO assets and the shipped results, installed or in a clone.

A wheel carries both inside the package (``tsc_kit/sumo_assets``, ``tsc_kit/results/paper``, copied
from the repository's top-level ``sumo_assets/`` and ``results/paper/`` when it is built); an
editable install or a clone finds the repository's own folders beside the package.
"""

from __future__ import annotations

from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent  # tsc_kit/


def _installed_or_repository(*parts: str) -> Path:
    inside = PACKAGE.joinpath(*parts)
    return inside if inside.is_dir() else PACKAGE.parent.joinpath(*parts)


ASSETS = _installed_or_repository("sumo_assets")  # nets, vehicle types, programs (their sources too)
SHIPPED_RESULTS = _installed_or_repository("results", "paper")  # the reproduction the kit ships
SHIPPED_REGIMES = _installed_or_repository("results", "regimes")  # the demand-regime sweep it ships
SHIPPED_NETWORKS = _installed_or_repository("results", "networks")  # the network studies it ships
SHIPPED_COLLAPSE = _installed_or_repository("results", "collapse")  # why agents collapse (lesson 07)
SHIPPED_RESCO = _installed_or_repository("results", "resco")  # RESCO's eight maps (lesson 09)
