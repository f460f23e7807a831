"""What a CookingWorld goal asks for, read off its formula.

Two kinds of goal: before the recipe is known, the cookbook read (``(exists (?b - book) (read
?b))``); after, the recipe itself: each ingredient cut and cooked as the recipe says, and the
meal eaten, with the foods named as constants::

    (:goal (and (cut red_potato sliced) (cooked red_potato roasted) (meal-eaten)))

The ingredients, in the order the goal names them, become the problem's recipe facts (the
domain's ``prepare-meal`` checks them); an ingredient the goal does not cut or cook must stay
uncut or raw, as the game's recipes say.
"""

from __future__ import annotations

from dataclasses import dataclass

from llmdp.pddl.model import And, Atom, Exists, Formula, Not

UNCUT, RAW = "uncut", "raw"


def _atoms(formula: Formula) -> list[Atom]:
    """The positive atoms of a goal (inside exists and and, not under a not)."""
    if isinstance(formula, Atom):
        return [formula]
    if isinstance(formula, And):
        return [a for part in formula.parts for a in _atoms(part)]
    if isinstance(formula, Exists):
        return _atoms(formula.body)
    if isinstance(formula, Not):
        return []
    return []


@dataclass(frozen=True)
class RecipeGoal:
    """The recipe (food, cut, cooked) a goal asks for, and whether it asks for reading."""

    formula: Formula | None
    recipe: tuple[tuple[str, str, str], ...] = ()
    wants_reading: bool = False
    wants_meal: bool = False

    @classmethod
    def of(cls, goal: object) -> RecipeGoal:
        """Read a `Goal` (or anything with a ``formula``); an empty one for None."""
        formula = getattr(goal, "formula", None)
        if formula is None:
            return cls(None)
        atoms = _atoms(formula)
        foods: dict[str, list[str]] = {}
        for atom in atoms:
            if atom.predicate in ("cut", "cooked") and len(atom.args) == 2 \
                    and not atom.args[0].startswith("?"):
                entry = foods.setdefault(atom.args[0], [UNCUT, RAW])
                entry[0 if atom.predicate == "cut" else 1] = atom.args[1]
        return cls(
            formula,
            tuple((food, cut, cooked) for food, (cut, cooked) in foods.items()),
            wants_reading=any(a.predicate == "read" for a in atoms),
            wants_meal=any(a.predicate == "meal-eaten" for a in atoms),
        )
