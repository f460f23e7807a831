"""The offline language module for ScienceWorld: a task sentence's goal in PDDL.

`tasks.read_task` reads which of the 30 tasks a sentence states and its slots; each family adds
its goal writer to `WRITERS` (task id -> slots -> goal text). Goals name things by their
constants (`items.slug` of the game's name: ``orange_box``).
"""

from __future__ import annotations

from collections.abc import Callable

from llmdp.envs.scienceworld.items import slug
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.errors import TaskParseError

Writer = Callable[[dict[str, str]], str]

_FIND_KINDS = {"4-1": "living", "4-2": "nonliving", "4-3": "plant", "4-4": "animal"}


def _find(kind: str) -> Writer:
    def write(slots: dict[str, str]) -> str:
        box = slug(f"{slots['box']} box")
        return (f"(:goal (exists (?x - thing) (and ({kind} ?x) (focused ?x) "
                f"(boxed ?x {box}))))")
    return write


WRITERS: dict[str, Writer] = {task: _find(kind) for task, kind in _FIND_KINDS.items()}


def translate(task: str) -> str:
    """The goal text of a task sentence; `TaskParseError` if the task is unreadable or its
    family has no offline goal yet."""
    spec = read_task(task)
    writer = WRITERS.get(spec.task_id)
    if writer is None:
        raise TaskParseError(f"ScienceWorld task {spec.task_id} has no offline goal yet: "
                             f"tasks {', '.join(sorted(WRITERS))} have")
    return writer(spec.slots)
