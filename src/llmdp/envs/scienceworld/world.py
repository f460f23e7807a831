"""W and B for one ScienceWorld episode: the house as seen so far, and where unseen things may be.

W: the rooms and doors (`house`), the things seen and where they are (`items`), what was
focused, and each family's own facts (`facts`). B: for each thing the goal needs that was never
seen (a constant it names, or a thing of a kind it asks for: a living thing, a plant), a
placeholder with the places it may still be: rooms known only by a door or never looked at, and
containers whose inside was never seen. A look around shows a room whole, so one look settles
every placeholder's hope in that room.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping

from llmdp.envs.scienceworld.families import FAMILIES
from llmdp.envs.scienceworld.house import House
from llmdp.envs.scienceworld.house_map import assumed_doors
from llmdp.envs.scienceworld.items import INVENTORY, Item, Items, slug
from llmdp.envs.scienceworld.observe import Kind, parse_inventory, parse_room
from llmdp.envs.scienceworld.tasks import TaskSpec
from llmdp.envs.scienceworld.world_goal import GoalNeeds
from llmdp.envs.scienceworld.world_looks import LookRules
from llmdp.pddl.model import Action, Problem
from llmdp.world.base import PLACEHOLDER_MARK

Categories = Callable[[str], frozenset[str]]
ROOM_NAME_SLOTS = ("room", "box_room")
_MOVED = re.compile(r"(?:\(disconnecting .+?\))?You move the (?P<thing>.+?) to the (?P<to>.+)\.$")


def no_categories(name: str) -> frozenset[str]:
    return frozenset()


class ScienceWorldModel(LookRules):
    """W and B for one ScienceWorld episode (a `llmdp.world.WorldModel`)."""

    location_predicate = "in-room"

    def __init__(self, goal: object, task: TaskSpec, *, teleport: bool = False,
                 categories: Categories = no_categories,
                 house_map: frozenset[frozenset[str]] = frozenset()) -> None:
        self.house = House()
        self.house_map = house_map  # the doors train variations printed (`house_map`)
        self.items = Items()
        known = {k: v for family in FAMILIES
                 for k, v in family.known_slots(task.task_id, task.slots).items()}
        self.task = task = TaskSpec(task.task_id, {**known, **task.slots})
        self.teleport = teleport
        self.categories = categories
        self.looked: set[str] = set()  # rooms whose full description was seen
        #: rooms the task sentence names: with teleport they are reachable before any door
        self.named_rooms = {task.slots[s] for s in ROOM_NAME_SLOTS if s in task.slots}
        self.focused: set[str] = set()  # constants focused on
        self.state = {family.name: family.start_state() for family in FAMILIES}  # theirs
        self.unmovable: set[str] = set()  # names the game refused to move
        self.liquids: set[str] = set()  # names the game refused to pick up as a liquid
        self._kinds: dict[str, frozenset[str]] = {}  # const -> kinds known under any name
        self.aliases: dict[str, str] = {}  # goal constant -> the seen thing it names
        #: the step (and command) the pending ambiguity prompt asks about: its number answers
        #: that step, whatever step a replan put first
        self.asked: tuple[Action, str] | None = None
        self.stale = False  # the last command was not understood: look before the next
        self.looked_instead = False  # that look was sent instead of a plan step: replan
        self._last = ""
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
        self._told()
        return news

    def _told(self) -> None:
        for family in FAMILIES:  # what the task sentence says of W (the box in its room)
            family.told(self)

    def update(self, action: Action, command: str, observation: str) -> bool:
        """Take in a step; True only for news (a room or inventory shown that differs from
        W, a refusal): a step that did what its plan expected keeps the plan, so a walk
        towards a sampled place is not re-sampled at every door."""
        planned, asked = action, self.asked
        unsure = False
        if asked is not None and command.strip().isdigit():
            action = asked[0]  # the number answered the step that asked
            unsure = self._twin_answer(action, command.strip())
        self._last = observation.strip()
        kind, news = self._take(command, self._last)
        news, self.looked_instead = news or self.looked_instead, False
        self.asked = (action, command) if kind is Kind.AMBIGUOUS else None
        news = news or action != planned or unsure  # the plan expected another step: replan
        if unsure:  # which of two twins the game took is unknown: look before anything else
            self.stale = True
            return True
        if kind not in (Kind.UNKNOWN, Kind.REFUSED, Kind.AMBIGUOUS):
            self._effects(action, kind)
        # a command the game did not understand names something W has wrong (a hatched egg,
        # a renamed thing): the next step looks again first
        self.stale = kind is Kind.UNKNOWN and not command.strip().isdigit()
        carries = action.name.startswith(("pick-up", "move", "put", "pour"))
        if kind is Kind.REFUSED and carries and action.args:  # not moveable; a liquid
            item = self.items.get(action.args[0])
            if item is not None:
                self.unmovable.add(item.name)
                if "liquid" in observation:  # found out by trying: it is poured, not carried
                    self.liquids.add(item.name)
                news = True
        for family in FAMILIES:  # each reads its own W from the answer (all of them run)
            news = family.observe(self, action, command, observation) or news
        self._told()
        return news

    def _twin_answer(self, action: Action, number: str) -> bool:
        """Whether the prompt's option ``number`` reads the same as another option while W
        tells their things apart (two glass cups in hand, one holding water): the game then
        took one of them, and which is unknown until a look."""
        options = self.house.pending or {}
        chosen = options.get(int(number))
        if chosen is None or sum(1 for text in options.values() if text == chosen) < 2:
            return False
        def held(const: str) -> tuple[str, ...]:
            return tuple(sorted(i.name for i in self.items.descendants(const)))

        def twin(item: Item) -> bool:  # another of its name beside it, holding other things
            return any(other.const != item.const and (other.room, other.parent) == (
                item.room, item.parent) and held(other.const) != held(item.const)
                for other in self.items.named(item.name))
        # any thing the step names: a circuit's answer step names the water and its cup
        return any(twin(item) for c in action.args if (item := self.items.get(c)) is not None)

    def _take(self, command: str, text: str) -> tuple[Kind, bool]:
        before = self.fingerprint()
        kind = self.house.observe(command, text)
        if kind is Kind.ROOM and (room := parse_room(text)) is not None:
            self.items.see_room(room)
            self.looked.add(room.name)
            self._assume_doors()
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
            moved = _MOVED.match(self._last)
            if moved and moved["to"] == "inventory" and set(moved["thing"].split()) & set(
                    item.name.split()):  # the game's referent now ("bee 0"), not "plant"
                item.name = moved["thing"]
        elif name.startswith(("put", "move")) and kind is Kind.MOVED and item:
            holder = self.items.get(args[-2])
            if holder is not None:
                self.items.move(item.const, holder.room, holder.const)
        elif name == "open" and kind in (Kind.OPENED, Kind.ALREADY) and item:
            item.is_open = True
        elif name in ("activate", "deactivate") and item and kind in (
                Kind.ACTIVATED, Kind.DEACTIVATED, Kind.ALREADY):
            item.active = name == "activate"
        elif name.startswith("focus") and kind is Kind.FOCUS and item:
            self.focused.add(item.const)

    def kinds(self, item: Item) -> frozenset[str]:
        """The kinds a thing certainly has: those of every name it was seen under (an egg
        that hatched into a moth stays the living thing it was known to be)."""
        known = self._kinds.get(item.const, frozenset()) | self.categories(item.name)
        self._kinds[item.const] = known
        return known

    def _assume_doors(self) -> None:
        """The map's doors W has not seen, assumed closed; a looked room keeps only the doors
        it printed."""
        seen = {name: set(room.doors) for name, room in self.house.rooms.items()}
        assumed = assumed_doors(seen, self.house_map)
        for door in list(self.house.doors):
            printed = any(room in seen and (door - {room}) <= seen[room] for room in door)
            if door not in assumed and not printed:
                del self.house.doors[door]
        for door in assumed:
            self.house.doors.setdefault(door, False)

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

    def goal_name(self, const: str) -> str:
        """What a goal constant is in this episode's problems: the seen thing it names, else
        its placeholder."""
        alias = self.needs.alias(self, const)
        if alias is not None:
            return alias
        return next((ph for ph, c in self.placeholders().items() if c == const), const)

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

    def _may_bind(self, item: Item) -> bool:
        """Whether a thing may fill a kind the goal asks for: once something was focused,
        only what was focused (the task's thing is chosen); before, things of the kind in
        the room, held, or one per other room (a whole house of them swamps the planner)."""
        kinds = self.kinds(item)
        if not any(set(k) <= kinds for k in self.needs.kinds):
            return False
        if self.focused:
            return item.const in self.focused
        if item.room is None or slug(item.room) == self.location:
            return True
        first = next((i for i in self.items if i.room == item.room
                      and any(set(k) <= self.kinds(i) for k in self.needs.kinds)
                      and i.movable and i.name not in self.unmovable), None)
        return first is not None and first.const == item.const

    def relevant(self) -> list[str]:
        """The things a problem includes: what the goal names or may bind (by kind), what
        each family asks for (`RELEVANT`), and what holds them; the rest of the house would
        only multiply the ground actions."""
        wanted = {self.goal_name(c) for c in self.needs.constants}
        keep = set()
        for item in self.items:
            if item.const in wanted or self._may_bind(item) \
                    or any(family.relevant(self, item) for family in FAMILIES):
                keep.add(item.const)
                keep.update(a.const for a in self.items.ancestors(item.const))
        return sorted(keep)

    def __repr__(self) -> str:
        return (f"ScienceWorldModel(at={self.location}, held={self.held()}, "
                f"looked={sorted(self.looked)}, placeholders={sorted(self.placeholders())})")


__all__ = ["INVENTORY", "ScienceWorldModel"]
