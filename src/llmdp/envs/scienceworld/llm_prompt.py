"""What the LLM goal writer is shown for ScienceWorld (``--language llm``): the instructions and
worked examples, each a train task sentence (variation 0 of its task, as the game printed it:
``data/train_tasks.json``) with the offline module's goal for it, so the examples grow with the
families that have goals and never disagree with them."""

from __future__ import annotations

import json
from functools import cache
from importlib import resources

from llmdp.errors import DataError, TaskParseError
from llmdp.language.base import GoalPrompt

FILE_NAME = "train_tasks.json"
INSTRUCTIONS = (
    "You turn a ScienceWorld task (an elementary science experiment in a house of rooms) into a "
    "PDDL goal for the domain below. Things are constants named as the game names them, spaces "
    "as underscores (orange_box, metal_pot, blue_jay_egg); a kind the task asks for (a living "
    "thing, a plant, an animal, a non-living thing) is an existential variable with its kind "
    "predicate. Never ask to focus on a thing the task does not name or describe: a wrong focus "
    "loses the game. Reply with the (:goal ...) expression only."
)


@cache
def train_tasks() -> dict[str, str]:
    """Game name -> task sentence, for each task's first train variation."""
    path = resources.files("llmdp.envs.scienceworld").joinpath("data", FILE_NAME)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        tasks = {str(k): str(v) for k, v in data["tasks"].items()}
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as exc:
        raise DataError(f"ScienceWorld's train task sentences ({FILE_NAME}) are unreadable "
                        f"({type(exc).__name__}): reinstall llmdp") from None
    return tasks


def goal_prompt() -> GoalPrompt:
    """The instructions and one worked example per task that has an offline goal."""
    from llmdp.envs.scienceworld.goals import translate

    shots = []
    for sentence in train_tasks().values():
        try:
            shots.append((sentence, translate(sentence)))
        except TaskParseError:
            continue
    return GoalPrompt(INSTRUCTIONS, tuple(shots))
