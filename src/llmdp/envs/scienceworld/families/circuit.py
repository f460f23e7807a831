"""Topic 3, electricity: turn a device on (3-1), with a renewable or nonrenewable source (3-2),
and test whether a thing conducts (3-3, 3-4). Schemas in `circuit_domain`; what the game never
prints (which sources are renewable, which need the outdoors or an activation, the room the
kit is in) is knowledge learned from train answers (`data/circuit.json`, `knowledge`).

W (``world.state["circuit"]``): the connects the game confirmed, the generators activated, and
the test's outcome once the bulb was seen. Things the plan needs before the workshop is seen
(a source, a bulb) are placeholders hidden where the goal's own placeholders are (the device,
the boxes), since the kit is always found with them; an unknown outdoors is a mark hidden in
each room never looked at. Water, which the game has only from a tap, is tested in the vessel
it was run into (`circuit_water`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cache
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.families import circuit_water as water
from llmdp.envs.scienceworld.families.base import Family, shipped_json
from llmdp.envs.scienceworld.families.circuit_domain import PART
from llmdp.envs.scienceworld.items import slug
from llmdp.envs.scienceworld.observe import Kind, kind_of
from llmdp.pddl.model import Atom

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.items import Item
    from llmdp.envs.scienceworld.problem import Builder
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

NAME = "circuit"
POWER, TESTS = ("3-1", "3-2"), ("3-3", "3-4")
_DISCONNECT = re.compile(r"\(disconnecting (?P<name>.+?)\)")
_DROPPED = re.compile(r"You move the (?P<name>.+?) to the (?P<room>.+?)\.$")


@cache
def knowledge() -> dict:
    """The shipped knowledge of the circuit tasks (`data/circuit.json`, with its evidence)."""
    return shipped_json("circuit.json")


def sources(kind: str | None) -> dict[str, dict]:
    """Source name -> its facts; ``kind`` renewable/nonrenewable, or None for 3-1's battery."""
    return {n: s for n, s in knowledge()["sources"].items() if s["class"] == kind}


def printed(thing: str) -> str:
    """The name the game prints for the task's thing (``apricot`` -> ``orange apricot``)."""
    return knowledge()["printed_names"].get(thing, thing)


@dataclass
class Circuit:
    """The circuit family's W."""

    links: set[tuple[str, ...]] = field(default_factory=set)  # (schema kind, *constants)
    activated: set[str] = field(default_factory=set)
    conductive: bool | None = None  # the test's outcome once seen


# ----- goals -----

def _power_goal(slots: dict[str, str]) -> str:
    d = slug(slots["device"])
    kind = slots.get("source")
    powered = f"(powered-by {d} ?s)" if kind is None else f"(and ({kind} ?s) (powered-by {d} ?s))"
    return f"(:goal (and (focused {d}) (exists (?s - thing) {powered})))"


def _test_goal(slots: dict[str, str]) -> str:
    x = slug(printed(slots["thing"]))
    yes, no = slug(f"{slots['conductive']} box"), slug(f"{slots['nonconductive']} box")
    if water.asks_water("3-3", slots):  # the tap's water: no constant names it
        return water.goal(yes, no)
    return (f"(:goal (and (focused {x}) (box-if-conductive {x} {yes}) "
            f"(box-if-nonconductive {x} {no}) "
            f"(exists (?b - thing) (and (right-box {x} ?b) (boxed {x} ?b)))))")


def known_slots(task_id: str, slots) -> dict[str, str]:
    out = dict(knowledge()["known_slots"].get(task_id, {}))
    if task_id in TESTS and "thing" in slots:
        out["subject"] = printed(slots["thing"])
    return out


# ----- facts -----

def _state(world: ScienceWorldModel) -> Circuit:
    return world.state[NAME]


def _names(world: ScienceWorldModel):
    return world.goal_name


def _is_source(world: ScienceWorldModel, item: Item) -> bool:
    task = world.task.task_id
    if task == "3-1" or task in TESTS:
        return item.name == "battery"
    return task == "3-2" and item.name in sources(world.task.slots.get("source"))


def _is_bulb(world: ScienceWorldModel, item: Item) -> bool:
    return world.task.task_id in TESTS and item.name.endswith("light bulb")


def relevant(world: ScienceWorldModel, item: Item) -> bool:
    return _is_source(world, item) or _is_bulb(world, item) or water.relevant(world, item)


def _hide_like(b: Builder, world: ScienceWorldModel, kit: str, anchors: list[str]) -> None:
    """A kit placeholder hidden where the goal's placeholders are, else in every room never
    looked at."""
    b.objects[kit] = "thing"
    b.add("movable", kit)
    places = [a for a in b.atoms if a.predicate in ("hidden-in-room", "hidden-in")
              and a.args[0] in anchors]
    for atom in places:
        b.atoms.add(Atom(atom.predicate, (kit, *atom.args[1:])))
    if not places:
        for room in world.unlooked_rooms():
            b.objects.setdefault(room, "room")
            b.add("hidden-in-room", kit, room)


def _source_facts(b: Builder, world: ScienceWorldModel, anchors: list[str]) -> None:
    kind = world.task.slots.get("source") if world.task.task_id == "3-2" else None
    table = sources(kind)
    seen = [i for i in world.items if i.const in b.objects and _is_source(world, i)]
    for item in seen:
        facts = table[item.name]
        _one_source(b, world, item.const, facts, kind, outdoors=item.room is not None and
                    slug(item.room) in _outdoor_rooms(world))
    if not seen:
        kit = f"{slug(kind or 'battery')}_source_h1"
        _hide_like(b, world, kit, anchors)
        _one_source(b, world, kit, next(iter(table.values())), kind, outdoors=False)


def _one_source(b: Builder, world: ScienceWorldModel, c: str, facts: dict, kind: str | None,
                outdoors: bool) -> None:
    b.add("power-source", c)
    if kind:
        b.add(kind, c)
    needs = facts["needs"]
    if needs == "activation":
        b.add("generator", c)
    elif needs == "outdoors":
        b.add("needs-outdoors", c)
        b.atoms.discard(Atom("movable", (c,)))  # taken by pick-up-source only
    if needs is None or (needs == "activation" and c in _state(world).activated) or \
            (needs == "outdoors" and outdoors):
        b.add("source-ready", c)


def _outdoor_rooms(world: ScienceWorldModel) -> set[str]:
    return {slug(r) for r in knowledge()["outdoor_rooms"]}


def _outdoors(b: Builder, world: ScienceWorldModel) -> None:
    known = {slug(r) for r in world.known_rooms()} & _outdoor_rooms(world)
    for room in known:
        b.objects.setdefault(room, "room")
        b.add("outdoors", room)
    if not known and world.task.slots.get("source") == "renewable":
        b.objects["outdoors_h1"] = "thing"
        b.add("outdoor-mark", "outdoors_h1")
        for room in world.unlooked_rooms():
            b.objects.setdefault(room, "room")
            b.add("hidden-in-room", "outdoors_h1", room)


def _links(b: Builder, world: ScienceWorldModel) -> None:
    predicates = {"half": "half-wired", "both": "both-wired", "bulb": "bulb-wired",
                  "subject": "subject-wired", "closed": "circuit-closed"}
    for kind, *args in _state(world).links:
        if all(a in b.objects for a in args):
            b.add(predicates[kind], *args)
            if kind == "both":
                b.add("half-wired", *args)


def _power_facts(b: Builder, world: ScienceWorldModel) -> None:
    name = _names(world)
    d = name(slug(world.task.slots["device"]))
    if d in b.objects:
        b.add("device", d)
    _source_facts(b, world, [d])
    _outdoors(b, world)
    _links(b, world)


def _test_facts(b: Builder, world: ScienceWorldModel) -> None:
    slots, name, state = world.task.slots, _names(world), _state(world)
    if water.asks_water(world.task.task_id, slots):
        subjects = water.facts(b, world)
    else:
        subjects = [name(slug(slots["subject"]))]
        b.add("test-subject", subjects[0])
    boxes = {name(slug(f"{slots[s]} box")): s for s in ("conductive", "nonconductive")}
    for box, outcome in boxes.items():
        b.atoms.discard(Atom("container", (box,)))  # no put before the test: see the domain
        right = state.conductive is not None and (outcome == "conductive") == state.conductive
        if not right:
            b.atoms.discard(Atom("answer-box", (box,)))
        for x in subjects:
            b.add(f"box-if-{outcome}", x, box)
            if right:
                b.add("right-box", x, box)
    if state.conductive is not None:
        for x in subjects:
            b.add("tested", x)
    bulbs = [i.const for i in world.items if i.const in b.objects and _is_bulb(world, i)
             and i.const not in subjects]
    for bulb in bulbs:
        b.add("test-bulb", bulb)
    if not bulbs:
        _hide_like(b, world, "light_bulb_h1", list(boxes))
        b.add("test-bulb", "light_bulb_h1")
    _source_facts(b, world, list(boxes))
    _links(b, world)


def _teleports(b: Builder, world: ScienceWorldModel) -> None:
    """With teleport, any known room from any other: a plan here teleports twice (workshop,
    then outside or the subject's room); the core's problem has the doors from here only."""
    if not world.teleport:
        return
    rooms = {slug(r) for r in world.known_rooms()} | ({world.location} - {None})
    for a in rooms:
        for c in rooms - {a}:
            b.objects.setdefault(a, "room")
            b.add("door", a, c)


def facts(b: Builder, world: ScienceWorldModel) -> None:
    task = world.task.task_id
    if task in (*POWER, *TESTS):
        _teleports(b, world)
    if task in POWER:
        _power_facts(b, world)
    elif task in TESTS:
        _test_facts(b, world)


# ----- news -----

_LINK_OF = {"wire-first": "half", "wire-second": "both", "wire-bulb": "bulb",
            "wire-subject": "subject", "close-circuit": "closed"}
_REACH = ("-held", "-carried")


def observe(world: ScienceWorldModel, action: Action, command: str, text: str) -> bool:
    if world.task.task_id not in (*POWER, *TESTS):
        return False
    state, text = _state(world), text.strip()
    news = _disconnect(world, state, text)
    kind = kind_of(text)
    link = _LINK_OF.get(next((action.name.removesuffix(r) for r in _REACH
                              if action.name.endswith(r)), action.name))
    if link and kind is Kind.CONNECTED:
        args = action.args[:-1]
        if link == "both":
            state.links.discard(("half", *args))
        state.links.add((link, *args))
    elif action.name == "activate-generator" and kind in (Kind.ACTIVATED, Kind.ALREADY):
        state.activated.add(action.args[0])
    elif action.name in ("pick-up-source", "take-subject", "take-subject-from") and \
            kind is Kind.MOVED:  # the vessel carries the water in it (`items.move`)
        world.items.move(action.args[0], None, None)
    elif action.name == "put-carrier-answer" and kind is Kind.MOVED:
        water.boxed(world, action)
    elif action.name.startswith("drop") and _DROPPED.match(text):
        item = world.items.get(action.args[0])
        if item is not None and world.house.here:
            world.items.move(item.const, world.house.here, None)
    elif action.name.startswith("test-") and kind is Kind.ROOM:
        bulb = world.items.get(action.args[2])
        if bulb is not None and bulb.switch:
            state.conductive = bulb.active
        return True
    return news


def _disconnect(world: ScienceWorldModel, state: Circuit, text: str) -> bool:
    match = _DISCONNECT.search(text)
    if not match:
        return False
    gone = match["name"]
    consts = {i.const for i in world.items if i.name == gone or i.name.endswith(" " + gone)}
    lost = {link for link in state.links if consts & set(link[1:])}
    state.links -= lost
    return bool(lost) and state.conductive is None


# ----- commands -----

def _spell(template: str):
    def command(world: ScienceWorldModel, action: Action) -> str:
        from llmdp.envs.scienceworld.commands import spell

        return template.format(*(spell(world, a) for a in action.args))
    return command


_TEMPLATES = {
    "activate-generator": "activate {0}", "pick-up-source": "pick up {0}",
    "drop-outdoors": "drop {0}",
    "drop-found-outdoors": "drop {0}", "wait-powered": "wait1",
    "wire-first": "connect {0} anode to {1} cathode",
    "wire-second": "connect {0} cathode to {1} anode",
    "wire-bulb": "connect {1} anode to {2} cathode", "wire-subject": "connect {2} anode to {0}",
    "close-circuit": "connect {0} to {1} cathode",
    "test-conductive": "look around", "test-nonconductive": "look around",
}
_HELD = ("wire-first", "wire-second", "wire-subject", "close-circuit")  # also "-held"
_CARRIED = ("wire-subject", "close-circuit")  # also "-carried" (in a carried vessel)
SPELLINGS = {**{name: _spell(t) for name, t in _TEMPLATES.items()},
             **{f"{name}-held": _spell(_TEMPLATES[name]) for name in _HELD},
             **{f"{name}-carried": _spell(_TEMPLATES[name]) for name in _CARRIED},
             "take-subject": _spell("pick up {0}"), "take-subject-from": _spell("pick up {0}"),
             "focus-carried": _spell("focus on {0}")}

FAMILY = Family(NAME, part=PART,
                goals={"3-1": _power_goal, "3-2": _power_goal, "3-3": _test_goal,
                       "3-4": _test_goal},
                facts=facts, relevant=relevant, observe=observe, spellings=SPELLINGS,
                known_slots=known_slots, start_state=Circuit)
