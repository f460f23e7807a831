"""The expected-steps selector: the plan whose first look saves the most search, in expectation."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

from llmdp.pddl.model import Action
from llmdp.planners.base import PlanResult, PlanStatus
from llmdp.selection.base import ActionSelector, Choice, SelectionContext
from llmdp.selection.shortest import ShortestPlanSelector
from llmdp.world.base import Sample, is_placeholder

if TYPE_CHECKING:
    from llmdp.world.base import WorldModel


class ExpectedStepsSelector(ActionSelector):
    """The plan whose first look minimises the expected number of remaining search steps.

    Each sampled world's plan first walks (and opens) its way to the receptacle where that world
    put a sought object: ``c`` actions, after which the agent sees inside. With probability
    ``p`` (the belief model's mass of any sought object being there, i.e. of the worlds that
    put one there) the search ends; otherwise it goes on. Classic search theory: with each
    remaining place looked at in decreasing p / c order, the expected search cost is

        E = c + (1 - p) * sum_i c_i * P(nothing found before place i)

    Receptacles shared with the agent's spot cost no walk, closed ones cost an extra "open", so
    a likely cabinet loses to an almost-as-likely open countertop. The rest of each plan (take,
    heat, put) is left out: it hangs on that world's other guesses (a second mug assumed
    already in place), which would reward lucky worlds rather than good first looks. Plans
    with no search step cost their length. Ties go to the shorter plan, then the earlier world.
    Without context it behaves like `ShortestPlanSelector`.

    BFS(f) plans are satisficing and often walk to the goal receptacle and open it before
    searching (same length as opening it at the end, one "go to" more in practice). Such a
    prefix of bare moves (go, open, close elsewhere) cannot help the look, so it is deferred:
    the agent looks first, and the replan after the look puts the moves back where needed.
    Likewise, with nothing left to find, a plan that opens a receptacle it will come back to
    opens it on that later visit instead (the world model's `defer_opening`). And a plan that
    would act on an unseen object without looking (ALFWorld's domain lets it "use" a lamp inside
    a closed drawer) gets the look it skipped put back (`look_first`), so every look is paid and
    seen. What a move, a look and its cost are is the environment's (`WorldModel`).
    """

    name = "expected"

    def choose(
        self,
        results: Sequence[PlanResult],
        worlds: Sequence[Sample],
        context: SelectionContext | None = None,
    ) -> Choice | None:
        solved = [
            i for i, r in enumerate(results) if r.status is PlanStatus.SOLVED and r.plan
        ]
        if not solved:
            return None
        if context is None:
            return ShortestPlanSelector().choose(results, worlds)
        marginals = context.marginals()
        scored = []
        state = context.state
        for i in solved:
            plan = state.defer_opening(results[i].plan)
            start = _deferrable(plan, worlds[i], state)
            plan = _look_first(plan[start:], worlds[i], state)
            cost, why = self.expected_steps(plan, worlds[i], marginals, context)
            if start:
                why += f", {start} moves deferred"
            scored.append((round(cost, 9), len(plan), i, why, plan))
        cost, _, index, why, plan = min(scored)
        return Choice(index, plan, f"expected {cost:.2f} steps of {len(solved)} plans: {why}")

    def expected_steps(
        self,
        plan: Sequence[Action],
        world: Sample,
        marginals: Mapping[str, Mapping[str, float]],
        context: SelectionContext,
    ) -> tuple[float, str]:
        """Expected search steps if the agent follows ``plan`` to its first look, then p/c order."""
        found = _first_look(plan, world)
        if found is None:
            return float(len(plan)), "no search"
        first, where = found
        look = max(first, 1)
        p = _found(marginals, where)
        later = _search_cost(marginals, where, context.state)
        return look + (1 - p) * later, f"look in {where} (p={p:.2f}, {look} to look)"


def _first_look(plan: Sequence[Action], world: Sample) -> tuple[int, str] | None:
    """(index of the plan's first step on a sought object, the receptacle it assumes)."""
    for t, action in enumerate(plan):
        sought = next((x for x in action.args if is_placeholder(x)), None)
        if sought is not None:
            where = world.get(sought)
            return (t, where) if where is not None else None
    return None


def _look_first(plan: tuple[Action, ...], world: Sample, state: WorldModel
                ) -> tuple[Action, ...]:
    """The look a plan skips put back in front of its first step on an unseen object."""
    found = _first_look(plan, world)
    if found is None:
        return plan
    first, where = found
    return state.look_first(plan, first, where)


def _deferrable(plan: Sequence[Action], world: Sample, state: WorldModel) -> int:
    """How many leading bare moves can wait until after the first look (0: none)."""
    found = _first_look(plan, world)
    if found is None:
        return 0
    first, where = found
    start = first
    while start > 0 and state.approaches(plan[start - 1], where):
        start -= 1  # the look itself: go to the place, open it
    if start == 0 or not all(state.is_bare_move(a) for a in plan[:start]):
        return 0
    if not state.is_walk(plan[start]) and where not in state.here():
        return 0  # the prefix is what brings the agent there
    return start


def _found(marginals: Mapping[str, Mapping[str, float]], receptacle: str) -> float:
    """P(at least one sought object is in ``receptacle``), objects independent."""
    missing = 1.0
    for dist in marginals.values():
        missing *= 1 - dist.get(receptacle, 0.0)
    return 1 - missing


def _search_cost(
    marginals: Mapping[str, Mapping[str, float]], looked: str, state: WorldModel
) -> float:
    """Expected steps to the first find, after ``looked`` was empty, in p/c order."""
    conditioned = {}
    for obj, dist in marginals.items():
        left = 1 - dist.get(looked, 0.0)
        if left > 1e-12:
            conditioned[obj] = {r: q / left for r, q in dist.items() if r != looked}
    places = sorted({r for dist in conditioned.values() for r in dist})
    if not places:
        return 0.0
    at = state.spot(looked)
    costs = {r: state.look_cost(r, at) for r in places}
    order = sorted(places, key=lambda r: (-_found(conditioned, r) / costs[r], r))
    total, seen = 0.0, dict.fromkeys(conditioned, 0.0)
    for r in order:
        none_yet = math.prod(max(0.0, 1 - s) for s in seen.values())
        total += costs[r] * none_yet
        for obj, dist in conditioned.items():
            seen[obj] += dist.get(r, 0.0)
    return total

