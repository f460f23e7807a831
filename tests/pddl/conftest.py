"""Fixtures for the PDDL tests: the ALFWorld data folder (train games only)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from tests.support.data import missing

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def alfworld_data() -> Path:
    """$ALFWORLD_DATA, else ../shared/alfworld from the repository root."""
    path = Path(os.environ.get("ALFWORLD_DATA", REPO.parent / "shared" / "alfworld"))
    if not (path / "json_2.1.1" / "train").is_dir():
        missing(f"no ALFWorld train games under {path}; set ALFWORLD_DATA")
    return path
