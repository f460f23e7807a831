"""The shipped ReAct examples: two train episodes per task type, in the chat format, and real."""

from __future__ import annotations

import json

import pytest

from llmdp.envs.alfworld.engine import AlfworldEnv
from llmdp.envs.alfworld.games import Game, task_type_of
from llmdp.envs.alfworld.observe import NOTHING_HAPPENS
from llmdp.envs.alfworld.react_examples import (
    EXAMPLES_PER_TYPE,
    TASK_TYPES,
    THINK_REPLY,
    example_messages,
    examples_path,
    load_examples,
    opening,
    parse_examples,
    task_type_of_task,
)
from llmdp.errors import DataError

FINAL_VERB = {"put": "move", "clean": "move", "heat": "move", "cool": "move", "puttwo": "move",
              "examine": "use"}


def test_two_train_examples_per_task_type():
    examples = load_examples()
    assert set(examples) == set(TASK_TYPES)
    for task_type, pair in examples.items():
        assert len(pair) == EXAMPLES_PER_TYPE
        assert len({e.game for e in pair}) == EXAMPLES_PER_TYPE
        for example in pair:
            assert example.game.startswith("train/")  # never an evaluation game
            assert task_type_of(example.game.split("/")[1]) == task_type
            assert example.turns[0].is_thought  # each starts by planning aloud
            assert example.actions[-1].split()[0] == FINAL_VERB[task_type]
            assert NOTHING_HAPPENS not in [t.observation for t in example.turns]


def test_examples_become_alternating_chat_turns():
    example = load_examples()["clean"][0]
    messages = example_messages(example)
    assert messages[0] == {"role": "user", "content": opening(example.scene, example.task)}
    roles = [m["role"] for m in messages[1:]]
    assert roles == ["assistant", "user"] * (len(roles) // 2)
    for said, answer in zip(messages[1::2], messages[2::2], strict=True):
        assert said["content"].startswith("> ")
        if said["content"].startswith("> think: "):
            assert answer["content"] == THINK_REPLY


def test_a_test_split_example_is_refused(tmp_path):
    data = json.loads(examples_path().read_text())
    data["examples"]["put"][0]["game"] = "valid_unseen/pick_and_place_simple-X-None-Y-1/trial_1"
    with pytest.raises(ValueError, match="not a train game"):
        parse_examples(data)
    path = tmp_path / "examples.json"
    path.write_text(json.dumps(data))
    with pytest.raises(DataError, match="--rebuild react-examples"):
        load_examples(path)


def test_missing_examples_name_the_rebuild(tmp_path):
    with pytest.raises(DataError, match="--rebuild react-examples"):
        load_examples(tmp_path / "nothing.json")
    data = json.loads(examples_path().read_text())
    data["examples"]["heat"] = data["examples"]["heat"][:1]
    path = tmp_path / "short.json"
    path.write_text(json.dumps(data))
    with pytest.raises(DataError, match="'heat' has 1 examples"):
        load_examples(path)


@pytest.mark.parametrize(
    ("task", "task_type"),
    [
        ("put some spraybottle on toilet.", "put"),
        ("look at bowl under the desklamp.", "examine"),
        ("examine the pen with the desklamp.", "examine"),
        ("put a clean lettuce in diningtable.", "clean"),
        ("heat some egg and put it in garbagecan.", "heat"),
        ("put a hot apple in fridge.", "heat"),
        ("cool some pan and put it in stoveburner.", "cool"),
        ("find two pillow and put them in sofa.", "puttwo"),
        ("put two cellphone in bed.", "puttwo"),
    ],
)
def test_task_type_from_the_sentence(task, task_type):
    assert task_type_of_task(task) == task_type


def test_an_example_replays_in_the_engine(data_dir):
    # The file claims its observations are the engine's own text and its examples are won
    # (the build script checks all twelve; one here keeps the suite fast).
    example = load_examples()["put"][0]
    path = data_dir / "json_2.1.1" / example.game / "game.tw-pddl"
    with AlfworldEnv(Game(example.game, path, "put")) as env:
        start = env.reset()
        assert (start.info["scene"], start.task) == (example.scene, example.task)
        step = None
        for turn in example.turns:
            if turn.is_thought:
                continue
            step = env.step(turn.action)
            assert step.observation == turn.observation
        assert step is not None and step.won

