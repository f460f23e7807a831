"""Shorten plans by action elimination before selecting one: BFS(f) is satisficing, not optimal.

Its plans sometimes walk somewhere pointless first (e.g. to the goal receptacle before the
search target), and every extra step is an action in the game. Greedy action elimination
(drop a step, keep the shorter plan if the simulator still validates it) removes such detours
without searching again; the result is a valid plan no longer than the original.
"""

from __future__ import annotations

from collections.abc import Sequence

from llmdp.errors import GoalTooHard
from llmdp.pddl.domain import PlanningDomain
from llmdp.pddl.model import Action, Problem
from llmdp.pddl.simulate import satisfied, trajectory


def eliminate_actions(problem: Problem, plan: Sequence[Action],
                      domain: PlanningDomain) -> tuple[Action, ...]:
    """The plan with every step removed whose removal keeps it valid (first to last, repeated).

    Each candidate is simulated from the state before the removed step (kept from the current
    plan's trajectory), not from the start: most removals break the very next step. A goal too
    costly to check (`GoalTooHard`) leaves the plan as the planner gave it.
    """
    try:
        return _eliminate(problem, tuple(plan), domain)
    except GoalTooHard:
        return tuple(plan)


def _eliminate(problem: Problem, current: tuple[Action, ...],
               domain: PlanningDomain) -> tuple[Action, ...]:
    types = dict(problem.objects)
    states = trajectory(problem.init, current, types, domain) if current else None
    if states is None or not satisfied(problem.goal, states[-1], types, domain):
        return current  # only polish what the simulator accepts
    changed = True
    while changed:
        changed = False
        for index in range(len(current)):
            rest = trajectory(states[index], current[index + 1:], types, domain)
            if rest is not None and satisfied(problem.goal, rest[-1], types, domain):
                current = current[:index] + current[index + 1:]
                states = states[:index] + rest
                changed = True
                break
    return current
