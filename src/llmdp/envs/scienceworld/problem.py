"""One planning problem from ScienceWorld's W, one completion of B, and the goal.

The known rooms and doors, every thing seen with where it is and what it can do, the kinds
knowledge gives its name (living, plant, ...), the answer boxes the task names, each family's
facts (`families`), and the placeholders where the sampled world puts them. A goal constant
never seen is renamed to its placeholder.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.families import FAMILIES
from llmdp.envs.scienceworld.items import slug
from llmdp.envs.scienceworld.world_goal import KINDS
from llmdp.pddl.model import Atom, Problem, rename

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.world import ScienceWorldModel

BOX_SLOTS = ("box", "above", "below", "conductive", "nonconductive", "dominant", "recessive")


class Builder:
    """Objects and init atoms, gathered part by part."""

    def __init__(self) -> None:
        self.objects: dict[str, str] = {}
        self.atoms: set[Atom] = set()

    def add(self, predicate: str, *args: str) -> None:
        self.atoms.add(Atom(predicate, args))


def _rooms(b: Builder, world: ScienceWorldModel) -> None:
    for room in world.known_rooms():
        b.objects[slug(room)] = "room"
        if room in world.looked:
            b.add("looked", slug(room))
    for pair, is_open in world.house.doors.items():
        if len(pair) != 2:
            continue
        x, y = sorted(pair)
        for a, c in ((x, y), (y, x)):
            b.add("door", slug(a), slug(c))
            if is_open:
                b.add("door-open", slug(a), slug(c))
    if world.location:
        b.objects[world.location] = "room"
        b.add("at", world.location)
    if len(world.house.focused) < world.needs.focuses:
        b.add("may-focus")
    if world.teleport:
        b.add("teleport-ok")
        rooms = {slug(r) for r in world.known_rooms()} | ({world.location} - {None})
        for a in rooms:  # teleport reaches any room known by name, from any room (a plan
            for c in rooms - {a}:  # may teleport twice: workshop, then outside)
                b.add("door", a, c)


def _things(b: Builder, world: ScienceWorldModel, sample: Mapping[str, str]) -> None:
    boxes = {slug(f"{world.task.slots[s]} box") for s in BOX_SLOTS if s in world.task.slots}
    keep = set(world.relevant())
    for place in sample.values():  # a container a placeholder is sampled in, and its holders
        if world.items.get(place) is not None:
            keep |= {place, *(a.const for a in world.items.ancestors(place))}
    for item in world.items:
        if item.const not in keep:
            continue
        c = item.const
        b.objects[c] = "thing"
        if item.room is None:
            b.add("held", c)
        elif world.items.reachable(c):
            b.add("in-room", c, slug(item.room))
        if item.parent is not None and item.parent in keep:
            b.add("inside", c, item.parent)
            b.add("contained", c)
            holder = world.items.get(item.parent)
            if holder is not None and holder.movable and holder.name not in world.unmovable:
                b.add("carried-by", c, item.parent)
        if item.contents_seen:
            b.add("contents-known", c)
        for flag, predicate in ((item.container, "container"), (item.openable, "openable"),
                                (item.is_open, "is-open"), (item.switch, "switch"),
                                (item.active, "active")):
            if flag:
                b.add(predicate, c)
        if item.movable and item.name not in world.unmovable:
            b.add("movable", c)
        if c in world.focused:
            b.add("focused", c)
        if c in boxes:
            b.add("answer-box", c)
        for holder in world.items.ancestors(c)[:2]:  # in a box, or in a pot in a box
            if holder.const in boxes:
                b.add("boxed", c, holder.const)
        for kind in world.kinds(item) & set(KINDS) if c not in boxes else ():
            b.add(kind, c)  # an answer box is never the thing it takes (4-2's box)


def _placeholders(b: Builder, world: ScienceWorldModel, sample: Mapping[str, str]) -> None:
    boxes = {slug(f"{world.task.slots[s]} box") for s in BOX_SLOTS if s in world.task.slots}
    for placeholder, stands_for in world.placeholders().items():
        b.objects[placeholder] = "thing"
        if stands_for in boxes:
            b.add("answer-box", placeholder)
            b.add("container", placeholder)
            b.add("is-open", placeholder)
        else:
            b.add("movable", placeholder)
        for kind in stands_for.split("+"):
            if kind in KINDS:
                b.add(kind, placeholder)
        place = sample.get(placeholder)
        if place is None:
            continue
        if world.items.get(place) is not None:
            b.add("hidden-in", placeholder, place)
        else:
            b.objects.setdefault(place, "room")
            b.add("hidden-in-room", placeholder, place)


def problem_for(world: ScienceWorldModel, sample: Mapping[str, str],
                name: str = "scienceworld") -> Problem:
    """W, the sampled places of B's placeholders, and the goal, as one problem."""
    b = Builder()
    _rooms(b, world)
    _things(b, world, sample)
    _placeholders(b, world, sample)
    for family in FAMILIES:
        family.facts(b, world)
    formula = world.needs.formula
    assert formula is not None, "a problem needs a goal"
    names = {const: world.goal_name(const) for const in world.needs.constants}
    return Problem(name, tuple(sorted(b.objects.items())), frozenset(b.atoms),
                   rename(formula, names))
