"""The command line's shared options and argument types: every command spells a seed, a count and
``--jobs`` the same way, and a bad value is refused while parsing, before anything runs, with a message
in the command line's terms (``argument --seeds: -1 is not a seed ...``)."""

from __future__ import annotations

import argparse

JOBS_HELP = "processes running at a time on this machine (default: %(default)s; -1: every core)"


def seed(text: str) -> int:
    """A seed: a whole number >= 0."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a seed: give whole numbers >= 0, e.g. 0 1 2") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"{value} is not a seed: a seed is a whole number >= 0 (numpy and SUMO "
                                         f"take no negative seed), e.g. {-value}")
    return value


def count(what: str):
    """The type of a count of `what` (a whole number >= 1)."""
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            value = None
        if value is None or value < 1:
            raise argparse.ArgumentTypeError(f"{text}: give the number of {what}, a whole number >= 1")
        return value
    parse.__name__ = what  # argparse names the type in its own messages
    return parse


def jobs(text: str) -> int:
    """``--jobs``: a number of processes >= 1, or -1 for every core."""
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1 and value != -1:
        raise argparse.ArgumentTypeError(f"{text}: give a number of processes >= 1, or -1 for every core")
    return value


def add_jobs(parser: argparse.ArgumentParser, help: str = JOBS_HELP) -> None:
    """``--jobs`` as every command takes it."""
    parser.add_argument("--jobs", type=jobs, default=1, metavar="N", help=help)
