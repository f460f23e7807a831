"""Two games of the "small" preset (seeds 1 and 2) and one of each bigger preset, generated
once per test process.

Generation costs seconds per game, so every tw-cooking test shares these; tests that change
files work on a copy (`copy_data`). The folder is removed when the process exits.
"""

from __future__ import annotations

import atexit
import functools
import shutil
import tempfile
from pathlib import Path

from llmdp.envs.contract import Game
from llmdp.envs.tw_cooking.games import list_games

PRESET = "small"
SPLIT = "seeds:1-2"


@functools.cache
def data_root() -> Path:
    """The data folder holding small/seed-1 and small/seed-2."""
    root = Path(tempfile.mkdtemp(prefix="llmdp-tests-tw-cooking-"))
    atexit.register(shutil.rmtree, root, ignore_errors=True)
    list_games(SPLIT, root, PRESET, workers=2, progress=False)
    return root


def small_games() -> list[Game]:
    return list_games(SPLIT, data_root(), PRESET, progress=False)


def copy_data(target: Path) -> Path:
    """A private copy of the data folder (for tests that damage or delete files)."""
    shutil.copytree(data_root(), target)
    return target


# One train game of each bigger preset, for the tests that play a whole game per preset and
# follow W and B through a house with doors (train seeds: test seeds are for measurements).
PRESET_SEEDS = {"medium": 10001, "hard": 10004}


@functools.cache
def preset_game(preset: str) -> Game:
    """The train game of ``preset`` (small: seed 1), generated once per test process."""
    if preset == PRESET:
        return small_games()[0]
    (game,) = list_games(f"seeds:{PRESET_SEEDS[preset]}", data_root(), preset, workers=1,
                         progress=False)
    return game
