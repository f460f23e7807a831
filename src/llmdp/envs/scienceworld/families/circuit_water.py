"""Water as the thing a conductivity test (3-3) asks about. The game has no loose water: the
tested water is the tap's (`tap`), run into a vessel at a sink, focused there, carried in the
vessel to the workshop, wired into the circuit where it is, and put in the box in its vessel.
What the game printed on train variation 0 (tests/envs/scienceworld/fixtures/
circuit_water.jsonl): the water takes two terminals like any subject (``connect red light bulb
anode to water`` -> ``... terminal 1 on water``), ``move water to ...`` is refused (a liquid),
``move glass cup to ...`` moves it with the water, and a subject inside a container in the box
counts (the foil in a cup in the box scored 100).

The focus rule: only water in a vessel is the task's water (as the heat family's tap water:
never the toilet's); once one was focused, only that one. The goal names no constant for it
(``(exists (?x - thing) (and (test-subject ?x) ...))``): before any is seen, the tap's water to
come (`tap.TAP`) is the subject, in a vessel at a sink (`tap.sink_facts`, `tap.hide_sink`, and
a placeholder vessel where the sinks are while none is seen).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.families import tap
from llmdp.envs.scienceworld.items import slug
from llmdp.pddl.model import Atom

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.items import Item
    from llmdp.envs.scienceworld.problem import Builder
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

VESSEL = "vessel_h1"


def asks_water(task_id: str, slots) -> bool:
    """A conductivity test of a substance that comes from the tap."""
    return task_id == "3-3" and tap.from_tap(slots.get("thing", ""))


def _asks(world: ScienceWorldModel) -> bool:
    return asks_water(world.task.task_id, world.task.slots)


def goal(yes: str, no: str) -> str:
    """The test goal on whichever water W is sure of (``yes``/``no``: the boxes)."""
    return ("(:goal (exists (?x - thing) (and (test-subject ?x) (focused ?x) "
            f"(box-if-conductive ?x {yes}) (box-if-nonconductive ?x {no}) "
            "(exists (?b - thing) (and (right-box ?x ?b) (boxed ?x ?b))))))")


def _in_vessel(world: ScienceWorldModel, item: Item) -> bool:
    holder = world.items.get(item.parent) if item.parent else None
    return tap.is_tap_water(item.name) and holder is not None and tap.is_vessel(holder.name)


def subjects(world: ScienceWorldModel) -> list[Item]:
    """The water W is sure is the task's: in a vessel; once one was focused, that one
    wherever it is."""
    focused = [i for i in world.items if i.const in world.focused and tap.is_tap_water(i.name)]
    return focused or [i for i in world.items if _in_vessel(world, i)]


def boxed(world: ScienceWorldModel, action: Action) -> None:
    """``put-carrier-answer`` moved the vessel into the box with the water in it (the core
    moved the water alone)."""
    water, vessel, box = (world.items.get(c) for c in action.args[:3])
    if _asks(world) and water and vessel and box:
        world.items.move(vessel.const, box.room, box.const)
        world.items.move(water.const, box.room, vessel.const)


def relevant(world: ScienceWorldModel, item: Item) -> bool:
    """The water, the sinks, and the vessels it may be run into (empty ones)."""
    if not _asks(world):
        return False
    if _in_vessel(world, item):
        return item in subjects(world)
    if subjects(world):
        return False  # the water is here: no sink or vessel is needed any more
    return tap.is_sink(item.name) or (tap.is_vessel(item.name) and
                                      not world.items.descendants(item.const))


def facts(b: Builder, world: ScienceWorldModel) -> list[str]:
    """The subjects' facts (the tap's water to come while none is seen), the sinks and the
    vessels; returns the subjects' constants."""
    consts = [i.const for i in subjects(world) if i.const in b.objects]
    for c in consts:  # reached through its vessel only (see `circuit_domain._vessels`)
        b.atoms.discard(Atom("movable", (c,)))  # a liquid is poured, never moved
        if Atom("held", (c,)) in b.atoms:
            b.atoms.discard(Atom("held", (c,)))
            b.add("subject-carried", c)
        b.atoms -= {a for a in b.atoms if a.predicate == "in-room" and a.args[0] == c}
    if not consts:
        consts = [tap.water_facts(b)]
        if not tap.sink_facts(b, world):
            tap.hide_sink(b, world)
        if not any(a.predicate == "vessel" for a in b.atoms):
            _hide_vessel(b, world)
    for c in consts:
        b.add("test-subject", c)
        b.add("liquid-subject", c)
    b.add("focus-in-hand")  # the core's focus waits for a thing in hand: `focus-carried` only
    return consts


def _hide_vessel(b: Builder, world: ScienceWorldModel) -> None:
    """A placeholder vessel hidden in the rooms never looked at where knowledge puts the sinks
    (a cup stood in the kitchen and the bathroom on every train variation), else in each room
    never looked at; found by a look there."""
    unlooked = world.unlooked_rooms()
    rooms = [r for r in (slug(x) for x in tap.knowledge()["sink_rooms"]) if r in unlooked]
    b.objects[VESSEL] = "thing"
    for predicate in ("vessel", "movable", "container", "is-open"):
        b.add(predicate, VESSEL)
    for room in rooms or sorted(unlooked):
        b.objects.setdefault(room, "room")
        b.add("hidden-in-room", VESSEL, room)
