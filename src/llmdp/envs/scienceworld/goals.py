"""The offline language module for ScienceWorld: a task sentence's goal in PDDL.

`tasks.read_task` reads which of the 30 tasks a sentence states and its slots; each task family
(`families`) writes the goals of its tasks. Goals name things by their constants (`items.slug`
of the game's name: ``orange_box``).
"""

from __future__ import annotations

from llmdp.envs.scienceworld.families import FAMILIES
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.errors import TaskParseError

WRITERS = {task: writer for family in FAMILIES for task, writer in family.goals.items()}


def translate(task: str) -> str:
    """The goal text of a task sentence; `TaskParseError` if the task is unreadable or its
    family has no offline goal yet."""
    spec = read_task(task)
    writer = WRITERS.get(spec.task_id)
    if writer is None:
        raise TaskParseError(f"ScienceWorld task {spec.task_id} has no offline goal yet: "
                             f"tasks {', '.join(sorted(WRITERS))} have")
    return writer(spec.slots)
