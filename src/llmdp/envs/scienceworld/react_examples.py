"""ReAct on ScienceWorld: one worked example per topic (a train variation's gold path), and
command reading.

The example file (``envs/scienceworld/data/react_examples.json``) is rebuilt by ``llmdp data
--env scienceworld --rebuild react-examples`` (`react_build`) from TRAIN variations, by
replaying the simulator's gold path through the real game with a few thoughts added; every
observation in it is the game's text. Each example serves the tasks it lists (its topic's, as
ALFWorld's examples serve their task type); an episode gets the examples of its task.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from importlib import resources
from pathlib import Path

from llmdp.baselines.react_format import example_messages
from llmdp.errors import DataError

FILE_NAME = "react_examples.json"
REBUILD = ("rebuild it with `llmdp data --env scienceworld --rebuild react-examples` (train "
           "variations only)")
#: The first words of the simulator's own actions (its ``help``: activate OBJ, close OBJ, ...,
#: wait1; ``reset task`` left out, it is no move in the game), the aliases it answers alike
#: (examine = look at, take/get = pick up, drop = put down, look = look around, walk = go,
#: consume = eat) and ``teleport`` (``--settings easy``).
VERBS = frozenset({
    "activate", "close", "connect", "deactivate", "disconnect", "dunk", "eat", "flush",
    "focus", "go", "inventory", "look", "mix", "move", "open", "pick", "pour", "put", "read",
    "task", "use", "wait", "wait1", "teleport", "examine", "take", "get", "drop", "walk",
    "consume"})
_NUMBER = re.compile(r"\d{1,3}")


@dataclass(frozen=True)
class Example:
    """A solved train variation: its opening text, its turns (thought | action + answer) and
    the tasks it serves."""

    game: str
    tasks: tuple[str, ...]
    opening: str
    turns: tuple[tuple[str, str, str], ...]  # (kind, text, observation): "think" or "act"

    def messages(self) -> list[dict[str, str]]:
        return example_messages(self.opening, self.turns)


def examples_path() -> Path:
    return Path(str(resources.files("llmdp.envs.scienceworld").joinpath("data", FILE_NAME)))


@cache
def _examples(source: str) -> tuple[Example, ...]:
    try:
        data = json.loads(Path(source).read_text(encoding="utf-8"))
        examples = tuple(
            Example(str(e["game"]), tuple(str(t) for t in e["tasks"]), str(e["opening"]),
                    tuple((str(k), str(t), str(o)) for k, t, o in e["turns"]))
            for e in data["examples"])
    except FileNotFoundError:
        raise DataError(f"scienceworld ReAct examples {source} are missing: {REBUILD}") from None
    except (json.JSONDecodeError, KeyError, TypeError, ValueError) as exc:
        raise DataError(f"scienceworld ReAct examples {source} are malformed ({exc}): "
                        f"{REBUILD}") from None
    if not examples or any(not e.game.startswith("train/") for e in examples):
        raise DataError(f"scienceworld ReAct examples {source} must hold train variations "
                        f"only: {REBUILD}")
    return examples


def load_examples(task_types: Sequence[str], path: str | None = None
                  ) -> Mapping[str, Sequence[Example]]:
    """The worked examples of every task type: those that list it (DataError if one has none)."""
    examples = _examples(str(path or examples_path()))
    chosen = {task: [e for e in examples if task in e.tasks] for task in task_types}
    missing = [task for task, found in chosen.items() if not found]
    if missing:
        raise DataError(f"scienceworld ReAct examples {path or examples_path()} serve no task "
                        f"{', '.join(missing)}: {REBUILD}")
    return chosen


def read_command(text: str) -> str | None:
    """A model's command as the game reads it (lower case, one space), or None if it is none:
    it starts with one of the game's verbs, or it is a bare number (an answer to the game's
    "enter the number for the action you intended")."""
    command = " ".join(text.strip().strip("`'\"").split()).rstrip(".").strip().lower()
    if _NUMBER.fullmatch(command):
        return command
    words = command.split()
    if not words or words[0] not in VERBS:
        return None
    return command
