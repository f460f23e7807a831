"""One planning problem from CookingWorld's W, one completion of B, and the goal.

The map's known rooms and frontiers with their exits and doors, the furniture, the items the
goal needs and everything held, food states, the inventory count and capacity, and the recipe
the goal asks for. A needed thing never seen is its placeholder, put where the sampled world
says (on a frontier's floor, or in a container), and the goal names it so.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

from llmdp.envs.tw_cooking.domain import COOKS, CUTS, MAX_COUNT, RAW, UNCUT
from llmdp.envs.tw_cooking.house_map import DIRECTIONS, OPPOSITE, frontier_name, is_frontier
from llmdp.pddl.model import Atom, Problem, rename

if TYPE_CHECKING:
    from llmdp.envs.tw_cooking.world import KitchenWorld

HEAT_STYLE = {"oven": "roasted", "stove": "fried", "bbq": "grilled"}


class _Builder:
    """Objects and init atoms, gathered part by part."""

    def __init__(self) -> None:
        self.objects: dict[str, str] = {}
        self.atoms: set[Atom] = set()

    def add(self, predicate: str, *args: str) -> None:
        self.atoms.add(Atom(predicate, args))

    def constants(self, world: KitchenWorld) -> None:
        for d in DIRECTIONS:
            self.objects[d] = "dir"
        for style in (*CUTS, UNCUT):
            self.objects[style] = "cutting"
        for style in (*COOKS, RAW):
            self.objects[style] = "cooking"
        for style in CUTS:
            self.add("cutting-style", style)
        capacity = MAX_COUNT if world.capacity is None else min(world.capacity, MAX_COUNT)
        for k in range(MAX_COUNT + 1):
            self.objects[f"n{k}"] = "count"
            if k:
                self.add("succ", f"n{k - 1}", f"n{k}")
            if k <= capacity:
                self.add("within-capacity", f"n{k}")
        self.add("holding", f"n{min(len(world.held), MAX_COUNT)}")
        if world.inventory_known:
            self.add("inventory-known")

    def rooms(self, world: KitchenWorld) -> None:
        house = world.map
        for room in house.rooms:
            self.objects[room] = "room"
            if room == "kitchen":
                self.add("cooking-room", room)
            if room in (world.location, "kitchen"):
                self.add("drop-room", room)
            for d, exit_ in house.exits.get(room, {}).items():
                target = house.neighbour(room, d) or frontier_name(room, d)
                self.objects[target] = "room"
                edges = [(room, d, target)]
                if is_frontier(target):  # and the way back, to plan a return trip
                    edges.append((target, OPPOSITE[d], room))
                for a, way, b in edges:
                    self.add("connects", a, way, b)
                    if exit_.door is None:
                        self.add("no-door", a, way)
                    else:
                        self.objects[exit_.door] = "door"
                        self.add("doorway", a, way, exit_.door)
                        if house.is_open(room, d):
                            self.add("door-open", exit_.door)
        if world.location is not None:
            self.add("at", world.location)

    def furniture(self, world: KitchenWorld) -> None:
        for holder, room in world.holders.items():
            self.objects[holder] = world.kinds.get(holder, "supporter")
            self.add("holder-in", holder, room)
            if holder in world.opened:
                self.add("container-open", holder)
            if holder in HEAT_STYLE:
                self.add("heat-source", holder, HEAT_STYLE[holder])

    def items(self, world: KitchenWorld, names: Mapping[str, str]) -> None:
        from llmdp.envs.tw_cooking.object_types import item_type

        wanted = set(world.needed())
        if all(world.cut.get(food, UNCUT) == cut for food, cut, _ in world.goal.recipe):
            wanted.discard("knife")  # every cut is done: the knife only fills a slot now
        for item in world.relevant_items():
            self.objects[item] = item_type(item)
            if item in world.held:
                self.add("held", item)
                if item not in wanted and item != "meal":
                    self.add("spare", item)
            elif item in world.where:
                kind, place = world.where[item]
                self.add("on-floor" if kind == "floor" else "inside", item, place)
                room = place if kind == "floor" else world.holders.get(place)
                if room is not None and item in wanted:
                    self.add("drop-room", room)  # a slot may have to be freed to take it
            if item == "knife":
                self.add("sharp", item)
            if item == "meal":
                self.add("meal-held")
        for food in (n for n, t in self.objects.items() if t == "food"):
            self.add("cut", food, world.cut.get(food, UNCUT))
            self.add("cooked", food, world.cooked.get(food, RAW))
        if world.read and "cookbook" in self.objects:
            self.add("read", "cookbook")

    def placeholders(self, world: KitchenWorld, sample: Mapping[str, str]) -> None:
        from llmdp.envs.tw_cooking.object_types import item_type

        for placeholder, thing in world.placeholders().items():
            place = sample.get(placeholder)
            if thing in HEAT_STYLE:
                self.objects[placeholder] = "container"
                self.add("heat-source", placeholder, HEAT_STYLE[thing])
                if place is not None:
                    self.add("holder-in", placeholder, place)
                continue
            self.objects[placeholder] = item_type(thing)
            if place == "inventory":
                self.add("held", placeholder)
            elif place is not None:
                self.add("on-floor" if is_frontier(place) else "inside", placeholder, place)
                # where it is taken, a slot may have to be freed first
                room = place if is_frontier(place) else world.holders.get(place)
                if room is not None:
                    self.add("drop-room", room)
            if thing == "knife":
                self.add("sharp", placeholder)
            if self.objects[placeholder] == "food":
                self.add("cut", placeholder, UNCUT)
                self.add("cooked", placeholder, RAW)

    def recipe(self, world: KitchenWorld, names: Mapping[str, str]) -> None:
        recipe = world.goal.recipe
        if not recipe:
            return
        self.add("recipe-size", f"n{len(recipe)}")
        for j, (food, cut, cooked) in enumerate(recipe, start=1):
            name = names.get(food, food)
            self.objects[f"p{j}"] = "pos"
            self.add("recipe-item", name, f"p{j}")
            self.add("wants-cut", name, cut)
            self.add("wants-cooked", name, cooked)


def problem_for(world: KitchenWorld, sample: Mapping[str, str],
                name: str = "tw-cooking") -> Problem:
    """W, the sampled places of B's placeholders, and the goal, as one problem."""
    names = {thing: placeholder for placeholder, thing in world.placeholders().items()}
    build = _Builder()
    build.constants(world)
    build.rooms(world)
    build.furniture(world)
    build.items(world, names)
    build.placeholders(world, sample)
    build.recipe(world, names)
    assert world.goal.formula is not None, "a problem needs a goal"
    goal = rename(world.goal.formula, names)
    return Problem(name, tuple(sorted(build.objects.items())), frozenset(build.atoms), goal)
