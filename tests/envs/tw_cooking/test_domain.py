"""A STRIPS domain as data: its grounding agrees with the PDDL path, its simulator with its plans.

The domain is tw-cooking's (envs/tw_cooking/domain.py); the problems are small houses built by
hand, solvable and not, so that both planners (our grounding fed to LAPKT, and PDDL text through
Tarski and clingo) can be compared on the same inputs.
"""

from __future__ import annotations

import pytest

from llmdp.envs.tw_cooking.domain import DOMAIN
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action, Atom, Problem
from llmdp.pddl.simulate import apply, satisfied, validate_plan
from llmdp.planners.ground_task import Unreachable


def atom(*words: str) -> Atom:
    return Atom(words[0], tuple(words[1:]))


def house(fridge_open: bool = False, capacity: int = 2, door: bool = False,
          potato: str = "fridge", apple: bool = False) -> tuple[dict[str, str], set[Atom]]:
    """A garden north of a kitchen (a closed door between them if ``door``); the player in
    the garden holds a green apple the recipe does not need if ``apple``."""
    objects = {"kitchen": "room", "garden": "room", "fridge": "container",
               "counter": "supporter", "oven": "container", "stove": "supporter",
               "red_potato": "food", "knife": "tool", "patio_door": "door",
               **{d: "dir" for d in ("north", "south", "east", "west")},
               **{s: "cutting" for s in ("sliced", "diced", "chopped", "uncut")},
               **{s: "cooking" for s in ("roasted", "fried", "grilled", "raw")},
               **{f"n{k}": "count" for k in range(10)}, "p1": "pos"}
    init = {atom("at", "garden"), atom("cooking-room", "kitchen"), atom("inventory-known"),
            atom("holder-in", "fridge", "kitchen"), atom("holder-in", "counter", "kitchen"),
            atom("holder-in", "oven", "kitchen"), atom("holder-in", "stove", "kitchen"),
            atom("heat-source", "oven", "roasted"), atom("heat-source", "stove", "fried"),
            atom("inside", "knife", "counter"), atom("sharp", "knife"), atom("holding", "n0"),
            atom("cut", "red_potato", "uncut"), atom("cooked", "red_potato", "raw"),
            atom("recipe-size", "n1"), atom("recipe-item", "red_potato", "p1"),
            atom("wants-cut", "red_potato", "sliced"),
            atom("wants-cooked", "red_potato", "roasted")}
    init |= {atom("cutting-style", s) for s in ("sliced", "diced", "chopped")}
    init |= {atom("succ", f"n{k - 1}", f"n{k}") for k in range(1, 10)}
    init |= {atom("within-capacity", f"n{k}") for k in range(capacity + 1)}
    for a, d, b in (("garden", "north", "kitchen"), ("kitchen", "south", "garden")):
        init.add(atom("connects", a, d, b))
        init.add(atom("doorway", a, d, "patio_door") if door else atom("no-door", a, d))
    init.add(atom("inside", "red_potato", potato) if potato != "garden"
             else atom("on-floor", "red_potato", "garden"))
    if fridge_open:
        init.add(atom("container-open", "fridge"))
    init |= {atom("drop-room", "garden"), atom("drop-room", "kitchen")}  # here, and the kitchen
    if apple:
        objects["green_apple"] = "food"
        init -= {atom("holding", "n0")}
        init |= {atom("held", "green_apple"), atom("spare", "green_apple"), atom("holding", "n1"),
                 atom("cut", "green_apple", "uncut"), atom("cooked", "green_apple", "raw")}
    return objects, init


RECIPE = "(:goal (and (cut red_potato sliced) (cooked red_potato roasted) (meal-eaten)))"
CASES = {
    "closed-fridge": house(),
    "open-fridge-door": house(fridge_open=True, door=True),
    "on-the-floor": house(potato="garden"),
    "one-slot": house(capacity=1),  # the knife and the potato cannot both be held
    "spare-apple": house(capacity=2, apple=True),  # the apple's slot is needed: drop it
}


def problem(case: str, goal: str = RECIPE) -> Problem:
    objects, init = CASES[case]
    return Problem(case, tuple(sorted(objects.items())), frozenset(init),
                   parse_goal(goal, DOMAIN).formula)


@pytest.fixture(scope="module")
def planners():
    from llmdp.planners.pool import PlannerPool

    with PlannerPool(1, "bfsf", domain=DOMAIN.name) as fast, \
            PlannerPool(1, "bfsf-pddl", domain=DOMAIN.name) as reference:
        yield fast, reference


@pytest.mark.parametrize("case", sorted(CASES))
def test_both_paths_agree_and_plans_validate(case: str, planners) -> None:
    fast, reference = planners
    p = problem(case)
    ours, theirs = fast.solve(p, 30.0), reference.solve(p, 60.0)
    assert ours.status == theirs.status, (ours.message, theirs.message)
    if case == "one-slot":
        assert not ours.solved  # cutting needs both in hand: no plan, on both paths
        return
    assert ours.solved and validate_plan(p, ours.plan, DOMAIN)
    assert theirs.solved and validate_plan(p, theirs.plan, DOMAIN)
    assert ours.plan[-1] == Action("eat-meal", ())


def test_spare_items_are_dropped_anywhere_needed_ones_only_here_or_in_the_kitchen() -> None:
    task = DOMAIN.ground(problem("spare-apple"))
    bindings = {s.name: s.bindings for s in task.schemas}
    assert {b[0] for b in bindings["drop-spare"]} == {"green_apple"}
    assert all(item != "green_apple" for item, *_ in bindings.get("drop", []))
    objects, init = house(fridge_open=True)
    init -= {atom("drop-room", "garden")}
    objects["shed"] = "room"
    init |= {atom("connects", "garden", "west", "shed"), atom("no-door", "garden", "west")}
    far = Problem("far", tuple(sorted(objects.items())), frozenset(init),
                  parse_goal(RECIPE, DOMAIN).formula)
    drops = next(s for s in DOMAIN.ground(far).schemas if s.name == "drop").bindings
    assert {room for _, room, *_ in drops} == {"kitchen"}


def test_losing_actions_do_not_exist() -> None:
    """Cooking twice, cooking or cutting the wrong way: the simulator refuses them."""
    p = problem("on-the-floor")
    types = dict(p.objects)
    state = set(p.init) | {atom("held", "red_potato"), atom("at", "kitchen")}
    state.discard(atom("at", "garden"))
    state = frozenset(state)
    wrong = Action("cook", ("red_potato", "fried", "stove", "kitchen"))  # the recipe roasts it
    assert DOMAIN.successor(state, wrong, types) is None
    right = Action("cook", ("red_potato", "roasted", "oven", "kitchen"))
    cooked = apply(state, right, types, DOMAIN)
    assert DOMAIN.successor(cooked, right, types) is None  # a second cooking would burn it
    assert satisfied(parse_goal("(:goal (cooked red_potato roasted))", DOMAIN).formula, cooked,
                     types, DOMAIN)


def test_the_grounding_keeps_only_reachable_actions() -> None:
    task = DOMAIN.ground(problem("closed-fridge"))
    names = {s.name for s in task.schemas}
    assert {"go", "open-container", "take-container", "cook", "cut", "prepare-meal-1",
            "eat-meal"} <= names
    assert "go-through" not in names and "prepare-meal-2" not in names  # no door, one item
    cook = next(s for s in task.schemas if s.name == "cook")
    assert cook.bindings == [("red_potato", "roasted", "oven", "kitchen")]


def test_the_grounding_memo_changes_no_task() -> None:
    """Type lists and join orders are kept between problems (the N worlds of a replan share
    most facts): grounding the cases in a row, each after the others, gives what a fresh
    process gives."""
    from llmdp.planners import strips_ground, strips_reach

    def fresh(case: str):
        strips_reach._full_steps.cache_clear()
        strips_ground._by_type.cache_clear()
        return DOMAIN.ground(problem(case))

    alone = {case: fresh(case) for case in CASES}
    for case in [*sorted(CASES), *reversed(sorted(CASES))]:
        assert DOMAIN.ground(problem(case)) == alone[case]


def test_an_unreachable_goal_is_said_at_grounding() -> None:
    with pytest.raises(Unreachable):
        DOMAIN.ground(problem("closed-fridge", "(:goal (cooked red_potato grilled))"))


def test_the_pddl_text_declares_constants_and_parents_first() -> None:
    text = DOMAIN.pddl_text()
    assert "(:constants " in text and "uncut - cutting" in text
    assert text.index("holder item") < text.index("container supporter - holder")
