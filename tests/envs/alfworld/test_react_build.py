"""The builder of ReAct's examples: its walkthrough reading and thoughts, and the shipped file's
format (the full rebuild replays train games: `llmdp data --env alfworld --rebuild
react-examples`, checked by hand to give back the committed file)."""

from __future__ import annotations

import json

from llmdp.envs.alfworld import react_build, vocabulary_build
from llmdp.envs.alfworld.data_tools import _shipped
from llmdp.envs.alfworld.react_examples import EXAMPLES_FILE, examples_path

WALKTHROUGH = ["go to countertop 1", "take mug 1 from countertop 1", "go to coffeemachine 1",
               "move mug 1 to coffeemachine 1"]


def test_a_walkthrough_that_acts_where_it_went_is_kept() -> None:
    assert react_build.acts_where_it_went(WALKTHROUGH)
    assert not react_build.acts_where_it_went(["go to countertop 1",
                                               "take mug 1 from countertop 2"])


def test_the_thoughts_follow_the_task_type() -> None:
    thinker = react_build.Thinker("put", WALKTHROUGH)
    assert thinker.plan() == ("To solve the task, I need to find and take a mug, then move it "
                              "to coffeemachine.")
    assert thinker.before(WALKTHROUGH[1]) == "Now I find a mug (1). Next, I need to take it."
    assert thinker.after(WALKTHROUGH[1]) == ("Now I take a mug (1). Next, I need to move it to "
                                             "coffeemachine 1.")


def test_the_shipped_files_are_in_the_builders_format() -> None:
    text = examples_path().read_text(encoding="utf-8")
    assert examples_path() == _shipped(EXAMPLES_FILE)
    assert react_build.to_json(json.loads(text)) == text
    assert json.loads(text)["built_by"] == react_build.BUILT_BY
    vocabulary = _shipped("vocabulary.json").read_text(encoding="utf-8")
    assert vocabulary_build.to_json(json.loads(vocabulary)) == vocabulary
