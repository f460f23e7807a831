"""Fixtures for the planner tests: the saved benchmark set and a shared pool."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from llmdp.pddl.model import Problem
from tests.planners.planner_cases import SAVED_DIR
from tests.support.alfred import read_problem


@pytest.fixture(scope="session")
def saved_problems() -> list[tuple[str, Problem]]:
    files = sorted(SAVED_DIR.glob("*.pddl"))
    assert files, (f"no saved problems in {SAVED_DIR}; run llmdp data --env alfworld --rebuild "
                   "planner-problems")
    return [(f.stem, read_problem(f)) for f in files]


@pytest.fixture(scope="module")
def pool() -> Iterator[object]:
    from llmdp.planners.pool import PlannerPool

    with PlannerPool(workers=2, domain="alfred") as p:
        yield p
