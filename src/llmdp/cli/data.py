"""`llmdp data`: make an environment's games ahead of time, or check that they are there.

    llmdp data --env tw-cooking --split test [--preset hard | --settings SPEC] [--data DIR]
               [--workers W]
    llmdp data --env alfworld [--split valid_unseen] [--data DIR]

CookingWorld's games are generated on first use anyway; this makes a whole split at once (in
parallel, with a progress bar) so that a later run starts at once. ALFWorld's games are
downloaded, not made: for it the command only checks the data folder.
"""

from __future__ import annotations

import argparse
import time

from rich.console import Console

from llmdp.config import DEFAULTS
from llmdp.console import LogConsole
from llmdp.errors import ConfigError, DataError

ENVS = ("alfworld", "tw-cooking")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    from llmdp.envs.tw_cooking.settings import DEFAULT_PRESET, PRESETS, SETTINGS_HELP, SPLIT_HELP

    parser.add_argument("--env", default=DEFAULTS.env, choices=ENVS, help="environment")
    parser.add_argument("--split", default=None,
                        help=f"split to make (tw-cooking: {SPLIT_HELP}) or check (alfworld) "
                             "(default: tw-cooking's test; for alfworld every split present)")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--preset", default=None, choices=list(PRESETS),
                       help=f"tw-cooking settings preset (default {DEFAULT_PRESET})")
    group.add_argument("--settings", default=None, metavar="SPEC",
                       help=f"tw-cooking custom settings: {SETTINGS_HELP} (default: the "
                            "preset's)")
    parser.add_argument("--data", default=None,
                        help="data folder (default: for tw-cooking $LLMDP_TW_COOKING, else "
                             "~/.cache/llmdp/tw-cooking; for alfworld $ALFWORLD_DATA, else "
                             "~/.cache/alfworld)")
    parser.add_argument("--workers", type=int, default=None,
                        help="tw-cooking generation processes (default: min(2, cores))")


def main(args: argparse.Namespace) -> int:
    console = LogConsole(highlight=False)
    if args.env == "alfworld":
        if args.preset or args.settings or args.workers is not None:
            raise ConfigError("--preset, --settings and --workers are tw-cooking options: "
                              "ALFWorld's games are downloaded, not generated")
        return check_alfworld(args, console)
    return make_tw_cooking(args, console)


def make_tw_cooking(args: argparse.Namespace, console: Console) -> int:
    """Generate what is missing of one split, then say where it is and how long it took."""
    from llmdp.envs.tw_cooking.games import list_games, settings_folder
    from llmdp.envs.tw_cooking.generate import is_complete, seed_folder
    from llmdp.envs.tw_cooking.settings import (
        DEFAULT_PRESET,
        DEFAULT_SPLIT,
        parse_settings,
        settings_name,
        split_seeds,
    )

    settings = parse_settings(args.settings or args.preset or DEFAULT_PRESET)
    split = args.split or DEFAULT_SPLIT
    seeds = split_seeds(split)
    folder = settings_folder(settings, args.data)
    missing = sum(not is_complete(seed_folder(folder, seed)) for seed in seeds)
    start = time.perf_counter()
    games = list_games(split, args.data, settings, workers=args.workers)
    wall = time.perf_counter() - start
    made = f"generated {missing} in {wall:.1f} s" if missing else "all were there already"
    console.print(f"tw-cooking {settings_name(settings)} ({settings.flags()}) split {split}: "
                  f"{len(games)} game{'s' * (len(games) != 1)}, seeds {describe_seeds(seeds)}, "
                  f"in {folder} ({made})", soft_wrap=True)
    return 0


def check_alfworld(args: argparse.Namespace, console: Console) -> int:
    """ALFWorld's data comes from `alfworld-download`: count what the folder holds."""
    from llmdp.registry import ENVIRONMENTS

    environment = ENVIRONMENTS.get("alfworld")
    folder = environment.data_folder(args.data)
    counts = {}
    for split in [args.split] if args.split else environment.splits:
        try:
            counts[split] = len(environment.list_games(split, args.data))
        except DataError:
            if args.split:
                raise
    listed = ", ".join(f"{split} {n} games" for split, n in counts.items()) or "no splits"
    console.print(f"alfworld: games are downloaded, not generated (`alfworld-download`, or "
                  f"--data DIR / $ALFWORLD_DATA); {folder} holds {listed}", soft_wrap=True)
    return 0


def describe_seeds(seeds: list[int]) -> str:
    """[1, 2, 3, 7] -> "1-3,7"."""
    runs: list[list[int]] = []
    for seed in seeds:
        if runs and seed == runs[-1][1] + 1:
            runs[-1][1] = seed
        else:
            runs.append([seed, seed])
    return ",".join(str(a) if a == b else f"{a}-{b}" for a, b in runs)
