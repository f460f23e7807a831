"""The part of the house the agent has seen: rooms on a grid, their exits, doors and frontiers.

TextWorld lays CookingWorld's rooms on a grid (each room in one cell, every connection between
neighbouring cells, going north then south returns: `tw_cooking/cooking.py`), so a room's grid
cell follows from the way the agent came in, and an exit towards a cell whose room is already
known leads there without walking it. An exit towards an unknown cell is a frontier: a place
where unseen things may be (`frontier_<room>_<dir>`), one step away from the map.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

DIRECTIONS = ("north", "south", "east", "west")
OPPOSITE = {"north": "south", "south": "north", "east": "west", "west": "east"}
STEP = {"north": (0, 1), "south": (0, -1), "east": (1, 0), "west": (-1, 0)}
FRONTIER = "frontier"


def frontier_name(room: str, direction: str) -> str:
    """The PDDL constant of the unknown room behind ``room``'s ``direction`` exit."""
    return f"{FRONTIER}_{room}_{direction}"


def is_frontier(name: str) -> bool:
    return name.startswith(f"{FRONTIER}_")


@dataclass
class Exit:
    """One exit of a room: its door (None: a doorway) and whether the door is open."""

    door: str | None = None
    door_open: bool = True


@dataclass
class HouseMap:
    """Known rooms with grid cells and exits; doors are shared by the two rooms they join."""

    rooms: dict[str, tuple[int, int]] = field(default_factory=dict)  # room -> grid cell
    exits: dict[str, dict[str, Exit]] = field(default_factory=dict)  # room -> dir -> exit
    door_open: dict[str, bool] = field(default_factory=dict)

    def add_room(self, room: str, came_from: str | None = None,
                 direction: str | None = None) -> None:
        """A room seen; its cell is its entrance's neighbour (the first room is at 0, 0)."""
        if room in self.rooms:
            return
        cell = (0, 0)
        if came_from in self.rooms and direction in STEP:
            x, y = self.rooms[came_from]
            dx, dy = STEP[direction]
            cell = (x + dx, y + dy)
        if cell in self.rooms.values():  # an unexpected layout: keep the room, off the grid
            cell = (10_000 + len(self.rooms), 10_000)
        self.rooms[room] = cell
        self.exits.setdefault(room, {})

    def set_exits(self, room: str, exits: dict[str, Exit]) -> None:
        """What a room's description says of its exits (the full list)."""
        self.exits[room] = dict(exits)
        for exit_ in exits.values():
            if exit_.door is not None:
                self.door_open[exit_.door] = exit_.door_open

    def neighbour(self, room: str, direction: str) -> str | None:
        """The known room behind an exit, from the grid; None for a frontier."""
        if room not in self.rooms or direction not in self.exits.get(room, {}):
            return None
        x, y = self.rooms[room]
        dx, dy = STEP[direction]
        return next((r for r, cell in self.rooms.items() if cell == (x + dx, y + dy)), None)

    def frontiers(self) -> list[tuple[str, str]]:
        """(room, direction) of every exit towards an unknown room, in a fixed order."""
        return [(room, d) for room in sorted(self.exits) for d in DIRECTIONS
                if d in self.exits[room] and self.neighbour(room, d) is None]

    def is_open(self, room: str, direction: str) -> bool:
        exit_ = self.exits[room][direction]
        return exit_.door is None or self.door_open.get(exit_.door, exit_.door_open)

    def path(self, start: str, goal: str) -> list[tuple[str, str]] | None:
        """The shortest walk (room, direction)* from ``start`` to a known room or a frontier."""
        if start == goal:
            return []
        came: dict[str, tuple[str, str]] = {}
        queue = deque([start])
        seen = {start}
        while queue:
            room = queue.popleft()
            for d in DIRECTIONS:
                if d not in self.exits.get(room, {}):
                    continue
                nxt = self.neighbour(room, d) or frontier_name(room, d)
                if nxt in seen:
                    continue
                seen.add(nxt)
                came[nxt] = (room, d)
                if nxt == goal:
                    return _walk(came, start, goal)
                if not is_frontier(nxt):
                    queue.append(nxt)
        return None

    def cost(self, start: str, goal: str) -> int | None:
        """Commands to get from ``start`` into ``goal``: one per step, one per closed door."""
        walk = self.path(start, goal)
        if walk is None:
            return None
        return sum(1 + (not self.is_open(room, d)) for room, d in walk)


def _walk(came: dict[str, tuple[str, str]], start: str, goal: str) -> list[tuple[str, str]]:
    steps = []
    node = goal
    while node != start:
        room, d = came[node]
        steps.append((room, d))
        node = room
    return steps[::-1]
