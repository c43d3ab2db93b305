"""The challenge from the shell: ``python -m tsc_kit challenge`` scores, ``python -m tsc_kit leaderboard`` ranks.

    export TSC_KIT_PHRASE='blue tram at noon'      # the teacher's phrase (or --phrase)
    python -m tsc_kit challenge intersection max-pressure --name ada
    python -m tsc_kit challenge intersection my_controller.py:policy --name ada --out class/ada.json
    python -m tsc_kit challenge intersection-x1.3 my_reward.py:reward --kind reward --name ada
    python -m tsc_kit challenge cologne1 my_model.zip --name ada
    python -m tsc_kit leaderboard class/
"""

from __future__ import annotations

import argparse
import importlib.util
import os
from pathlib import Path

from . import challenge as ch

PHRASE_VAR = "TSC_KIT_PHRASE"  # the phrase from the environment: it stays out of the shell's history


def load_submission(text: str):
    """``file.py:name`` -> that function of the file; anything else as given (a controller or reward name,
    a .zip)."""
    if ":" not in text or not text.split(":")[0].endswith(".py"):
        return text
    file, name = text.rsplit(":", 1)
    if not Path(file).is_file():
        raise FileNotFoundError(f"{text}: no file {file}. Give FILE.py:FUNCTION, e.g. my_controller.py:policy.")
    spec = importlib.util.spec_from_file_location(Path(file).stem, file)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    if not callable(getattr(module, name, None)):
        functions = [k for k, v in vars(module).items() if callable(v) and not k.startswith("_")]
        raise ValueError(f"{text}: {file} has no function {name!r}; it has {functions}.")
    return getattr(module, name)


def phrase(args: argparse.Namespace) -> str:
    text = args.phrase if args.phrase is not None else os.environ.get(PHRASE_VAR)
    if not text or not text.strip():
        raise ValueError(f"the teacher's secret phrase is missing: pass --phrase '...' or set {PHRASE_VAR} "
                         "(it chooses the demands of the scoring).")
    return text


def add_challenge(subparsers) -> None:
    p = subparsers.add_parser(
        "challenge", help="score a controller, a reward or a saved model on a challenge's secret demands",
        description="Score SUBMISSION on SCENARIO over demands chosen by the teacher's secret phrase, beside the "
                    "bars to beat (Webster's fixed time, Max Pressure, the best agent the kit ships), print the "
                    "score (delay per vehicle, backlog beside it), and write the submission file (JSON) and its "
                    "bar chart (PNG). Lesson 10.")
    p.add_argument("scenario", metavar="SCENARIO", help=f"one of {', '.join(ch.SCENARIOS)}")
    p.add_argument("submission", metavar="SUBMISSION",
                   help="a controller name (max-pressure, ...), FILE.py:FUNCTION (a controller snapshot -> green, or "
                        "a reward f(now, before)), a reward name, or a saved model (.zip)")
    p.add_argument("--name", required=True, help="the student's (or team's) name on the leaderboard")
    p.add_argument("--phrase", default=None, help=f"the teacher's secret phrase (default: ${PHRASE_VAR})")
    p.add_argument("--kind", choices=("controller", "reward", "model"), default=None,
                   help="what SUBMISSION is (default: guessed; a one-argument reward needs --kind reward)")
    p.add_argument("--out", default=None, metavar="FILE.json",
                   help="the submission file (default: NAME_SCENARIO.json here); its chart beside it (.png)")
    p.set_defaults(func=run_challenge)


def run_challenge(args: argparse.Namespace) -> int:
    ch.check_scenario(args.scenario)  # before the submission's file runs
    result = ch.score(load_submission(args.submission), args.scenario, phrase(args), name=args.name,
                      kind=args.kind, out=args.out)
    figure = result.path.with_suffix(".png")
    result.figure.savefig(figure, dpi=120)
    print(result.summary())
    print(f"bar chart: {figure}")
    return 0


def add_leaderboard(subparsers) -> None:
    p = subparsers.add_parser(
        "leaderboard", help="rank a class's challenge submission files",
        description="Rank the submission files (*.json) in FOLDER by scenario, the lowest delay per vehicle "
                    "first, after checking each (refused: an edited file, another phrase, other demands). Lesson 10.")
    p.add_argument("folder", metavar="FOLDER", help="the folder of the class's submission files")
    p.add_argument("--phrase", default=None, help=f"the teacher's secret phrase (default: ${PHRASE_VAR})")
    p.add_argument("--figure", default=None, metavar="FILE.png", help="also save the leaderboard's figure")
    p.set_defaults(func=run_leaderboard)


def run_leaderboard(args: argparse.Namespace) -> int:
    board = ch.leaderboard(args.folder, phrase(args), plot=args.figure is not None)
    print(board)
    if args.figure:
        board.figure.savefig(args.figure, dpi=120)
        print(f"figure: {args.figure}")
    return 0
