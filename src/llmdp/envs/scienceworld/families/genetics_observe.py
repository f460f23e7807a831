"""The genetics family's W (see `genetics`): which pots hold the parents and which the
offspring (F1), how many ``wait`` were sent since the hive opened, since the last look and
since the F1 were planted, and the decision the looks gave.

The decision is Punnett reasoning on what the game printed, never a table: the two parents
show two different values of the task's trait (their seed names in the jar, or their grown
plants), and every F1 seen (at least two) shows one of them. With pure-breeding parents
(AA x aa) the F1 all show the dominant value; so the task's value is dominant iff the F1 show
it. Mixed F1 decide nothing (a heterozygous parent): no decision, no focus. A value is read
from its trait's own phrase only (``with a tall height``, ``with elliptical leaves``, a
flower's or a seed's adjective at the place where the parents differ), never from a bare
word (``flower`` is in ``flower pot``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cache
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.families.base import shipped_json
from llmdp.envs.scienceworld.families.grow_observe import (
    _moved_into,
    holder,
    is_pot,
    opened_or_ran,
    plant_in,
)
from llmdp.envs.scienceworld.observe import Kind, kind_of

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.items import Item
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

NAME = "genetics"
TASKS = ("10-1", "10-2")
SEED_TRAITS = ("seed color", "seed shape")
# the plant's own text: "in the adult stage with a short height and pointed leaves"; a trait
# of the plant or its leaves (height; leaf shape, leaf size) is read from its phrase, the
# words before the noun
_PHRASE_NOUNS = {"plant": "height", "leaf": "leaves"}


@cache
def knowledge() -> dict:
    """The shipped knowledge (`data/genetics.json`, with its source)."""
    return shipped_json("genetics.json", "llmdp-scienceworld-genetics-knowledge")


@dataclass
class Genetics:
    """The genetics family's W."""

    parent_pots: list[str] = field(default_factory=list)  # pots a jar seed was planted in
    f1_pots: list[str] = field(default_factory=list)  # pots an F1 seed was planted in
    jar_seeds: list[str] = field(default_factory=list)  # the parents' seed names, first seen
    hive_waits: int = 0  # ``wait`` sent since the hive was opened
    look_waits: int = 0  # ``wait`` sent since the last look
    f1_waits: int = 0  # ``wait`` sent since the first F1 seed was planted
    decision: str | None = None  # "dominant" / "recessive", once the looks decide it
    evidence: str = ""  # what decided it (parents' values, F1 values)
    self_wet: set[str] = field(default_factory=set)  # pots printed with water before planting
    plant_seen: dict[str, list[str]] = field(default_factory=dict)  # pot -> its plant's value


def state(world: ScienceWorldModel) -> Genetics:
    return world.state[NAME]


def active(world: ScienceWorldModel) -> bool:
    return world.task.task_id in TASKS


def trait(world: ScienceWorldModel) -> tuple[str, str]:
    """The task's value and trait kind: ("tall", "plant height")."""
    value, _, kind = world.task.slots.get("trait", "").partition(" ")
    return value, kind


def seed_trait(world: ScienceWorldModel) -> bool:
    return trait(world)[1] in SEED_TRAITS


def plant_word(world: ScienceWorldModel) -> str:
    return world.task.slots.get("plant", "")


def is_plant_seed(world: ScienceWorldModel, item: Item) -> bool:
    return item.name.endswith(f"{plant_word(world)} seed")


def adjectives(world: ScienceWorldModel, name: str, noun: str) -> list[str] | None:
    """The words before ``noun`` in a thing's name, ``wilting`` left out; None if the name
    does not end with the noun."""
    if not name.endswith(noun):
        return None
    return [w for w in name[:-len(noun)].split() if w != "wilting"]


def _slot(world: ScienceWorldModel, parents: list[list[str]]) -> tuple[int, str] | None:
    """Where the parents' names differ at the task's value: (index, the other value)."""
    value = trait(world)[0]
    if len(parents) != 2 or len(parents[0]) != len(parents[1]):
        return None
    a, b = parents
    for i, (x, y) in enumerate(zip(a, b, strict=True)):
        if value in (x, y) and x != y:
            return i, y if x == value else x
    return None


def words_before(text: str, noun: str) -> list[list[str]]:
    """Each run of words just before ``noun`` back to "with", "and" or an article:
    ``with a short height and pointed leaves`` -> [["pointed"]] for "leaves"."""
    words = re.findall(r"[\w-]+|[^\w\s]", text)
    runs = []
    for at, word in enumerate(words):
        if word != noun:
            continue
        start = at
        while start > 0 and re.fullmatch(r"[\w-]+", words[start - 1]) \
                and words[start - 1] not in _STOP:
            start -= 1
        if start < at:
            runs.append(words[start:at])
    return runs


_STOP = frozenset({"with", "and", "a", "an", "the", "stage"})


def _plants(world: ScienceWorldModel, pots: list[str]) -> list[Item]:
    out = []
    for const in pots:
        pot = world.items.get(const)
        plant = plant_in(world, pot) if pot is not None else None
        if plant is not None and plant.stage is not None:
            out.append(plant)
    return out


def plant_values(world: ScienceWorldModel, plant: Item) -> list[list[str]]:
    """The word lists of a plant's trait: its phrase (``[["tall"]]``), or each flower's
    adjectives; [] if the plant does not print it (yet)."""
    part = trait(world)[1].split(" ", 1)[0]
    if part in _PHRASE_NOUNS:
        return words_before(plant.text.split(". On the ")[0], _PHRASE_NOUNS[part])
    if part != "flower":
        return []  # a trait this family cannot read: nothing decides it
    flowers = [i for i in world.items if i.parent == plant.const]
    return [a for f in flowers if (a := adjectives(world, f.name, "flower")) is not None]


def _seed_evidence(world: ScienceWorldModel, st: Genetics) -> tuple[list[list[str]], list]:
    noun = f"{plant_word(world)} seed"
    parents = [a for n in st.jar_seeds if (a := adjectives(world, n, noun)) is not None]
    kids = []
    for item in world.items:
        up = holder(world, item)
        if up is None or not is_plant_seed(world, item):
            continue
        if is_pot(up):  # fallen into the pot of a dead parent (a live one's own seed: no)
            pot, fallen = up, any(i.name.startswith("dead ") for i in world.items
                                  if i.parent == up.const)
        else:
            pot, fallen = holder(world, up), True
        if fallen and pot is not None and pot.const in st.parent_pots:
            kids.append(adjectives(world, item.name, noun))
    return parents, kids


def _plant_evidence(world: ScienceWorldModel, st: Genetics) -> tuple[list[list[str]], list]:
    """Each plant's value as first printed, kept across looks (a flower is printed for a
    while only: it wilts and turns into a seed)."""
    for plant in _plants(world, st.parent_pots + st.f1_pots):
        values = plant_values(world, plant)
        if values and plant.parent is not None:
            st.plant_seen.setdefault(plant.parent, values[0])
    parents = [st.plant_seen[p] for p in st.parent_pots if p in st.plant_seen]
    kids = [st.plant_seen[p] for p in st.f1_pots if p in st.plant_seen]
    return parents, kids


def decide(world: ScienceWorldModel) -> str | None:
    """The decision the printed parents and F1 give (see the module's docstring)."""
    st = state(world)
    if st.decision is not None:
        return st.decision
    parents, kids = (_seed_evidence if seed_trait(world) else _plant_evidence)(world, st)
    slot = _slot(world, parents)
    if slot is None or len(kids) < int(knowledge()["f1_needed"]):
        return None
    index, other = slot
    value = trait(world)[0]
    seen = {k[index] if k is not None and len(k) == len(parents[0]) else None for k in kids}
    if len(seen) != 1 or not seen <= {value, other}:
        return None  # mixed, or unreadable: the evidence does not decide
    st.decision = "dominant" if seen == {value} else "recessive"
    st.evidence = f"parents {parents}, F1 {kids}"
    return st.decision


def _jar(world: ScienceWorldModel, st: Genetics) -> None:
    if st.jar_seeds:
        return
    for jar in (i for i in world.items if i.name == "seed jar"):
        seeds = [i.name for i in world.items if i.parent == jar.const
                 and is_plant_seed(world, i)]
        if len(seeds) == 2:
            st.jar_seeds = seeds


def observe(world: ScienceWorldModel, action: Action, command: str, text: str) -> bool:
    """Read one answer: True if it is news (replan)."""
    if not active(world):
        return False
    st, kind, name = state(world), kind_of(text.strip()), action.name
    if kind is Kind.ROOM:
        _jar(world, st)
        if not st.parent_pots:  # water in a pot no one watered: a self-watering pot (easy)
            st.self_wet |= {i.parent for i in world.items if i.name == "water" and i.parent
                            and is_pot(world.items.get(i.parent) or i)}
        waited, st.look_waits = st.look_waits, 0
        before = st.decision
        return decide(world) != before or waited > 0 or name.startswith("read-")
    if kind is Kind.WAITED:
        st.look_waits += 1
        hive = [i for i in world.items if i.name == "bee hive" and i.is_open]
        st.hive_waits += 1 if hive else 0
        st.f1_waits += 1 if st.f1_pots else 0
        return True  # the plan counts one wait: plan again from W's count
    if kind is Kind.MOVED and name in ("plant-here", "plant-held"):
        _jar(world, st)
        _moved_into(world, action.args[0], action.args[1])
        if action.args[1] not in st.parent_pots:
            st.parent_pots.append(action.args[1])
    elif kind is Kind.MOVED and name == "move-f1-seed":
        if action.args[1] not in st.f1_pots:
            st.f1_pots.append(action.args[1])
    else:
        opened_or_ran(world, action, kind)
    return False
