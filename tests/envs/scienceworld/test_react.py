"""ReAct on ScienceWorld: the shipped examples (train only, every task served, the builder's
format), command reading, the builder's checks, and `llmdp eval --agent react` playing one
train variation through the scripted server and the real simulator (the full rebuild plays 9
train variations: `llmdp data --env scienceworld --rebuild react-examples`)."""

from __future__ import annotations

import json
import threading
from collections import Counter
from pathlib import Path
from typing import Any

import pytest

from llmdp.envs.contract import Step
from llmdp.envs.scienceworld import ENVIRONMENT, react_build
from llmdp.envs.scienceworld.games import BY_ID, TASK_TYPES, Variation, to_game
from llmdp.envs.scienceworld.react_examples import examples_path, load_examples, read_command
from llmdp.errors import ConfigError, DataError
from llmdp.llm.usage import count_message_tokens
from tests.support.scripted_eval import run

REPO = Path(__file__).parents[3]
TASK_MARK = "Your task is to"
# 4-2 train variation 2: the kitchen's cupboard is non-living and the blue box is there. The
# model's spelling (capitals, a full stop) is the game's once read.
GAME = "4-2-find-non-living-thing/var-2"
ANSWERS = ("> Look around", "> Focus on Cupboard.", "> move cupboard to blue box")
SENT = ("look around", "focus on cupboard", "move cupboard to blue box")


def test_every_task_gets_its_topics_train_example() -> None:
    examples = ENVIRONMENT.react_examples()
    assert set(examples) == set(TASK_TYPES)
    for task, chosen in examples.items():
        assert [e.game.startswith("train/") for e in chosen] == [True]
        topic = chosen[0].game.split("/")[1].split("-")[0]
        assert topic == (task.split("-")[0] if not task.startswith("10-") else "5")
        messages = chosen[0].messages()
        assert messages[0]["content"].startswith(TASK_MARK)
        assert count_message_tokens(messages) < 3000  # room for the episode in 16k


def test_the_shipped_file_is_in_the_builders_format() -> None:
    text = examples_path().read_text(encoding="utf-8")
    payload = json.loads(text)
    assert react_build.to_json(payload) == text and payload["built_by"] == react_build.BUILT_BY
    for spec, example in zip(react_build.SPECS, payload["examples"], strict=True):
        variation = Variation(BY_ID[spec.task], spec.variation)
        assert example["game"] == f"train/{to_game(variation).name}"
        assert example["tasks"] == list(spec.serves)
        thoughts = [t for kind, t, _ in example["turns"] if kind == "think"]
        assert thoughts == [t for _, t in spec.thoughts]


def test_an_example_missing_a_task_or_malformed_is_one_line(tmp_path: Path) -> None:
    payload = json.loads(examples_path().read_text(encoding="utf-8"))
    payload["examples"] = payload["examples"][:1]
    short = tmp_path / "short.json"
    short.write_text(json.dumps(payload))
    with pytest.raises(DataError, match="serve no task 2-1, 2-2"):
        load_examples(TASK_TYPES, str(short))
    payload["examples"][0]["game"] = "test/1-2-melt/var-21"
    (tmp_path / "test.json").write_text(json.dumps(payload))
    with pytest.raises(DataError, match="train variations only"):
        load_examples(TASK_TYPES, str(tmp_path / "test.json"))
    (tmp_path / "bad.json").write_text("{")
    with pytest.raises(DataError, match="malformed"):
        load_examples(TASK_TYPES, str(tmp_path / "bad.json"))


@pytest.mark.parametrize(("text", "command"), [
    ("Open door to Kitchen.", "open door to kitchen"),
    ("`focus on  Ice`", "focus on ice"),
    ("0", "0"), (" 12 ", "12"),
    ("wait1", "wait1"), ("look at inclined plane B", "look at inclined plane b"),
    ("pick up thermometer", "pick up thermometer"), ("teleport to kitchen", "teleport to kitchen"),
    ("I think we should melt the ice", None), ("reset task", None), ("", None),
    ("1000", None), ("Sorry, my mistake", None),
])
def test_commands_are_read_as_the_game_spells_them(text: str, command: str | None) -> None:
    assert read_command(text) == command


def test_the_builder_takes_train_variations_only_and_places_every_thought() -> None:
    spec = react_build.SPECS[0]
    with pytest.raises(ConfigError, match="must come from a train variation"):
        react_build.build(react_build.Spec(spec.task, 21, spec.serves, spec.thoughts))
    with pytest.raises(ConfigError, match="serves task 2-1"):
        react_build.build_file(react_build.SPECS[:1])

    class Game:
        def __init__(self) -> None:
            self.sent: list[str] = []

        def step(self, command: str) -> Step:
            self.sent.append(command)
            won = len(self.sent) == 2
            return Step(f"after {command}", won, False, (), len(self.sent), {"won": won})

    turns = react_build._play(Game(), ["look around", "focus on ice", "wait"],
                              [("", "first"), ("focus", "sure")], "g")
    assert turns == [("think", "first", ""), ("act", "look around", "after look around"),
                     ("think", "sure", ""), ("act", "focus on ice", "after focus on ice")]
    with pytest.raises(DataError, match="no command starting with 'mix'"):
        react_build._play(Game(), ["look around", "focus on ice"], [("mix", "x")], "g")
    with pytest.raises(DataError, match="did not win"):
        react_build._play(Game(), ["look around"], [], "g")


class _Player:
    """The scripted model: one thought, then `ANSWERS` in turn, counted from the episode's
    turns (the episode opens with the last user message stating a task)."""

    def __init__(self) -> None:
        self.asked: Counter[str] = Counter()
        self._lock = threading.Lock()

    def __call__(self, messages: list[dict[str, Any]]) -> str:
        opening = max(i for i, m in enumerate(messages)
                      if m["role"] == "user" and str(m["content"]).startswith(TASK_MARK))
        answers = [m for m in messages[opening:] if m["role"] == "assistant"]
        kind = "act" if answers else "think"
        with self._lock:
            self.asked[kind] += 1
        if not answers:
            return "> think: A cupboard is not alive. I look around, then focus on it."
        return ANSWERS[min(len(answers) - 1, len(ANSWERS) - 1)]


def test_react_plays_a_train_variation(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.chdir(REPO)
    player = _Player()
    out = tmp_path / "react"
    stats = run(["--env", "scienceworld", "--agent", "react", "--split",
                 "variations:4-2:2", "--workers", "1", "--no-progress", "--no-cache",
                 "--out", str(out)], lifetime_s=120.0, model=player)
    assert stats["exit_code"] == 0, stats
    (result,) = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert result["game"] == GAME and result["agent"] == "react", result
    assert result["success"] and result["score"] == 100.0 and result["steps"] == 3, result
    assert player.asked == {"think": 1, "act": 3}
    (trace,) = (out / "traces").iterdir()
    steps = [json.loads(line) for line in trace.read_text().splitlines()]
    start = steps[0]
    assert start["react_examples"] == ["train/4-1-find-living-thing/var-3"]
    acted = [(r["action"], r["observation"]) for r in steps if r.get("action")]
    assert [a for a, _ in acted] == list(SENT)
    assert acted[1][1] == "You focus on the cupboard."
    assert acted[2][1].endswith("You move the cupboard to the blue box.")
