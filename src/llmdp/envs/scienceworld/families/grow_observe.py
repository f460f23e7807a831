"""The grow family's W and what it reads from the game's answers (see `grow`): which pot's seed
was focused, how many ``wait`` were sent since the pots were last looked at, the seed moved into
a pot, the soil moved or dug, the hive opened. The life stages, the water and the fruit are read
from the looks (`observe.parse_entry` gives ``Thing.stage``)."""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.families.base import shipped_json
from llmdp.envs.scienceworld.families.grow_domain import STAGES
from llmdp.envs.scienceworld.items import Item
from llmdp.envs.scienceworld.observe import Kind, kind_of

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

NAME = "grow"
TASKS = ("5-1", "5-2")
DUG = "You dig a hole in the ground"
NOT_FRUIT = ("flower", "pollen", "bee", "seed")


@cache
def knowledge() -> dict:
    """The shipped knowledge (`data/grow.json`, with its source)."""
    return shipped_json("grow.json", "llmdp-scienceworld-grow-knowledge")


@dataclass
class Grow:
    """The grow family's W."""

    focused_pot: str | None = None  # the pot whose seed was focused on (5-1)
    waits: int = 0  # ``wait`` sent since the pots' room was last looked at


def state(world: ScienceWorldModel) -> Grow:
    return world.state[NAME]


def active(world: ScienceWorldModel) -> bool:
    return world.task.task_id in TASKS


def word(world: ScienceWorldModel) -> str:
    """The task's plant: ``apple`` (5-1 "grow a apple plant", 5-2 "grow a apple")."""
    slots = world.task.slots
    return slots.get("plant") or slots.get("fruit") or ""


def seed_name(world: ScienceWorldModel) -> str:
    return f"{word(world)} seed"


def is_pot(item: Item) -> bool:
    return item.name.startswith("flower pot")


def is_sink(item: Item) -> bool:
    return item.name == "sink"


def is_hive(item: Item) -> bool:
    return item.name == "bee hive"


def is_shovel(item: Item) -> bool:
    return item.name == "shovel"


def is_soil(item: Item) -> bool:
    return item.name == "soil"


def holder(world: ScienceWorldModel, item: Item) -> Item | None:
    return world.items.get(item.parent) if item.parent else None


def is_jar_seed(world: ScienceWorldModel, item: Item) -> bool:
    """A seed of the task's plant still in a seed jar."""
    jar = holder(world, item)
    return item.name == seed_name(world) and jar is not None and jar.name == "seed jar"


def inside(world: ScienceWorldModel, pot: Item) -> list[Item]:
    return [i for i in world.items if i.parent == pot.const]


def plant_in(world: ScienceWorldModel, pot: Item) -> Item | None:
    """The seed or plant growing in a pot (a seed, or a thing printed with a life stage)."""
    for item in inside(world, pot):
        if item.name.endswith(" seed") or item.stage is not None:
            return item
    return None


def stage_of(world: ScienceWorldModel, pot: Item) -> int | None:
    """The life stage of the pot's plant as printed (index in `STAGES`); None: no live plant."""
    plant = plant_in(world, pot)
    if plant is None:
        return None
    if plant.stage is None:
        return 0 if plant.name.endswith(" seed") else None
    return STAGES.index(plant.stage) if plant.stage in STAGES else None


def is_watered(world: ScienceWorldModel, pot: Item) -> bool:
    """Water printed in the pot, or the pot stands in a running sink."""
    if any(i.name == "water" for i in inside(world, pot)):
        return True
    sink = holder(world, pot)
    return sink is not None and is_sink(sink) and sink.active


def is_task_fruit(world: ScienceWorldModel, item: Item) -> bool:
    """A fruit printed on a plant that grows in a flower pot, named with the task's word."""
    tree = holder(world, item)
    pot = holder(world, tree) if tree else None
    if tree is None or pot is None or not is_pot(pot) or tree.stage is None:
        return False
    if any(w in item.name for w in NOT_FRUIT):
        return False
    return re.search(rf"\b{re.escape(word(world))}\b", item.name) is not None


def _new_item(world: ScienceWorldModel, name: str, room: str | None) -> None:
    const = world.items._new_const(name, {})
    world.items.by_const[const] = Item(const, name, room)


def _moved_into(world: ScienceWorldModel, thing: str, pot: str) -> None:
    holder_item = world.items.get(pot)
    if world.items.get(thing) is not None and holder_item is not None:
        world.items.move(thing, holder_item.room, pot)


def observe(world: ScienceWorldModel, action: Action, command: str, text: str) -> bool:
    """Read one answer: True if it is news the plan did not expect (replan)."""
    if not active(world):
        return False
    st, kind, name = state(world), kind_of(text), action.name
    if kind is Kind.ROOM:
        waited, st.waits = st.waits, 0
        return waited > 0  # the stages seen after waiting: plan from them
    if kind is Kind.WAITED:
        st.waits += 1
        return False
    if kind is Kind.MOVED and name.startswith(("plant-", "add-soil-")):
        _moved_into(world, action.args[0], action.args[1])
    elif kind is Kind.FOCUS and name == "focus-seed":
        st.focused_pot = action.args[1]
    elif text.strip().startswith(DUG):
        _new_item(world, "soil", world.house.here)
        return True
    else:
        opened_or_ran(world, action, kind)
    return False


def opened_or_ran(world: ScienceWorldModel, action: Action, kind: Kind) -> None:
    """An opened bee hive, a sink turned on (or already so): W's hive or sink says so."""
    thing = world.items.get(action.args[0]) if action.args else None
    if thing is None:
        return
    if kind in (Kind.OPENED, Kind.ALREADY) and action.name.startswith("open-hive"):
        thing.is_open = True
    elif kind in (Kind.ACTIVATED, Kind.ALREADY) and action.name.startswith("activate-sink"):
        thing.active = True
