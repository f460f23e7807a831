"""Action elimination removes detours and keeps plans valid."""

from __future__ import annotations

from llmdp.pddl.model import Action, Atom, Problem
from tests.support.alfred import eliminate_actions, validate_plan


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


def _naive(problem: Problem, plan: tuple[Action, ...]) -> tuple[Action, ...]:
    """The definition: drop the first step whose removal still validates, from the start, again."""
    current = plan
    if not current or not validate_plan(problem, current):
        return current
    while True:
        for index in range(len(current)):
            shorter = current[:index] + current[index + 1:]
            if validate_plan(problem, shorter):
                current = shorter
                break
        else:
            return current


def test_the_incremental_simulation_gives_the_definitions_result() -> None:
    """On every plan of up to five steps over a small room (valid or not), and on valid plans
    with random detours, both agree."""
    import itertools
    import random

    problem = _problem()
    receptacles = ("cabinet_1", "countertop_1", "microwave_1")
    steps = [Action("GotoReceptacle", (r,)) for r in receptacles]
    steps += [Action("PickupObjectFromReceptacle", ("mug_1", r)) for r in receptacles]
    steps += [Action("PutObject", ("mug_1", r)) for r in receptacles]
    steps += [Action("OpenReceptacle", ("microwave_1",)), Action("HeatObject", ("mug_1",
                                                                               "microwave_1"))]
    checked = valid = 0
    for length in range(1, 6):
        for plan in itertools.product(steps, repeat=length):
            if length == 5 and plan[0].name != "GotoReceptacle":
                continue  # keep the test quick; long plans that start elsewhere never apply
            checked += 1
            valid += validate_plan(problem, plan)
            assert eliminate_actions(problem, plan) == _naive(problem, plan), plan
    assert valid >= 6 and checked > 10_000
    rng = random.Random(0)  # and valid plans with detours inserted, up to eight steps
    base = [Action("GotoReceptacle", ("cabinet_1",)),
            Action("PickupObjectFromReceptacle", ("mug_1", "cabinet_1")),
            Action("GotoReceptacle", ("countertop_1",)), Action("PutObject", ("mug_1",
                                                                              "countertop_1"))]
    detours = 0
    for _ in range(3000):
        plan = list(base)
        for _ in range(rng.randint(1, 4)):
            plan.insert(rng.randint(0, len(plan)), rng.choice(steps))
        plan = tuple(plan)
        detours += validate_plan(problem, plan)
        assert eliminate_actions(problem, plan) == _naive(problem, plan), plan
    assert detours > 50


def test_a_goal_too_costly_to_check_leaves_the_plan_as_given() -> None:
    """Checking this goal would try 16**4 bindings (over the simulator's budget): the plan, detour
    and all, is returned as the planner gave it."""
    from llmdp.pddl.model import And, Equals, Exists, Not

    problem = _problem()
    mugs = tuple((f"mug_{i}", "mug") for i in range(2, 18))
    names = ("?a", "?b", "?c", "?d")
    never = Not(And(tuple(Equals(v, v) for v in names)))  # one conjunct over all four
    hard = Problem("p", problem.objects + mugs, problem.init,
                   Exists(tuple((v, "mug") for v in names), never))
    detour = [Action("GotoReceptacle", ("microwave_1",)), Action("GotoReceptacle", ("cabinet_1",))]
    assert eliminate_actions(hard, detour) == tuple(detour)
