"""Extract RESCO's own learning curves into results/resco/resco_curves.csv (tsc_kit.studies.beside_resco).

    python results/migrations/extract_resco_curves.py PATH/TO/RESCO/resco_benchmark/utils/avg_timeLoss.py

The file is RESCO's (github.com/Pi-Star-Lab/RESCO, commit fc65e91): per method and map, the average delay of
each training episode (the mean over its trials) and its spread; the methods of KEPT are kept. It is read as
data, never executed.
"""

from __future__ import annotations

import sys

from tsc_kit.studies.beside_resco import CURVES, KEPT, read_resco_curves

if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    curves = read_resco_curves(sys.argv[1])
    curves = curves[curves["resco_method"].isin(KEPT)]  # the methods the fair table sets beside the kit's
    curves.round(4).to_csv(CURVES, index=False)
    print(f"{len(curves)} rows, {curves.groupby(['map', 'resco_method']).ngroups} curves -> {CURVES}")
