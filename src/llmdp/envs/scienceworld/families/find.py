"""Topic 4, find a living thing / non-living thing / plant / animal: focus on one, then put it
in the named box. The kinds are knowledge (`knowledge`); the core's schemas do the rest. The
thing is picked up before it is focused (the game takes a focus on a thing in hand), so the one
focus is never spent on a liquid or a fixture that cannot be carried to the box; in 4-2's box
room it is focused and moved in where it is. The box is in W where the task sentence puts it,
and each kind is looked for in its room first (`_KIND_ROOMS`)."""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.families.base import Family, GoalWriter
from llmdp.envs.scienceworld.items import Item, slug

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.problem import Builder
    from llmdp.envs.scienceworld.world import ScienceWorldModel

#: a thing counted one by one is printed with an article ("a bowl"); a mass ("blue paint",
#: "soil") without one
_COUNTED = re.compile(r"(?:a|an|the) ", re.IGNORECASE)
KINDS = {"4-1": "living", "4-2": "nonliving", "4-3": "plant", "4-4": "animal"}


def _writer(kind: str) -> GoalWriter:
    def write(slots: dict[str, str]) -> str:
        box = slug(f"{slots['box']} box")
        return f"(:goal (exists (?x - thing) (and ({kind} ?x) (focused ?x) (boxed ?x {box}))))"
    return write


def _facts(b: Builder, world: ScienceWorldModel) -> None:
    """The thing is focused once it is in hand: a liquid or a fixture the game will not let
    go of is found out before the one focus is spent on it. In 4-2's box room a thing is
    focused where it is and moved straight into the box (no pick-up): masses are never the
    thing (`_told`), and every other thing a 4-2 train run picked up was carried."""
    task = world.task.task_id
    in_box_room = task == "4-2" and world.location == slug(world.task.slots.get("box_room", ""))
    if task in KINDS and not in_box_room:
        b.add("focus-in-hand")


def _told(world: ScienceWorldModel) -> None:
    """The box is where the task sentence says ("the red box in the kitchen"; printed loose
    there on every train variation): it is in W before that room is looked at, so no look is
    spent on finding it. A look at the room replaces it by what the room shows."""
    slots = world.task.slots
    if world.task.task_id not in KINDS:
        return
    # a substance is poured, not carried ("You can't pick up a liquid directly": 4-2 var 1's
    # "wood cup (containing blue paint)", printed without an article): never the thing, while
    # a room always has things that are carried
    world.unmovable.update(i.name for i in world.items if i.substance or (
        i.parent is not None and not _COUNTED.match(i.text)))
    if "box" not in slots or "box_room" not in slots:
        return
    room = next((r for r in world.known_rooms() if slug(r) == slug(slots["box_room"])), None)
    const = slug(f"{slots['box']} box")
    if room is None or room in world.looked or world.items.get(const) is not None:
        return
    world.items.by_const[const] = Item(const, f"{slots['box']} box", room, container=True,
                                       movable=False)


#: where every train variation had the kind loose: animals outside (the greenhouse's bees are
#: shut in their hive), plants in the greenhouse's pots, non-living things in the box's room
_KIND_ROOMS = {"4-2": ("nonliving", ""), "4-3": ("plant", "greenhouse"),
               "4-4": ("animal", "outside")}


def _room_hints(world: ScienceWorldModel) -> dict[str, str]:
    """The kind's room, until a look there found none of it (then anywhere unseen): no look
    is spent in a room passed on the way (the greenhouse on the way outside)."""
    kind, room = _KIND_ROOMS.get(world.task.task_id, ("", ""))
    room = room or slug(world.task.slots.get("box_room", ""))
    looked = {slug(r) for r in world.looked}
    return {kind: room} if kind and room and room not in looked else {}


FAMILY = Family("find", goals={task: _writer(kind) for task, kind in KINDS.items()},
                facts=_facts, told=_told, room_hints=_room_hints)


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
