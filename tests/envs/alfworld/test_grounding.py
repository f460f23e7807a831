"""Our grounding: what it keeps, what it drops, and when it knows the goal is out of reach."""

from __future__ import annotations

import pytest

from llmdp.envs.alfworld.grounding import Unreachable, ground
from llmdp.pddl.model import Atom
from tests.planners.planner_cases import TASKS, room_problem


def actions(problem) -> dict[str, set[tuple[str, ...]]]:
    out: dict[str, set[tuple[str, ...]]] = {}
    for schema in ground(problem).schemas:
        out.setdefault(schema.name, set()).update(schema.bindings)
    return out


def test_only_goal_items_move_and_useless_actions_are_left_out() -> None:
    acts = actions(room_problem(TASKS["heat"]))
    moved = {o for o, _ in acts["PickupObjectFromReceptacle"]}
    assert moved == {"apple_1"}  # the mug, plate, knife ... cannot help heat an apple
    assert {r for (r,) in acts["GotoReceptacle"]} >= {"fridge_1", "microwave_1", "desk_1"}
    assert acts["HeatObject"] == {("apple_1", "microwave_1")}
    assert acts["CoolObject"] == {("apple_1", "fridge_1")}  # it would undo isHot
    assert "CleanObject" not in acts and "examineObjectInLight" not in acts
    assert "CloseReceptacle" not in acts  # no goal asks for a closed door
    assert {r for (r,) in acts["OpenReceptacle"]} == {"cabinet_1", "cabinet_2", "drawer_1",
                                                      "fridge_1", "microwave_1"}


def test_an_irrelevant_item_in_hand_can_only_be_put_down() -> None:
    problem = room_problem(TASKS["put"], extra={Atom("holds", ("knife_1",))},
                           drop={Atom("inReceptacle", ("knife_1", "countertop_2"))})
    acts = actions(problem)
    assert "knife_1" in {o for o, _ in acts["PutObject"]}
    assert "knife_1" not in {o for o, _ in acts["PickupObjectFromReceptacle"]}


def test_examine_uses_the_lamp_where_it_stands() -> None:
    acts = actions(room_problem(TASKS["examine"]))
    assert acts["examineObjectInLight"] == {("alarmclock_1", "desklamp_1", "sidetable_1")}
    assert "desklamp_1" not in {o for o, _ in acts["PickupObjectFromReceptacle"]}


def test_close_is_kept_when_the_goal_mentions_opened() -> None:
    acts = actions(room_problem("(not (exists (?r - fridge) (opened ?r)))",
                                extra={Atom("opened", ("fridge_1",))}))
    assert acts["CloseReceptacle"] == {("fridge_1",), ("cabinet_1",), ("cabinet_2",),
                                       ("drawer_1",), ("microwave_1",)}


@pytest.mark.parametrize("goal", [
    "(exists (?t - mug ?r - safe) (inReceptacle ?t ?r))",  # no safe in the room
    "(exists (?t - desklamp) (holds ?t))",  # lamps cannot be taken
    "(exists (?t - pencil) (holds ?t))",  # no pencil anywhere
    "(exists (?t1 - plate ?t2 - plate ?r - desk) (and (inReceptacle ?t1 ?r) "
    "(inReceptacle ?t2 ?r) (not (= ?t1 ?t2))))",  # only one plate
])
def test_goals_out_of_reach_even_ignoring_deletes(goal: str) -> None:
    with pytest.raises(Unreachable):
        ground(room_problem(goal))


def test_unplaced_goal_objects_cannot_be_used() -> None:
    problem = room_problem(TASKS["heat"], drop={Atom("inReceptacle", ("apple_1", "fridge_1"))})
    with pytest.raises(Unreachable, match="placed somewhere"):
        ground(problem)
