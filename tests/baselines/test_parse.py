"""Reading ReAct answers: thoughts, actions as written, the put-spelling fix, what is invalid."""

from __future__ import annotations

from functools import partial

import pytest

from llmdp.baselines.react import parse_answer
from llmdp.envs.alfworld.commands import normalise_command, read_command

MOVE = "move {o} to {r}"
OLD_PUT = "put {o} in/on {r}"


@pytest.mark.parametrize(
    ("text", "kind", "value"),
    [
        ("> think: First I need to find a mug.", "think", "First I need to find a mug."),
        ("think: the mug is likely in a cabinet", "think", "the mug is likely in a cabinet"),
        ("> Think: Now I take a mug (1).", "think", "Now I take a mug (1)."),
        ("> go to cabinet 1", "act", "go to cabinet 1"),
        ("go to cabinet 1", "act", "go to cabinet 1"),
        (">   Go to  Cabinet 1.", "act", "go to cabinet 1"),
        ("> open fridge 1\nYou open the fridge 1.", "act", "open fridge 1"),  # first line only
        ("I apologize for the confusion. > go to drawer 2", "act", "go to drawer 2"),
        ("> take mug 1 from countertop 1", "act", "take mug 1 from countertop 1"),
        ("> look", "act", "look"),
        ("> use desklamp 1", "act", "use desklamp 1"),
    ],
)
def test_reads_thoughts_and_actions(text, kind, value):
    answer = parse_answer(text, partial(read_command, template=MOVE))
    assert (answer.kind, answer.text) == (kind, value)


@pytest.mark.parametrize(
    ("text", "reason"),
    [
        ("", "empty"),
        ("   \n ", "empty"),
        ("> think:", "empty"),
        ("I apologize, I made a mistake.", "apology"),
        ("Sorry, I cannot do that.", "apology"),
        ("The mug is probably in the cabinet.", "off-format"),
        ("> going to the kitchen", "off-format"),
        ("Action: go to cabinet 1", "off-format"),
        ("thinking about it", "off-format"),
    ],
)
def test_invalid_answers_say_why(text, reason):
    answer = parse_answer(text, partial(read_command, template=MOVE))
    assert answer.kind == "invalid"
    assert answer.reason == reason
    assert answer.text == text  # the raw answer is kept for the trace


@pytest.mark.parametrize(
    "written",
    [
        "put mug 1 in cabinet 2",
        "put mug 1 on cabinet 2",
        "put mug 1 in/on cabinet 2",
        "put mug 1 in/on the cabinet 2",
        "move mug 1 to cabinet 2",
        "move mug 1 in cabinet 2",
        "place mug 1 on cabinet 2",
    ],
)
def test_put_spellings_become_the_games_own(written):
    # The paper rewrote "in" and "on" to "in/on"; this data spells PutObject "move O to R".
    assert normalise_command(written, MOVE) == "move mug 1 to cabinet 2"
    assert normalise_command(written, OLD_PUT) == "put mug 1 in/on cabinet 2"


def test_other_commands_are_left_as_written():
    for command in ("take mug 1 from cabinet 2", "go to cabinet 2", "heat mug 1 with microwave 1"):
        assert normalise_command(command, MOVE) == command
    # Not a put of one named object into one named receptacle: left for the game to refuse.
    assert normalise_command("put mug in cabinet", MOVE) == "put mug in cabinet"
