"""Tap water, shared by every family whose task needs water (heat 1-x, thermometer 2-2, circuits
3-3): the game has no loose water; a vessel placed in a sink fills when the sink runs.

The domain part (``fill``, sent as ``activate sink``): a vessel (``vessel``) inside a sink
(``runs-water``) fills with the tap's water (``tap-water``: the constant `TAP` stands for the
water no one has seen yet). The answer "The sink is now activated." puts a new ``water`` item in
the vessel in W (`filled`); "The sink appears broken" marks the sink broken (`Tap.broken`), so no
plan fills at it again. A family that wants tap water asserts the facts: `water_facts` (the
water to come), `sink_facts` (the seen sinks and vessels in its problem) and `hide_sink` (a
placeholder sink where knowledge puts the sinks, while none is seen). Its knowledge
(``data/tap.json``): which things are sinks and vessels, which substances come from the tap.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cache
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.domain_core import DomainPart
from llmdp.envs.scienceworld.families.base import Family, shipped_json
from llmdp.envs.scienceworld.items import Item, slug
from llmdp.envs.scienceworld.observe import Kind, kind_of
from llmdp.pddl.strips import Schema, lits

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.problem import Builder
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

NAME = "tap"
TAP = "tap_water"
SINK = "sink_h1"
T, R = "thing", "room"
SIGNATURES: dict[str, tuple[str, ...]] = {"runs-water": (T,), "tap-water": (T,), "vessel": (T,)}


def _fill() -> Schema:
    return Schema("fill", (("?w", T), ("?c", T), ("?k", T), ("?r", R)),
                  lits("at ?r", "in-room ?k ?r", "runs-water ?k", "inside ?c ?k", "vessel ?c",
                       "tap-water ?w", "not contained ?w"),
                  add=lits("inside ?w ?c", "in-room ?w ?r", "contained ?w", "active ?k"))


PART = DomainPart(SIGNATURES, (_fill(),))


# ----- knowledge -----

@cache
def knowledge() -> dict:
    """The shipped knowledge (`data/tap.json`)."""
    return shipped_json("tap.json", "llmdp-scienceworld-tap-knowledge")


def is_sink(name: str) -> bool:
    return name in knowledge()["sinks"]


def from_tap(substance: str) -> bool:
    """The substance comes from a sink (the game has none of it loose)."""
    return substance in knowledge()["tap"]


def is_vessel(name: str) -> bool:
    """A thing that holds a liquid (the tap's water, a poured substance)."""
    return name in knowledge()["vessels"]


def is_tap_water(name: str) -> bool:
    """The printed name of the tap's water."""
    return name in knowledge()["tap"]


# ----- W -----

@dataclass
class Tap:
    """The shared W: the sinks the game said are broken."""

    broken: set[str] = field(default_factory=set)


def state(world: ScienceWorldModel) -> Tap:
    return world.state[NAME]


def filled(world: ScienceWorldModel, action: Action,
           holds: Callable[[Item], bool] | None = None) -> bool:
    """``fill``'s sink ran into the vessel: the sink is on and the tap's water is in the
    vessel (a new ``water`` item unless it holds some already: ``holds``, by default a thing
    printed as the tap's water). False if W knows neither."""
    vessel, sink = world.items.get(action.args[1]), world.items.get(action.args[2])
    if vessel is None or sink is None:
        return False
    sink.active = True
    has = holds or (lambda item: is_tap_water(item.name))
    if not any(has(i) for i in world.items.descendants(vessel.const)):
        const = world.items._new_const("water", {})
        world.items.by_const[const] = Item(const, "water", vessel.room, vessel.const,
                                           substance=True)
    return True


def observe(world: ScienceWorldModel, action: Action, command: str, text: str) -> bool:
    """The answer to ``fill`` (whichever family planned it)."""
    if action.name != "fill":
        return False
    if "appears broken" in text:
        state(world).broken.add(action.args[2])
        return True
    return kind_of(text.strip()) is Kind.ACTIVATED and filled(world, action)


# ----- facts -----

def water_facts(b: Builder) -> str:
    """The tap's water still to come (`TAP`); the caller asserts what the task says of it."""
    b.objects[TAP] = "thing"
    b.add("tap-water", TAP)
    return TAP


def sink_facts(b: Builder, world: ScienceWorldModel) -> bool:
    """``runs-water`` for the working sinks in the problem, ``vessel`` for its vessels that hold
    nothing (a cup of orange juice would mix); True if a working sink is among them."""
    broken, found = state(world).broken, False
    for item in world.items:
        if item.const not in b.objects:
            continue
        if is_sink(item.name) and item.const not in broken:
            b.add("runs-water", item.const)
            found = True
        if empty_vessel(world, item):
            b.add("vessel", item.const)
    return found


def empty_vessel(world: ScienceWorldModel, item: Item) -> bool:
    """A vessel seen holding nothing (a cup of orange juice would mix with the water)."""
    return is_vessel(item.name) and item.contents_seen and \
        not world.items.descendants(item.const)


def hide_sink(b: Builder, world: ScienceWorldModel) -> None:
    """A placeholder sink (`SINK`) in the rooms never looked at where knowledge puts sinks, else
    in every room never looked at."""
    unlooked = world.unlooked_rooms()
    rooms = [r for r in (slug(x) for x in knowledge()["sink_rooms"]) if r in unlooked]
    b.objects[SINK] = "thing"
    for room in rooms or sorted(unlooked):
        b.objects.setdefault(room, "room")  # as if there: the step on it is a look there
        b.add("in-room", SINK, room)
    for predicate in ("runs-water", "container", "is-open"):
        b.add(predicate, SINK)


# ----- commands -----

def _fill_command(world: ScienceWorldModel, action: Action) -> str:
    sink = world.items.get(action.args[2])
    return f"activate {sink.name if sink is not None else world.room_name(action.args[2])}"


FAMILY = Family(NAME, part=PART, observe=observe, spellings={"fill": _fill_command},
                start_state=Tap)
