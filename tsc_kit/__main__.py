"""The command line: ``python -m tsc_kit <command> ...``; ``python -m tsc_kit <command> --help``.

Commands are subparsers: each has an ``add_<command>(subparsers)`` that declares its options and
sets ``func``, the function that runs it with the parsed arguments. Every command's ``--help``
shows the defaults of its options (:class:`DefaultsFormatter`).

    python -m tsc_kit lab                      # JupyterLab on the lessons (adds --allow-root for root)
    python -m tsc_kit evaluate max-pressure --traffic heterogeneous --seeds 0 1 2
    python -m tsc_kit evaluate max-pressure lqf fixed-time actuated --jobs 2 --markdown
    python -m tsc_kit evaluate green-wave --net arterial3     # or --net my.net.xml / my.sumocfg
    python -m tsc_kit challenge intersection my_controller.py:policy --name ada --phrase '...'
    python -m tsc_kit leaderboard class/ --phrase '...'
"""

from __future__ import annotations

import argparse
import difflib
import importlib
import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import pandas as pd

from .arguments import add_jobs, seed
from .classroom.challenge_cli import add_challenge, add_leaderboard
from .controllers import CONTROLLERS, GreenWave
from .env import EVAL_SEEDS
from .env_factory import is_network, scenario_env
from .evaluate import evaluate
from .network import NETWORKS
from .policies import as_policy
from .reporting.tables import markdown_table, summary_table
from .sim.demand import MIXES
from .sim.paths import PACKAGE
from .sim.resco_maps import MAPS as RESCO_MAPS
from .sim.resco_maps import resco_scenario
from .studies.experiments import add_reproduce
from .studies.network_study import add_network
from .studies.regimes import add_sweep
from .studies.resco import add_resco

CLUSTER_EXTRA = "pip install 'tsc_kit[cluster]'"  # Dask and distributed, for --scheduler
LESSONS = PACKAGE.parent / "notebooks"  # the lessons, in a clone of the kit
FIRST_LESSON = "00_welcome.ipynb"


class DefaultsFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """``--help`` with every option's default (not for flags, options without one, or a help that
    already says it)."""

    def _get_help_string(self, action):
        if action.default in (None, False) or "default" in (action.help or ""):
            return action.help
        return super()._get_help_string(action)


class Parser(argparse.ArgumentParser):
    """An ArgumentParser whose help shows the defaults (every subcommand is one)."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", DefaultsFormatter)
        super().__init__(*args, **kwargs)


# ----------------------------------------------------------------------------- evaluate
def add_evaluate(subparsers) -> None:
    """The ``evaluate`` command: evaluate policies, print each episode and the Table I summary."""
    p = subparsers.add_parser(
        "evaluate", help="evaluate controllers or saved models over seeds and print the table",
        description="Run one episode per seed for each POLICY and print one row per episode, then "
                    "the summary in the layout of the paper's Table I (mean ± std over seeds; with "
                    "--markdown, the best per metric in bold).")
    p.add_argument("policies", nargs="+", metavar="POLICY",
                   help=f"a controller ({', '.join(CONTROLLERS)}) or the path of a saved "
                        "stable-baselines3 model (.zip); several may be given")
    p.add_argument("--traffic", choices=sorted(MIXES), default=None,
                   help="vehicle mix of the kit's generated demand: cars only, or cars, trucks, buses and "
                        "motorcycles (default: homogeneous; not with a .sumocfg, whose route files bring "
                        "their own vehicles)")
    p.add_argument("--seeds", nargs="+", type=seed, default=list(EVAL_SEEDS), metavar="SEED",
                   help=f"demand seeds (whole numbers >= 0), a list, one episode each (default: the evaluation "
                        f"seeds {EVAL_SEEDS[0]}..{EVAL_SEEDS[-1]}, disjoint from training seeds)")
    add_jobs(p, "processes running episodes in parallel; the results are the same as with 1 "
                "(default: %(default)s; -1: every core)")
    p.add_argument("--episode-s", type=int, default=None,
                   help="simulated seconds per episode (default: 1000 as in the paper; a RESCO map's hour, 3600)")
    p.add_argument("--net", default=None, metavar="NET",
                   help=f"where to run: a shipped network of signals ({', '.join(sorted(NETWORKS))}; a controller "
                        "per signal, a model shared by all, the network's metrics), a RESCO map "
                        f"({', '.join(RESCO_MAPS)}; pip install 'tsc_kit[resco]'), the path of a SUMO net "
                        "(.net.xml) or of a SUMO configuration (.sumocfg) (default: the kit's intersection)")
    p.add_argument("--markdown", action="store_true",
                   help="print the summary as a markdown table, the best per metric in **bold**")
    p.add_argument("--csv", metavar="FILE", help="also write the per-episode rows to FILE (CSV)")
    p.set_defaults(func=run_evaluate)


def scenario_options(net: str | None, traffic: str | None = None) -> dict:
    """The keywords of :func:`tsc_kit.evaluate` for ``--net`` (and ``--traffic``), checked: a shipped
    network name -> ``net=``, a ``.sumocfg`` -> ``sumocfg=``, a ``.net.xml`` -> ``net_file=``. Errors
    name the command line's options."""
    options = {} if traffic is None else {"traffic": traffic}
    if net is None:
        return options
    if net in NETWORKS:
        return {**options, "net": net}
    if net in RESCO_MAPS:
        if traffic is not None:
            raise ValueError(f"--traffic {traffic}: RESCO's {net} brings its own vehicles in its route file. "
                             "Leave --traffic out.")
        return resco_scenario(net)
    path = Path(net).expanduser()
    if net.endswith(".sumocfg") or net.endswith(".xml"):
        if not path.is_file():
            raise FileNotFoundError(f"--net {net}: no such file. Give the path of an existing .net.xml or .sumocfg, "
                                    f"or a shipped network: {', '.join(sorted(NETWORKS))}.")
        if net.endswith(".sumocfg"):
            if traffic is not None:
                raise ValueError(f"--traffic {traffic} sets the mix of the kit's own generated demand; {path.name} "
                                 "brings its own vehicles and types in its route files. Leave --traffic out.")
            return {**options, "sumocfg": str(path.resolve())}
        return {**options, "net_file": str(path.resolve())}
    close = difflib.get_close_matches(net, [*NETWORKS, *RESCO_MAPS], n=1)
    hint = f" (did you mean {close[0]!r}?)" if close else ""
    raise ValueError(f"--net {net}: not a shipped network{hint} nor a .net.xml or .sumocfg file. Choose one of "
                     f"{', '.join(sorted(NETWORKS))}, a RESCO map ({', '.join(RESCO_MAPS)}), or give the path of a "
                     "SUMO net (.net.xml) or configuration (.sumocfg).")


def check_evaluate(args: argparse.Namespace) -> dict:
    """Every argument of ``evaluate`` checked before any simulation starts; the scenario's keywords."""
    for policy in args.policies:
        as_policy(policy)  # an unknown name lists the controllers
    if len(set(args.seeds)) != len(args.seeds):
        raise ValueError(f"--seeds {' '.join(map(str, args.seeds))} repeats a seed: each seed is one "
                         "(deterministic) episode; give each once.")
    if args.episode_s is not None and args.episode_s <= 0:
        raise ValueError(f"--episode-s {args.episode_s}: give the simulated seconds of an episode, > 0 "
                         "(1000 as in the paper).")
    if args.csv and not Path(args.csv).expanduser().resolve().parent.is_dir():
        raise FileNotFoundError(f"--csv {args.csv}: the folder {Path(args.csv).parent} does not exist; "
                                "create it first, or write the CSV elsewhere.")
    where = scenario_options(args.net, args.traffic)
    if "green-wave" in args.policies and is_network(where):
        check_green_wave(args.net, where)
    return where


def check_green_wave(net: str, where: dict) -> None:
    """A green wave needs one cycle at every signal; the command line runs Webster's plans, so say so
    in its terms before any episode runs (the net is read, SUMO does not start)."""
    env = scenario_env(**where)
    try:
        cycles = GreenWave().cycles(env)
    finally:
        env.close()
    if len(cycles) > 1:
        others = ", ".join(c for c in CONTROLLERS if c != "green-wave")
        raise ValueError(f"green-wave --net {net}: a green wave runs one cycle at every signal, and Webster's plans "
                         f"for the signals of {net} have cycles of {', '.join(map(str, cycles))} s. Choose another "
                         f"controller for this net ({others}); green-wave runs on {', '.join(sorted(NETWORKS))}.")


def run_evaluate(args: argparse.Namespace) -> int:
    where = check_evaluate(args)  # every name is checked before any simulation starts
    if args.episode_s is not None or "episode_s" not in where:
        where["episode_s"] = args.episode_s or 1000
    results = pd.concat([evaluate(policy, seeds=args.seeds, jobs=args.jobs, **where).rows
                         for policy in args.policies], ignore_index=True)
    with pd.option_context("display.width", 200, "display.max_columns", 20):
        print(results.to_string(index=False, float_format=lambda v: f"{v:.2f}"))
    print()
    table = summary_table(results, bold=args.markdown, extra=("backlog",))  # **: markdown's bold, none in plain text
    traffic = ", ".join(str(t) for t in results["traffic"].unique())
    print(f"{traffic} traffic, {len(args.seeds)} seed(s), {where['episode_s']} s episodes"
          + (f", network {args.net}" if args.net else ""))
    print(markdown_table(table) if args.markdown else table.to_string())
    spread = "mean ± std over the seeds' episodes" if len(args.seeds) > 1 else "one episode per method: no ± (std)"
    print(f"{spread}; Backlog: vehicles whose departure time had come but that never entered (a policy that "
          "keeps them out looks better on waiting and travel time)"
          + ("; best per column in bold" if args.markdown else ""))
    if args.csv:
        results.to_csv(args.csv, index=False)
        print(f"wrote {args.csv}")
    return 0


# ----------------------------------------------------------------------------- lab
def add_lab(subparsers) -> None:
    """The ``lab`` command: JupyterLab on the lessons, as a normal user or as root in a container."""
    p = subparsers.add_parser(
        "lab", help="start JupyterLab on the lessons (notebooks/), opening lesson 00",
        description="Start JupyterLab with the lessons folder as its root and lesson 00 open. As root (in a "
                    "container) it adds --allow-root, which JupyterLab otherwise demands. Any other option "
                    "is passed to JupyterLab, e.g. python -m tsc_kit lab --no-browser --ip=0.0.0.0 --port=8888.",
        allow_abbrev=False)
    p.add_argument("--dir", default=None, metavar="FOLDER",
                   help=f"the lessons folder (default: {LESSONS}, the clone's notebooks/)")
    p.add_argument("--dry-run", action="store_true", help="print the JupyterLab command instead of running it")
    p.set_defaults(func=run_lab)


def lab_command(folder: str | Path | None = None, extra: list[str] | tuple = (), *,
                root: bool | None = None) -> list[str]:
    """The argv that starts JupyterLab on the lessons `folder` (default :data:`LESSONS`) with lesson 00
    open; ``--allow-root`` when running as root (`root`: None asks ``os.geteuid()``); `extra` goes to
    JupyterLab as given."""
    folder = Path(folder if folder is not None else LESSONS).expanduser().resolve()
    if not folder.is_dir():
        raise FileNotFoundError(f"no lessons folder at {folder}: the lessons are the notebooks/ folder of a clone "
                                "of the kit (git clone, then run python -m tsc_kit lab inside it), or pass --dir "
                                "FOLDER with the folder that holds the lesson notebooks.")
    if root is None:
        root = hasattr(os, "geteuid") and os.geteuid() == 0
    command = [sys.executable, "-m", "jupyterlab", f"--ServerApp.root_dir={folder}"]
    if (folder / FIRST_LESSON).is_file():
        command.append(f"--LabApp.default_url=/lab/tree/{FIRST_LESSON}")
    if root and "--allow-root" not in extra:
        command.append("--allow-root")
    return command + list(extra)


def run_lab(args: argparse.Namespace) -> int:
    command = lab_command(args.dir, args.extra)
    if args.dry_run:
        print(" ".join(command))
        return 0
    if importlib.util.find_spec("jupyterlab") is None:
        raise FileNotFoundError("JupyterLab is not installed: pip install jupyterlab (or pip install -r "
                                "environment.txt, which has it).")
    return start_lab(command)


def start_lab(command: list[str]) -> int:
    """Run JupyterLab so that stopping this command stops it. On POSIX this process becomes JupyterLab
    (exec: the same process id), so a kill, Ctrl-C or a closed terminal reaches JupyterLab itself and
    nothing is left behind; elsewhere a child process, stopped with this one."""
    sys.stdout.flush()
    sys.stderr.flush()
    if os.name == "posix":
        os.execv(command[0], command)  # does not return
    child = subprocess.Popen(command)
    try:
        return child.wait()
    except KeyboardInterrupt:  # Ctrl-C stops JupyterLab, and this command with it
        return 0
    finally:
        if child.poll() is None:
            child.terminate()
            child.wait()


# ----------------------------------------------------------------------------- the parser
def build_parser() -> argparse.ArgumentParser:
    """The parser with every command; other modules add theirs as ``add_<command>(subparsers)``."""
    parser = Parser(prog="python -m tsc_kit",
                    description="tsc_kit: deep RL for traffic signal control, from the shell. "
                                "python -m tsc_kit COMMAND --help explains a command.")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", required=True, parser_class=Parser)
    add_lab(subparsers)
    add_evaluate(subparsers)
    add_reproduce(subparsers)
    add_sweep(subparsers)
    add_network(subparsers)
    add_resco(subparsers)
    add_challenge(subparsers)
    add_leaderboard(subparsers)
    return parser


def missing_extra(args: argparse.Namespace) -> str | None:
    """The one-line install advice if `args` need an optional extra that is not installed, else None."""
    if getattr(args, "scheduler", None):
        for module in ("dask", "distributed"):
            try:
                importlib.import_module(module)
            except ImportError:
                return f"--scheduler needs Dask ({module} is not installed): {CLUSTER_EXTRA}"
    return None


def main(argv: list[str] | None = None) -> int:
    """Parse `argv` (default: the command line) and run the command; errors exit with status 2."""
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if args.command == "lab":
        args.extra = extra  # JupyterLab's own options, passed on
    elif extra:
        parser.error(f"unrecognized arguments: {' '.join(extra)}")
    prefix = f"{parser.prog} {args.command}: error:"
    advice = missing_extra(args)  # before the command writes anything
    if advice:
        parser.exit(2, f"{prefix} {advice}\n")
    try:
        return args.func(args)
    except ModuleNotFoundError as error:  # an optional extra that the command imports itself
        module = (error.name or "").split(".")[0]
        if module in ("dask", "distributed"):
            parser.exit(2, f"{prefix} {module} is not installed, an optional extra: {CLUSTER_EXTRA}\n")
        raise
    except (ValueError, FileNotFoundError, FileExistsError, TypeError) as error:
        parser.exit(2, f"{prefix} {error}\n")


if __name__ == "__main__":
    sys.exit(main())
