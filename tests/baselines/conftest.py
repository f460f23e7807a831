"""Fixtures for the baseline tests: one real valid_train game per task type, a scripted client."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from llmdp.envs.alfworld.games import Game, list_games
from llmdp.llm.client import ChatClient, RetryPolicy
from tests.support.data import missing

REPO = Path(__file__).parents[2]


@pytest.fixture(scope="session")
def data_dir() -> Path:
    data = Path(os.environ.get("ALFWORLD_DATA") or REPO.parent / "shared" / "alfworld")
    if not (data / "json_2.1.1" / "valid_train").is_dir():
        missing(f"ALFWorld games not found under {data}; set ALFWORLD_DATA")
    return data


@pytest.fixture(scope="session")
def games(data_dir: Path) -> dict[str, Game]:
    """The first valid_train game of each task type (never a test-split game)."""
    first: dict[str, Game] = {}
    for game in list_games("valid_train", data_dir):
        first.setdefault(game.task_type, game)
    return first


@pytest.fixture
def client(openai_server) -> ChatClient:
    """The real client on the scripted server; no retries, so a missing reply fails at once."""
    return ChatClient("scripted", openai_server.url, "sk-test", retry=RetryPolicy(0),
                      sleep=lambda _: None)
