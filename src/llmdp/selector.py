"""Action selectors: pick the plan whose first action the agent takes next.

Registry `SELECTORS` feeds the CLI's choices. A selector returns a `Choice` (which world's plan,
and a short reason for the trace) or None when no sampled world gave a usable plan. The agent
also passes a `SelectionContext` (W, B and the sampler's belief model) as ``context=``; the
paper's shortest-plan rule ignores it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol

from llmdp.pddl import vocabulary
from llmdp.pddl.model import Action
from llmdp.planners.base import PlanResult, PlanStatus
from llmdp.sampling import World
from llmdp.world.state import WorldState, is_placeholder


@dataclass(frozen=True)
class Choice:
    """The selected plan and why."""

    world: int
    plan: tuple[Action, ...]
    reason: str


class ActionSelector(Protocol):
    """Chooses among the plans of the sampled worlds."""

    name: str

    def choose(
        self,
        results: Sequence[PlanResult],
        worlds: Sequence[World],
        context: SelectionContext | None = None,
    ) -> Choice | None: ...


class ShortestPlanSelector:
    """The paper's selector: the shortest plan found (ties: the earliest sampled world)."""

    name = "shortest"

    def choose(
        self,
        results: Sequence[PlanResult],
        worlds: Sequence[World],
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


SELECTORS: dict[str, Callable[..., ActionSelector]] = {"shortest": ShortestPlanSelector}


# ----- expected remaining steps -----


@dataclass(frozen=True)
class SelectionContext:
    """What a selector may know beyond the plans: W and B, and the sampler's belief model."""

    state: WorldState
    sampler: object | None = None

    def marginals(self) -> dict[str, dict[str, float]]:
        """Placeholder -> receptacle -> probability: the sampler's, else uniform (random's)."""
        beliefs = self.state.beliefs()
        model = getattr(self.sampler, "marginals", None)
        if callable(model):
            return model(beliefs)
        return {p: {r: 1 / len(c) for r in c} for p, c in beliefs.items() if c}

    def look_cost(self, receptacle: str, at: frozenset[str]) -> int:
        """Actions to see inside ``receptacle`` from spot ``at``: go unless there, open if shut."""
        closed = (self.state.types.get(receptacle) in vocabulary.openable_types()
                  and receptacle not in self.state.opened)
        return max(1, int(receptacle not in at) + int(closed))


class ExpectedStepsSelector:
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
    opens it on that later visit instead (`defer_opening`). And a plan that would act on an
    unseen object without looking (the domain lets it "use" a lamp inside a closed drawer)
    gets the open or examine it skipped (`_look_first`), so every look is paid and seen.
    """

    name = "expected"

    def choose(
        self,
        results: Sequence[PlanResult],
        worlds: Sequence[World],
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
        for i in solved:
            plan = defer_opening(results[i].plan, context.state.location)
            start = _deferrable(plan, worlds[i], context)
            plan = _look_first(plan[start:], worlds[i], context)
            cost, why = self.expected_steps(plan, worlds[i], marginals, context)
            if start:
                why += f", {start} moves deferred"
            scored.append((round(cost, 9), len(plan), i, why, plan))
        cost, _, index, why, plan = min(scored)
        return Choice(index, plan, f"expected {cost:.2f} steps of {len(solved)} plans: {why}")

    def expected_steps(
        self,
        plan: Sequence[Action],
        world: World,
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
        later = _search_cost(marginals, where, context)
        return look + (1 - p) * later, f"look in {where} (p={p:.2f}, {look} to look)"


MOVES = frozenset({"GotoReceptacle", "OpenReceptacle", "CloseReceptacle"})


def defer_opening(plan: Sequence[Action], location: str | None = None) -> tuple[Action, ...]:
    """``go X, open X, go Y, ..., go X, ...`` -> ``go Y, ..., go X, open X, ...``: one step less.

    Valid for the domain: only actions at X need X open, and the agent is not at X between
    leaving it and the next "go X", so opening X on that next visit serves them all. ``go Y``
    stays valid unless the agent was at Y already (``location``, or the plan's last "go" before
    the detour); then it goes too.
    """
    plan = list(plan)
    i = 0
    while i + 2 < len(plan):
        go, opening, onward = plan[i], plan[i + 1], plan[i + 2]
        back = next((j for j in range(i + 3, len(plan)) if plan[j] == go), None)
        if (go.name == "GotoReceptacle" and opening == Action("OpenReceptacle", go.args)
                and onward.name == "GotoReceptacle" and onward.args != go.args
                and back is not None):
            before = next((a.args[0] for a in reversed(plan[:i]) if a.name == "GotoReceptacle"),
                          location)
            drop = 3 if onward.args[0] == before else 2
            plan = [*plan[:i], *plan[i + drop:back + 1], opening, *plan[back + 1:]]
            continue
        i += 1
    return tuple(plan)


def _first_look(plan: Sequence[Action], world: World) -> tuple[int, str] | None:
    """(index of the plan's first step on a sought object, the receptacle it assumes)."""
    for t, action in enumerate(plan):
        sought = next((x for x in action.args if is_placeholder(x)), None)
        if sought is not None:
            where = world.get(sought)
            return (t, where) if where is not None else None
    return None


def _look_first(plan: tuple[Action, ...], world: World, context: SelectionContext
                ) -> tuple[Action, ...]:
    """The look a plan skips, put back in front of its first step on an unseen object.

    The game knows no ``desklamp_h1``, and the domain lets a plan "use" a lamp inside a closed
    drawer: sent as is, such a step answers "Nothing happens.", and the next replan may walk
    on to another closed drawer without ever opening one. So a shut receptacle is opened
    before that step, and one at the agent's spot is examined ("go to" becomes "examine").
    """
    found = _first_look(plan, world)
    if found is None:
        return plan
    first, where = found
    state = context.state
    closed = (state.types.get(where) in vocabulary.openable_types() and where not in state.opened
              and Action("OpenReceptacle", (where,)) not in plan[:first])
    if closed:
        return (*plan[:first], Action("OpenReceptacle", (where,)), *plan[first:])
    if first == 0:
        return (Action("GotoReceptacle", (where,)), *plan)
    return plan


def _deferrable(plan: Sequence[Action], world: World, context: SelectionContext) -> int:
    """How many leading bare moves can wait until after the first look (0: none)."""
    found = _first_look(plan, world)
    if found is None:
        return 0
    first, where = found
    start = first
    while start > 0 and plan[start - 1].name in ("GotoReceptacle", "OpenReceptacle") and \
            plan[start - 1].args == (where,):
        start -= 1  # the look itself: go to the place, open it
    if start == 0 or any(a.name not in MOVES for a in plan[:start]):
        return 0
    walks = plan[start].name == "GotoReceptacle"
    if not walks and where not in context.state.here():
        return 0  # the prefix is what brings the agent there
    return start


def _found(marginals: Mapping[str, Mapping[str, float]], receptacle: str) -> float:
    """P(at least one sought object is in ``receptacle``), objects independent."""
    missing = 1.0
    for dist in marginals.values():
        missing *= 1 - dist.get(receptacle, 0.0)
    return 1 - missing


def _search_cost(
    marginals: Mapping[str, Mapping[str, float]], looked: str, context: SelectionContext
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
    at = context.state.spot(looked)
    costs = {r: context.look_cost(r, at) for r in places}
    order = sorted(places, key=lambda r: (-_found(conditioned, r) / costs[r], r))
    total, seen = 0.0, dict.fromkeys(conditioned, 0.0)
    for r in order:
        none_yet = math.prod(max(0.0, 1 - s) for s in seen.values())
        total += costs[r] * none_yet
        for obj, dist in conditioned.items():
            seen[obj] += dist.get(r, 0.0)
    return total


SELECTORS["expected"] = ExpectedStepsSelector
