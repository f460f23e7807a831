"""The adapter on real games: reset text, a won episode, "Nothing happens.", the step limit."""

from __future__ import annotations

from pathlib import Path

import pytest

from llmdp.envs.alfworld import ENVIRONMENT
from llmdp.envs.alfworld.engine import AlfworldEnv
from llmdp.envs.alfworld.games import list_games
from llmdp.envs.alfworld.observe import NOTHING_HAPPENS, parse_scene, split_intro

HEAT_EGG = "pick_heat_then_place_in_recep-Egg-None-GarbageCan-10"


@pytest.fixture(scope="module")
def examine_game(data_dir: Path):
    return list_games("valid_unseen", data_dir)[0]


def test_reset_gives_task_scene_and_receptacles(examine_game) -> None:
    with AlfworldEnv(examine_game) as env:
        start = env.reset()
    assert start.task == "examine the alarmclock with the desklamp."
    assert start.info["scene"].startswith("You are in the middle of a room.")
    receptacles = parse_scene(start.info["scene"])
    assert receptacles[:3] == ("bed 1", "desk 2", "desk 1")
    assert "shelf 1" in receptacles and len(receptacles) == 18
    assert "go to desk 2" in start.admissible
    assert start.info["put_template"] == "move {o} to {r}"


def test_environment_finds_and_makes_games(examine_game) -> None:
    """The contract's `find_game` reads a path or a results.jsonl name; `make` plays it."""
    by_name = ENVIRONMENT.find_game(examine_game.name)
    by_path = ENVIRONMENT.find_game(str(examine_game.path.parent))
    assert by_name == by_path == examine_game
    env = ENVIRONMENT.make(by_name, step_limit=5)
    try:
        assert env.reset().task and env.step_limit == 5
    finally:
        env.close()


def test_walkthrough_wins_and_ends(examine_game) -> None:
    with AlfworldEnv(examine_game) as env:
        env.reset()
        for command in env.walkthrough[:-1]:
            step = env.step(command)
            assert not step.won and not step.done
        step = env.step(env.walkthrough[-1])
    assert step.won and step.terminated and not step.truncated
    assert step.steps == len(env.walkthrough)


def test_nothing_happens_and_step_limit(examine_game) -> None:
    with AlfworldEnv(examine_game, step_limit=3) as env:
        env.reset()
        first = env.step("take moon 1 from sky 1")
        assert first.observation == NOTHING_HAPPENS and not first.done and first.no_effect
        assert not env.step("look").no_effect
        last = env.step("inventory")
        assert last.truncated and not last.terminated and not last.won and last.steps == 3
        with pytest.raises(RuntimeError):
            env.step("look")
        again = env.reset()  # a reset starts a fresh episode on the same engine
        assert env.steps == 0 and again.task


def test_colocated_receptacles_quirk(data_dir: Path) -> None:
    """After going to the coffeemachine, the countertop at the same spot answers only to acts."""
    game = next(g for g in list_games("valid_unseen", data_dir) if g.name.split("/")[1] == HEAT_EGG)
    with AlfworldEnv(game) as env:
        env.reset()
        env.step("go to coffeemachine 1")
        assert env.step("go to countertop 1").observation == NOTHING_HAPPENS
        assert "On the countertop 1" in env.step("examine countertop 1").observation


def test_intro_parsing_pure() -> None:
    text = (
        "-= Welcome to TextWorld, ALFRED! =-\n\nYou are in the middle of a room. Looking quickly "
        "around you, you see a cabinet 2, a cabinet 1, and a sinkbasin 1.\n\n"
        "Your task is to: put a clean plate in microwave."
    )
    scene, task = split_intro(text)
    assert task == "put a clean plate in microwave."
    assert parse_scene(scene) == ("cabinet 2", "cabinet 1", "sinkbasin 1")


def test_adapter_conforms(examine_game) -> None:
    from llmdp.envs.contract import check_env

    with AlfworldEnv(examine_game, step_limit=4) as env:
        check_env(env)
