"""Looking where a sampled world puts an unseen object: go there, open it, or examine it."""

from __future__ import annotations

from llmdp.envs.alfworld.world import WorldState
from llmdp.pddl.model import Action
from llmdp.selection.looks import look_for, uses_placeholder, verify_choice


def _world() -> WorldState:
    return WorldState(["drawer 1", "desk 1", "shelf 1"], {"desklamp": 1, "book": 1})


def test_far_receptacle_is_gone_to() -> None:
    world = _world()
    assert world.look_step("drawer_1") == Action("GotoReceptacle", ("drawer_1",))


def test_closed_receptacle_here_is_opened_and_open_one_examined() -> None:
    world = _world()
    world.apply(Action("GotoReceptacle", ("drawer_1",)),
                "You arrive at drawer 1. The drawer 1 is closed.")
    assert world.look_step("drawer_1") == Action("OpenReceptacle", ("drawer_1",))
    world.apply(Action("GotoReceptacle", ("desk_1",)),
                "You arrive at desk 1. On the desk 1, you see a pen 1.")
    assert world.look_step("desk_1") == Action("GotoReceptacle", ("desk_1",))  # sent as examine


def test_a_plan_step_on_a_placeholder_becomes_a_look() -> None:
    world = _world()
    world.apply(Action("GotoReceptacle", ("drawer_1",)),
                "You arrive at drawer 1. The drawer 1 is closed.")
    step = Action("examineObjectInLight", ("book_h1", "desklamp_h1", "drawer_1"))
    sample = {"book_h1": "shelf_1", "desklamp_h1": "drawer_1"}
    assert look_for(step, world, sample) == Action("GotoReceptacle", ("shelf_1",))
    step = Action("PickupObjectFromReceptacle", ("book_h1", "drawer_1"))
    assert look_for(step, world, {"book_h1": "drawer_1", "desklamp_h1": "desk_1"}) == Action(
        "OpenReceptacle", ("drawer_1",))


def test_only_steps_on_unseen_objects_are_held_back() -> None:
    assert uses_placeholder(Action("PickupObjectFromReceptacle", ("book_h1", "drawer_1")))
    assert not uses_placeholder(Action("PickupObjectFromReceptacle", ("book_1", "drawer_1")))


def test_worlds_that_already_hold_the_goal_send_the_agent_to_look() -> None:
    """Empty plans (the sampled world satisfies the goal): look where it put the object."""
    from llmdp.planners.base import PlanResult, PlanStatus

    world = _world()
    results = [PlanResult(PlanStatus.SOLVED, ()), PlanResult(PlanStatus.SOLVED, ())]
    worlds = [{}, {"book_h1": "shelf_1"}]
    choice = verify_choice(world, results, worlds, lambda c: c.replace("_", " "))
    assert choice is not None and choice.world_index == 1
    assert choice.plan == (Action("GotoReceptacle", ("shelf_1",)),)
    assert choice.reason == "look for book_h1 at shelf 1"
    assert verify_choice(world, results[:1], worlds[:1], str) is None


def test_a_placeholder_the_world_does_not_place_is_looked_for_where_the_step_acts() -> None:
    world = _world()
    step = Action("examineObjectInLight", ("book_h1", "desklamp_h1", "drawer_1"))
    assert look_for(step, world, {"desklamp_h1": "shelf_1"}) == Action(
        "GotoReceptacle", ("drawer_1",))


def test_only_a_solved_empty_plan_sends_the_agent_to_look() -> None:
    """A plan still to follow, or a planner that gave up, says nothing about the goal holding."""
    from llmdp.planners.base import PlanResult, PlanStatus

    world = _world()
    worlds = [{"book_h1": "shelf_1"}]
    walk = (Action("GotoReceptacle", ("shelf_1",)),)
    for result in (PlanResult(PlanStatus.SOLVED, walk), PlanResult(PlanStatus.TIMEOUT),
                   PlanResult(PlanStatus.UNSOLVABLE)):
        assert verify_choice(world, [result], worlds, str) is None


def test_plans_and_worlds_must_pair_up() -> None:
    """One plan per sampled world: a mismatch is a bug to report, not pairs to drop."""
    import pytest

    from llmdp.planners.base import PlanResult, PlanStatus

    world = _world()
    results = [PlanResult(PlanStatus.SOLVED, ()), PlanResult(PlanStatus.SOLVED, ())]
    with pytest.raises(ValueError):
        verify_choice(world, results, [{}], str)
    with pytest.raises(ValueError):
        verify_choice(world, results[:1], [{}, {"book_h1": "shelf_1"}], str)
