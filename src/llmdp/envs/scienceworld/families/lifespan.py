"""Topic 7, lifespans: 7-1 focus on the longest-lived animal outside, 7-2 on the shortest-lived,
7-3 on the longest-lived and then on the shortest-lived.

The tiers (long, mid, short) are knowledge learned offline from the game's focus answers on the
train variations (`lifespan_learn`, shipped as ``data/lifespan.json``). The goal names two
constants, ``longest_animal`` and ``shortest_animal``; while they are undecided they are
placeholders the sampled worlds hide in the task's room (``outside``), so a plan walks there
and looks. Once that room was looked at, each stands for the seen animal the table decides
(`decide`): every loose thing there is an animal of the table (by base name: ``baby wolf``,
``giant tortoise egg`` and ``adult giant tortoise`` are one) or a thing the find knowledge
knows is no animal, and the animal of the highest (lowest) tier is the only one of its tier.
Otherwise nothing is decided, the placeholders have nowhere left to be and the agent ends with
no plan: it never focuses on a guess.

The focus is this family's own schemas (`focus-first`, and in 7-3 `focus-then`, which needs the
longest-lived one focused first); the core's ``focus`` is switched off for these tasks and the
targets are not movable in the problem (no ``pick-up`` then ``focus-held``). The command names
the animal by its base name (``focus on giant tortoise``), which the game takes at any stage.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.domain_core import DomainPart
from llmdp.envs.scienceworld.families.base import Family, shipped_json
from llmdp.envs.scienceworld.families.lifespan_learn import FILE_NAME, FORMAT, TIERS
from llmdp.envs.scienceworld.items import slug
from llmdp.envs.scienceworld.knowledge import base_name
from llmdp.pddl.model import Atom
from llmdp.pddl.strips import Schema, lits

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.problem import Builder
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

T, R = "thing", "room"
LONGEST, SHORTEST = "longest_animal", "shortest_animal"
#: task id -> the goal constants it focuses, in the task's order
ORDER = {"7-1": (LONGEST,), "7-2": (SHORTEST,), "7-3": (LONGEST, SHORTEST)}

SIGNATURES = {"first-target": (T,), "then-target": (T, T)}
_R = (("?r", R),)
SCHEMAS = (
    Schema("focus-first", (("?x", T), *_R),
           lits("may-focus", "at ?r", "in-room ?x ?r", "first-target ?x", "not focused ?x"),
           add=lits("focused ?x")),
    # 7-3: the shortest-lived one only once the longest-lived one was focused
    Schema("focus-then", (("?y", T), ("?x", T), *_R),
           lits("may-focus", "at ?r", "in-room ?y ?r", "then-target ?y ?x", "focused ?x",
                "not focused ?y"),
           add=lits("focused ?y")),
)


@lru_cache(maxsize=1)
def tiers() -> dict[str, str]:
    """Base name -> tier, for the animals the learner gave one."""
    data = shipped_json(FILE_NAME, FORMAT)
    return {name: entry["tier"] for name, entry in data["animals"].items()
            if entry.get("tier") in TIERS}


def _write(task_id: str) -> str:
    focused = " ".join(f"(focused {c})" for c in ORDER[task_id])
    return f"(:goal (and {focused}))"


def _room(world: ScienceWorldModel) -> str:
    return slug(world.task.slots.get("room", "outside"))


def _is_animal(name: str) -> bool | None:
    from llmdp.envs.scienceworld.knowledge import shipped

    return shipped().is_animal(name)


def decide(world: ScienceWorldModel, table: dict[str, str] | None = None) -> dict[str, str]:
    """Goal constant -> the seen animal it names, where the table decides (see the module's
    docstring); empty while the room is unlooked or any thing there may be an unknown animal."""
    table = tiers() if table is None else table
    room = _room(world)
    if room not in {slug(r) for r in world.looked}:
        return {}
    animals: dict[str, int] = {}
    for item in world.items:
        if item.room is None or slug(item.room) != room:
            continue  # in or on something there too: the water in the fountain
        tier = table.get(base_name(item.name))
        if tier is not None:
            animals[item.const] = TIERS.index(tier)
        elif _is_animal(item.name) is not False:
            return {}  # maybe an animal the table does not know: never a guess
    out = {}
    for const, pick in ((LONGEST, max), (SHORTEST, min)):
        rank = pick(animals.values(), default=None)
        best = [a for a, r in animals.items() if r == rank]
        if len(animals) >= 2 and len(best) == 1 and len(set(animals.values())) >= 2:
            out[const] = best[0]
    return out


@dataclass
class LifespanState:
    """This family's W: the animals chosen, and the base names the game said were focused
    (an animal renamed by its age is still the one focused)."""

    chosen: dict[str, str] = field(default_factory=dict)
    focused: set[str] = field(default_factory=set)


def _stand_ins(world: ScienceWorldModel) -> dict[str, str]:
    if world.task.task_id not in ORDER:
        return {}
    chosen = world.state["lifespan"].chosen
    if not all(world.items.get(c) is not None for c in chosen.values()):
        chosen.clear()  # a renamed animal: decide again from the last look
    if not chosen:
        chosen.update(decide(world))
    return dict(chosen)


def _facts(b: Builder, world: ScienceWorldModel) -> None:
    order = ORDER.get(world.task.task_id)
    if order is None:
        return
    b.add("focus-in-hand")  # the core's focus is off: only this family's schemas focus
    names = [world.goal_name(c) for c in order]
    b.add("first-target", names[0])
    if len(names) == 2:
        b.add("then-target", names[1], names[0])
    focused = world.state["lifespan"].focused
    for name in names:
        b.atoms.discard(Atom("movable", (name,)))
        item = world.items.get(name)
        if item is not None and base_name(item.name) in focused:
            b.add("focused", name)


def _observe(world: ScienceWorldModel, action: Action, command: str, text: str) -> bool:
    if action.name in ("focus-first", "focus-then") and text.startswith("You focus on"):
        item = world.items.get(action.args[0])
        if item is not None:
            world.state["lifespan"].focused.add(base_name(item.name))
    return False


def _room_hints(world: ScienceWorldModel) -> dict[str, str]:
    if world.task.task_id not in ORDER:
        return {}
    return {c: _room(world) for c in (LONGEST, SHORTEST)}


def _spell(world: ScienceWorldModel, action: Action) -> str:
    item = world.items.get(action.args[0])
    return f"focus on {base_name(item.name) if item else action.args[0]}"


FAMILY = Family("lifespan", part=DomainPart(SIGNATURES, SCHEMAS),
                goals={task: (lambda slots, t=task: _write(t)) for task in ORDER},
                facts=_facts, stand_ins=_stand_ins, room_hints=_room_hints, observe=_observe,
                start_state=LifespanState,
                spellings={"focus-first": _spell, "focus-then": _spell})
