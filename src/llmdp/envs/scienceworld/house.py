"""The part of ScienceWorld's house the agent has seen, kept from what the game printed.

ScienceWorld's rooms are joined by doors, each printed from both sides (``A door to the
hallway (that is closed)``), so a door is one pair of rooms with one state. A room known only
by a door is a frontier: unseen things may be there. The house keeps the room the agent is in
(from ``look around`` and ``You move to the X.``), each visited room's last description, the
doors, the inventory, what was focused on, and a pending ambiguity prompt. `path` is the
shortest way over known doors. W and B for the planner are to be built on it.
"""

from __future__ import annotations

import re
from collections import deque
from dataclasses import dataclass, field

from llmdp.envs.scienceworld.observe import (
    Kind,
    Room,
    Thing,
    ambiguity_options,
    kind_of,
    parse_inventory,
    parse_room,
)

_MOVED_TO = re.compile(r"You (?:move|teleport) to the (?P<room>.+?)\.$")
_OPEN_DOOR = re.compile(r"(?P<verb>open|close) door to (?P<room>.+)$")
_FOCUS = re.compile(r"You focus on the (?P<thing>.+?)\.$")


def door_key(a: str, b: str) -> frozenset[str]:
    return frozenset((a, b))


@dataclass
class House:
    """What the agent knows of the house (see the module's docstring)."""

    here: str | None = None
    rooms: dict[str, Room] = field(default_factory=dict)  # visited room -> its last look
    doors: dict[frozenset[str], bool] = field(default_factory=dict)  # rooms -> open
    inventory: tuple[Thing, ...] | None = None  # None until an inventory was printed
    focused: list[str] = field(default_factory=list)
    pending: dict[int, str] | None = None  # the ambiguity prompt's options, while it waits

    def observe(self, command: str, text: str) -> Kind:
        """Take in one command and the game's answer; the answer's kind."""
        kind = kind_of(text)
        self.pending = ambiguity_options(text) if kind is Kind.AMBIGUOUS else None
        if kind is Kind.ROOM:
            self.see_room(parse_room(text))
        elif kind is Kind.INVENTORY:
            self.inventory = parse_inventory(text)
        elif kind is Kind.MOVED_TO and (match := _MOVED_TO.match(text.strip())):
            self.here = match["room"]
        elif kind in (Kind.OPENED, Kind.ALREADY, Kind.CLOSED) and self.here:
            door = _OPEN_DOOR.match(command.strip())
            if door and door["room"] != self.here:
                self.doors[door_key(self.here, door["room"])] = door["verb"] == "open"
        elif kind is Kind.FOCUS and (match := _FOCUS.match(text.strip())):
            self.focused.append(match["thing"])
        return kind

    def see_room(self, room: Room | None) -> None:
        if room is None:
            return
        self.here = room.name
        self.rooms[room.name] = room
        for other, is_open in room.doors.items():
            self.doors[door_key(room.name, other)] = is_open

    def known_rooms(self) -> set[str]:
        """Every room visited or seen behind a door."""
        return set(self.rooms) | {room for pair in self.doors for room in pair}

    def frontier(self) -> set[str]:
        """Rooms known only by a door: not visited yet."""
        return self.known_rooms() - set(self.rooms)

    def neighbours(self, room: str) -> dict[str, bool]:
        """The rooms ``room``'s known doors lead to, and whether each door is open."""
        return {next(iter(pair - {room})): is_open for pair, is_open in self.doors.items()
                if room in pair and len(pair) == 2}

    def path(self, start: str, goal: str) -> list[str] | None:
        """The rooms from ``start`` to ``goal`` over known doors (fewest doors), or None."""
        before: dict[str, str | None] = {start: None}
        queue = deque([start])
        while queue:
            room = queue.popleft()
            if room == goal:
                rooms = [room]
                while (room := before[room]) is not None:  # type: ignore[assignment]
                    rooms.append(room)
                return rooms[::-1]
            for other in sorted(self.neighbours(room)):
                if other not in before:
                    before[other] = room
                    queue.append(other)
        return None

    def where(self, name: str) -> list[tuple[str, tuple[str, ...]]]:
        """Where a thing named ``name`` was last seen: (room, holders from the room down)."""
        found = []
        for room_name, room in self.rooms.items():
            for thing in room.things:
                found.extend((room_name, holders) for holders in _paths(thing, name, ()))
        return found


def _paths(thing: Thing, name: str, holders: tuple[str, ...]):
    if thing.name == name:
        yield holders
    for inner in thing.contents or ():
        yield from _paths(inner, name, (*holders, thing.name))
