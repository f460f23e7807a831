"""`llmdp play --env scienceworld` with the agent's hint (llmdp.hint), through scripted stdin on
train variations: the find tasks have an offline goal, so a hint is a game command; a task with
none yet says so in one line, and the game goes on."""

from __future__ import annotations

import argparse
import io
import re

import pytest

from llmdp.cli import play
from llmdp.envs.scienceworld import jvm
from llmdp.envs.scienceworld.games import TASKS
from llmdp.envs.scienceworld.goals import WRITERS
from llmdp.envs.scienceworld.react_examples import read_command


def session(game: str, lines: list[str]) -> tuple[int, str]:
    parser = argparse.ArgumentParser()
    play.add_arguments(parser)
    args = parser.parse_args([game, "--env", "scienceworld"])
    out = io.StringIO()
    code = play.main(args, stdin=io.StringIO("".join(f"{line}\n" for line in lines)),
                     stdout=out)
    return code, out.getvalue()


def hints(out: str) -> list[str]:
    return re.findall(r"^hint: (.*)$", out, re.MULTILINE)


def test_the_hint_of_a_find_task_is_a_game_command(deadline: jvm.Simulator) -> None:
    code, out = session("4-1-find-living-thing/var-3", ["hint", "look around", "hint", "quit"])
    assert code == 1 and out.rstrip().endswith("left the game without winning")
    found = hints(out)
    assert len(found) == 2, out[-800:]
    for hint in found:
        assert not hint.startswith("not available"), hint
        assert read_command(hint) == hint, hint  # a command in the game's own spelling
    assert "[1] > hint" in out  # the second hint came after the player's look around


def test_a_task_without_an_offline_goal_says_so_in_one_line(deadline: jvm.Simulator) -> None:
    # the first task no family writes a goal for yet (the families of issue 25 fill them in)
    missing = [task for task in TASKS if task.id not in WRITERS]
    if not missing:
        pytest.skip("every ScienceWorld task has an offline goal")
    task = missing[0]
    code, out = session(f"{task.id}-{task.name}/var-0", ["hint", "commands", "look around",
                                                         "quit"])
    assert code == 1
    (hint,) = hints(out)
    assert re.fullmatch(rf"not available \(ScienceWorld task {task.id} has no offline goal yet: "
                        r"tasks [0-9, -]+ have\)", hint), hint
    assert "(this game lists none: `help` shows a few)" in out
    looked = out.split("[1] > look around")[0]
    assert "This room is called the" in looked or "This outside location" in looked
    assert "[2] > quit" not in out and "[1] > quit" in out  # the hint and `commands` are free


def test_the_ambiguity_prompt_is_answered_with_a_number(deadline: jvm.Simulator) -> None:
    # 5-1 train variation 0: the seed jar's seeds are all "apple seed", so the game asks which
    code, out = session("5-1-grow-plant/var-0", [
        "open door to kitchen", "go to kitchen", "pick up seed jar", "open door to hallway",
        "go to hallway", "open door to greenhouse", "go to greenhouse",
        "move apple seed to flower pot 2", "0", "quit"])
    assert code == 1
    asked = out.split("move apple seed to flower pot 2", 1)[1]
    assert "Please enter the number for the action you intended" in asked
    assert "does not apply here" not in asked.split("[8] > 0")[0]
    assert "You move the apple seed to the flower pot 2." in asked.split("[8] > 0")[1]
