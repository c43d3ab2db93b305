"""How long each lesson takes in class mode: the durations of the teacher's guide (notebooks/README.md).

Each lesson runs alone, one after the other, from its own folder, with `jupyter nbconvert --execute`
(no TSC_KIT_FAST; the executed copies go to --out, the committed notebooks stay clean). A cell that
raises is reported, and the lesson runs on to its end. Prints the
guide's table rows, the date and the load average:

    python benchmarks/time_lessons.py [--out /tmp/classmode] [LESSON ...]
"""

import argparse
import datetime
import json
import os
import subprocess
import sys
import time
from pathlib import Path

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("lessons", nargs="*", help="lesson numbers (default: every lesson)")
    parser.add_argument("--out", default="/tmp/classmode", help="where the executed copies go")
    parser.add_argument("--timeout-s", type=int, default=600, help="give a lesson up after this long")
    args = parser.parse_args()
    env = {k: v for k, v in os.environ.items() if k != "TSC_KIT_FAST"}
    print(f"{datetime.date.today()}, load average {os.getloadavg()[0]:.1f} at the start")
    for path in sorted(NOTEBOOKS.glob("*.ipynb")):
        if args.lessons and path.name[:2] not in args.lessons:
            continue
        for attempt in (1, 2):  # nbconvert can wait forever on an idle kernel (a lost message): once more
            start = time.perf_counter()
            try:
                subprocess.run([sys.executable, "-m", "jupyter", "nbconvert", "--to", "notebook", "--execute",
                                "--ExecutePreprocessor.timeout=-1", "--allow-errors",
                                "--output-dir", args.out, str(path)],
                               check=True, env=env, capture_output=True, timeout=args.timeout_s)
                break
            except subprocess.TimeoutExpired:
                print(f"{path.name[:2]}  no answer after {args.timeout_s} s (attempt {attempt})", flush=True)
        else:
            continue
        minutes = (time.perf_counter() - start) / 60
        errors = [o["ename"] for c in json.loads((Path(args.out) / path.name).read_text())["cells"]
                  for o in c.get("outputs", []) if o.get("output_type") == "error"]
        print(f"{path.name[:2]}  {minutes:.1f} min" + (f"  (cells raised {errors})" if errors else ""), flush=True)
    print(f"load average {os.getloadavg()[0]:.1f} at the end")


if __name__ == "__main__":
    main()
