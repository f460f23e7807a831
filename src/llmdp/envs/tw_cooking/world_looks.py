"""How looking works in CookingWorld: walking to a frontier or a container and what it costs.

A mixin of `world.KitchenWorld`, for the selectors (`llmdp.selection`). A look is the walk
along the known map (a step per exit, an "open" per closed door), plus opening a container
once in its room; entering a frontier shows the room behind it. Plans need no rewriting: the
domain never lets a plan act on what is out of sight.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from llmdp.envs.tw_cooking.house_map import HouseMap, frontier_name, is_frontier
from llmdp.pddl.model import Action

INVENTORY = "inventory"
WALKS = frozenset({"go", "go-through"})


class LookRules:
    """The looking half of `KitchenWorld` (which defines the attributes used here)."""

    map: HouseMap
    location: str | None
    holders: dict[str, str]

    if TYPE_CHECKING:  # defined by KitchenWorld
        opened: set[str]

    def here(self) -> frozenset[str]:
        """The room the agent is in and the furniture in it."""
        if self.location is None:
            return frozenset()
        return frozenset({self.location, *(h for h, r in self.holders.items()
                                           if r == self.location)})

    def spot(self, place: str) -> frozenset[str]:
        return frozenset({place})

    def _room_of(self, place: str) -> tuple[str | None, int]:
        """The known room from which ``place`` is looked at, and the steps beyond it."""
        if place == INVENTORY:
            return self.location, 0
        if place in self.holders:
            return self.holders[place], 0
        if is_frontier(place):
            return next((room for room, d in self.map.frontiers()
                         if frontier_name(room, d) == place), None), 1
        return (place if place in self.map.rooms else None), 0

    def look_cost(self, place: str, at: frozenset[str]) -> int:
        """Commands to see ``place`` from the spot ``at`` (a room, furniture or a frontier)."""
        if place == INVENTORY:
            return 1
        start, beyond = self._room_of(next(iter(at))) if at else (self.location, 0)
        if start is None:
            start = self.location
        opening = int(place in self.holders and place not in self.opened)
        if start is None:
            return 1 + opening
        target = place if is_frontier(place) else self._room_of(place)[0]
        if target is None:
            return 1 + opening
        walk = self.map.cost(start, target)
        return max(1, beyond + (walk if walk is not None else 1) + opening)

    def look_step(self, place: str) -> Action:
        """The next command towards seeing ``place``: a step of the walk, or opening it."""
        if place == INVENTORY:
            return Action("check-inventory", ())
        if place in self.holders and self.holders[place] == self.location:
            return Action("open-container", (place, self.holders[place]))
        target = place if is_frontier(place) else self._room_of(place)[0]
        walk = self.map.path(self.location, target) if self.location and target else None
        if not walk:
            return Action("look", ())
        room, d = walk[0]
        exit_ = self.map.exits[room][d]
        nxt = self.map.neighbour(room, d) or frontier_name(room, d)
        if exit_.door is None:
            return Action("go", (room, d, nxt))
        if not self.map.is_open(room, d):
            return Action("open-door", (room, d, exit_.door))
        return Action("go-through", (room, d, nxt, exit_.door))

    def look_first(self, plan: tuple[Action, ...], first: int, where: str) -> tuple[Action, ...]:
        return plan  # the domain already makes every plan look before it acts

    def defer_opening(self, plan: Sequence[Action]) -> tuple[Action, ...]:
        return tuple(plan)

    def is_bare_move(self, action: Action) -> bool:
        """No move can wait until after a look: unlike ALFWorld's "go to", a step through an
        exit changes where every later step starts."""
        return False

    def approaches(self, action: Action, place: str) -> bool:
        if action.name == "open-container":
            return action.args[0] == place
        if action.name == "check-inventory":
            return place == INVENTORY
        if action.name in WALKS:
            return action.args[2] == place or self.holders.get(place) == action.args[2]
        if action.name == "open-door" and is_frontier(place):
            return frontier_name(action.args[0], action.args[1]) == place
        return False

    def is_walk(self, action: Action) -> bool:
        return action.name in WALKS
