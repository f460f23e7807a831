"""How the agent looks in ScienceWorld: walk to the room (opening doors), open the container,
then ``look around``, which shows the whole room (the selectors' look rules)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.house import door_key
from llmdp.envs.scienceworld.items import slug
from llmdp.pddl.model import Action

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.world import ScienceWorldModel

LOOK = Action("look-around", ())  # the look the selectors add is sent as "look around"
WALKS = ("go", "teleport")


class LookRules:
    """The look rules of `llmdp.world.WorldModel` for ScienceWorld (see the module's doc)."""

    def here(self: ScienceWorldModel) -> frozenset[str]:  # type: ignore[misc]
        return frozenset({self.location}) if self.location else frozenset()

    def spot(self, place: str) -> frozenset[str]:
        return frozenset({place})

    def _target(self: ScienceWorldModel, place: str) -> tuple[str | None, str | None]:  # type: ignore[misc]
        """The room a place is seen from, and the container to open there (if any)."""
        item = self.items.get(place)
        if item is None:
            return place, None
        room = item.room if item.room else self.house.here
        return (slug(room) if room else None), (None if item.is_open else item.const)

    def _walk(self: ScienceWorldModel, room: str) -> list[str] | None:  # type: ignore[misc]
        here = self.house.here
        if here is None:
            return None
        return self.house.path(here, self.room_name(room))

    def look_cost(self: ScienceWorldModel, place: str, at: frozenset[str]) -> int:  # type: ignore[misc]
        room, opening = self._target(place)
        if room is None or room == self.location:
            return 1 + int(opening is not None)
        if self.teleport:
            return 2 + int(opening is not None)
        walk = self._walk(room) or []
        doors = self.house.doors
        shut = sum(1 for a, b in zip(walk, walk[1:], strict=False)
                   if not doors.get(door_key(a, b), False))
        return max(len(walk) - 1, 1) + shut + 1 + int(opening is not None)

    def look_step(self: ScienceWorldModel, place: str) -> Action:  # type: ignore[misc]
        """The next command towards seeing ``place``."""
        room, opening = self._target(place)
        if room is None or room == self.location:
            return Action("open", (opening, self.location)) if opening else LOOK
        here = self.location
        if self.teleport:
            return Action("teleport", (here, room))
        walk = self._walk(room)
        if not walk or len(walk) < 2:
            return LOOK
        nxt = walk[1]
        if not self.house.doors.get(door_key(walk[0], nxt), False):
            return Action("open-door", (here, slug(nxt)))
        return Action("go", (here, slug(nxt)))

    def look_first(self, plan: tuple[Action, ...], first: int, where: str) -> tuple[Action, ...]:
        return plan  # `find` is a plan step: every plan looks before it acts

    def defer_opening(self, plan: Sequence[Action]) -> tuple[Action, ...]:
        return tuple(plan)

    def is_bare_move(self, action: Action) -> bool:
        return False

    def approaches(self: ScienceWorldModel, action: Action, place: str) -> bool:  # type: ignore[misc]
        room, _ = self._target(place)
        if action.name in WALKS or action.name == "open-door":
            return action.args[1] == room
        return action.name == "open" and action.args[0] == place

    def is_walk(self, action: Action) -> bool:
        return action.name in WALKS
