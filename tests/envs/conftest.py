"""Fixtures for the environment tests: real games from ../shared/alfworld (or $ALFWORLD_DATA)."""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def data_dir() -> Path:
    from llmdp.envs.games import resolve_data_dir

    return resolve_data_dir()
