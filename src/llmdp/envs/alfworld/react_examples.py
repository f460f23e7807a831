"""ALFWorld's ReAct examples: two solved training episodes per task type, shipped as package data.

The file (src/llmdp/envs/alfworld/data/react_examples.json) is rebuilt by `llmdp data --env
alfworld --rebuild react-examples` (`react_build`) from TRAIN games only, by replaying their
expert walkthroughs through the real environment; every observation in it is the game's own
text. Here it is read, checked and turned into chat turns.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

from llmdp.baselines.react_format import THINK_PREFIX, THINK_REPLY
from llmdp.errors import DataError

TASK_TYPES = ("put", "examine", "clean", "heat", "cool", "puttwo")
EXAMPLES_PER_TYPE = 2
EXAMPLES_FILE = "react_examples.json"
REBUILD = ("rebuild it with `llmdp data --env alfworld --rebuild react-examples` (train games "
           "only)")


@dataclass(frozen=True)
class Turn:
    """One model turn of an example: a thought (answered "OK.") or an action and its result."""

    thought: str | None = None
    action: str | None = None
    observation: str | None = None

    @property
    def is_thought(self) -> bool:
        return self.thought is not None


@dataclass(frozen=True)
class Example:
    """A solved episode: where it came from, its opening text and its turns."""

    game: str
    task_type: str
    scene: str
    task: str
    turns: tuple[Turn, ...]

    @property
    def actions(self) -> tuple[str, ...]:
        """The commands it sends to the game, in order."""
        return tuple(t.action for t in self.turns if t.action is not None)

    def messages(self) -> list[dict[str, str]]:
        """The example as chat turns (`example_messages`)."""
        return example_messages(self)


def opening(scene: str, task: str) -> str:
    """The first user message of an episode: the scene line and the task, as the game words them."""
    return f"{scene}\nYour task is to: {task}"


def example_messages(example: Example) -> list[dict[str, str]]:
    """The example as chat turns: its opening, then "> think: ..."/"OK." and "> action"/result."""
    messages = [{"role": "user", "content": opening(example.scene, example.task)}]
    for turn in example.turns:
        if turn.is_thought:
            messages.append({"role": "assistant", "content": f"> {THINK_PREFIX}{turn.thought}"})
            messages.append({"role": "user", "content": THINK_REPLY})
        else:
            messages.append({"role": "assistant", "content": f"> {turn.action}"})
            messages.append({"role": "user", "content": turn.observation or ""})
    return messages


def examples_path() -> Path:
    """Where the package's examples file is."""
    return Path(str(resources.files("llmdp.envs.alfworld").joinpath("data", EXAMPLES_FILE)))


def load_examples(path: str | Path | None = None) -> dict[str, tuple[Example, ...]]:
    """Task type -> its two examples, from `path` or the package's file; DataError if unusable."""
    source = Path(path) if path is not None else examples_path()
    return _load(str(source))


@cache
def _load(source: str) -> dict[str, tuple[Example, ...]]:
    try:
        data = json.loads(Path(source).read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DataError(f"ReAct examples file {source} is missing: {REBUILD}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise DataError(
            f"ReAct examples file {source} is not valid JSON ({exc}): {REBUILD}") from None
    try:
        return parse_examples(data)
    except (KeyError, TypeError, ValueError) as exc:
        raise DataError(f"ReAct examples file {source} is malformed ({exc}): {REBUILD}") from None


def parse_examples(data: Mapping[str, Any]) -> dict[str, tuple[Example, ...]]:
    """Check and convert the file's JSON; raise ValueError naming what is wrong."""
    by_type = data["examples"]
    out: dict[str, tuple[Example, ...]] = {}
    for task_type in TASK_TYPES:
        entries = by_type.get(task_type, [])
        if len(entries) != EXAMPLES_PER_TYPE:
            raise ValueError(
                f"task type {task_type!r} has {len(entries)} examples, not {EXAMPLES_PER_TYPE}")
        out[task_type] = tuple(_example(task_type, entry) for entry in entries)
    return out


def _example(task_type: str, entry: Mapping[str, Any]) -> Example:
    game = str(entry["game"])
    if not game.startswith("train/"):
        # The examples are in every ReAct prompt: one from an evaluation split would leak it.
        raise ValueError(f"example game {game!r} is not a train game")
    turns = []
    for raw in entry["turns"]:
        if "think" in raw:
            turns.append(Turn(thought=str(raw["think"])))
        else:
            turns.append(Turn(action=str(raw["action"]), observation=str(raw["observation"])))
    if not any(not t.is_thought for t in turns):
        raise ValueError(f"example {game!r} has no actions")
    return Example(game, task_type, str(entry["scene"]), str(entry["task"]), tuple(turns))


def task_type_of_task(task: str) -> str:
    """The task type of a task sentence, for an env that does not say (game folders do)."""
    words = task.lower().replace(".", " ").split()
    if words[:2] == ["look", "at"] or words[:1] == ["examine"]:
        return "examine"
    for word, task_type in (("two", "puttwo"), ("clean", "clean"), ("hot", "heat"),
                            ("heat", "heat"), ("cool", "cool")):
        if word in words:
            return task_type
    return "put"
