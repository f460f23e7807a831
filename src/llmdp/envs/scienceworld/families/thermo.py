"""Topic 2, the thermometer: 2-1 measure a thing's temperature and box it by a threshold;
2-2 / 2-3 find which side of a threshold a substance's melting point lies, and focus on that
side's box.

The plan: pick up and focus the thermometer, then focus the thing, then measure it
(``use thermometer on X``: a sensing step). A reading is optimistic in the plan (``decided``:
"this reading settles it"); the answer is W's knowledge (`thermo_w`) and always news, so the
agent replans: either the readings decide (W asserts ``box-for`` only for the right box and
``decided``), or the next experiment is planned: a solid heated in the metal pot on the stove or
in the oven, a liquid cooled in the freezer (``wait`` then a reading). Before the decision both
boxes are ``box-for`` (the plan walks to either), and nothing but ``decided`` lets a plan reach
the goal: a box is focused (or filled) only when the readings decided. 2-2's water is the
tap's (`tap`): unseen, it is `tap.TAP` (made, not found: ``fill`` an empty vessel at a sink),
then the water in that vessel, whatever it is printed as (``ice`` once frozen).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.domain_core import DomainPart
from llmdp.envs.scienceworld.families import tap
from llmdp.envs.scienceworld.families.base import Family
from llmdp.envs.scienceworld.families.thermo_w import MELT_TASKS, Thermo, knowledge
from llmdp.envs.scienceworld.items import slug
from llmdp.envs.scienceworld.observe import Kind, kind_of, temperature
from llmdp.pddl.model import Atom
from llmdp.pddl.strips import Schema, lits

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.items import Item
    from llmdp.envs.scienceworld.problem import Builder
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

NAME = "thermo"
T = "thing"
SIGNATURES = {
    "is-thermometer": (T,), "is-pot": (T,), "heater": (T,), "cooler": (T,),
    "noted": (T,), "measured": (T,), "decided": (T,), "answered": (T,),
    "box-for": (T, T), "read-first": (T,), "read-at-box": (T,), "needs-heat": (T,),
    "needs-cool": (T,),
    "near": (T,), "answer-by-box": (T,), "answer-by-focus": (T,),
}
TOOLS = ("thermometer", "metal pot", "stove", "oven", "freezer")
_TX = (("?t", T), ("?x", T))
_R = (("?r", "room"),)
_HELD_T = ("is-thermometer ?t", "held ?t")


def _schemas() -> tuple[Schema, ...]:
    sensed = lits("measured ?x", "decided ?x")
    return (
        # the thing is focused second, after the thermometer (the task's order)
        Schema("focus-second", (("?x", T), ("?t", T), *_R),
               lits(*_HELD_T, "focused ?t", "at ?r", "in-room ?x ?r", "not noted ?x"),
               add=lits("focused ?x", "noted ?x")),
        Schema("focus-second-held", (("?x", T), ("?t", T)),
               lits(*_HELD_T, "focused ?t", "held ?x", "not noted ?x"),
               add=lits("focused ?x", "noted ?x")),
        Schema("measure", (*_TX, *_R),
               lits(*_HELD_T, "at ?r", "in-room ?x ?r", "read-first ?x"), add=sensed),
        Schema("measure-held", _TX, lits(*_HELD_T, "held ?x", "read-first ?x"), add=sensed),
        # 2-1: read right before boxing (the thing's temperature drifts as it is carried)
        Schema("measure-at-box", (*_TX, ("?b", T), *_R),
               lits(*_HELD_T, "held ?x", "read-at-box ?x", "at ?r", "in-room ?b ?r",
                    "answer-box ?b"), add=sensed),
        Schema("measure-heated", (*_TX, ("?p", T), ("?h", T), *_R),
               lits(*_HELD_T, "needs-heat ?x", "inside ?x ?p", "is-pot ?p", "inside ?p ?h",
                    "heater ?h", "active ?h", "at ?r", "in-room ?h ?r"), add=sensed),
        Schema("wait-cool", (("?x", T), ("?p", T), ("?f", T), *_R),
               lits("needs-cool ?x", "inside ?x ?p", "inside ?p ?f", "cooler ?f",
                    "not near ?x", "at ?r", "in-room ?f ?r"), add=lits("near ?x")),
        Schema("measure-cooled", (*_TX, ("?p", T), ("?f", T), *_R),
               lits(*_HELD_T, "needs-cool ?x", "near ?x", "inside ?x ?p", "inside ?p ?f",
                    "cooler ?f", "at ?r", "in-room ?f ?r"), add=sensed),
        # 2-1: the measured thing goes to the box the reading chose
        Schema("put-right", (("?x", T), ("?b", T), *_R),
               lits("answer-by-box ?x", "at ?r", "held ?x", "noted ?x", "decided ?x",
                    "box-for ?x ?b", "in-room ?b ?r"),
               add=lits("boxed ?x ?b", "answered ?x", "inside ?x ?b", "in-room ?x ?r",
                        "contained ?x"), delete=lits("held ?x")),
        # 2-2 / 2-3: the box the readings chose is focused
        Schema("focus-answer", (("?b", T), ("?x", T), *_R),
               lits("answer-by-focus ?x", "at ?r", "noted ?x", "decided ?x", "box-for ?x ?b",
                    "in-room ?b ?r"),
               add=lits("focused ?b", "answered ?x")),
    )


PART = DomainPart(SIGNATURES, _schemas(),
                  goal_predicates=("is-thermometer", "is-pot", "noted", "answered"))


def _boxes(slots: dict[str, str]) -> tuple[str, str]:
    return slug(f"{slots['above']} box"), slug(f"{slots['below']} box")


def write_2_1(slots: dict[str, str]) -> str:
    x = slug(slots["thing"])
    above, below = _boxes(slots)
    return (f"(:goal (and (is-thermometer thermometer) (focused thermometer) (noted {x}) "
            f"(answer-box {above}) (answer-box {below}) (answered {x})))")


def write_melt(slots: dict[str, str]) -> str:
    x = slug(slots["substance"])
    above, below = _boxes(slots)
    # the metal pot is named so that a plan may look for it when the substance needs heating
    return (f"(:goal (and (is-thermometer thermometer) (focused thermometer) (noted {x}) "
            f"(is-pot metal_pot) (answer-box {above}) (answer-box {below}) (answered {x})))")


def spell(world: ScienceWorldModel, const: str) -> str:
    """The game's name of a seen thing (as `commands.spell`, which imports the families)."""
    item = world.items.get(const)
    return item.name if item is not None else world.room_name(const)


def state_of(world: ScienceWorldModel) -> Thermo:
    return world.state[NAME].setup(world)


def _class(const: str) -> str:
    head, mark, tail = const.rpartition("_h")
    return head if mark and tail.isdigit() else const


def facts(b: Builder, world: ScienceWorldModel) -> None:
    if world.task.task_id not in ("2-1", *MELT_TASKS):
        return
    w = state_of(world)
    for const in list(b.objects):
        item = world.items.get(const)
        name = item.name if item else _class(const).replace("_", " ")
        if name == "thermometer":
            b.add("is-thermometer", const)
        elif name == "metal pot":
            b.add("is-pot", const)
            if item is None:  # a placeholder pot holds what is put in it
                b.add("container", const)
                b.add("is-open", const)
    _experiment_facts(b, world, w)
    if names_of(world, w.subject) == tap.TAP:
        _tap_facts(b, world)
    above, below = _boxes(world.task.slots)
    for side, box in (("above", above), ("below", below)):
        if w.decision in (None, side):  # before the decision either box; then the right one
            b.add("box-for", names_of(world, w.subject), names_of(world, box))


def _from_tap(world: ScienceWorldModel) -> bool:
    """2-2's substance is one the game has only from a sink (water)."""
    return world.task.task_id == "2-2" and tap.from_tap(world.task.slots.get("substance", ""))


def stand_ins(world: ScienceWorldModel) -> dict[str, str]:
    """Water no one has seen is the tap's (`tap.TAP`): filled into a vessel at a sink; once
    filled, what the vessel holds under any of its names (``ice`` once it froze)."""
    if not _from_tap(world):
        return {}
    w = state_of(world)
    if w.vessel is None:
        return {w.subject: tap.TAP}
    names = set(w.names().values()) | {w.base}
    inside = [i for i in world.items.descendants(w.vessel) if i.name in names]
    return {w.subject: inside[0].const} if inside else {}


def _tap_facts(b: Builder, world: ScienceWorldModel) -> None:
    """The tap's water comes from a working sink (seen, else hidden where knowledge puts
    sinks) into an empty vessel (a seen one, or the metal pot to find); poured, not carried."""
    tap.water_facts(b)
    b.atoms.discard(Atom("movable", (tap.TAP,)))
    if not tap.sink_facts(b, world):
        tap.hide_sink(b, world)
    for const in b.objects:
        if world.items.get(const) is None and _class(const) == "metal_pot":
            b.add("vessel", const)


def _water_bound(world: ScienceWorldModel, action: Action, text: str) -> bool:
    """A fill ran the sink into the vessel: the water in it is the task's (wherever the sink
    is: the kitchen's may be broken), so the goal's constant names it from now on."""
    if action.name != "fill" or kind_of(text.strip()) is not Kind.ACTIVATED:
        return False
    water = [i for i in world.items.descendants(action.args[1]) if tap.is_tap_water(i.name)]
    if not water:
        return False
    w = state_of(world)
    world.aliases[w.subject], w.vessel = water[0].const, action.args[1]
    return True


def names_of(world: ScienceWorldModel, const: str) -> str:
    """A goal constant's name in the problem: the seen thing it names, else its placeholder."""
    return world.goal_name(const)


def _experiment_facts(b: Builder, world: ScienceWorldModel, w: Thermo) -> None:
    x = names_of(world, w.subject)
    b.add("answer-by-box" if w.task == "2-1" else "answer-by-focus", x)
    if x in world.focused or w.subject in world.focused or w.noted:
        b.add("noted", x)
    if w.decision is not None:
        if w.task == "2-1":
            b.add("measured", x)
        b.add("decided", x)
        return
    if w.exhausted():
        return  # a cooled liquid levelled off still liquid: no experiment left decides
    if w.task == "2-1":
        b.add("read-at-box", x)
        return
    phase = {"first": "read-first", "heat": "needs-heat", "cool": "needs-cool"}[w.phase]
    b.add(phase, x)
    if w.near:
        b.add("near", x)
    heater = "oven" if w.threshold >= knowledge()["oven_from"] else "stove"
    for item in world.items:
        if item.const not in b.objects:
            continue
        if item.name == heater:
            b.add("heater", item.const)
        elif item.name == "freezer":
            b.add("cooler", item.const)
        if item.substance and item.const == names_of(world, w.subject) \
                and w.state_now == "liquid":
            b.atoms.discard(Atom("movable", (item.const,)))  # a liquid goes in its holder


def relevant(world: ScienceWorldModel, item: Item) -> bool:
    task = world.task.task_id
    if task == "2-1":
        return item.name == "thermometer"
    if task in MELT_TASKS and item.name in TOOLS:
        return True
    if not _from_tap(world) or names_of(world, state_of(world).subject) != tap.TAP:
        return False
    return tap.is_sink(item.name) or tap.empty_vessel(world, item)


def room_hints(world: ScienceWorldModel) -> dict[str, str]:
    if world.task.task_id not in ("2-1", *MELT_TASKS):
        return {}
    return {slug(name): slug(room) for name, room in knowledge()["rooms"].items()}


def observe(world: ScienceWorldModel, action: Action, command: str, text: str) -> bool:
    if world.task.task_id not in ("2-1", *MELT_TASKS):
        return False
    w = state_of(world)
    if _water_bound(world, action, text):
        return True
    if action.name.startswith("focus-second") and kind_of(text.strip()) is Kind.FOCUS:
        w.noted = True  # for good: a renamed substance (ice) is not focused again
    if action.name.startswith("measure"):
        t = temperature(text)
        if t is not None:
            w.reading(command, t)
        elif kind_of(text) is Kind.UNKNOWN:
            w.no_match(command)
        return True
    if w.task == "2-1" and kind_of(text) is Kind.UNKNOWN and action.name in DECOY_TESTS:
        return _decoy(world, w.subject)
    w.fresh = False  # 2-1: any other step lets the thing's temperature drift
    if w.task == "2-1" and w.decision is not None:
        w.decision = None
        return True
    if action.name == "wait-cool" and kind_of(text) is Kind.WAITED:
        w.near = True
        return True
    return False


DECOY_TESTS = ("focus-second", "pick-up", "pick-up-from")


def _decoy(world: ScienceWorldModel, const: str) -> bool:
    """The game knows no thing of that name here (2-1 var 20: the kitchen's jar of sodium
    chloride, while the task's is in the bedroom): W renames the one seen, so the task's
    thing is a placeholder again, looked for where the task sentence says."""
    item = world.items.by_const.pop(const, None)
    if item is None:
        return False
    item.const = f"{const}_decoy"
    world.items.by_const[item.const] = item
    return True


def _measure(world: ScienceWorldModel, action: Action) -> str:
    w = state_of(world)
    thing = action.args[1]
    subject = _class(thing) == w.subject or thing == names_of(world, w.subject)
    name = w.measure_name() if subject else spell(world, thing)
    return f"use thermometer on {name}"


def _focus_second(world: ScienceWorldModel, action: Action) -> str:
    w = state_of(world)
    thing = action.args[0]
    subject = thing in (w.subject, names_of(world, w.subject))
    name = w.name_in(w.state_now) if subject else spell(world, thing)
    return f"focus on {name}"


SPELLINGS = {
    "focus-second": _focus_second, "focus-second-held": _focus_second,
    "measure": _measure, "measure-held": _measure, "measure-at-box": _measure,
    "measure-heated": _measure, "measure-cooled": _measure,
    "wait-cool": lambda world, action: "wait",
    "put-right": lambda world, action: (f"move {spell(world, action.args[0])} to "
                                        f"{spell(world, action.args[1])}"),
    "focus-answer": lambda world, action: f"focus on {spell(world, action.args[0])}",
}

FAMILY = Family(NAME, part=PART, goals={"2-1": write_2_1, "2-2": write_melt, "2-3": write_melt},
                facts=facts, relevant=relevant, observe=observe, spellings=SPELLINGS,
                room_hints=room_hints, stand_ins=stand_ins, start_state=Thermo)
