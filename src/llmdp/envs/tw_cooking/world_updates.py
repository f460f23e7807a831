"""How CookingWorld's answers change W: rooms seen, things taken and dropped, food processed.

A mixin of `world.KitchenWorld`. Every update comes from the game's own text, read by
`observe.parse_observation`; the command that produced it tells where the agent went (the new
room's grid cell) and which refusal taught what ("too many things": the inventory is full).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from llmdp.envs.tw_cooking.house_map import DIRECTIONS, Exit, HouseMap

if TYPE_CHECKING:
    from llmdp.envs.tw_cooking.recipe_goal import RecipeGoal
    from llmdp.pddl.model import Action


def _pddl(name: str) -> str:
    from llmdp.envs.tw_cooking.vocabulary import to_pddl

    return to_pddl(name)


class WorldUpdates:
    """The update half of `KitchenWorld` (which defines the attributes used here)."""

    map: HouseMap
    location: str | None
    holders: dict[str, str]
    kinds: dict[str, str]
    opened: set[str]
    contents_seen: set[str]
    where: dict[str, tuple[str, str]]
    held: list[str]
    cut: dict[str, str]
    cooked: dict[str, str]
    capacity: int | None
    inventory_known: bool
    read: bool
    meal: bool
    pending_task: str | None
    goal: RecipeGoal

    if TYPE_CHECKING:  # defined by KitchenWorld

        def _snapshot(self) -> tuple: ...

    def observe(self, observation: str, command: str | None = None) -> bool:
        """What one answer of the game shows; True if W or B changed."""
        from llmdp.envs.tw_cooking.observe import parse_observation

        before = self._snapshot()
        obs = parse_observation(observation, command)
        self._apply(obs, command or "")
        return before != self._snapshot()

    def apply_step(self, action: Action, command: str, observation: str) -> bool:
        """A plan step and the game's answer; True only if the answer told something the
        plan did not predict (a new room, a container's contents, a refusal's lesson).

        The step's own effects (taking, dropping, cutting, a walk into a known room) are
        applied first, as the domain says, so that they alone trigger no replan: replanning
        redraws B's samples, and a plan redrawn at every step wanders between frontiers."""
        from llmdp.envs.tw_cooking.observe import parse_observation

        obs = parse_observation(observation, command)
        if not obs.no_effect:
            self._predict(action)
        predicted = self._snapshot()
        self._apply(obs, command)
        return predicted != self._snapshot()

    def _predict(self, action: Action) -> None:
        """W after ``action`` as the domain's effects say (see `domain.SCHEMAS`)."""
        name, args = action.name, action.args
        if name in ("go", "go-through") and args[2] in self.map.rooms:
            self.location = args[2]
        elif name == "open-door":
            self.map.door_open[args[2]] = True
        elif name.startswith("take-"):
            self.where.pop(args[0], None)
            if args[0] not in self.held:
                self.held.append(args[0])
        elif name in ("drop", "drop-spare") and args[0] in self.held:
            self.held.remove(args[0])
            self.where[args[0]] = ("floor", args[1] if name == "drop" else self.location)
        elif name == "cut":
            self.cut[args[0]] = args[1]
        elif name == "cook":
            self.cooked[args[0]] = args[1]
        elif name.startswith("read-"):
            self.read = True
        elif name.startswith("prepare-meal"):
            self._prepared()

    def _apply(self, obs, command: str) -> None:
        kind = str(obs.kind)
        if obs.room is not None and kind in ("intro", "room", "look"):
            self._room(obs.room, command)
        elif kind in ("open_container", "open_container_revealing"):
            self._opened(_pddl(obs.target or command.partition(" ")[2]), obs.items)
        elif kind == "open_door":
            self.map.door_open[_pddl(obs.target or command.partition(" ")[2])] = True
        elif kind in ("take_floor", "take_from"):
            self._take(obs)
        elif kind == "drop":
            self._drop(obs)
        elif kind in ("inventory", "inventory_empty"):
            self._inventory(obs.inventory or [])
        elif kind == "cut_ok" and obs.target:
            self.cut[_pddl(obs.target)] = obs.result
        elif kind == "cook_ok" and obs.target:
            self.cooked[_pddl(obs.target)] = obs.result
        elif kind == "read_cookbook":
            self._recipe(obs)
        elif kind == "prepare_ok":
            self._prepared()
        elif kind == "take_full":
            self.capacity = len(self.held)
        elif kind == "go_door_closed" and obs.target:
            self.map.door_open[_pddl(obs.target)] = False

    def _room(self, view, command: str) -> None:
        room = _pddl(view.name)
        words = command.split()
        direction = words[-1] if words and words[-1] in DIRECTIONS else None
        self.map.add_room(room, self.location, direction)
        self.map.set_exits(room, {
            e.direction: Exit(_pddl(e.door) if e.door else None,
                              bool(e.door_open) if e.door else True)
            for e in view.exits})
        self.location = room
        for item, place in [(i, w) for i, w in self.where.items() if w[0] == "floor"]:
            if place[1] == room:
                del self.where[item]  # what lies here is listed again below
        for item in view.floor:
            self._seen(item, ("floor", room))
        for holder in view.holders:
            self._holder(_pddl(holder.name), holder, room)

    def _holder(self, name: str, holder, room: str) -> None:
        self.holders[name] = room
        self.kinds[name] = "container" if holder.kind == "container" else "supporter"
        if holder.kind == "container" and holder.is_open:
            self.opened.add(name)
        elif holder.kind == "container" and holder.is_open is False:
            self.opened.discard(name)
        if holder.contents is not None:
            self._contents(name, holder.contents)

    def _contents(self, holder: str, items) -> None:
        """The full contents of a holder: those items are there, no other is."""
        self.contents_seen.add(holder)
        for item, place in list(self.where.items()):
            if place == ("in", holder):
                del self.where[item]
        for item in items:
            self._seen(item, ("in", holder))

    def _seen(self, item, place: tuple[str, str]) -> None:
        name = _pddl(item.name)
        if name in self.held:
            self.held.remove(name)
        self.where[name] = place
        self._states(name, item)

    def _states(self, name: str, item) -> None:
        if getattr(item, "cut", None):
            self.cut[name] = item.cut
        if getattr(item, "cooked", None):
            self.cooked[name] = item.cooked

    def _opened(self, container: str, items) -> None:
        self.opened.add(container)
        self._contents(container, items or [])

    def _take(self, obs) -> None:
        if not obs.target:
            return
        name = _pddl(obs.target)
        self.where.pop(name, None)
        if name not in self.held:
            self.held.append(name)

    def _drop(self, obs) -> None:
        if not obs.target or self.location is None:
            return
        name = _pddl(obs.target)
        if name in self.held:
            self.held.remove(name)
        self.where[name] = ("floor", self.location)

    def _inventory(self, items) -> None:
        self.inventory_known = True
        self.held = [_pddl(i.name) for i in items]
        for item in items:
            name = _pddl(item.name)
            self.where.pop(name, None)
            self._states(name, item)
        self.meal = "meal" in self.held

    def _recipe(self, obs) -> None:
        self.read = True
        if obs.recipe is not None and not self.goal.recipe:
            self.pending_task = obs.text

    def _prepared(self) -> None:
        ingredients = {food for food, _, _ in self.goal.recipe}
        self.held = [i for i in self.held if i not in ingredients and i != "meal"] + ["meal"]
        self.meal = True
