"""What the heat tasks need that the game never prints, learned from its answers on train
variations (`data/heat.json`, with the evidence): which substances are liquid at room
temperature, which printed names are one substance (ice, water, steam), which devices change
which substance, where the pot and the blast furnace are (sinks, vessels and the tap's water
are `tap`'s, shared). The LLM's part of LLM-DP; offline it is this file."""

from __future__ import annotations

from functools import cache

from llmdp.envs.scienceworld.families import tap
from llmdp.envs.scienceworld.families.base import shipped_json

STATES = ("solid", "liquid", "gas")
_PREFIX = {"liquid ": "liquid", "solid ": "solid", "gaseous ": "gas"}
_FIRE = " (on fire)"


@cache
def knowledge() -> dict:
    """The shipped knowledge (`data/heat.json`)."""
    return shipped_json("heat.json", "llmdp-scienceworld-heat-knowledge")


def forms(substance: str) -> dict[str, str]:
    """Printed name -> state for the names the substance goes by (bare names only)."""
    k = knowledge()
    for table in k["forms"].values():
        if substance in table:
            return dict(table)
    return {substance: k["room_temperature"].get(substance, k["default_state"])}


def known(substance: str) -> bool:
    """Whether knowledge says the substance's state at room temperature (else its bare printed
    name says nothing: it is found out by trying to carry it, `heat`)."""
    k = knowledge()
    return substance in k["room_temperature"] or any(substance in t for t in k["forms"].values())


def state_of(substance: str, name: str) -> str | None:
    """The state a printed name says the task's substance is in; None if it is not it."""
    if name.endswith(_FIRE):
        return "gas" if state_of(substance, name[:-len(_FIRE)]) else None
    table = forms(substance)
    if name in table:
        return table[name]
    for prefix, state in _PREFIX.items():
        if name.startswith(prefix) and name[len(prefix):] in table:
            return state
    return None


def devices(event: str, substance: str) -> list[str]:
    """The device names that can melt (``melt``) or boil (``boil``) the substance."""
    k = knowledge()
    table = k.get(f"{event}_devices", {})
    base = next(iter(forms(substance)))
    return list(table.get(substance, table.get(base, k[f"{event}_devices_default"])))


def heater_kind(name: str) -> str | None:
    return knowledge()["heaters"].get(name)


def is_cooler(name: str) -> bool:
    return name in knowledge()["coolers"]


def is_reserve_cooler(name: str) -> bool:
    """A colder device, tried only once a cooler proved too weak for the substance (the
    workshop's ultra low temperature freezer)."""
    return name in knowledge().get("reserve_coolers", ())


is_sink, from_tap, is_vessel = tap.is_sink, tap.from_tap, tap.is_vessel  # shared (`tap`)


def is_heat_safe(name: str) -> bool:
    return name in knowledge()["heat_safe"]


def is_cool_vessel(name: str) -> bool:
    """A vessel the hot pot's contents are poured into to freeze (a thin metal cup)."""
    return name in knowledge()["cool_vessels"]


def place(what: str) -> dict:
    return dict(knowledge()["places"].get(what, {}))
