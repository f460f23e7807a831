"""Topic 1, changes of state: boil (1-1), melt (1-2), freeze (1-3), change the state of matter
of (1-4) a substance. Schemas in `heat_domain`; knowledge the game never prints in
`heat_knowledge` (`data/heat.json`).

W (``world.state["heat"]``): whether the substance was focused, the state it was last printed
in and the changes seen since (the goal's events), devices the game said are broken, devices
that did not change it within the wait limit (too weak for it), containers heated in a device
that scalds. The substance's state is read from its printed name (``liquid chocolate``,
``steam``) each time the game prints it: in a room, or in ``look at`` the container, which is
how a wait whose change is not the goal's is checked. Things the plan needs before they are
seen (the substance, the metal pot, a sink, the blast furnace, the freezer) are placeholders
hidden where knowledge puts them, else in every room never looked at and closed container.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.families import heat_knowledge as kn
from llmdp.envs.scienceworld.families import tap
from llmdp.envs.scienceworld.families.base import Family
from llmdp.envs.scienceworld.families.heat_domain import PART
from llmdp.envs.scienceworld.families.heat_observe import (
    NAME,
    Heat,
    active,
    closed_here,
    focused_item,
    is_candidate,
    is_substance,
    observe,
    seen_all,
    state,
    substance,
)
from llmdp.envs.scienceworld.items import slug
from llmdp.pddl.model import Atom

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.items import Item
    from llmdp.envs.scienceworld.problem import Builder
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

EVENTS = {"1-1": "boiled", "1-2": "melted", "1-3": "frozen", "1-4": "changed"}
WAIT_EVENT = {"wait-melt": "melted", "wait-melt-scald": "melted", "wait-boil": "boiled",
              "wait-freeze": "frozen"}


# ----- goals -----

def _writer(event: str):
    def write(slots: dict[str, str]) -> str:
        return (f"(:goal (exists (?s - thing) (and (task-substance ?s) (focused ?s) "
                f"({event} ?s))))")
    return write


# ----- which things -----

def _is_device(item: Item) -> bool:
    return bool(kn.heater_kind(item.name)) or kn.is_cooler(item.name) or kn.is_sink(item.name)


def too_cold_needed(world: ScienceWorldModel) -> bool:
    """Whether a cooler proved too weak for the substance: the reserve coolers join."""
    weak = (world.items.get(c) for c in state(world).too_weak)
    return any(i is not None and kn.is_cooler(i.name) for i in weak)


def _cools(world: ScienceWorldModel, item: Item) -> bool:
    """A cooler the plan may use: not proved too weak; a reserve one once a cooler was."""
    if item.const in state(world).too_weak:
        return False
    return kn.is_cooler(item.name) or (kn.is_reserve_cooler(item.name)
                                       and too_cold_needed(world))


def relevant(world: ScienceWorldModel, item: Item) -> bool:
    """The substance, the devices, a pot, an empty vessel (to pour into) and closed holders
    while something is still to be found in them."""
    if not active(world):
        return False
    if kn.is_reserve_cooler(item.name):
        return _cools(world, item)
    if kn.is_sink(item.name) and not kn.from_tap(substance(world)):
        return False  # only the tap's water needs a sink (four sinks slowed every search)
    if is_substance(world, item) or _is_device(item) or kn.is_heat_safe(item.name):
        return True
    if kn.is_vessel(item.name):
        return world.task.task_id == "1-3" and kn.is_cool_vessel(item.name) and \
            not world.items.descendants(item.const)
    if not (item.container and not item.contents_seen and item.movable is False):
        return False
    return not seen_all(world)  # still something to find in them


# ----- facts -----

def _in_heater(world: ScienceWorldModel, const: str) -> bool:
    item = world.items.get(const)
    return item is not None and bool(kn.heater_kind(item.name))


def _hide(b: Builder, world: ScienceWorldModel, const: str, what: str) -> None:
    """A placeholder where knowledge puts ``what`` (in its rooms, in its holder there); with
    those rooms looked at, in every room never looked at and closed container; with one of
    them not known yet, in the rooms never looked at (the house is explored first). Never in
    a heater: no train variation left anything in the oven or the blast furnace."""
    spec = kn.place(what)
    unlooked, known = world.unlooked_rooms(), {slug(r) for r in world.known_rooms()}
    rooms = [slug(r) for r in spec.get("rooms", ())]
    if spec.get("via") and not set(rooms) & known:
        rooms.append(slug(spec["via"]))
    places: list[tuple[str, str]] = [("hidden-in-room", r) for r in rooms if r in unlooked]
    holder, loose = spec.get("holder"), what in ("substance", "metal pot")
    for item in world.items:
        if loose and item.const in b.objects and item.container and not item.contents_seen \
                and item.room and slug(item.room) in rooms and holder in (None, item.name) \
                and not _in_heater(world, item.const):
            places.append(("hidden-in", item.const))
    if not places:
        places = [("hidden-in-room", r) for r in sorted(unlooked)]
        if loose and set(rooms) <= known:
            places += [("hidden-in", c) for c in sorted(world.closed_holders())
                       if c in b.objects and not _in_heater(world, c)]
    b.objects[const] = "thing"
    for predicate, where in places:
        if predicate == "hidden-in-room":  # as if there: the step on it is a look there
            b.objects.setdefault(where, "room")
            predicate = "in-room"
        b.add(predicate, const, where)


def _untested(world: ScienceWorldModel, st: Heat, item: Item) -> bool:
    """A substance knowledge does not know, under its bare name, never tried: its state is
    unknown (not the default's guess) until the game carries it or refuses it as a liquid."""
    s = substance(world)
    return not kn.known(s) and item.name == s and not st.tested and \
        item.name not in world.liquids


def _substance_facts(b: Builder, world: ScienceWorldModel, st: Heat) -> list[str]:
    s = substance(world)
    items = [i for i in world.items if i.const in b.objects and is_candidate(world, i)]
    mine = focused_item(world, st)
    if mine is not None:  # focused: the referent is settled, a second soap is no longer it
        items = [mine]
    consts = []
    for item in items:
        c = item.const
        consts.append(c)
        form = "liquid" if item.name in world.liquids else kn.state_of(s, item.name)
        b.add("task-substance", c)
        b.add(form, c)
        if form != "solid" or _untested(world, st, item):
            b.atoms.discard(Atom("movable", (c,)))  # a liquid is poured, not moved
        if _untested(world, st, item):
            b.add("untested", c)  # tried first: carried if solid, refused if liquid
        holder = world.items.get(item.parent) if item.parent in b.objects else None
        if holder is not None and holder.movable is not False \
                and holder.name not in world.unmovable:  # a paper cup of mercury, no fridge
            b.add("vessel", holder.const)  # what holds it can pour it
        if item is mine:
            b.add("focused", c)
        else:
            b.atoms.discard(Atom("focused", (c,)))
        for event in st.events:
            b.add(event, c)
    if items:
        return consts
    if kn.from_tap(s):
        water = tap.water_facts(b)
        b.add("task-substance", water)
        b.add("liquid", water)
        return [water]
    ph = f"{slug(s)}_h1"
    _hide(b, world, ph, "substance")
    form = kn.state_of(s, s) or "solid"
    b.add("task-substance", ph)
    b.add(form, ph)
    b.add("movable", ph)
    return [ph]


def _device_facts(b: Builder, world: ScienceWorldModel, st: Heat, subs: list[str]) -> set[str]:
    """Devices, vessels and sinks; the heaters that can melt or boil the substance."""
    s = substance(world)
    usable: set[str] = set()
    for item in world.items:
        c = item.const
        if c not in b.objects:
            continue
        if c in st.broken:
            b.atoms.discard(Atom("switch", (c,)))
            continue
        kind = kn.heater_kind(item.name)
        cools = _cools(world, item)
        if kind or cools:
            b.atoms.discard(Atom("container", (c,)))
            b.add("takes", c)
        if kind:
            b.atoms.discard(Atom("switch", (c,)))  # turned on by heat-on
            b.add("heater", c)
            if kind == "scalds":
                b.add("scalds", c)
            usable |= _heats(b, c, item.name, s, subs, st)
        if cools:
            b.add("cooler", c)
            usable.add("cooler")
        if kn.is_sink(item.name):
            b.add("runs-water", c)
            usable.add("sink")
        if kn.is_heat_safe(item.name):
            b.add("heat-safe", c)
            usable.add("pot")
        if kn.is_vessel(item.name):
            b.add("vessel", c)
    for c in st.hot:
        if c in b.objects:
            b.add("hot", c)
    return usable


def _heats(b: Builder, c: str, name: str, s: str, subs: list[str], st: Heat) -> set[str]:
    out = set()
    if c in st.too_weak:
        return out
    for event, predicate in (("melt", "melts-in"), ("boil", "boils-in")):
        if name in kn.devices(event, s):
            out.add(event)
            for x in subs:
                b.add(predicate, x, c)
    return out


def _missing_devices(b: Builder, world: ScienceWorldModel, usable: set[str],
                     subs: list[str]) -> None:
    """Placeholders for what the plan needs and W has not seen (or saw broken)."""
    s = substance(world)
    if "pot" not in usable:
        _hide(b, world, "metal_pot_h1", "metal pot")
        for predicate in ("heat-safe", "vessel", "container", "is-open", "movable",
                          "contents-known"):
            b.add(predicate, "metal_pot_h1")
    if "sink" not in usable and tap.TAP in subs:
        tap.hide_sink(b, world)
    colder = too_cold_needed(world)
    spent = any(kn.is_reserve_cooler(i.name) for c in state(world).too_weak
                if (i := world.items.get(c)) is not None)
    if "cooler" not in usable and not spent:
        what = next(iter(kn.knowledge().get("reserve_coolers", ())), "") if colder else ""
        ph = f"{slug(what)}_h1" if what else "freezer_h1"
        _hide(b, world, ph, what or "freezer")
        for predicate in ("cooler", "takes", "is-open"):
            b.add(predicate, ph)
    need = "boil" if world.task.task_id == "1-1" else "melt"
    if need not in usable:
        kitchen = kn.place("stove").get("rooms", ["kitchen"])[0]
        mild = kitchen not in world.looked and "stove" in kn.devices(need, s)
        ph, what = ("stove_h1", "stove") if mild else ("blast_furnace_h1", "blast furnace")
        _hide(b, world, ph, what)
        for predicate in ("heater", "takes", "is-open"):
            b.add(predicate, ph)
        if not mild:
            b.add("scalds", ph)
        for event, predicate in (("melt", "melts-in"), ("boil", "boils-in")):
            if what in kn.devices(event, s):
                for x in subs:
                    b.add(predicate, x, ph)


def facts(b: Builder, world: ScienceWorldModel) -> None:
    if not active(world):
        return
    st = state(world)
    subs = _substance_facts(b, world, st)
    usable = _device_facts(b, world, st, subs)
    _missing_devices(b, world, usable, subs)


# ----- commands -----

def _name(world: ScienceWorldModel, const: str) -> str:
    from llmdp.envs.scienceworld.commands import spell

    return spell(world, const)


def _wait(world: ScienceWorldModel, action: Action) -> str:
    """``wait`` for the goal's change (the game ends at it); for another change, ``wait`` on a
    slow device then ``look at`` the container (every tick on a device that scalds)."""
    goal = EVENTS.get(world.task.task_id)
    final = goal == "changed" or WAIT_EVENT.get(action.name) == goal
    st = state(world)
    if final:
        return "wait"
    d = action.args[2]
    scalding = (item := world.items.get(d)) is not None and kn.heater_kind(item.name) == "scalds"
    if st.check_next or scalding:
        return f"look at {_name(world, d)}"  # one of its kind: no prompt (two pots may be)
    return "wait"


def _pour(world: ScienceWorldModel, action: Action) -> str:
    """``pour X into Y``: of two glass cups the prompt is answered by where each is (``pour X
    containing S`` fails once S's printed name has changed)."""
    c, c2 = (_name(world, a) for a in action.args[:2])
    return f"pour {c} into {c2}"


def _place(world: ScienceWorldModel, action: Action) -> str:
    return f"move {_name(world, action.args[0])} to {_name(world, action.args[-2])}"


def _look_in(world: ScienceWorldModel, action: Action) -> str:
    """Before looking into one container, open the others the substance or the pot may be in
    here: one ``look around`` then shows them all."""
    if active(world) and closed_here(world, action.args[0]):
        return f"open {closed_here(world, action.args[0])[0].name}"
    return "look around"


def _heat_on(world: ScienceWorldModel, action: Action) -> str:
    return f"activate {_name(world, action.args[0])}"


def _test(world: ScienceWorldModel, action: Action) -> str:
    s = _name(world, action.args[0])
    if action.name.startswith("move"):
        return f"move {s} to {_name(world, action.args[-2])}"
    return f"pick up {s}"


SPELLINGS = {**{name: _wait for name in WAIT_EVENT},
             **{f"pour-{a}-{b}": _pour for a in ("in-room", "held") for b in ("in-room", "held")},
             **{f"{verb}-{kind}{tail}": _place for verb in ("put", "move")
                for kind in ("heat", "cool") for tail in ("", "-from")
                if not (verb == "put" and tail)},
             **{name: _test for name in ("move-test", "move-test-from", "pick-up-test",
                                         "pick-up-test-from")},
             "look-in": _look_in, "heat-on": _heat_on}  # ``fill``: `tap`

FAMILY = Family(NAME, part=PART, goals={task: _writer(e) for task, e in EVENTS.items()},
                facts=facts, relevant=relevant, observe=observe, spellings=SPELLINGS,
                start_state=Heat)
