"""The simulator: the game's rules as checked by playing it, goals, plans, expert walkthroughs."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from llmdp.envs.alfworld.domain import type_facts
from llmdp.envs.alfworld.scenes import full_problem, load_scene, train_games
from llmdp.errors import PlannerError
from llmdp.pddl.model import Action, Atom, Problem
from tests.support.alfred import applicable, apply, parse_goal, satisfied, validate_plan

OBJECTS = {"countertop_1": "countertop", "fridge_1": "fridge", "microwave_1": "microwave",
           "drawer_1": "drawer", "sinkbasin_1": "sinkbasin", "sidetable_1": "sidetable",
           "apple_1": "apple", "mug_1": "mug", "desklamp_1": "desklamp", "cd_1": "cd"}
BASE = type_facts(OBJECTS.items()) | {
    Atom("inReceptacle", ("apple_1", "countertop_1")),
    Atom("inReceptacle", ("mug_1", "drawer_1")),
    Atom("inReceptacle", ("desklamp_1", "sidetable_1")),
    Atom("inReceptacle", ("cd_1", "sidetable_1")),
}


def go(r: str) -> Action:
    return Action("GotoReceptacle", (r,))


def run(state, *actions: Action):
    for a in actions:
        assert applicable(state, a, OBJECTS), a
        state = apply(state, a, OBJECTS)
    return state


def test_heat_and_cool_work_with_the_door_closed() -> None:
    state = run(BASE, go("countertop_1"),
                Action("PickupObjectFromReceptacle", ("apple_1", "countertop_1")),
                go("microwave_1"), Action("HeatObject", ("apple_1", "microwave_1")))
    assert Atom("isHot", ("apple_1",)) in state
    state = run(state, go("fridge_1"), Action("CoolObject", ("apple_1", "fridge_1")))
    assert Atom("isCool", ("apple_1",)) in state and Atom("isHot", ("apple_1",)) not in state


def test_put_into_a_closed_receptacle_fails_until_opened() -> None:
    state = run(BASE, go("countertop_1"),
                Action("PickupObjectFromReceptacle", ("apple_1", "countertop_1")), go("fridge_1"))
    put = Action("PutObject", ("apple_1", "fridge_1"))
    assert not applicable(state, put, OBJECTS)
    state = run(state, Action("OpenReceptacle", ("fridge_1",)), put)
    assert Atom("inReceptacle", ("apple_1", "fridge_1")) in state
    assert not applicable(state, Action("OpenReceptacle", ("fridge_1",)), OBJECTS)
    state = run(state, Action("CloseReceptacle", ("fridge_1",)))
    assert not applicable(state, Action("PickupObjectFromReceptacle", ("apple_1", "fridge_1")),
                          OBJECTS)


def test_taking_from_a_closed_drawer_fails_and_hands_hold_one_item() -> None:
    state = run(BASE, go("drawer_1"))
    take_mug = Action("PickupObjectFromReceptacle", ("mug_1", "drawer_1"))
    assert not applicable(state, take_mug, OBJECTS)
    state = run(state, Action("OpenReceptacle", ("drawer_1",)), take_mug, go("countertop_1"))
    assert not applicable(state, Action("PickupObjectFromReceptacle",
                                        ("apple_1", "countertop_1")), OBJECTS)


def test_acting_needs_being_there_and_lamps_stay_put() -> None:
    assert not applicable(BASE, Action("PickupObjectFromReceptacle",
                                       ("apple_1", "countertop_1")), OBJECTS)
    at_lamp = run(BASE, go("sidetable_1"))
    assert not applicable(at_lamp, Action("PickupObjectFromReceptacle",
                                          ("desklamp_1", "sidetable_1")), OBJECTS)
    state = run(at_lamp, Action("PickupObjectFromReceptacle", ("cd_1", "sidetable_1")))
    examine = Action("examineObjectInLight", ("cd_1", "desklamp_1", "sidetable_1"))
    assert applicable(state, examine, OBJECTS)
    away = run(state, go("countertop_1"))
    assert not applicable(away, examine, OBJECTS)  # the lamp must be where the agent is
    assert not applicable(away, Action("examineObjectInLight",
                                       ("cd_1", "desklamp_1", "countertop_1")), OBJECTS)
    assert Atom("examined", ("cd_1", "desklamp_1")) in run(state, examine)


def test_clean_needs_a_sink_and_types_are_checked() -> None:
    state = run(BASE, go("countertop_1"),
                Action("PickupObjectFromReceptacle", ("apple_1", "countertop_1")))
    assert not applicable(state, Action("CleanObject", ("apple_1", "countertop_1")), OBJECTS)
    assert not applicable(state, Action("GotoReceptacle", ("apple_1",)), OBJECTS)
    assert not applicable(state, Action("GotoReceptacle", ("nowhere_1",)), OBJECTS)
    assert not applicable(state, Action("Teleport", ("fridge_1",)), OBJECTS)
    state = run(state, go("sinkbasin_1"), Action("CleanObject", ("apple_1", "sinkbasin_1")))
    assert Atom("isClean", ("apple_1",)) in state


def test_apply_refuses_what_does_not_apply() -> None:
    with pytest.raises(PlannerError, match="does not apply"):
        apply(BASE, Action("OpenReceptacle", ("fridge_1",)), OBJECTS)


def test_satisfied_with_exists_not_and_equality() -> None:
    two = parse_goal("(exists (?a - apple ?b - apple) (and (inReceptacle ?a countertop_1) "
                     "(inReceptacle ?b countertop_1) (not (= ?a ?b))))").formula
    assert not satisfied(two, BASE, OBJECTS)
    objects = {**OBJECTS, "apple_2": "apple"}
    assert satisfied(two, BASE | {Atom("inReceptacle", ("apple_2", "countertop_1"))}, objects)
    none_held = parse_goal("(not (exists (?o - item) (holds ?o)))").formula
    assert satisfied(none_held, BASE, OBJECTS)
    assert not satisfied(none_held, BASE | {Atom("holds", ("mug_1",))}, OBJECTS)


def test_validate_plan() -> None:
    goal = parse_goal("(exists (?t - apple ?r - fridge) (and (inReceptacle ?t ?r) "
                      "(isHot ?t)))").formula
    problem = Problem("p", tuple(sorted(OBJECTS.items())), frozenset(BASE), goal)
    plan = [go("countertop_1"), Action("PickupObjectFromReceptacle", ("apple_1", "countertop_1")),
            go("microwave_1"), Action("HeatObject", ("apple_1", "microwave_1")), go("fridge_1"),
            Action("OpenReceptacle", ("fridge_1",)), Action("PutObject", ("apple_1", "fridge_1"))]
    assert validate_plan(problem, plan)
    assert not validate_plan(problem, plan[:-1])  # goal not reached
    assert not validate_plan(problem, plan[:5] + plan[6:])  # the fridge was never opened


_VERBS = {"clean": "CleanObject", "heat": "HeatObject", "cool": "CoolObject"}


def _command_to_action(command: str, state, at: str | None) -> Action | None:
    def n(text: str) -> str:
        return text.strip().replace(" ", "_")

    verb, _, rest = command.partition(" ")
    if command.startswith("go to "):
        return Action("GotoReceptacle", (n(command[6:]),))
    if verb in ("open", "close"):
        return Action("OpenReceptacle" if verb == "open" else "CloseReceptacle", (n(rest),))
    if verb == "take":
        item, place = rest.split(" from ")
        return Action("PickupObjectFromReceptacle", (n(item), n(place)))
    if verb in ("move", "put"):
        item, place = rest.split(" to " if " to " in rest else " in/on ")
        return Action("PutObject", (n(item), n(place)))
    if verb in _VERBS:
        item, place = rest.split(" with ")
        return Action(_VERBS[verb], (n(item), n(place)))
    if verb == "use":
        held = [a.args[0] for a in state if a.predicate == "holds"]
        return Action("examineObjectInLight", (held[0], n(rest), at)) if held else None
    return None


def test_expert_walkthroughs_of_train_games_replay_in_our_domain(alfworld_data: Path) -> None:
    """Our rules accept what the game's expert does, for every task type.

    Two known differences are bridged the way the agent must: several receptacles can share
    one spot in the game (a walkthrough may take from one it did not "go to"), and the game
    lets you switch the lamp on before taking the object, which our examine step cannot.
    """
    games = train_games(alfworld_data)[::4]
    task_types = set()
    for game in games:
        scene = load_scene(game, alfworld_data)
        problem = full_problem(scene)
        objects = dict(problem.objects)
        state, at = problem.init, None
        for command in json.loads(game.read_text())["walkthrough"]:
            action = _command_to_action(command, state, at)
            if action is None:
                continue
            place = action.args[-1]
            if action.name != "GotoReceptacle" and place != at and place in scene.receptacles:
                state, at = apply(state, go(place), objects), place  # same spot in the game
            assert applicable(state, action, objects), f"{game}: {command}"
            state = apply(state, action, objects)
            if action.name == "GotoReceptacle":
                at = action.args[0]
        if scene.task_type == "examine" and not satisfied(problem.goal, state, objects):
            lamp = next(o for o, c in sorted(objects.items()) if c == scene.place)
            lamp_at = scene.location[lamp][0]
            held = next(a.args[0] for a in state if a.predicate == "holds")
            state = run_in(state, objects, go(lamp_at) if at != lamp_at else None,
                           Action("examineObjectInLight", (held, lamp, lamp_at)))
        assert satisfied(problem.goal, state, objects), game
        task_types.add(scene.task_type)
    assert task_types == {"put", "examine", "clean", "heat", "cool", "puttwo"}


def run_in(state, objects, *actions):
    for a in actions:
        if a is not None:
            state = apply(state, a, objects)
    return state
