"""Topic 4, find a living thing / non-living thing / plant / animal: focus on one, then put it
in the named box. The kinds are knowledge (`knowledge`); the core's schemas do the rest (a
plant goes to the box in its pot)."""

from __future__ import annotations

from collections.abc import Callable

from llmdp.envs.scienceworld.families.base import Family, GoalWriter
from llmdp.envs.scienceworld.items import slug

KINDS = {"4-1": "living", "4-2": "nonliving", "4-3": "plant", "4-4": "animal"}


def _writer(kind: str) -> GoalWriter:
    def write(slots: dict[str, str]) -> str:
        box = slug(f"{slots['box']} box")
        return f"(:goal (exists (?x - thing) (and ({kind} ?x) (focused ?x) (boxed ?x {box}))))"
    return write


FAMILY = Family("find", goals={task: _writer(kind) for task, kind in KINDS.items()})


#: the knowledge file's category names -> the domain's kind predicates
_PREDICATE = {"living": "living", "non-living": "nonliving", "plant": "plant",
              "animal": "animal"}


def kinds_for(task_id: str) -> Callable[[str], frozenset[str]]:
    """The kinds a name certainly has, as the domain's predicates, for one task: only where
    the game answered (or its answers imply) it, and never a focus this task's game ignored
    (4-2's sink): the focus rule's certainty."""
    from llmdp.envs.scienceworld.knowledge import shipped

    knowledge = shipped()

    def kinds(name: str) -> frozenset[str]:
        return frozenset(predicate for category, predicate in _PREDICATE.items()
                         if knowledge.target(name, category, task_id))
    return kinds
