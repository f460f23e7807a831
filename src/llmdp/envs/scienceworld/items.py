"""The things the agent has seen in ScienceWorld, kept as a table it can update.

Each `Item` has a PDDL constant (stable across looks: a re-printed room reuses the constants of
the names it held), the game's name for it now, and where it is: in a room (at the top, or
inside another item) or in the inventory. What the printed entry shows decides what it is: an
entry with contents or an ``On/In the X is:`` sentence holds things, ``The X door is open``
opens, a state clause (``which is turned off``) makes it a switch. A room's new description
replaces what was known of that room; an inventory listing replaces the inventory.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from llmdp.envs.scienceworld.observe import Room, Thing

INVENTORY = "inventory"
FIXED = frozenset({"agent", "air", "ground"})  # printed in rooms, never carried
_SLUG = re.compile(r"[^a-z0-9]+")
_HOLDS_SENTENCE = re.compile(r"\. (?:On|In) the .+? is:")


def slug(name: str) -> str:
    """A game name as a PDDL constant: ``orange box`` -> ``orange_box``."""
    text = _SLUG.sub("_", name.lower()).strip("_") or "thing"
    return text if text[0].isalpha() else f"t_{text}"


@dataclass
class Item:
    """One thing as last seen (see the module's docstring)."""

    const: str
    name: str
    room: str | None  # None: in the inventory
    parent: str | None = None  # the holding item's constant; None at the top of a room
    container: bool = False
    openable: bool = False
    is_open: bool = True
    contents_seen: bool = True
    switch: bool = False
    active: bool = False
    movable: bool = True
    substance: bool = False
    text: str = ""
    temperature: float | None = None
    stage: str | None = None


class Items:
    """The table of seen things: constants, names, places."""

    def __init__(self) -> None:
        self.by_const: dict[str, Item] = {}

    def __iter__(self):
        return iter(list(self.by_const.values()))

    def get(self, const: str) -> Item | None:
        return self.by_const.get(const)

    def named(self, name: str) -> list[Item]:
        return [i for i in self.by_const.values() if i.name == name]

    def _new_const(self, name: str, reuse: dict[str, list[str]]) -> str:
        pool = reuse.get(name)
        if pool:
            return pool.pop(0)
        base = slug(name)
        const, k = base, 1
        while const in self.by_const:
            k += 1
            const = f"{base}_{k}"
        return const

    def see_room(self, room: Room) -> None:
        """Replace what was known of ``room`` by its new description."""
        reuse = self._forget(lambda i: i.room == room.name)
        for thing in room.things:
            self._add(thing, room.name, None, reuse)

    def see_inventory(self, things: tuple[Thing, ...]) -> None:
        reuse = self._forget(lambda i: i.room is None)
        for thing in things:
            self._add(thing, None, None, reuse)

    def _forget(self, which) -> dict[str, list[str]]:
        reuse: dict[str, list[str]] = {}
        for item in [i for i in self.by_const.values() if which(i)]:
            reuse.setdefault(item.name, []).append(item.const)
            del self.by_const[item.const]
        return reuse

    def _add(self, thing: Thing, room: str | None, parent: str | None,
             reuse: dict[str, list[str]]) -> None:
        const = self._new_const(thing.name, reuse)
        if thing.name == "agent":
            return
        holds = (thing.contents is not None or thing.relation is not None
                 or thing.is_open is not None)
        furniture = thing.is_open is not None or bool(_HOLDS_SENTENCE.search(thing.text))
        item = Item(const, thing.name, room, parent, container=holds,
                    openable=thing.is_open is not None,
                    is_open=thing.is_open is not False,
                    contents_seen=thing.contents is not None or thing.is_open is not False,
                    switch=thing.on is not None, active=bool(thing.on),
                    movable=thing.name not in FIXED and not furniture, substance=thing.substance,
                    text=thing.text, temperature=thing.temperature, stage=thing.stage)
        self.by_const[const] = item
        for inner in thing.contents or ():
            self._add(inner, room, const, reuse)

    def descendants(self, const: str) -> list[Item]:
        out, frontier = [], [const]
        while frontier:
            parent = frontier.pop()
            for item in self.by_const.values():
                if item.parent == parent:
                    out.append(item)
                    frontier.append(item.const)
        return out

    def move(self, const: str, room: str | None, parent: str | None) -> None:
        """``const`` (and what it holds) now in ``room`` (None: inventory) under ``parent``."""
        item = self.by_const.get(const)
        if item is None:
            return
        item.room, item.parent = room, parent
        for inner in self.descendants(const):
            inner.room = room

    def ancestors(self, const: str) -> list[Item]:
        out, item = [], self.by_const.get(const)
        while item is not None and item.parent is not None:
            item = self.by_const.get(item.parent)
            if item is not None:
                out.append(item)
        return out

    def reachable(self, const: str) -> bool:
        """Seen and not shut inside a closed holder."""
        return all(a.is_open for a in self.ancestors(const))
