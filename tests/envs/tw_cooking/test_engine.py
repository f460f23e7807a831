"""CookingEnv on a real small game: reset, a won walkthrough, losing, refusals, the limit."""

from __future__ import annotations

import re

import pytest

from llmdp.envs.contract import check_env
from llmdp.envs.tw_cooking.engine import (
    OBJECTIVE,
    CookingEnv,
    split_status,
)
from tests.envs.tw_cooking.small_games import small_games

STATUS_TAIL = re.compile(r"-= .+ =-\d+/\d+\s*$")


@pytest.fixture
def env():
    with CookingEnv(small_games()[0]) as env:
        yield env


def test_reset_gives_the_objective_and_the_start_room(env: CookingEnv) -> None:
    start = env.reset()
    assert start.task == OBJECTIVE
    assert start.text.startswith(OBJECTIVE) and "-= Kitchen =-" in start.text
    assert "$$" not in start.text and not STATUS_TAIL.search(start.text)  # no banner, no status
    assert start.info["room"] == "Kitchen" and start.info["max_score"] == 5
    assert "look" in start.admissible and "examine cookbook" in start.admissible


def test_the_walkthrough_wins(env: CookingEnv) -> None:
    env.reset()
    assert env.walkthrough and env.walkthrough[-1] == "eat meal"
    for command in env.walkthrough:
        step = env.step(command)
        assert not STATUS_TAIL.search(step.observation)
        assert step.done == (command == "eat meal")
    assert step.terminated and step.won and not step.truncated and not step.info["lost"]
    assert "*** The End ***" in step.observation
    assert step.info["score"] == step.info["max_score"] == 5
    assert step.steps == len(env.walkthrough)
    with pytest.raises(RuntimeError, match="after the episode ended"):
        env.step("look")


def test_cooking_twice_loses(env: CookingEnv) -> None:
    env.reset()
    first_cook = next(i for i, c in enumerate(env.walkthrough) if c.startswith("cook "))
    for command in env.walkthrough[: first_cook + 1]:
        assert not env.step(command).done
    step = env.step(env.walkthrough[first_cook])
    assert step.terminated and not step.won and step.info["lost"] and not step.truncated
    assert "You burned the" in step.observation and "*** You lost! ***" in step.observation


def test_refusals_have_no_effect(env: CookingEnv) -> None:
    env.reset()
    wall = env.step("go north")
    assert wall.observation == "You can't go that way." and wall.no_effect
    assert not env.step("look").no_effect
    assert env.step("dance").no_effect
    assert env.step("slice cookbook with knife").no_effect  # the knife is not held


def test_the_step_limit_truncates_and_reset_restarts() -> None:
    with CookingEnv(small_games()[0], step_limit=3) as env:
        first = env.reset()
        assert not env.step("look").done and not env.step("inventory").done
        last = env.step("look")
        assert last.truncated and not last.terminated and last.steps == 3
        again = env.reset()
        assert again.text == first.text and env.steps == 0


def test_the_contract_holds() -> None:
    check_env(CookingEnv(small_games()[1], step_limit=6))


def test_status_lines() -> None:
    text, room = split_status("\nYou drop the knife.\n\n\n>   -= Living Room =-3/17")
    assert (text, room) == ("You drop the knife.", "Living Room")
    assert split_status("  no status here ") == ("no status here", None)


def test_a_refused_command_has_no_effect_and_says_what_the_parser_read(env) -> None:
    env.reset()
    refused = env.step("take the moon")
    assert refused.no_effect and refused.info["kind"] == "unknown_object"
    looked = env.step("look")
    assert not looked.no_effect and looked.info["kind"] == "look"


def test_interpreter_escapes_and_line_breaks_reach_the_game_as_one_plain_command(env) -> None:
    """A backslash is a hotkey of the Z-machine interpreter (``\\help`` printed its help and
    then waited for input forever): every command reaches the game as one plain line, and
    the game answers it (a thread with a deadline: a hang fails the test, not the suite)."""
    import threading

    from llmdp.envs.tw_cooking.engine import engine_command

    assert engine_command("\\help") == "help"
    assert engine_command("look\ninventory\t") == "look inventory"
    long = engine_command("take " + "é" * 300)  # cut to Jericho's bytes, never mid-character
    assert len(long.encode()) <= 197 and long.startswith("take é") and long.endswith("é")
    env.reset()
    answers: list = []
    worker = threading.Thread(
        target=lambda: answers.extend(env.step(c) for c in ("\\help", "\\x", "look")),
        daemon=True)
    worker.start()
    worker.join(timeout=120)
    assert not worker.is_alive(), "the engine hung on an interpreter escape"
    assert [s.steps for s in answers] == [1, 2, 3]
    assert "Kitchen" in answers[-1].observation
