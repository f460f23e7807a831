"""Action elimination removes detours and keeps plans valid."""

from __future__ import annotations

from llmdp.pddl.model import Action, Atom, Problem
from llmdp.pddl.simulate import validate_plan
from llmdp.plan_polish import eliminate_actions


def _problem() -> Problem:
    objects = (("cabinet_1", "cabinet"), ("countertop_1", "countertop"),
               ("microwave_1", "microwave"), ("mug_1", "mug"))
    init = frozenset({
        Atom("isReceptacle", ("cabinet_1",)), Atom("isReceptacle", ("countertop_1",)),
        Atom("isReceptacle", ("microwave_1",)), Atom("isMicrowave", ("microwave_1",)),
        Atom("openable", ("microwave_1",)), Atom("inReceptacle", ("mug_1", "cabinet_1")),
    })
    return Problem("p", objects, init, Atom("inReceptacle", ("mug_1", "countertop_1")))


def test_detour_is_removed() -> None:
    detour = (Action("GotoReceptacle", ("countertop_1",)),
              Action("GotoReceptacle", ("microwave_1",)),
              Action("GotoReceptacle", ("cabinet_1",)),
              Action("PickupObjectFromReceptacle", ("mug_1", "cabinet_1")),
              Action("GotoReceptacle", ("countertop_1",)),
              Action("PutObject", ("mug_1", "countertop_1")))
    problem = _problem()
    assert validate_plan(problem, detour)
    short = eliminate_actions(problem, detour)
    assert short == detour[2:]
    assert validate_plan(problem, short)


def test_invalid_or_empty_plans_are_left_alone() -> None:
    problem = _problem()
    broken = (Action("PutObject", ("mug_1", "countertop_1")),)
    assert eliminate_actions(problem, broken) == broken
    assert eliminate_actions(problem, ()) == ()
