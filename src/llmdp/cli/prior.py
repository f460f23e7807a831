"""`llmdp prior`: fit an environment's location prior on train games, or show what it believes.

    llmdp prior fit [--env ENV] --split train [--force] [--out FILE] [--alpha A]
    llmdp prior show [--env ENV] mug [--scene "cabinet 1, countertop 1, ..."] [--top K]

Fitting on any split but train would leak evaluation games into the agent, so it is refused
unless --force is given (for experiments only; never ship such a file).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from rich.console import Console

from llmdp.config import DEFAULTS
from llmdp.console import LogConsole
from llmdp.registry import ENVIRONMENTS

TRAIN = "train"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="prior_command", required=True, metavar="ACTION")
    fit = sub.add_parser("fit", help="count where items start in a split's games and write the "
                                     "prior file", description="fit the location prior")
    fit.add_argument("--env", default=DEFAULTS.env, choices=ENVIRONMENTS.names(),
                     help="whose prior to fit")
    fit.add_argument("--split", default=TRAIN,
                     help="games to learn from (only train games, unless --force; the "
                          "environment's splits, as `llmdp list` shows them)")
    fit.add_argument("--settings", default="",
                     help="the games' settings preset, for an environment that has them "
                          "(default: its default)")
    fit.add_argument("--force", action="store_true",
                     help="allow a split other than train (leaks evaluation games: never ship it)")
    fit.add_argument("--data", default=None,
                     help="data folder (default: the environment's own, as `llmdp eval` uses "
                          "it)")
    fit.add_argument("--out", default=None,
                     help="file to write (default: the environment's shipped prior file)")
    fit.add_argument("--alpha", type=float, default=None,
                     help="smoothing strength, for a prior that has one (default: chosen by "
                          "held-out likelihood on the split, grouped by floor plan)")
    fit.add_argument("--limit", type=int, default=None,
                     help="only the first K games by name (default: every game)")
    show = sub.add_parser("show", help="print where the prior looks for an item class",
                          description="print the prior's receptacle ranking for an item class")
    fit.set_defaults(_parser=fit)
    show.add_argument("--env", default=DEFAULTS.env, choices=ENVIRONMENTS.names(),
                      help="whose prior to show")
    show.add_argument("item", help="item class, e.g. mug or alarmclock")
    show.add_argument("--scene", default=None,
                      help="comma-separated receptacles of a scene (default: one of each class)")
    show.add_argument("--top", type=int, default=10, help="rows to print")
    show.add_argument("--file", default=None, help="prior file (default: the shipped one)")
    show.set_defaults(_parser=show)


def fit_command(args: argparse.Namespace, console: Console) -> int:
    """Fit the chosen environment's prior (`Environment.fit_prior`) and say what was written."""
    environment = ENVIRONMENTS.get(args.env)
    out = Path(args.out) if args.out else None
    for line in environment.fit_prior(args.split, args.data, args.settings, out,
                                      alpha=args.alpha, limit=args.limit, force=args.force):
        console.print(line, markup=False, highlight=False)
    return 0


def show_command(args: argparse.Namespace, console: Console) -> int:
    """Print the chosen environment's ranking of places for one item (`Environment.show_prior`)."""
    console.print(ENVIRONMENTS.get(args.env).show_prior(args.item, args.scene, args.top, args.file))
    return 0


def main(args: argparse.Namespace) -> int:
    console = LogConsole()
    if args.prior_command == "fit":
        return fit_command(args, console)
    return show_command(args, console)
