"""The command line: ``python -m tsc_kit <command> ...``; ``python -m tsc_kit <command> --help``.

Commands are subparsers: each has an ``add_<command>(subparsers)`` that declares its options and
sets ``func``, the function that runs it with the parsed arguments.

    python -m tsc_kit evaluate max-pressure --traffic heterogeneous --seeds 0 1 2
    python -m tsc_kit evaluate max-pressure lqf fixed-time actuated --jobs 2 --markdown
"""

from __future__ import annotations

import argparse
import sys

from .controllers import CONTROLLERS
from .env import EVAL_SEEDS
from .experiments import add_reproduce
from .network_study import add_network
from .regimes import add_sweep
from .scenario import MIXES


def add_evaluate(subparsers) -> None:
    """The ``evaluate`` command: evaluate policies, print each episode and the Table I summary."""
    p = subparsers.add_parser(
        "evaluate", help="evaluate controllers or saved models over seeds and print the table",
        description="Run one episode per seed for each POLICY and print one row per episode, then "
                    "the summary in the layout of the paper's Table I (mean ± std over seeds; with "
                    "--markdown, the best per metric in bold).")
    p.add_argument("policies", nargs="+", metavar="POLICY",
                   help=f"a controller ({', '.join(CONTROLLERS)}) or the path of a saved "
                        "stable-baselines3 DQN model (.zip); several may be given")
    p.add_argument("--traffic", choices=sorted(MIXES), default="homogeneous",
                   help="vehicle mix: cars only, or cars, trucks, buses and motorcycles (default: %(default)s)")
    p.add_argument("--seeds", nargs="+", type=int, default=list(EVAL_SEEDS), metavar="SEED",
                   help=f"demand seeds, one episode each (default: the evaluation seeds "
                        f"{EVAL_SEEDS[0]}..{EVAL_SEEDS[-1]}, disjoint from training seeds)")
    p.add_argument("--jobs", type=int, default=1,
                   help="processes running episodes in parallel; the results are the same as with 1 "
                        "(default: %(default)s; -1: every core)")
    p.add_argument("--episode-s", type=int, default=1000,
                   help="simulated seconds per episode (default: %(default)s, as in the paper)")
    p.add_argument("--net", default=None, metavar="NETWORK",
                   help="run on a shipped network of signals (arterial3, grid2x2): a controller per signal, "
                        "a model shared by all; the metrics are the network's (default: the kit's intersection)")
    p.add_argument("--markdown", action="store_true",
                   help="print the summary as a markdown table, the best per metric in **bold**")
    p.add_argument("--csv", metavar="FILE", help="also write the per-episode rows to FILE (CSV)")
    p.set_defaults(func=run_evaluate)


def run_evaluate(args: argparse.Namespace) -> int:
    import pandas as pd

    from .episode import as_policy
    from .evaluate import evaluate
    from .network import network_file
    from .tables import markdown_table, summary_table

    for policy in args.policies:  # every name is checked before any simulation starts
        as_policy(policy)
    where = {"net": args.net} if args.net else {}
    if args.net:
        network_file(args.net)  # an unknown network lists the shipped ones
    results = pd.concat([evaluate(policy, traffic=args.traffic, seeds=args.seeds, jobs=args.jobs,
                                  episode_s=args.episode_s, **where) for policy in args.policies],
                        ignore_index=True)
    with pd.option_context("display.width", 200, "display.max_columns", 20):
        print(results.to_string(index=False, float_format=lambda v: f"{v:.2f}"))
    print()
    table = summary_table(results, bold=args.markdown)  # ** is markdown's bold: plain text without it
    print(f"{args.traffic} traffic, {len(args.seeds)} seed(s), {args.episode_s} s episodes"
          + (f", network {args.net}" if args.net else ""))
    print(markdown_table(table) if args.markdown else table.to_string())
    if args.csv:
        results.to_csv(args.csv, index=False)
        print(f"wrote {args.csv}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The parser with every command; other modules add theirs as ``add_<command>(subparsers)``."""
    parser = argparse.ArgumentParser(prog="python -m tsc_kit",
                                     description="tsc_kit: deep RL for traffic signal control, from the shell.")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    add_evaluate(subparsers)
    add_reproduce(subparsers)
    add_sweep(subparsers)
    add_network(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Parse `argv` (default: the command line) and run the command; errors exit with status 2."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, FileNotFoundError, FileExistsError, TypeError) as error:
        parser.exit(2, f"{parser.prog} {args.command}: error: {error}\n")


if __name__ == "__main__":
    sys.exit(main())
