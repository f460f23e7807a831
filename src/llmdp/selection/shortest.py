"""The paper's selector: the first step of the shortest plan (ties: the earliest sampled world)."""

from __future__ import annotations

from collections.abc import Sequence

from llmdp.planners.base import PlanResult, PlanStatus
from llmdp.selection.base import ActionSelector, Choice, SelectionContext
from llmdp.world.base import Sample


class ShortestPlanSelector(ActionSelector):
    """The shortest plan found (ties: the earliest sampled world)."""

    name = "shortest"

    def choose(
        self,
        results: Sequence[PlanResult],
        worlds: Sequence[Sample],
        context: SelectionContext | None = None,  # unused: the paper's rule needs no context
    ) -> Choice | None:
        solved = [
            (len(r.plan), i) for i, r in enumerate(results)
            if r.status is PlanStatus.SOLVED and r.plan
        ]
        if not solved:
            return None
        length, index = min(solved)
        return Choice(index, results[index].plan,
                      f"shortest of {len(solved)} plans ({length} steps)")
