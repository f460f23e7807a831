"""Fixtures for the ALFWorld tests: real games, recorded real observations, every task sentence.

Games come from ../shared/alfworld (or $ALFWORLD_DATA); a missing data folder fails under CI.
"""

from __future__ import annotations

import json
import os
from collections import defaultdict
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from tests.support.data import missing

FIXTURES = Path(__file__).parent / "fixtures"
REPO = Path(__file__).parents[3]


def load_jsonl(name: str) -> list[dict]:
    with open(FIXTURES / name) as f:
        return [json.loads(line) for line in f]


@pytest.fixture(scope="session")
def observations() -> list[dict]:
    """Distinct observation shapes from real train/valid_train games, with the engine's truth."""
    return load_jsonl("observations.jsonl")


@pytest.fixture(scope="session")
def episodes() -> dict[str, list[dict]]:
    """Whole recorded episodes (walkthrough, probes, random commands), one per task type."""
    games: dict[str, list[dict]] = defaultdict(list)
    for record in load_jsonl("episodes.jsonl"):
        games[record["game"]].append(record)
    return dict(games)


def data_root() -> Path:
    """The ALFWorld data folder: $ALFWORLD_DATA, else ../shared/alfworld from the repo root."""
    return Path(os.environ.get("ALFWORLD_DATA") or REPO.parent / "shared" / "alfworld")


@pytest.fixture(scope="session")
def games_dir() -> Path:
    root = data_root() / "json_2.1.1"
    if not root.is_dir():
        missing(f"ALFWorld games not found under {root}; set ALFWORLD_DATA")
    return root


class LiveGame:
    """A real game in TextWorld with the engine's facts, to compare W against the truth."""

    def __init__(self, gamefile: Path) -> None:
        import textworld
        from alfworld.agents.environment.alfred_tw_env import AlfredDemangler, AlfredInfos

        infos = textworld.EnvInfos(won=True, admissible_commands=True, facts=True)
        self.walkthrough: list[str] = json.loads(gamefile.read_text())["walkthrough"]
        self.env = textworld.start(
            str(gamefile), request_infos=infos, wrappers=[AlfredDemangler(), AlfredInfos]
        )
        self.state = None

    def reset(self) -> str:
        self.state = self.env.reset()
        return self.state["feedback"]

    def step(self, command: str) -> str:
        self.state, _, _ = self.env.step(command)
        return self.state["feedback"]

    @property
    def won(self) -> bool:
        return bool(self.state["won"])

    def facts(self, name: str) -> list[tuple[str, ...]]:
        return [tuple(a.name for a in p.arguments) for p in self.state["facts"] if p.name == name]

    def close(self) -> None:
        self.env.close()


@pytest.fixture(scope="session")
def live_game(games_dir: Path) -> Iterator[Callable[[str], LiveGame]]:
    """Real games by relative folder, each loaded once (loading takes a second); reset per use."""
    opened: dict[str, LiveGame] = {}

    def open_game(relative: str) -> LiveGame:
        if relative not in opened:
            opened[relative] = LiveGame(games_dir / relative / "game.tw-pddl")
        return opened[relative]

    yield open_game
    for game in opened.values():
        game.close()


@pytest.fixture(scope="session")
def data_dir() -> Path:
    from llmdp.envs.alfworld.games import resolve_data_dir

    return resolve_data_dir()


@pytest.fixture(scope="session")
def games_root() -> Path:
    data = Path(os.environ.get("ALFWORLD_DATA") or REPO.parent / "shared" / "alfworld")
    root = data / "json_2.1.1"
    if not root.is_dir():
        missing(f"ALFWorld games not found under {root}; set ALFWORLD_DATA")
    return root
