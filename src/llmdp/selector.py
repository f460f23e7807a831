"""Action selectors: pick the plan whose first action the agent takes next.

Registry `SELECTORS` feeds the CLI's choices. A selector returns a `Choice` (which world's plan,
and a short reason for the trace) or None when no sampled world gave a usable plan.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

from llmdp.pddl.model import Action
from llmdp.planners.base import PlanResult, PlanStatus
from llmdp.sampling import World


@dataclass(frozen=True)
class Choice:
    """The selected plan and why."""

    world: int
    plan: tuple[Action, ...]
    reason: str


class ActionSelector(Protocol):
    """Chooses among the plans of the sampled worlds."""

    name: str

    def choose(self, results: Sequence[PlanResult], worlds: Sequence[World]) -> Choice | None: ...


class ShortestPlanSelector:
    """The paper's selector: the shortest plan found (ties: the earliest sampled world)."""

    name = "shortest"

    def choose(self, results: Sequence[PlanResult], worlds: Sequence[World]) -> Choice | None:
        solved = [
            (len(r.plan), i) for i, r in enumerate(results)
            if r.status is PlanStatus.SOLVED and r.plan
        ]
        if not solved:
            return None
        length, index = min(solved)
        return Choice(index, results[index].plan,
                      f"shortest of {len(solved)} plans ({length} steps)")


SELECTORS: dict[str, Callable[..., ActionSelector]] = {"shortest": ShortestPlanSelector}
