"""Ship what the regime recipe campaign has finished: results/regimes_recipe, beside Table I's results/regimes.

    python results/migrations/ship_regimes_recipe.py [CAMPAIGN]   (default campaign/regimes_recipe)

The campaign (``python -m tsc_kit sweep --preset recipe --out campaign/regimes_recipe --jobs 1``) resumes cell
by cell across sessions. This writes the study's results from the cells it holds (its report marked
"Incomplete" while cells are missing), copies them without the cells into ``results/regimes_recipe``, and
writes there ``settings.csv`` and ``README.md``: the recipe against Table I, per method and demand level
(``tsc_kit.studies.regimes.write_settings``), and the findings of ``results/README.md``. Nothing is retrained
or re-evaluated.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

from tsc_kit.sim.paths import SHIPPED_REGIMES
from tsc_kit.studies.engine import write_results
from tsc_kit.studies.regimes import SWEEP_PRESETS, write_settings
from tsc_kit.studies.report import update_readme, write_report

SHIPPED = SHIPPED_REGIMES.parent / "regimes_recipe"

if __name__ == "__main__":
    campaign = Path(sys.argv[1] if len(sys.argv) > 1 else "campaign/regimes_recipe")
    study = SWEEP_PRESETS["recipe"]
    write_results(study, campaign)
    write_report(campaign)
    shutil.rmtree(SHIPPED, ignore_errors=True)
    shutil.copytree(campaign, SHIPPED, ignore=shutil.ignore_patterns("cells"))
    write_settings(SHIPPED)
    update_readme(SHIPPED.parent / "README.md")  # the findings of results/README.md
    done = sum(1 for _ in (campaign / "cells").glob("*/cell.json"))
    print(f"{done} of {len(study.cells())} cells shipped into {SHIPPED}")
