"""The planner interface: a problem in, a `PlanResult` with a status out, never None."""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from llmdp.pddl.model import Action, Problem

DEFAULT_TIMEOUT_S = 10.0  # seconds per planning problem (`--planner-timeout`)


class PlanStatus(enum.Enum):
    """How a planning call ended."""

    SOLVED = "solved"
    UNSOLVABLE = "unsolvable"
    TIMEOUT = "timeout"
    ERROR = "error"


@dataclass(frozen=True)
class PlanResult:
    """The outcome of one call: a plan in the domain's action spelling, timings in seconds.

    ``ground_s`` covers everything before the search (compiling, grounding, loading the C++
    task); ``search_s`` the search itself; ``wall_s`` the whole call as the caller saw it.
    """

    status: PlanStatus
    plan: tuple[Action, ...] = ()
    wall_s: float = 0.0
    ground_s: float = 0.0
    search_s: float = 0.0
    message: str = ""

    @property
    def solved(self) -> bool:
        """Whether a plan (possibly empty: the goal already held) was found."""
        return self.status is PlanStatus.SOLVED


@runtime_checkable
class Planner(Protocol):
    """Anything that solves problems of one domain."""

    def solve(self, problem: Problem, timeout: float) -> PlanResult:
        """Plan for ``problem``; give up with TIMEOUT after ``timeout`` seconds where possible."""
        ...
