"""Shorten plans by action elimination: BFS(f) is satisficing, not optimal.

Its plans sometimes walk somewhere pointless first (e.g. to the goal receptacle before the
search target), and every extra step is an action in the game. Greedy action elimination
(drop a step, keep the shorter plan if the simulator still validates it) removes such detours
without searching again; the result is a valid plan no longer than the original.
"""

from __future__ import annotations

from collections.abc import Sequence

from llmdp.pddl.model import Action, Problem
from llmdp.pddl.simulate import validate_plan


def eliminate_actions(problem: Problem, plan: Sequence[Action]) -> tuple[Action, ...]:
    """The plan with every step removed whose removal keeps it valid (first to last, repeated)."""
    current = tuple(plan)
    if not current or not validate_plan(problem, current):
        return current  # only polish what the simulator accepts
    changed = True
    while changed:
        changed = False
        for index in range(len(current)):
            shorter = current[:index] + current[index + 1:]
            if validate_plan(problem, shorter):
                current, changed = shorter, True
                break
    return current
