"""The selection stage in one call: the plans of the sampled worlds -> the plan to follow.

Every plan is polished first (action elimination); the selector then picks one world's plan;
when it finds none, worlds that already satisfy the goal send the agent to look where they say;
and a chosen plan whose first step is on an unseen object becomes the look where its world put
that object. The agent loop calls `Selection.next_step` once per batch of planned worlds.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from llmdp.pddl.domain import PlanningDomain
from llmdp.pddl.model import Problem
from llmdp.planners.base import PlanResult
from llmdp.selection.base import ActionSelector, Choice, SelectionContext
from llmdp.selection.looks import look_for, uses_placeholder, verify_choice
from llmdp.selection.polish import eliminate_actions
from llmdp.world.base import Sample


@dataclass(frozen=True)
class NextStep:
    """The polished plans (one per world, for the trace) and the choice among them (None: no
    usable plan); the choice's plan starts with a step the game can take."""

    results: tuple[PlanResult, ...]
    choice: Choice | None


@dataclass(frozen=True)
class Selection:
    """A selector with what turning its choice into a sendable step needs from the
    environment: the domain (to polish plans) and how it spells a place (for reasons)."""

    selector: ActionSelector
    domain: PlanningDomain
    spell: Callable[[str], str]

    def next_step(self, problems: Sequence[Problem], results: Sequence[PlanResult],
                  samples: Sequence[Sample], context: SelectionContext) -> NextStep:
        """Polish, choose, fall back on a look where the goal holds, make the first step
        sendable."""
        polished = tuple(
            replace(r, plan=eliminate_actions(p, r.plan, self.domain)) if r.plan else r
            for p, r in zip(problems, results, strict=True)
        )
        choice = self.selector.choose(polished, samples, context=context)
        if choice is None:
            choice = verify_choice(context.state, polished, samples, self.spell)
        if choice is not None and uses_placeholder(choice.plan[0]):
            look = look_for(choice.plan[0], context.state, samples[choice.world_index])
            choice = replace(choice, plan=(look,))
        return NextStep(polished, choice)
