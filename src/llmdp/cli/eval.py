"""`llmdp eval`: run an agent on every game of a split, resumably, and print the paper's table.

`--seeds 1-3` plays one run per seed (each in its own folder: ``<out>/s<seed>`` with --out,
else the default name, which ends in the seed) and then prints the report over them.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from llmdp.config import DEFAULTS, RunConfig, add_run_options
from llmdp.errors import ConfigError


class _Unset(int):
    """The default --seed, told apart from a --seed the user gave (argparse gives plain ints)."""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from llmdp.run.sweep import SEEDS_HELP

    add_run_options(parser)
    parser.set_defaults(seed=_Unset(DEFAULTS.seed))
    parser.add_argument("--seeds", default=None, metavar="LIST",
                        help=f"one run per seed ({SEEDS_HELP}), each in its own folder "
                        "(<out>/s<seed> with --out), then the report over them (default: "
                        "the one run of --seed)")


def main(args: argparse.Namespace) -> int:
    from llmdp.run.run import run

    if args.seeds is None:
        return run(RunConfig.from_args(_with(args, seed=int(args.seed))))
    return sweep(args)


def sweep(args: argparse.Namespace) -> int:
    """`--seeds`: one configuration per seed, every one checked before the first runs."""
    from llmdp.console import LogConsole
    from llmdp.run.sweep import parse_seeds, report, run_all

    if not isinstance(args.seed, _Unset):
        raise ConfigError("--seed and --seeds both choose seeds: pass one of them")
    out = Path(args.out) if args.out else None
    configs = [RunConfig.from_args(_with(args, seed=seed,
                                         out=str(out / f"s{seed}") if out else None))
               for seed in parse_seeds(args.seeds)]
    console = LogConsole()
    code = run_all(configs, console)
    if code != 130:
        report([c.out for c in configs], console, markdown=out / "report.md" if out else None)
    return code


def _with(args: argparse.Namespace, **changes: object) -> argparse.Namespace:
    return argparse.Namespace(**{**vars(args), **changes})
