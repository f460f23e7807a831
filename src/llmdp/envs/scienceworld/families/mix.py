"""Topic 6, chemistry mixes: 6-1 (a substance from the recipe in the room), 6-2 (a secondary
paint), 6-3 (a tertiary paint, the secondary focused first).

The recipes are knowledge learned from the game's answers on train variations
(``data/mix.json``: what ``read recipe`` printed, what ``mix`` made); a recipe the game prints
(``read recipe``) replaces it. The products are made, not found: while unseen, a product's
constant stands for itself (`Family.stand_ins`) with its recipe (`mix_domain`), its parts the
things seen under the parts' names (else a placeholder where knowledge puts them), the tap's
water (`tap`) for water, the mixing container a clean container of a name the game mixed in.
Only what the game printed as made becomes the product in W (the answer to ``mix``; the
answer's "blue green paint" is the "green-blue paint" a look shows: `printed_as`), so a focus is
only ever on the thing the game made. 6-3's sentence names the secondary as the final paint:
the goal focuses the secondary, then the tertiary made of it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cache
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.families import tap
from llmdp.envs.scienceworld.families.base import Family, shipped_json
from llmdp.envs.scienceworld.families.mix_domain import MIXES, PART
from llmdp.envs.scienceworld.items import Item, slug

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.problem import Builder
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

NAME = "mix"
TASKS = ("6-1", "6-2", "6-3")
VESSEL = "vessel_h1"
RECIPE = "recipe_h1"
_MADE = re.compile(r"(?:.+ and .+|The paints) mix to produce (?:an? )?(?P<made>.+?)\.$")
_RECIPE = re.compile(r"To make (?P<made>.+?), you need to mix (?P<parts>.+?)\.\s*$")
_POURED = re.compile(r"You pour the (?P<thing>.+?) into the (?P<to>.+?)\.$")
_NOTHING = ("does not appear to produce anything new", "There is only one thing")


@cache
def knowledge() -> dict:
    return shipped_json("mix.json", "llmdp-scienceworld-mix-knowledge")


@dataclass
class Mix:
    """This family's W: recipes the game printed, mixers whose mix made nothing."""

    recipes: dict[str, tuple[str, ...]] = field(default_factory=dict)
    spoiled: set[str] = field(default_factory=set)
    opened: set[str] = field(default_factory=set)  # closed-looking containers opened
    unreadable: set[str] = field(default_factory=set)  # products a read did not tell
    #: commands the game did not understand (how often): a thing named by one twice is not
    #: used again (it is no part; it must be named otherwise)
    unknown: dict[str, int] = field(default_factory=dict)
    unusable: set[str] = field(default_factory=set)


def state(world: ScienceWorldModel) -> Mix:
    return world.state[NAME]


# ----- goals -----

def chain(task_id: str, slots: dict[str, str]) -> tuple[str, ...]:
    """The products the task makes, in order (6-3: the secondary, then the tertiary)."""
    if task_id == "6-1":
        return (slots["substance"],)
    if task_id == "6-2":
        return (f"{slots['paint']} paint",)
    if task_id == "6-3":
        return (f"{slots['named_final']} paint", f"{slots['paint']} paint")
    return ()


def _writer(task_id: str):
    def write(slots: dict[str, str]) -> str:
        focus = " ".join(f"(focused {slug(p)})" for p in chain(task_id, slots))
        return f"(:goal (and {focus}))"
    return write


# ----- W -----

def recipe(world: ScienceWorldModel, product: str) -> tuple[str, ...]:
    printed = state(world).recipes.get(product)
    return printed or tuple(knowledge()["recipes"].get(product, ()))


def products(world: ScienceWorldModel) -> tuple[str, ...]:
    return chain(world.task.task_id, world.task.slots)


def _product_item(world: ScienceWorldModel, product: str) -> Item | None:
    return next((i for i in world.items if i.name == product), None)


def part_names(world: ScienceWorldModel) -> set[str]:
    return {p for product in products(world) for p in recipe(world, product)}


def is_part(world: ScienceWorldModel, name: str, part: str) -> bool:
    """A thing named the part or the part with words before it ("red jam" for the recipe's
    "jam"), never a product ("blue paper" is no "paper") nor the recipe itself."""
    return name == part or (name.endswith(f" {part}") and name not in products(world)
                            and not name.startswith("recipe"))


def canonical(world: ScienceWorldModel, printed: str) -> str:
    """The name of what the game said it made, as a look prints it: the learned rewrites
    (`printed_as`), else a product of this task with the same words."""
    named = knowledge()["printed_as"].get(printed)
    if named is not None:
        return named
    words = sorted(printed.replace("-", " ").split())
    return next((p for p in products(world) if sorted(p.replace("-", " ").split()) == words),
                printed)


def _mixed(world: ScienceWorldModel, action: Action, text: str) -> bool:
    mixer = world.items.get(action.args[0]) if action.args else None
    if mixer is None:
        return False
    made = _MADE.match(text)
    if made is None:
        if any(s in text for s in _NOTHING):
            state(world).spoiled.add(mixer.const)
            return True
        return False
    for inner in world.items.descendants(mixer.const):
        del world.items.by_const[inner.const]
    name = canonical(world, made["made"])
    const = world.items._new_const(name, {})
    world.items.by_const[const] = Item(const, name, mixer.room, mixer.const, substance=True)
    if name not in products(world):
        state(world).spoiled.add(mixer.const)
    return True


def _poured(world: ScienceWorldModel, action: Action, text: str) -> bool:
    poured = _POURED.match(text)
    thing, into = (world.items.get(a) for a in action.args[:2])
    if poured is None or thing is None or into is None:
        return False
    world.items.move(thing.const, into.room, into.const)
    return False


def observe(world: ScienceWorldModel, action: Action, command: str, text: str) -> bool:
    """A printed recipe, what a mix made (or that it made nothing), a pour."""
    if world.task.task_id not in TASKS:
        return False
    text = text.strip()
    if text.startswith("No known action") and action.args and not command.isdigit():
        seen = state(world).unknown[command] = state(world).unknown.get(command, 0) + 1
        if seen >= 2:
            state(world).unusable.add(action.args[0])
            return True
        return False
    read = _RECIPE.search(text)
    if read is not None:
        parts = tuple(p.strip() for p in read["parts"].split(","))
        news = state(world).recipes.get(read["made"]) != parts
        state(world).recipes[read["made"]] = parts
        return news
    if action.name == "read-recipe":  # read, yet no recipe came: never read it again
        state(world).unreadable.add(action.args[1])
        return True
    if action.name in MIXES or command.startswith("mix "):
        return _mixed(world, action, text)
    if action.name.startswith("pour"):
        return _poured(world, action, text)
    if action.name == "open" and action.args and ("now open" in text or "already" in text):
        item = world.items.get(action.args[0])
        state(world).opened.add(action.args[0])
        return item is not None and item.name in knowledge()["closed"]  # now a vessel
    return False


def _told(world: ScienceWorldModel) -> None:
    """Paint is poured, not carried (the game: "You can't pick up a liquid directly"); a cup
    of paint that shares its name with another in its room is poured where it is (the game
    asks which "wood cup" is meant, listing them all as "(in art studio)")."""
    if world.task.task_id not in TASKS:
        return
    poured = set(knowledge()["poured"])
    world.unmovable.update(poured)
    parts = part_names(world)
    for item in world.items:  # "A blank paper" is "paper" to the parser (the recipe's word)
        named = next((p for p in parts if item.name != p and is_part(world, item.name, p)), None)
        if named is not None:
            item.name = named
    for item in world.items:  # a glass jar is shut though a look shows what it holds
        if item.name in knowledge()["closed"] and item.const not in state(world).opened:
            item.openable, item.is_open = True, False
    for item in world.items:
        if item.name in poured and item.parent is not None:
            cup = world.items.get(item.parent)
            if cup is not None and sum(1 for i in world.items
                                       if i.name == cup.name and i.room == cup.room) > 1:
                world.unmovable.add(cup.name)


# ----- facts -----

def _stand_ins(world: ScienceWorldModel) -> dict[str, str]:
    """A product not seen (yet, or any more: 6-3's secondary mixed into the tertiary) is its
    own constant; seen anywhere (the sentence's room or not), it is the thing seen."""
    out = {}
    for product in products(world):
        item = _product_item(world, product)
        out[slug(product)] = item.const if item is not None else slug(product)
    return out


def _mixers(world: ScienceWorldModel, b: Builder) -> list[str]:
    """Clean mixing containers in the problem: a name the game mixed in, held by no one else
    of that name (a pour "in wood cup" would ask which), holding nothing but parts."""
    parts, found = part_names(world) | set(products(world)), []
    for item in world.items:
        if item.const not in b.objects or item.name not in knowledge()["mixers"]:
            continue
        inside = {i.name for i in world.items.descendants(item.const)}
        near = [i for i in world.items if i.name == item.name and i.room in (item.room, None)]
        clean = all(n in parts or any(is_part(world, n, p) for p in parts) for n in inside)
        if len(near) == 1 and clean and item.const not in state(world).unusable and \
                item.const not in state(world).spoiled and item.contents_seen:
            found.append(item.const)
    return found


def _hide(b: Builder, world: ScienceWorldModel, const: str, rooms: list[str]) -> None:
    """A placeholder in the rooms knowledge puts it (those unlooked), else in every unlooked
    room and closed container."""
    unlooked = world.unlooked_rooms()
    known = [r for r in rooms if r in unlooked]
    b.objects[const] = "thing"
    for r in known or sorted(unlooked):
        b.objects.setdefault(r, "room")
        b.add("hidden-in-room", const, r)
    for holder in world.closed_holders() if not known else ():
        b.objects[holder] = "thing"
        b.add("hidden-in", const, holder)


def _candidates(b: Builder, world: ScienceWorldModel, part: str) -> list[str]:
    out = [i.const for i in world.items if is_part(world, i.name, part) and i.const in b.objects
           and not (tap.from_tap(part) and not _in_vessel(world, i))
           and i.const not in state(world).unusable]
    if part in products(world):
        out.append(_stand_ins(world)[slug(part)])
    if tap.from_tap(part):
        out.append(tap.water_facts(b))
    room = knowledge()["rooms"].get(part) or world.task.slots.get("room")
    for k in range(1, _need(world, part) - len(out) + 1):  # one per recipe still to make
        const = f"{slug(part)}_h{k}"
        _hide(b, world, const, [slug(room)] if room else [])
        b.add("movable", const)
        out.append(const)
    return out


def _in_vessel(world: ScienceWorldModel, item: Item) -> bool:
    """Water the agent can use: in a cup or pot, not a toilet's or a fountain's (dev 6-1 var
    21: "You can't pick up a liquid directly")."""
    holder = world.items.get(item.parent) if item.parent else None
    return holder is not None and holder.name in knowledge()["mixers"]


def _need(world: ScienceWorldModel, part: str) -> int:
    """How many of the products still to make use the part (6-3's blue paint: twice)."""
    return sum(1 for product in products(world)
               if _product_item(world, product) is None and slug(product) not in world.focused
               and part in recipe(world, product))


def _read_facts(b: Builder, world: ScienceWorldModel, const: str) -> None:
    """A recipe to read: a recipe seen (``A recipe titled instructions to make ...``), else
    one hidden in the task's room."""
    if const in state(world).unreadable:
        return
    b.add("unread", const)
    recipes = [i.const for i in world.items if i.name.startswith("recipe")]
    if not recipes:
        room = world.task.slots.get("room")
        _hide(b, world, RECIPE, [slug(room)] if room else [])
        recipes = [RECIPE]
    for x in recipes:
        b.objects[x] = "thing"
        b.add("recipe-of", x, const)


def _recipe_facts(b: Builder, world: ScienceWorldModel, product: str, const: str) -> bool:
    parts = recipe(world, product)
    if len(parts) not in (2, 3, 4):
        _read_facts(b, world, const)
        return False
    b.add("unmade", const)
    b.add({2: "two-parts", 3: "three-parts", 4: "four-parts"}[len(parts)], const)
    if world.task.task_id == "6-3" and product == products(world)[-1]:
        b.add("after-focus", const)
    water = False
    for letter, part in zip("abcd", parts, strict=False):
        for cand in _candidates(b, world, part):
            b.add(f"part-{letter}", const, cand)
        water = water or tap.from_tap(part)
    return water


def facts(b: Builder, world: ScienceWorldModel) -> None:
    if world.task.task_id not in TASKS:
        return
    water = False
    for product in products(world):
        const = slug(product)
        if _product_item(world, product) is not None:
            continue
        b.objects[const] = "thing"
        if const in world.focused:  # made, focused, mixed away (6-3's secondary)
            b.add("focused", const)
            continue
        water = _recipe_facts(b, world, product, const) or water
    poured = set(knowledge()["poured"]) | world.liquids  # and what the game called a liquid
    for item in world.items:
        if item.const in b.objects and item.name in poured and item.parent is not None:
            b.add("pourable", item.const)
    mixers = _mixers(world, b)
    for const in mixers:
        b.add("mixer", const)
        item = world.items.get(const)
        if item is not None and item.is_open:  # a shut jar in a running sink stays dry
            b.add("vessel", const)
    for item in world.items:  # what a shut jar shows is there once it is opened
        holder = world.items.get(item.parent) if item.parent else None
        if holder is not None and holder.name in knowledge()["closed"] and holder.room \
                and item.const in b.objects and world.items.reachable(holder.const):
            b.add("in-room", item.const, slug(holder.room))
    if not mixers:
        _hide(b, world, VESSEL, [slug(r) for r in knowledge()["mixer_rooms"]])
        for predicate in ("mixer", "vessel", "container", "is-open", "movable",
                          "contents-known"):
            b.add(predicate, VESSEL)
    if water and not tap.sink_facts(b, world):
        tap.hide_sink(b, world)


def relevant(world: ScienceWorldModel, item: Item) -> bool:
    if world.task.task_id not in TASKS:
        return False
    parts = part_names(world)
    if any(is_part(world, item.name, p) for p in parts) or item.name in products(world):
        return True
    if item.name in knowledge()["mixers"]:
        return True
    if item.openable and not item.contents_seen:  # where a part not seen may be (`_hide`)
        return True
    if item.name.startswith("recipe") and not all(recipe(world, p) for p in products(world)):
        return True
    return tap.is_sink(item.name) and any(tap.from_tap(p) for p in parts)


# ----- commands -----

def spell(world: ScienceWorldModel, const: str) -> str:
    item = world.items.get(const)
    return item.name if item is not None else world.room_name(const)


def _pour(world: ScienceWorldModel, action: Action) -> str:
    return f"pour {spell(world, action.args[0])} in {spell(world, action.args[1])}"


def _mix(world: ScienceWorldModel, action: Action) -> str:
    return f"mix {spell(world, action.args[0])}"


def _read(world: ScienceWorldModel, action: Action) -> str:
    return "read recipe"


SPELLINGS = {"pour": _pour, "pour-held": _pour, "read-recipe": _read,
             **{name: _mix for name in MIXES}}

FAMILY = Family(NAME, part=PART, goals={t: _writer(t) for t in TASKS}, facts=facts,
                relevant=relevant, observe=observe, spellings=SPELLINGS,
                stand_ins=_stand_ins, told=_told, start_state=Mix)
