"""`llmdp data`: make an environment's games ahead of time or check that they are there, or
rebuild one of its shipped data files from train games.

    llmdp data --env ENV [--split SPLIT] [--preset NAME | --settings SPEC] [--data DIR]
               [--workers W]
    llmdp data --env ENV --rebuild NAME [--seed N] [--data DIR] [--out PATH]

Each environment owns what this means (`Environment.describe_data`, `Environment.rebuild`):
one that generates its games makes the split's missing ones (in parallel, with a progress
bar) so that a later run starts at once; one whose games are downloaded counts them.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from llmdp.config import DEFAULTS
from llmdp.console import LogConsole
from llmdp.errors import ConfigError
from llmdp.registry import ENVIRONMENTS


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--env", default=DEFAULTS.env, choices=ENVIRONMENTS.names(),
                        help="environment")
    parser.add_argument("--split", default=None,
                        help="split to make or check (default: for an environment that makes "
                             "its games its default split, else every split present)")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--preset", default=None, metavar="NAME",
                       help="the games' settings preset, for an environment that has them "
                            "(as --settings; default: the environment's default preset)")
    group.add_argument("--settings", default=None, metavar="SPEC",
                       help="the games' settings: a preset name or the environment's own "
                            "options (default: its default preset)")
    parser.add_argument("--data", default=None,
                        help="data folder (default: the environment's own, as `llmdp eval` "
                             "uses it)")
    parser.add_argument("--workers", type=int, default=None,
                        help="generation processes, for an environment that makes its games "
                             "(default: min(2, cores))")
    parser.add_argument("--rebuild", default=None, metavar="NAME",
                        help="rebuild one of the environment's shipped data files from train "
                             "games (e.g. react-examples; an unknown NAME lists them) (default: "
                             "none: make or check the games)")
    parser.add_argument("--seed", type=int, default=None,
                        help="--rebuild's seed (default: the one the shipped file was built "
                             "with)")
    parser.add_argument("--out", default=None,
                        help="--rebuild's output (default: over the shipped file)")


def main(args: argparse.Namespace) -> int:
    console = LogConsole(highlight=False)
    environment = ENVIRONMENTS.get(args.env)
    if args.rebuild is None:
        for name in ("seed", "out"):
            if getattr(args, name) is not None:
                raise ConfigError(f"--{name} is an option of --rebuild: add --rebuild NAME, "
                                  f"or drop --{name}")
        line = environment.describe_data(args.split, args.data,
                                         args.settings or args.preset or "", args.workers)
        console.print(line, soft_wrap=True, markup=False)
        return 0
    for name in ("split", "preset", "settings", "workers"):
        if getattr(args, name) is not None:
            raise ConfigError(f"--rebuild reads the train games it needs: drop --{name}")
    out = Path(args.out) if args.out else None
    for line in environment.rebuild(args.rebuild, args.data, out, args.seed):
        console.print(line, soft_wrap=True, markup=False)
    return 0
