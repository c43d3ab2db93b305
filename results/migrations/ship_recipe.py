"""Ship what the RESCO recipe campaign has finished: results/resco_recipe, the fair table, the RESCO README.

    python results/migrations/ship_recipe.py [CAMPAIGN]   (default campaign/resco_recipe)

The campaign (``python -m tsc_kit resco --preset recipe --out campaign/resco_recipe --jobs 1``) resumes
cell by cell across sessions. This writes the study's results from the cells it holds (the engine's layout,
its report marked "Incomplete" while cells are missing, ``summary.csv``, its README), copies them without
the cells into ``results/resco_recipe``, then rewrites the shipped fair table (``results/resco/beside_resco.csv``)
``results/resco/README.md`` and the findings of ``results/README.md``. Nothing is retrained or re-evaluated.
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

from tsc_kit.sim.paths import SHIPPED_RESCO
from tsc_kit.studies import resco
from tsc_kit.studies.beside_resco import write_fair_table
from tsc_kit.studies.engine import write_results
from tsc_kit.studies.report import update_readme, write_report

SHIPPED = SHIPPED_RESCO.parent / "resco_recipe"

if __name__ == "__main__":
    campaign = Path(sys.argv[1] if len(sys.argv) > 1 else "campaign/resco_recipe")
    study = resco.resco_study("recipe")
    write_results(study, campaign)
    write_report(campaign)
    resco.write_summary(campaign)
    write_fair_table(campaign)
    resco.write_readme(campaign)
    shutil.rmtree(SHIPPED, ignore_errors=True)
    shutil.copytree(campaign, SHIPPED, ignore=shutil.ignore_patterns("cells"))
    write_fair_table(SHIPPED_RESCO)
    resco.write_readme(SHIPPED_RESCO)
    update_readme(SHIPPED_RESCO.parent / "README.md")  # the findings of results/README.md
    done = sum(1 for _ in (campaign / "cells").glob("*/cell.json"))
    print(f"{done} of {len(study.cells())} cells shipped into {SHIPPED}")
