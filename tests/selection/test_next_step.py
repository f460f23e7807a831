"""The selection stage in one call: polish, choose, look where the goal holds, look first."""

from __future__ import annotations

from llmdp.envs.alfworld.world import WorldState
from llmdp.pddl.model import Action, Atom, Problem
from llmdp.planners.base import PlanResult, PlanStatus
from llmdp.selection.base import ActionSelector, SelectionContext
from llmdp.selection.next_step import Selection
from llmdp.selection.shortest import ShortestPlanSelector
from tests.support.alfred import DOMAIN

GOTO = "GotoReceptacle"


def _world() -> WorldState:
    return WorldState(["cabinet 1", "countertop 1", "microwave 1", "shelf 1"], {"mug": 1})


def _problem() -> Problem:
    objects = (("cabinet_1", "cabinet"), ("countertop_1", "countertop"),
               ("microwave_1", "microwave"), ("mug_1", "mug"))
    init = frozenset({
        Atom("isReceptacle", ("cabinet_1",)), Atom("isReceptacle", ("countertop_1",)),
        Atom("isReceptacle", ("microwave_1",)), Atom("inReceptacle", ("mug_1", "cabinet_1")),
    })
    return Problem("p", objects, init, Atom("inReceptacle", ("mug_1", "countertop_1")))


def _selection(selector: ActionSelector | None = None) -> Selection:
    return Selection(selector or ShortestPlanSelector(), DOMAIN, lambda c: c.replace("_", " "))


def test_plans_are_polished_before_the_selector_sees_them() -> None:
    """The detour of the longer plan is gone, so it is chosen as the shortest."""
    tail = (Action(GOTO, ("cabinet_1",)), Action("PickupObjectFromReceptacle", ("mug_1",
            "cabinet_1")), Action(GOTO, ("countertop_1",)),
            Action("PutObject", ("mug_1", "countertop_1")))
    detour = (Action(GOTO, ("microwave_1",)), *tail)
    seen: list[tuple] = []

    class Watching(ShortestPlanSelector):
        def choose(self, results, worlds, context=None):
            seen.extend(r.plan for r in results)
            return super().choose(results, worlds, context)

    problem = _problem()
    step = _selection(Watching()).next_step(
        [problem], [PlanResult(PlanStatus.SOLVED, detour)], [{}],
        SelectionContext(_world()))
    assert seen == [tail] and step.results[0].plan == tail
    assert step.choice is not None and step.choice.plan == tail


def test_a_first_step_on_an_unseen_object_becomes_the_look_where_its_world_put_it() -> None:
    """The look goes where the chosen world (of this batch) puts the object."""
    unseen = (Action("PickupObjectFromReceptacle", ("mug_h1", "shelf_1")),)
    far = (Action(GOTO, ("cabinet_1",)), Action(GOTO, ("shelf_1",)))
    results = [PlanResult(PlanStatus.SOLVED, far), PlanResult(PlanStatus.SOLVED, unseen)]
    samples = [{"mug_h1": "cabinet_1"}, {"mug_h1": "shelf_1"}]
    step = _selection().next_step([_problem(), _problem()], results, samples,
                                  SelectionContext(_world()))
    assert step.choice is not None and step.choice.world_index == 1
    assert step.choice.plan == (Action(GOTO, ("shelf_1",)),)
    assert step.choice.reason.startswith("shortest of 2 plans")


def test_worlds_that_hold_the_goal_send_the_agent_to_look_when_no_plan_is_chosen() -> None:
    results = [PlanResult(PlanStatus.TIMEOUT), PlanResult(PlanStatus.SOLVED, ())]
    samples = [{"mug_h1": "cabinet_1"}, {"mug_h1": "shelf_1"}]
    step = _selection().next_step([_problem(), _problem()], results, samples,
                                  SelectionContext(_world()))
    assert step.choice is not None and step.choice.world_index == 1
    assert step.choice.plan == (Action(GOTO, ("shelf_1",)),)
    assert step.choice.reason == "look for mug_h1 at shelf 1"


def test_no_usable_plan_is_no_choice_with_every_result_kept() -> None:
    results = [PlanResult(PlanStatus.UNSOLVABLE), PlanResult(PlanStatus.TIMEOUT)]
    step = _selection().next_step([_problem(), _problem()], results, [{}, {}],
                                  SelectionContext(_world()))
    assert step.choice is None and step.results == tuple(results)
