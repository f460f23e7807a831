"""What a ScienceWorld goal asks the world model to find: the things it names and the kinds of
thing it wants (``(exists (?x - thing) (and (living ?x) ...))``), and where the task sentence
says each may be ("located around the kitchen", "the boxes are in the bathroom").
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.items import slug
from llmdp.pddl.model import And, Atom, Exists, Formula, Not

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.world import ScienceWorldModel

KINDS = ("living", "nonliving", "plant", "animal")
#: A task slot naming a thing -> the slot naming the room it is around.
ROOM_SLOTS = {"box": "box_room", "above": "box_room", "below": "box_room", "thing": "room",
              "substance": "room", "conductive": "box_room", "nonconductive": "box_room",
              "device": "room", "subject": "room"}


def _atoms(formula: Formula, positive: bool = True) -> Iterator[tuple[Atom, bool]]:
    if isinstance(formula, Atom):
        yield formula, positive
    elif isinstance(formula, Not):
        yield from _atoms(formula.arg, not positive)
    elif isinstance(formula, And):
        for part in formula.parts:
            yield from _atoms(part, positive)
    elif isinstance(formula, Exists):
        yield from _atoms(formula.body, positive)


@dataclass(frozen=True)
class GoalNeeds:
    """The goal's formula, the thing constants it names and the kinds its variables want."""

    formula: Formula | None
    constants: tuple[str, ...] = ()
    kinds: tuple[tuple[str, ...], ...] = ()  # per variable that wants a kind: its kinds
    focuses: int = 0  # how many focus atoms the goal has: the episode's focus budget

    @classmethod
    def of(cls, goal: object) -> GoalNeeds:
        formula = getattr(goal, "formula", None)
        if formula is None:
            return cls(None)
        constants: dict[str, None] = {}
        wanted: dict[str, set[str]] = {}
        for atom, positive in _atoms(formula):
            if atom.predicate in ("at", "door", "door-open"):
                continue
            for arg in atom.args:
                if arg.startswith("?"):
                    if positive and atom.predicate in KINDS:
                        wanted.setdefault(arg, set()).add(atom.predicate)
                elif positive:
                    constants[arg] = None
        focuses = sum(1 for atom, positive in _atoms(formula)
                      if positive and atom.predicate == "focused")
        return cls(formula, tuple(constants), tuple(tuple(sorted(k)) for k in wanted.values()),
                   focuses)

    def alias(self, world: ScienceWorldModel, const: str) -> str | None:
        """The seen thing a goal constant names, else what a family makes stand for it while
        it is unseen (`Family.stand_ins`: the tap's water, which is made, not found), else None
        (a placeholder is looked for)."""
        seen = self._seen(world, const)
        if seen is not None:
            return seen
        from llmdp.envs.scienceworld.families import FAMILIES

        return next((s for family in FAMILIES
                     if (s := family.stand_ins(world).get(const)) is not None), None)

    def _seen(self, world: ScienceWorldModel, const: str) -> str | None:
        """The seen thing a goal constant names. Where the task sentence says which room the
        thing is around, only a thing of that name seen there is it (a shovel outside is a
        decoy when the task's is in the workshop); once chosen, it stays chosen wherever it is
        carried."""
        chosen = world.aliases.get(const)
        if chosen is not None and world.items.get(chosen) is not None:
            return chosen
        room = self.sentence_room(const, world)
        if room is None:
            return const if world.items.get(const) is not None else None
        named = [i for i in world.items if slug(i.name) == const or i.const == const]
        here = [i for i in named if i.room is not None and slug(i.room) == room]
        if not here:
            return None
        world.aliases[const] = here[0].const
        return here[0].const

    def sentence_room(self, const: str, world: ScienceWorldModel) -> str | None:
        """The room the task sentence puts a goal constant's thing around, if it says."""
        slots = world.task.slots
        for slot, room_slot in ROOM_SLOTS.items():
            value = slots.get(slot)
            if value and room_slot in slots and const in (slug(value), slug(f"{value} box")):
                return slug(slots[room_slot])
        return None

    def placeholders(self, world: ScienceWorldModel) -> dict[str, str]:
        out: dict[str, str] = {}
        for const in self.constants:
            if self.alias(world, const) is None:
                out[f"{const}_h1"] = const
        for kinds in self.kinds:
            if not any(set(kinds) <= world.kinds(i) and i.movable
                       and i.name not in world.unmovable for i in world.items):
                out[f"{'_'.join(kinds)}_h1"] = "+".join(kinds)
        return out

    def room_hint(self, placeholder: str, world: ScienceWorldModel) -> str | None:
        """The room the task sentence puts a placeholder's thing around, if it says."""
        stands_for = world.placeholders().get(placeholder, "")
        slots = world.task.slots
        for slot, room_slot in ROOM_SLOTS.items():
            value = slots.get(slot)
            if value and room_slot in slots and stands_for in (slug(value), slug(f"{value} box")):
                return slug(slots[room_slot])
        from llmdp.envs.scienceworld.families import FAMILIES

        for family in FAMILIES:  # what a family's knowledge says (the thermometer's kitchen)
            if (room := family.room_hints(world).get(stands_for)) is not None:
                return room
        return None
