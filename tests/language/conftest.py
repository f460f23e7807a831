"""Fixtures for the language tests: every task sentence of the ALFWorld games."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).parents[2]


@pytest.fixture(scope="session")
def games_root() -> Path:
    data = Path(os.environ.get("ALFWORLD_DATA") or REPO.parent / "shared" / "alfworld")
    root = data / "json_2.1.1"
    if not root.is_dir():
        pytest.skip(f"ALFWorld games not found under {root}; set ALFWORLD_DATA")
    return root
