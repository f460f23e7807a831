"""Test data: missing data is skipped on a developer's machine and a failure under CI
(CI=true); an ALFWorld data folder with damaged games, for runs that must meet them."""

from __future__ import annotations

import os
from pathlib import Path

import pytest


def missing(reason: str) -> None:
    """Skip for a reason, except under CI, where the data must be there and this fails."""
    if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
        pytest.fail(f"{reason} (CI=true: the test data must be present)")
    pytest.skip(reason)


def data_with_broken_games(root: Path, broken: int, games: int = 2) -> Path:
    """A data folder (``root/data``) of the first ``games`` valid_train games, linked to the
    real files, the first ``broken`` of them replaced by a file that is no JSON."""
    from llmdp.envs.alfworld.games import list_games

    data = root / "data"
    for n, game in enumerate(list_games("valid_train")[:games]):
        file = data / "json_2.1.1" / game.name / "game.tw-pddl"
        file.parent.mkdir(parents=True)
        if n < broken:
            file.write_text("{not json")
        else:
            file.symlink_to(game.path)
    return data
