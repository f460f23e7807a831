"""Missing test data: skipped on a developer's machine, a failure under CI (CI=true)."""

from __future__ import annotations

import os

import pytest


def missing(reason: str) -> None:
    """Skip for a reason, except under CI, where the data must be there and this fails."""
    if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
        pytest.fail(f"{reason} (CI=true: the test data must be present)")
    pytest.skip(reason)
