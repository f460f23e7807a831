"""Topic 5, growing: grow a plant from seed to its reproducing stage (5-1), grow a fruit by
cross-pollination (5-2). Schemas in `grow_domain`; W and answers in `grow_observe`; what the
game never prints (where pots and shovels are, where one digs, how many plants) in
``data/grow.json``, learned on train variations.

Things the plan needs before they are seen are placeholders hidden where the task or knowledge
says: the seed jar (and its seeds) in the task's seed room, the flower pots in the greenhouse
(assumed ready: the look there tells which soil case it is), the shovel in the greenhouse or
outside; else in every room never looked at. Soil to be dug is ``dug_soil_N`` (no placeholder:
``dig`` is sent, and its answer puts real soil in W). 5-2's fruit is ``<plant>_fruit_h1``:
unripe until a ``wait-fruit`` was sent, then hidden in the pots' room, so the plan looks there;
only a fruit the look printed on a plant in a pot is focused on.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.families.base import Family
from llmdp.envs.scienceworld.families.grow_domain import MAX_DOORS, PART, STAGES
from llmdp.envs.scienceworld.families.grow_observe import (
    NAME,
    Grow,
    active,
    holder,
    is_hive,
    is_jar_seed,
    is_pot,
    is_shovel,
    is_sink,
    is_soil,
    is_task_fruit,
    is_watered,
    knowledge,
    observe,
    plant_in,
    seed_name,
    stage_of,
    state,
    word,
)
from llmdp.envs.scienceworld.items import slug
from llmdp.pddl.model import Atom

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.items import Item
    from llmdp.envs.scienceworld.problem import Builder
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

GOALS = {
    "5-1": "(:goal (exists (?p - thing) (and (seed-focused ?p) (st-reproducing ?p))))",
    "5-2": "(:goal (exists (?f - thing) (and (task-fruit ?f) (focused ?f))))",
}


def _writer(task: str):
    def write(slots: dict[str, str]) -> str:
        return GOALS[task]
    return write


def plants_needed(world: ScienceWorldModel) -> int:
    return int(knowledge()["plants_needed"].get(world.task.task_id, 1))


# ----- which things -----

def _soil_pots(world: ScienceWorldModel) -> int:
    return sum(1 for i in world.items if is_pot(i) and any(
        is_soil(x) for x in world.items.descendants(i.const)))


def _loose_soil(world: ScienceWorldModel) -> list[Item]:
    return [i for i in world.items
            if is_soil(i) and (holder(world, i) is None or not is_pot(holder(world, i)))]


def soil_missing(world: ScienceWorldModel) -> int:
    """How many more loads of soil the plants need than W has (pots with soil, loose soil)."""
    pots = [i for i in world.items if is_pot(i)]
    if not pots:
        return 0  # the pots are not seen yet: assumed ready
    have = _soil_pots(world) + len(_loose_soil(world))
    return max(0, min(plants_needed(world), len(pots)) - have)


def _seeds_to_plant(world: ScienceWorldModel) -> list[str]:
    """As many jar seeds as plants are still to be planted (the others only widen the
    search)."""
    planted = sum(1 for i in world.items if is_pot(i) and plant_in(world, i) is not None)
    seeds = sorted(i.const for i in world.items if is_jar_seed(world, i))
    return seeds[:max(0, plants_needed(world) - planted)]


def relevant(world: ScienceWorldModel, item: Item) -> bool:
    if not active(world):
        return False
    if is_pot(item) or item.name == "seed jar":
        return True
    if is_jar_seed(world, item):
        return item.const in _seeds_to_plant(world)
    if is_sink(item):  # a sink where the pots are (any while none is seen)
        rooms = {i.room for i in world.items if is_pot(i)}
        return not rooms or item.room in rooms or item.room is None
    if is_soil(item):
        return True
    if is_shovel(item):
        return soil_missing(world) > 0
    if world.task.task_id == "5-2":
        return is_hive(item) or is_task_fruit(world, item)
    parent = holder(world, item)
    return parent is not None and is_pot(parent) and plant_in(world, parent) is item


# ----- facts -----

def _rooms_for(world: ScienceWorldModel, rooms: list[str]) -> list[str]:
    """Rooms to hide a placeholder in: the named ones not looked at yet (with teleport, also
    those not known yet: `teleport_to` reaches them); when none of them is known yet, the
    rooms knowledge says lead to them (``via``) not looked at yet; else every room never
    looked at."""
    unlooked = world.unlooked_rooms()
    known = {slug(r) for r in world.known_rooms()}
    if world.teleport:
        unlooked |= {slug(r) for r in rooms if slug(r) not in known}
        known |= {slug(r) for r in rooms}
    named = [slug(r) for r in rooms if slug(r) in unlooked]
    if not named and not known & {slug(r) for r in rooms}:
        via = knowledge().get("via", {})
        named = [slug(v) for r in rooms for v in via.get(r, ()) if slug(v) in unlooked]
    return sorted(set(named)) or sorted(unlooked)


def teleport_to(b: Builder, world: ScienceWorldModel, room: str) -> None:
    """With teleport, a room the house always has (knowledge) is one step away, known or not."""
    if world.teleport and world.location and room != world.location:
        b.objects.setdefault(room, "room")
        b.add("door", world.location, room)


def _hide(b: Builder, const: str, rooms: list[str], *predicates: str,
          world: ScienceWorldModel | None = None) -> None:
    b.objects[const] = "thing"
    for room in rooms:
        b.objects.setdefault(room, "room")
        b.add("hidden-in-room", const, room)
        if world is not None:
            teleport_to(b, world, room)
    for predicate in predicates:
        b.add(predicate, const)


def _jar_facts(b: Builder, world: ScienceWorldModel) -> None:
    seeds = [i for i in world.items if i.const in b.objects and is_jar_seed(world, i)]
    for item in world.items:
        if item.const in b.objects and item.name == "seed jar":
            b.add("seed-jar", item.const)
    for seed in seeds:
        b.add("task-seed", seed.const)
        b.atoms.discard(Atom("movable", (seed.const,)))  # planted by plant-*, not moved
    for item in world.items:  # a seed planted (5-1 focuses on it there)
        parent = holder(world, item)
        if item.const in b.objects and item.name == seed_name(world) and parent is not None \
                and is_pot(parent):
            b.add("task-seed", item.const)
    planted = sum(1 for i in world.items if is_pot(i) and plant_in(world, i) is not None)
    if seeds or planted >= plants_needed(world):
        return
    jar = "seed_jar_h1"
    _hide(b, jar, _rooms_for(world, [world.task.slots.get("room", "")]),
          "seed-jar", "movable", "container", "is-open", "contents-known")
    for k in range(1, plants_needed(world) + 1):
        seed = f"{slug(word(world))}_seed_h{k}"
        b.objects[seed] = "thing"
        for predicate in ("task-seed", "contained"):
            b.add(predicate, seed)
        b.add("inside", seed, jar)


def _pot_facts(b: Builder, world: ScienceWorldModel) -> list[str]:
    st = state(world)
    pots = [i for i in world.items if i.const in b.objects and is_pot(i)]
    for pot in pots:
        c = pot.const
        b.add("flowerpot", c)
        for x in world.items.descendants(c):  # soil and plants stay in their pot
            b.atoms.discard(Atom("movable", (x.const,)))
        if any(is_soil(x) for x in world.items.descendants(c)):
            b.add("has-soil", c)
        if is_watered(world, pot):
            b.add("watered", c)
        if plant_in(world, pot) is not None:
            b.add("seeded", c)
        stage = stage_of(world, pot)
        if stage is not None:
            b.add(f"st-{STAGES[stage]}", c)
        if st.focused_pot == c:
            b.add("seed-focused", c)
    consts = [p.const for p in pots]
    if not pots:
        rooms = _rooms_for(world, knowledge()["rooms"]["flower pot"])
        for k in range(1, plants_needed(world) + 1):
            consts.append(f"flower_pot_h{k}")
            _hide(b, consts[-1], rooms, "flowerpot", "has-soil", "watered", "movable",
                  "contents-known", world=world)
    for a in consts:
        for c in consts:
            if a != c:
                b.add("distinct", a, c)
    if st.focused_pot is not None or world.focused or world.task.task_id != "5-1":
        b.add("focus-spent")  # one focus on a seed, in 5-1 only (5-2 focuses on the fruit)
    return consts


def _soil_facts(b: Builder, world: ScienceWorldModel) -> None:
    for item in world.items:
        if item.const in b.objects and is_soil(item):
            b.add("soil-load", item.const)
    for room in knowledge()["dig_rooms"]:
        if world.teleport:
            teleport_to(b, world, slug(room))
        if slug(room) in b.objects:
            b.add("diggable", slug(room))
    missing = soil_missing(world)
    if not missing:
        return
    shovels = [i for i in world.items if i.const in b.objects and is_shovel(i)]
    for shovel in shovels:
        b.add("digging-tool", shovel.const)
    if not shovels:
        _hide(b, "shovel_h1", _rooms_for(world, knowledge()["rooms"]["shovel"]),
              "digging-tool", "movable", world=world)
    for k in range(1, missing + 1):
        b.objects[f"dug_soil_{k}"] = "thing"
        b.add("undug", f"dug_soil_{k}")
        b.add("movable", f"dug_soil_{k}")


def _fruit_facts(b: Builder, world: ScienceWorldModel, pots: list[str]) -> None:
    """The bee hive (opened by `open-hive` only), the open doors of the pots' rooms, the
    fruit seen or to come."""
    hives = [i for i in world.items if i.const in b.objects and is_hive(i)]
    for item in hives:
        b.add("beehive", item.const)
        b.atoms.discard(Atom("openable", (item.const,)))
    rooms = {slug(i.room) for i in world.items if is_pot(i) and i.room}
    if not hives:
        _hide(b, "bee_hive_h1", sorted(rooms) or
              _rooms_for(world, knowledge()["rooms"]["flower pot"]), "beehive")
    for room in [r for r, t in b.objects.items() if t == "room"]:
        doors = sorted(slug(d) for d in world.house.neighbours(world.room_name(room)))
        if world.teleport or room not in {slug(r) for r in world.looked}:
            doors = []  # easy: the bees stayed in with the doors open; unlooked: no doors known
        if len(doors) <= MAX_DOORS:
            b.add(f"exits-{len(doors)}", room, *doors)
    fruits = [i for i in world.items if i.const in b.objects and is_task_fruit(world, i)]
    for fruit in fruits:
        b.add("task-fruit", fruit.const)
    if fruits:
        return
    fruit = f"{slug(word(world))}_fruit_h1"
    b.objects[fruit] = "thing"
    b.add("task-fruit", fruit)
    b.add("unripe", fruit)
    if state(world).waits > 0:
        for room in rooms:
            b.add("fruit-time", room)


def facts(b: Builder, world: ScienceWorldModel) -> None:
    if not active(world):
        return
    for item in world.items:
        if item.const in b.objects and is_sink(item):
            b.add("water-tap", item.const)
            b.atoms.discard(Atom("switch", (item.const,)))  # turned on by activate-sink-n
        if item.const in b.objects and (is_sink(item) or is_pot(item) or is_hive(item)):
            # filled by this family's schemas only: the core's put/move would only widen
            # the search (a shovel in the sink, a pot in a pot)
            b.atoms.discard(Atom("container", (item.const,)))
    _jar_facts(b, world)
    pots = _pot_facts(b, world)
    _soil_facts(b, world)
    if world.task.task_id == "5-2":
        _fruit_facts(b, world, pots)
    _guard_focus(b)
    if world.teleport:  # a teleport reaches every room from every room, not only from here
        rooms = [r for r, kind in b.objects.items() if kind == "room"]
        for a in rooms:
            for c in rooms:
                if a != c:
                    b.add("door", a, c)


def _guard_focus(b: Builder) -> None:
    """The focus rule: the core's ``focus`` takes any thing not focused yet, and a plan may
    carry a stray one (a focus on a pot ends the game). Every thing but the task's fruit is
    asserted focused, so no plan focuses on it (5-1 focuses with ``focus-seed`` only)."""
    fruits = {a.args[0] for a in b.atoms if a.predicate == "task-fruit"}
    for const, kind in list(b.objects.items()):
        if kind == "thing" and const not in fruits:
            b.add("focused", const)


# ----- commands -----

def _name(world: ScienceWorldModel, const: str) -> str:
    from llmdp.envs.scienceworld.commands import spell

    return spell(world, const)


def _wait(world: ScienceWorldModel, action: Action) -> str:
    """``wait`` while the waits sent since the last look are those the plan counts before this
    one; more than that (the plan was made again from an old look): look first."""
    if action.name.startswith("wait-fruit"):
        return "wait"
    pot = world.items.get(action.args[0])
    seen = stage_of(world, pot) if pot is not None else 0
    ahead = STAGES.index(action.name.removeprefix("wait-")) - 1 - (seen or 0)
    return "wait" if state(world).waits <= ahead else "look around"


def _two(template: str):
    def spell(world: ScienceWorldModel, action: Action) -> str:
        return template.format(*(_name(world, a) for a in action.args[:2]))
    return spell


def _dig(world: ScienceWorldModel, action: Action) -> str:
    return f"use {_name(world, action.args[0])} in inventory on ground"


def _close(world: ScienceWorldModel, action: Action) -> str:
    return f"close door to {_name(world, action.args[-1])}"


SPELLINGS = {
    **{f"wait-{s}": _wait for s in STAGES[1:]},
    **{f"wait-fruit-{n}": _wait for n in range(MAX_DOORS + 1)},
    **{f"open-hive-{n}": _two("open {0}") for n in range(MAX_DOORS + 1)},
    "plant-held": _two("move {0} to {1}"), "plant-here": _two("move {0} to {1}"),
    "add-soil-here": _two("move {0} to {1}"), "add-soil-held": _two("move {0} to {1}"),
    "focus-seed": _two("focus on {0} in {1}"), "move-pot-wet": _two("move {0} to {1}"),
    **{f"activate-sink-{n}": _two("activate {0}") for n in range(3)},
    "dig": _dig, "shut-door": _close,
}

FAMILY = Family(NAME, part=PART, goals={task: _writer(task) for task in GOALS}, facts=facts,
                relevant=relevant, observe=observe, spellings=SPELLINGS, start_state=Grow)
