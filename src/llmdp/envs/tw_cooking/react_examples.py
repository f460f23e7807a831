"""ReAct on CookingWorld: one worked example (a train game's walkthrough), and command reading.

The example file (``envs/tw_cooking/data/react_examples.json``) is rebuilt by ``llmdp data
--env tw-cooking --rebuild react-examples`` (`react_build`) from a TRAIN seed, by replaying the
generator's own walkthrough through the real game with a few thoughts added; every observation
in it is the game's text. As in the anchor's setup, the same single example serves every task type.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from importlib import resources
from pathlib import Path

from llmdp.baselines.react_format import example_messages
from llmdp.errors import DataError

FILE_NAME = "react_examples.json"
REBUILD = ("rebuild it with `llmdp data --env tw-cooking --rebuild react-examples` (train seeds "
           "only)")
VERBS = frozenset({"go", "north", "south", "east", "west", "open", "close", "take", "drop",
                   "put", "insert", "examine", "read", "slice", "dice", "chop", "cook",
                   "prepare", "eat", "inventory", "look"})


@dataclass(frozen=True)
class Example:
    """A solved train episode: its opening text and its turns (thought | action + answer)."""

    game: str
    opening: str
    turns: tuple[tuple[str, str, str], ...]  # (kind, text, observation): "think" or "act"

    def messages(self) -> list[dict[str, str]]:
        return example_messages(self.opening, self.turns)


def examples_path() -> Path:
    return Path(str(resources.files("llmdp.envs.tw_cooking").joinpath("data", FILE_NAME)))


@cache
def _examples(source: str) -> tuple[Example, ...]:
    try:
        data = json.loads(Path(source).read_text(encoding="utf-8"))
        examples = tuple(
            Example(str(e["game"]), str(e["opening"]),
                    tuple((str(k), str(t), str(o)) for k, t, o in e["turns"]))
            for e in data["examples"])
    except FileNotFoundError:
        raise DataError(f"tw-cooking ReAct examples {source} are missing: {REBUILD}") from None
    except (json.JSONDecodeError, KeyError, TypeError, ValueError) as exc:
        raise DataError(f"tw-cooking ReAct examples {source} are malformed ({exc}): "
                        f"{REBUILD}") from None
    if not examples or any(not e.game.startswith("train/") for e in examples):
        raise DataError(f"tw-cooking ReAct examples {source} must hold train games only: "
                        f"{REBUILD}")
    return examples


def load_examples(task_types: Sequence[str], path: str | None = None
                  ) -> Mapping[str, Sequence[Example]]:
    """The worked examples for every task type (one set shared by all)."""
    examples = _examples(str(path or examples_path()))
    return {task_type: examples for task_type in task_types}


def read_command(text: str) -> str | None:
    """A model's command, normalised as the game reads it, or None if it is no command."""
    command = " ".join(text.strip().strip("`'\"").split()).rstrip(".").strip()
    words = command.lower().split()
    if not words or words[0] not in VERBS:
        return None
    return " ".join(w if w == "BBQ" else w.lower() for w in command.split())
