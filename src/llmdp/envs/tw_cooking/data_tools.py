"""CookingWorld's data tools (`llmdp data`, `llmdp prior fit`): make a split's games ahead of
time, fit the location prior on train seeds, rebuild ReAct's worked example.

Games are generated on first use anyway; `describe` makes a whole split at once (in parallel,
with a progress bar) so that a later run starts at once.
"""

from __future__ import annotations

import time
from pathlib import Path

from llmdp.errors import ConfigError
from llmdp.files import write_text_atomically

TRAIN = "train"


def describe(split: str | None, data: str | None, settings: str, workers: int | None) -> str:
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

    chosen = parse_settings(settings or DEFAULT_PRESET)
    split = split or DEFAULT_SPLIT
    seeds = split_seeds(split)
    folder = settings_folder(chosen, data)
    missing = sum(not is_complete(seed_folder(folder, seed)) for seed in seeds)
    start = time.perf_counter()
    games = list_games(split, data, chosen, workers=workers)
    wall = time.perf_counter() - start
    made = f"generated {missing} in {wall:.1f} s" if missing else "all were there already"
    return (f"tw-cooking {settings_name(chosen)} ({chosen.flags()}) split {split}: "
            f"{len(games)} game{'s' * (len(games) != 1)}, seeds {describe_seeds(seeds)}, "
            f"in {folder} ({made})")


def describe_seeds(seeds: list[int]) -> str:
    """[1, 2, 3, 7] -> "1-3,7"."""
    runs: list[list[int]] = []
    for seed in seeds:
        if runs and seed == runs[-1][1] + 1:
            runs[-1][1] = seed
        else:
            runs.append([seed, seed])
    return ",".join(str(a) if a == b else f"{a}-{b}" for a, b in runs)


def fit_prior(split: str, data: str | None, settings: str, out: Path | None, *,
              limit: int | None, force: bool) -> list[str]:
    """The prior of a split's start places (read from the games' .json files), written out;
    any seeds within the train range are train games."""
    from llmdp.envs.tw_cooking import ENVIRONMENT
    from llmdp.envs.tw_cooking.games import read_game_json
    from llmdp.envs.tw_cooking.prior_fit import fit_games
    from llmdp.envs.tw_cooking.priors import default_path
    from llmdp.envs.tw_cooking.settings import SPLITS, split_seeds
    from llmdp.sampling.location_prior import check_fit_split

    is_train = split == TRAIN or set(split_seeds(split)) <= set(SPLITS[TRAIN])
    check_fit_split(split, force, is_train=is_train)
    games = ENVIRONMENT.list_games(split, data, settings)
    if limit is not None:
        games = games[:limit]
    prior = fit_games((read_game_json(g.path.with_suffix(".json")) for g in games), split)
    out = out or default_path()
    write_text_atomically(out, prior.to_json())
    return [f"wrote {out}: {len(prior.counts)} things from {len(games)} {split} games"]


def rebuild(name: str, data: str | None, out: Path | None, seed: int | None) -> list[str]:
    """Remake ReAct's worked example (``react-examples``) from a train seed."""
    from llmdp.envs.tw_cooking import react_build
    from llmdp.envs.tw_cooking.react_examples import examples_path

    if name != "react-examples":
        raise ConfigError(f"the tw-cooking environment rebuilds no {name!r}: choose "
                          "react-examples")
    payload = react_build.build_file(react_build.SEED if seed is None else seed, data)
    out = out or examples_path()
    write_text_atomically(out, react_build.to_json(payload))
    return [f"wrote {out}"]

