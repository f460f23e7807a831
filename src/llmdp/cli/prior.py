"""`llmdp prior`: fit ALFWorld's location prior on train games, or show what it believes.

    llmdp prior fit --split train [--force] [--out FILE] [--alpha A]
    llmdp prior show mug [--scene "cabinet 1, countertop 1, ..."] [--top K]

Fitting on any split but train would leak evaluation games into the agent, so it is refused
unless --force is given (for experiments only; never ship such a file).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from rich.console import Console
from rich.table import Table

from llmdp.console import LogConsole
from llmdp.envs.alfworld import priors
from llmdp.envs.alfworld.games import SPLITS, list_games, read_game_file
from llmdp.envs.alfworld.names import to_pddl
from llmdp.envs.alfworld.vocabulary import class_of, receptacle_types
from llmdp.errors import ConfigError
from llmdp.files import write_text_atomically

TRAIN = "train"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="prior_command", required=True, metavar="ACTION")
    fit = sub.add_parser("fit", help="count where items start in a split's games and write the "
                                     "prior file", description="fit the location prior")
    fit.add_argument("--env", default="alfworld", choices=["alfworld", "tw-cooking"],
                     help="whose prior to fit")
    fit.add_argument("--split", default=TRAIN,
                     help=f"games to learn from (only train, unless --force; ALFWorld: one of "
                          f"{', '.join(SPLITS)}; tw-cooking: train or seeds:A-B)")
    fit.add_argument("--settings", default="",
                     help="tw-cooking: the games' settings preset (default: hard)")
    fit.add_argument("--force", action="store_true",
                     help="allow a split other than train (leaks evaluation games: never ship it)")
    fit.add_argument("--data", default=None,
                     help="data folder (default: for alfworld $ALFWORLD_DATA, else "
                          "~/.cache/alfworld; for tw-cooking $LLMDP_TW_COOKING, else "
                          "~/.cache/llmdp/tw-cooking)")
    fit.add_argument("--out", default=None,
                     help=f"file to write (default: the shipped {priors.default_path()})")
    fit.add_argument("--alpha", type=float, default=None,
                     help="smoothing strength (default: chosen by held-out likelihood on the "
                          "split, grouped by floor plan)")
    fit.add_argument("--limit", type=int, default=None,
                     help="only the first K games by name (default: every game)")
    show = sub.add_parser("show", help="print where the prior looks for an item class",
                          description="print the prior's receptacle ranking for an item class")
    fit.set_defaults(_parser=fit)
    show.add_argument("item", help="item class, e.g. mug or alarmclock")
    show.add_argument("--scene", default=None,
                      help="comma-separated receptacles of a scene (default: one of each class)")
    show.add_argument("--top", type=int, default=10, help="rows to print")
    show.add_argument("--file", default=None, help="prior file (default: the shipped one)")
    show.set_defaults(_parser=show)


def check_split(split: str, force: bool, env: str = "alfworld") -> None:
    """Refuse to learn from evaluation games unless told to (tw-cooking: any seeds within
    its train range are train games)."""
    if env == "tw-cooking" and split != TRAIN:
        from llmdp.envs.tw_cooking.settings import SPLITS as COOKING_SPLITS
        from llmdp.envs.tw_cooking.settings import split_seeds

        if set(split_seeds(split)) <= set(COOKING_SPLITS[TRAIN]):
            return
    if split != TRAIN and not force:
        raise ConfigError(
            f"refusing to fit the prior on split {split!r}: its games are for evaluation, and "
            f"a prior fitted on them leaks them into the agent; use --split {TRAIN}, or add "
            "--force for an experiment (never ship that file)"
        )


def fit_cooking(args: argparse.Namespace, console: Console) -> int:
    """tw-cooking's prior from its train seeds' start places (read from their .json files)."""
    from llmdp.envs.tw_cooking import ENVIRONMENT
    from llmdp.envs.tw_cooking.games import read_game_json
    from llmdp.envs.tw_cooking.prior_fit import fit_games
    from llmdp.envs.tw_cooking.priors import default_path

    games = ENVIRONMENT.list_games(args.split, args.data, args.settings)
    if args.limit is not None:
        games = games[: args.limit]
    prior = fit_games((read_game_json(g.path.with_suffix(".json")) for g in games), args.split)
    out = Path(args.out) if args.out else default_path()
    write_text_atomically(out, prior.to_json())
    console.print(f"wrote {out}: {len(prior.counts)} things from {len(games)} {args.split} "
                  f"games", highlight=False)
    return 0


def fit_command(args: argparse.Namespace, console: Console) -> int:
    check_split(args.split, args.force, getattr(args, "env", "alfworld"))
    if getattr(args, "env", "alfworld") == "tw-cooking":
        return fit_cooking(args, console)
    if args.split not in SPLITS:
        raise ConfigError(f"unknown ALFWorld split {args.split!r}: choose one of "
                          f"{', '.join(SPLITS)}")
    if args.alpha is not None and args.alpha <= 0:
        raise ConfigError(f"--alpha must be positive (got {args.alpha})")
    if args.limit is not None and args.limit < 1:
        raise ConfigError(f"--limit must be at least 1 (got {args.limit})")
    games = list_games(args.split, args.data)
    if args.limit is not None:
        games = games[: args.limit]
    pairs = [(g.name, read_game_file(g.path)["pddl_problem"]) for g in games]
    prior = priors.fit(pairs, args.split, alpha=args.alpha)
    out = Path(args.out) if args.out else priors.default_path()
    write_text_atomically(out, prior.to_json())
    if prior.selection:
        scores = ", ".join(f"{a:g}: {v:.4f}" for a, v in sorted(prior.selection.items()))
        console.print(f"held-out log-likelihood per alpha (floor-plan folds): {scores}")
    console.print(f"wrote {out}: {len(prior.instances)} item classes from {len(games)} "
                  f"{args.split} games, alpha {prior.alpha:g}", markup=False, highlight=False)
    return 0


def show_command(args: argparse.Namespace, console: Console) -> int:
    prior = priors.load(args.file)
    if args.scene:
        receptacles = [to_pddl(r.strip()) for r in args.scene.split(",") if r.strip()]
    else:
        receptacles = [f"{c}_1" for c in sorted(receptacle_types())]
    dist = prior.distribution(args.item, {r: class_of(r) for r in receptacles})
    note = "" if prior.known_item(args.item) else " (unknown item class: pooled back-off)"
    table = Table(title=f"where to look for a {args.item}{note}")
    table.add_column("receptacle")
    table.add_column("rate", justify="right")
    table.add_column("P(here)", justify="right")
    for r, p in sorted(dist.items(), key=lambda kv: -kv[1])[: args.top]:
        table.add_row(r, f"{prior.rate(args.item, class_of(r)):.3f}", f"{p:.3f}")
    console.print(table)
    return 0


def main(args: argparse.Namespace) -> int:
    console = LogConsole()
    if args.prior_command == "fit":
        return fit_command(args, console)
    return show_command(args, console)
