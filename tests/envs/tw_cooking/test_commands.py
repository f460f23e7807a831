"""Plan actions <-> tw-cooking commands: the game's own spellings, both ways, on real games."""

from __future__ import annotations

import pytest

from llmdp.envs.contract import Reset
from llmdp.envs.tw_cooking import ENVIRONMENT
from llmdp.envs.tw_cooking.commands import to_action, to_command
from llmdp.envs.tw_cooking.engine import CookingEnv
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action
from tests.envs.tw_cooking.recorded import BY_KIND
from tests.envs.tw_cooking.small_games import small_games


@pytest.mark.parametrize("index", [0, 1])
def test_every_walkthrough_command_is_an_action_and_back(index: int) -> None:
    game = small_games()[index]
    with CookingEnv(game) as env:
        start = env.reset()
        world = ENVIRONMENT.new_world(start, parse_goal("(:goal (meal-eaten))", ENVIRONMENT.domain))
        for command in env.walkthrough:
            action = to_action(command, world)
            assert action is not None, command
            assert to_command(action) == command
            step = env.step(command)
            assert not step.no_effect, (command, step.observation)
            world.update(action, command, step.observation)
        assert step.won


def _world_in(room_text: str):
    """W after a reset that showed ``room_text``."""
    return ENVIRONMENT.new_world(Reset(room_text, "", ()),
                                 parse_goal("(:goal (meal-eaten))", ENVIRONMENT.domain))


def test_moves_and_doors_follow_the_room_the_agent_is_in() -> None:
    row = next(r for r in BY_KIND["intro"] if "closed sliding patio door" in r["observation"])
    world = _world_in(row["observation"])
    room = world.location
    door_exit = next(d for d, e in world.map.exits[room].items() if e.door)
    door = world.map.exits[room][door_exit].door
    opened = to_action(f"open {door.replace('_', ' ')}", world)
    assert opened == Action("open-door", (room, door_exit, door))
    assert to_command(opened) == f"open {door.replace('_', ' ')}"
    went = to_action(f"go {door_exit}", world)
    assert went == Action("go-through", (room, door_exit, f"frontier_{room}_{door_exit}", door))
    assert to_command(went) == f"go {door_exit}"


@pytest.mark.parametrize(("action", "command"), [
    (Action("cut", ("red_hot_pepper", "diced", "knife")), "dice red hot pepper with knife"),
    (Action("cook", ("block_of_cheese", "grilled", "bbq", "backyard")),
     "cook block of cheese with BBQ"),
    (Action("take-container", ("pork_chop", "fridge", "kitchen", "n0", "n1")),
     "take pork chop from fridge"),
    (Action("take-floor", ("carrot", "garden", "n1", "n2")), "take carrot"),
    (Action("open-door", ("kitchen", "east", "frosted_glass_door")), "open frosted-glass door"),
    (Action("read-supporter", ("cookbook", "table", "kitchen")), "examine cookbook"),
    (Action("check-inventory", ()), "inventory"),
    (Action("prepare-meal-2", ()), "prepare meal"),
])
def test_commands_use_the_games_spellings(action: Action, command: str) -> None:
    assert to_command(action) == command


def test_an_action_without_a_command_is_an_error() -> None:
    with pytest.raises(ValueError, match="no tw-cooking command"):
        to_command(Action("teleport", ("kitchen",)))
