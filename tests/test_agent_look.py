"""Looking where a sampled world puts an unseen object: go there, open it, or examine it."""

from __future__ import annotations

from llmdp.agent import _look_at, _look_for
from llmdp.pddl.model import Action
from llmdp.world.state import WorldState


def _world() -> WorldState:
    return WorldState(["drawer 1", "desk 1", "shelf 1"], {"desklamp": 1, "book": 1})


def test_far_receptacle_is_gone_to() -> None:
    world = _world()
    assert _look_at(world, "drawer_1") == Action("GotoReceptacle", ("drawer_1",))


def test_closed_receptacle_here_is_opened_and_open_one_examined() -> None:
    world = _world()
    world.apply(Action("GotoReceptacle", ("drawer_1",)),
                "You arrive at drawer 1. The drawer 1 is closed.")
    assert _look_at(world, "drawer_1") == Action("OpenReceptacle", ("drawer_1",))
    world.apply(Action("GotoReceptacle", ("desk_1",)),
                "You arrive at desk 1. On the desk 1, you see a pen 1.")
    assert _look_at(world, "desk_1") == Action("GotoReceptacle", ("desk_1",))  # sent as examine


def test_a_plan_step_on_a_placeholder_becomes_a_look() -> None:
    world = _world()
    world.apply(Action("GotoReceptacle", ("drawer_1",)),
                "You arrive at drawer 1. The drawer 1 is closed.")
    step = Action("examineObjectInLight", ("book_h1", "desklamp_h1", "drawer_1"))
    sample = {"book_h1": "shelf_1", "desklamp_h1": "drawer_1"}
    assert _look_for(step, world, sample) == Action("GotoReceptacle", ("shelf_1",))
    step = Action("PickupObjectFromReceptacle", ("book_h1", "drawer_1"))
    assert _look_for(step, world, {"book_h1": "drawer_1", "desklamp_h1": "desk_1"}) == Action(
        "OpenReceptacle", ("drawer_1",))
