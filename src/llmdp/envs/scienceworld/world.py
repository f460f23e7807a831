"""W and B for one ScienceWorld episode: the house as seen so far, and where unseen things may be.

W: the rooms and doors (`house`), the things seen and where they are (`items`), what was
focused, and each family's own facts (`facts`). B: for each thing the goal needs that was never
seen (a constant it names, or a thing of a kind it asks for: a living thing, a plant), a
placeholder with the places it may still be: rooms known only by a door or never looked at, and
containers whose inside was never seen. A look around shows a room whole, so one look settles
every placeholder's hope in that room.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from llmdp.envs.scienceworld.families import FAMILIES
from llmdp.envs.scienceworld.house import House
from llmdp.envs.scienceworld.items import INVENTORY, Items, slug
from llmdp.envs.scienceworld.observe import Kind, parse_inventory, parse_room
from llmdp.envs.scienceworld.tasks import TaskSpec
from llmdp.envs.scienceworld.world_goal import GoalNeeds
from llmdp.envs.scienceworld.world_looks import LookRules
from llmdp.pddl.model import Action, Problem
from llmdp.world.base import PLACEHOLDER_MARK

Categories = Callable[[str], frozenset[str]]
ROOM_NAME_SLOTS = ("room", "box_room")


def no_categories(name: str) -> frozenset[str]:
    return frozenset()


class ScienceWorldModel(LookRules):
    """W and B for one ScienceWorld episode (a `llmdp.world.WorldModel`)."""

    location_predicate = "in-room"

    def __init__(self, goal: object, task: TaskSpec, *, teleport: bool = False,
                 categories: Categories = no_categories) -> None:
        self.house = House()
        self.items = Items()
        self.task = task
        self.teleport = teleport
        self.categories = categories
        self.looked: set[str] = set()  # rooms whose full description was seen
        #: rooms the task sentence names: with teleport they are reachable before any door
        self.named_rooms = {task.slots[s] for s in ROOM_NAME_SLOTS if s in task.slots}
        self.focused: set[str] = set()  # constants focused on
        self.state = {family.name: family.start_state() for family in FAMILIES}  # theirs
        self.unmovable: set[str] = set()  # names the game refused to move
        self.asked: Action | None = None  # the plan step the pending ambiguity prompt is about
        self.set_goal(goal)

    # ----- W -----

    @property
    def location(self) -> str | None:  # type: ignore[override]
        return slug(self.house.here) if self.house.here else None

    def known_rooms(self) -> set[str]:
        """Rooms seen or behind a seen door; with teleport also those the task names."""
        return self.house.known_rooms() | (self.named_rooms if self.teleport else set())

    def room_name(self, const: str) -> str:
        return next((r for r in self.known_rooms() if slug(r) == const),
                    const.replace("_", " "))

    def set_goal(self, goal: object) -> None:
        self.needs = GoalNeeds.of(goal)

    def observe(self, observation: str) -> bool:
        news = False
        for part in observation.split("\n\n"):
            news = self._take("", part.strip())[1] or news
        return news

    def update(self, action: Action, command: str, observation: str) -> bool:
        """Take in a step; True only for news (a room or inventory shown that differs from
        W, a refusal): a step that did what its plan expected keeps the plan, so a walk
        towards a sampled place is not re-sampled at every door."""
        answered = self.asked if command.strip().isdigit() else None
        if answered is not None:  # the number answers the step the prompt asked about
            action = answered
        kind, news = self._take(command, observation.strip())
        self.asked = action if kind is Kind.AMBIGUOUS else None
        news = news or answered is not None  # the plan made while it waited is stale
        if kind not in (Kind.UNKNOWN, Kind.REFUSED, Kind.AMBIGUOUS):
            self._effects(action, kind)
        if kind is Kind.REFUSED and "not moveable" in observation and action.args:
            item = self.items.get(action.args[0])
            if item is not None:
                self.unmovable.add(item.name)
                news = True
        for family in FAMILIES:  # each reads its own W from the answer (all of them run)
            news = family.observe(self, action, command, observation) or news
        return news

    def _take(self, command: str, text: str) -> tuple[Kind, bool]:
        before = self.fingerprint()
        kind = self.house.observe(command, text)
        if kind is Kind.ROOM and (room := parse_room(text)) is not None:
            self.items.see_room(room)
            self.looked.add(room.name)
        elif kind is Kind.INVENTORY and (things := parse_inventory(text)) is not None:
            self.items.see_inventory(things)
        else:
            return kind, False
        return kind, self.fingerprint() != before

    def _effects(self, action: Action, kind: Kind) -> None:
        """What a plan step did, as the game confirmed it."""
        name, args = action.name, action.args
        item = self.items.get(args[0]) if args else None
        if name in ("pick-up", "pick-up-from") and kind is Kind.MOVED and item:
            self.items.move(item.const, None, None)
        elif name.startswith(("put", "move")) and kind is Kind.MOVED and item:
            holder = self.items.get(args[-2])
            if holder is not None:
                self.items.move(item.const, holder.room, holder.const)
        elif name == "open" and kind in (Kind.OPENED, Kind.ALREADY) and item:
            item.is_open = True
        elif name in ("activate", "deactivate") and item:
            item.active = name == "activate"
        elif name.startswith("focus") and kind is Kind.FOCUS and item:
            self.focused.add(item.const)

    def held(self) -> list[str]:
        return [i.const for i in self.items if i.room is None]

    # ----- B -----

    def placeholders(self) -> dict[str, str]:
        """Placeholder -> what it stands for (a goal constant, or a kind such as living)."""
        return self.needs.placeholders(self)

    def unlooked_rooms(self) -> set[str]:
        return {slug(r) for r in self.known_rooms() - self.looked}

    def closed_holders(self) -> set[str]:
        return {i.const for i in self.items
                if i.container and not i.contents_seen and self.items.reachable(i.const)}

    def candidates(self, placeholder: str) -> frozenset[str]:
        """Rooms never looked at and closed containers; where the task sentence names the
        room, only that room (or, before it is known, rooms never looked at: it is beyond)."""
        rooms = self.unlooked_rooms()
        places = rooms | self.closed_holders()
        hint = self.needs.room_hint(placeholder, self)
        if hint is not None:
            known = {slug(r) for r in self.known_rooms()}
            places = ({p for p in places if p == hint or self._room_of_place(p) == hint}
                      if hint in known else rooms)
        return frozenset(places)

    def _room_of_place(self, place: str) -> str | None:
        item = self.items.get(place)
        if item is None:
            return place
        return slug(item.room) if item.room else self.location

    def beliefs(self) -> dict[str, frozenset[str]]:
        return {p: self.candidates(p) for p in self.placeholders()}

    def class_of(self, name: str) -> str:
        head, mark, tail = name.rpartition(PLACEHOLDER_MARK)
        if mark and tail.isdigit():
            return head
        item = self.items.get(name)
        return slug(item.name) if item else name

    def to_problem(self, goal: object, sample: Mapping[str, str]) -> Problem:
        from llmdp.envs.scienceworld.problem import problem_for

        return problem_for(self, sample)

    def take_pending_task(self) -> str | None:
        return None

    # ----- for samplers and replans -----

    def known_facts(self) -> str:
        lines = [f"(at {self.location})"] if self.location else []
        lines += [f"(held {c})" for c in self.held()]
        lines += [f"(in-room {i.const} {slug(i.room)})" for i in self.items if i.room]
        return "\n".join(lines[:200]) or "(nothing seen yet)"

    def fingerprint(self) -> tuple:
        things = tuple(sorted((i.const, i.name, i.room, i.parent, i.is_open, i.active,
                               i.contents_seen, i.stage, i.temperature) for i in self.items))
        return (self.house.here, tuple(sorted(self.looked)),
                tuple(sorted((tuple(sorted(k)), v) for k, v in self.house.doors.items())),
                things, tuple(sorted(self.focused)), tuple(sorted(self.unmovable)))

    def relevant(self) -> list[str]:
        """The things a problem includes: what the goal names or may bind (by kind), what
        each family asks for (`RELEVANT`), and what holds them; the rest of the house would
        only multiply the ground actions."""
        wanted = set(self.needs.constants)
        keep = set()
        for item in self.items:
            kinds = self.categories(item.name)
            if item.const in wanted or any(set(k) <= kinds for k in self.needs.kinds) \
                    or any(family.relevant(self, item) for family in FAMILIES):
                keep.add(item.const)
                keep.update(a.const for a in self.items.ancestors(item.const))
        return sorted(keep)

    def __repr__(self) -> str:
        return (f"ScienceWorldModel(at={self.location}, held={self.held()}, "
                f"looked={sorted(self.looked)}, placeholders={sorted(self.placeholders())})")


__all__ = ["INVENTORY", "ScienceWorldModel"]
