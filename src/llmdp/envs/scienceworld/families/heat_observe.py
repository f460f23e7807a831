"""The heat family's W and what it reads from the game's answers (see `heat`): a broken
device, the sink's water in the pot, a pour, the focus, each wait, ``look at`` the container,
and the substance's state whenever its name is printed (the changes are the goal's events)."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.families import heat_knowledge as kn
from llmdp.envs.scienceworld.families import tap
from llmdp.envs.scienceworld.items import Item
from llmdp.envs.scienceworld.observe import Kind, kind_of, parse_entry

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

NAME = "heat"
TASKS = ("1-1", "1-2", "1-3", "1-4")
#: (state before, state after) -> the events the change is
CHANGES = {("solid", "liquid"): ("melted",), ("liquid", "solid"): ("frozen",),
           ("liquid", "gas"): ("boiled",), ("solid", "gas"): ("boiled",),
           ("gas", "liquid"): (), ("gas", "solid"): ()}


@dataclass
class Heat:
    """The heat family's W (see `heat`)."""

    focused: bool = False
    #: where the focused substance is: (room, holder); a re-printed room may give its name's
    #: constant to another thing of that name, so it is told by where it is
    focus_at: tuple[str | None, str | None] | None = None
    last: str | None = None  # the state it was last printed in
    events: set[str] = field(default_factory=set)
    broken: set[str] = field(default_factory=set)
    too_weak: set[str] = field(default_factory=set)
    hot: set[str] = field(default_factory=set)
    waits: Counter = field(default_factory=Counter)
    check_next: bool = False  # a wait was sent: look at the container next
    tested: bool = False  # the game carried the substance: it is solid


def state(world: ScienceWorldModel) -> Heat:
    return world.state[NAME]


def active(world: ScienceWorldModel) -> bool:
    return world.task.task_id in TASKS


def substance(world: ScienceWorldModel) -> str:
    return world.task.slots.get("substance", "")


def is_substance(world: ScienceWorldModel, item: Item) -> bool:
    """The task's substance as W is sure of it (tap water only in a vessel, never the
    toilet's)."""
    if kn.state_of(substance(world), item.name) is None:
        return False
    holder = world.items.get(item.parent) if item.parent else None
    if kn.from_tap(substance(world)):
        return holder is not None and kn.is_vessel(holder.name)
    return holder is None or holder.name != "toilet"


def is_candidate(world: ScienceWorldModel, item: Item) -> bool:
    """Before the focus: the substance printed under the task's own name (``ice``, not the
    fountain's water; ``liquid lead`` is lead); after it, the focused one is followed whatever
    it is called (`focused_item`)."""
    s = substance(world)
    name = item.name.removesuffix(" (on fire)")
    named = name == s or any(name == f"{p}{s}" for p in ("liquid ", "solid ", "gaseous "))
    return named and is_substance(world, item)


def seen_all(world: ScienceWorldModel) -> bool:
    """The substance and a pot both seen."""
    items = list(world.items)
    return (kn.from_tap(substance(world)) or any(is_candidate(world, i) for i in items)) and \
        any(kn.is_heat_safe(i.name) for i in items)


def closed_here(world: ScienceWorldModel, besides: str) -> list[Item]:
    """Closed furniture here (no heater) while the substance or the pot is still unseen."""
    here = world.house.here
    if here is None or seen_all(world):
        return []
    found = kn.from_tap(substance(world)) or any(is_candidate(world, i) for i in world.items)
    holder = kn.place("metal pot").get("holder") if found else None  # only the pot to find
    return [i for i in world.items if i.room == here and i.openable and not i.is_open
            and not i.movable and i.const != besides and not kn.heater_kind(i.name)
            and holder in (None, i.name)]


def _substances(world: ScienceWorldModel) -> list[Item]:
    return [i for i in world.items if is_substance(world, i)]


def focused_item(world: ScienceWorldModel, st: Heat) -> Item | None:
    """The substance focused on: the one where it was left (else the only one seen)."""
    if not st.focused:
        return None
    mine = [i for i in _substances(world) if (i.room, i.parent) == st.focus_at]
    if mine:
        return mine[0]
    named = [i for i in world.items if is_candidate(world, i)]
    return named[0] if len(named) == 1 else None


def _track(world: ScienceWorldModel, st: Heat) -> bool:
    """The substance's printed state against the last one: a change is an event."""
    items = [i for i in world.items if is_candidate(world, i)]
    mine = focused_item(world, st) or (items[0] if items else None)
    if mine is None:
        return False
    now = kn.state_of(substance(world), mine.name)
    before, st.last = st.last, now
    if before is None or now == before:
        return False
    if st.focused:
        st.events.update((*CHANGES.get((before, now), ()), "changed"))
    holder = world.items.get(mine.parent) if mine.parent else None
    device = world.items.get(holder.parent) if holder and holder.parent else None
    if holder and device and kn.heater_kind(device.name) == "scalds":
        st.hot.add(holder.const)
    st.check_next = False
    return True


def _pour(world: ScienceWorldModel, st: Heat, action: Action) -> bool:
    target = world.items.get(action.args[1])
    if target is None:
        return False
    for item in world.items.descendants(action.args[0]):
        if is_substance(world, item):
            world.items.move(item.const, target.room, target.const)
            if st.focused:
                st.focus_at = (item.room, item.parent)
    return True


def _follow(world: ScienceWorldModel, st: Heat, action: Action) -> None:
    """The focused substance, or the container it is in, was moved (W has moved it)."""
    item = world.items.get(action.args[0])
    if item is None:
        return
    if is_substance(world, item):
        st.focus_at = (item.room, item.parent)
    elif st.focus_at and st.focus_at[1] == item.const:
        st.focus_at = (item.room, item.const)


def _contents(world: ScienceWorldModel, thing, name: str):
    """What the printed entry shows ``name`` holding (it, or a thing inside it; of two pots
    the one holding the substance)."""
    held = [inner.contents for inner, _ in thing.walk()
            if inner.name == name and inner.contents is not None]
    for contents in held:
        if any(kn.state_of(substance(world), t.name) for t in contents):
            return contents
    return held[0] if held else None


def _look_at(world: ScienceWorldModel, const: str, text: str) -> None:
    """``look at`` the device (or the container): the substance under its printed name."""
    holder, thing = world.items.get(const), parse_entry(text)
    if holder is None or thing is None:
        return
    contents = _contents(world, thing, holder.name)
    if contents is None:
        return
    inside = [i for i in world.items.descendants(const) if is_substance(world, i)]
    for printed in contents:
        if kn.state_of(substance(world), printed.name) is None:
            continue
        if inside:
            inside[0].name = printed.name
        else:
            new = world.items._new_const(printed.name, {})
            world.items.by_const[new] = Item(new, printed.name, holder.room, const,
                                             substance=True)
        return


def _wait(world: ScienceWorldModel, st: Heat, action: Action, kind: Kind,
          text: str) -> None:
    """A wait (then look next), or the look's answer (a prompt is answered first)."""
    if kind is Kind.AMBIGUOUS:
        return
    device = action.args[2]
    waited = kind is Kind.WAITED
    if waited:
        st.check_next = True
    else:
        _look_at(world, action.args[0], text)
        st.check_next = False
    item = world.items.get(device)
    if item is None or (not waited and kn.heater_kind(item.name) != "scalds"):
        return  # a look between waits: the waits count
    key = "wait_limit" if waited else "look_limit"
    st.waits[(device, key)] += 1
    last = item.name == "blast furnace" or kn.is_reserve_cooler(item.name)  # nothing beyond
    limit = kn.knowledge()["cool_wait_limit" if waited and kn.is_cooler(item.name) else key]
    if st.waits[(device, key)] >= limit and not last:
        st.too_weak.add(device)  # it did not change the substance: a hotter or colder one


def _look_on_entering(world: ScienceWorldModel, kind: Kind) -> None:
    """Entered a room never looked at where the substance may be: look now (one command),
    not on a later walk back (a plan may pass through it towards another candidate)."""
    here = world.house.here
    if kind is not Kind.MOVED_TO or here is None or here in world.looked or \
            kn.from_tap(substance(world)) or any(is_candidate(world, i) for i in world.items):
        return
    rooms = kn.place("substance").get("rooms", [])
    if here in rooms or all(r in world.looked for r in rooms):
        world.stale = True  # the next plan step is sent as a look around (`commands`)


def observe(world: ScienceWorldModel, action: Action, command: str, text: str) -> bool:
    if not active(world):
        return False
    st, text = state(world), text.strip()
    kind = kind_of(text)
    _look_on_entering(world, kind)
    news = False
    if action.name == "look-in" and command.startswith("open "):  # another one opened first
        name = command.removeprefix("open ").strip()
        for item in world.items:
            if item.name == name and item.room == world.house.here:
                item.is_open = kind in (Kind.OPENED, Kind.ALREADY) or item.is_open
                item.openable = item.openable and kind is not Kind.REFUSED
        return False
    if "appears broken" in text and action.args:
        device = action.args[2] if action.name == "fill" else action.args[0]
        st.broken.add(device)
        return True
    if action.name == "heat-on" and kind in (Kind.ACTIVATED, Kind.ALREADY):
        if (item := world.items.get(action.args[0])) is not None:
            item.active = True
    elif action.name == "fill" and kind is Kind.ACTIVATED:
        news = tap.filled(world, action, lambda i: is_substance(world, i))
    elif action.name.startswith("pour") and kind is Kind.POURED:
        news = _pour(world, st, action)
    elif action.name.startswith("focus") and kind is Kind.FOCUS:
        item = world.items.get(action.args[0])
        if item is not None and is_substance(world, item):
            st.focused, st.focus_at = True, (item.room, item.parent)
    elif action.name.endswith(("-test", "-test-from")) and kind is Kind.MOVED:
        st.tested = news = True  # carried: a solid (a liquid is refused)
        if action.name.startswith("pick-up"):
            world.items.move(action.args[0], None, None)
        if st.focused:
            _follow(world, st, action)
    elif kind is Kind.MOVED and action.args and st.focused:
        _follow(world, st, action)
    elif action.name.startswith("wait-"):
        _wait(world, st, action, kind, text)
        news = True
    return _track(world, st) or news
