"""`llmdp play`'s hint: the agent's next action from the player's position, on a real game."""

from __future__ import annotations

from llmdp.cli.play import PlayState
from llmdp.envs.alfworld import ENVIRONMENT
from llmdp.envs.alfworld.commands import to_action as command_to_action
from llmdp.envs.alfworld.engine import AlfworldEnv
from llmdp.envs.alfworld.games import list_games
from llmdp.hint import agent_suggestion
from llmdp.pddl.model import Action


def test_commands_map_to_domain_actions() -> None:
    class W:
        held, location = "mug_1", "desk_1"

    assert command_to_action("go to desk 1", W) == Action("GotoReceptacle", ("desk_1",))
    assert command_to_action("move mug 1 to desk 1", W) == Action("PutObject",
                                                                  ("mug_1", "desk_1"))
    assert command_to_action("heat mug 1 with microwave 1", W) == Action(
        "HeatObject", ("mug_1", "microwave_1"))
    assert command_to_action("use desklamp 1", W) == Action(
        "examineObjectInLight", ("mug_1", "desklamp_1", "desk_1"))
    assert command_to_action("look", W) is None
    # "examine R" is how the agent sends a "go to" where it already stands
    assert command_to_action("examine desk 1", W) == Action("GotoReceptacle", ("desk_1",))


def test_hint_is_an_admissible_next_command_and_follows_the_player() -> None:
    game = list_games("valid_train")[0]
    with AlfworldEnv(game) as env:
        start = env.reset()
        first = agent_suggestion(PlayState(ENVIRONMENT, game.path, start, (), start.admissible))
        assert first in start.admissible
        step = env.step(first)
        history = ((first, step.observation),)
        second = agent_suggestion(PlayState(ENVIRONMENT, game.path, start, history,
                                            step.admissible))
        assert second in step.admissible
