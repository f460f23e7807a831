"""The cookbook's recipe -> ingredients with the cut and the cooking each one needs.

The text is TextWorld's own (``cooking.py`` l.1204-1233): an "Ingredients:" block with one name
per line, then a "Directions:" block with, per ingredient in list order, ``"<cut verb> the
<name>"`` and ``"<cook verb> the <name>"`` when the recipe asks for them, then "prepare meal".
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from llmdp.envs.tw_cooking.vocabulary import COOKED_BY_VERB, CUT_BY_VERB


@dataclass(frozen=True)
class Ingredient:
    """One recipe ingredient. ``cut`` ("sliced", "diced", "chopped") and ``cook`` ("roasted",
    "fried", "grilled") are what the directions ask; None means the directions never name it,
    and then any cut (or cooking) of this ingredient loses the game (the generator's fail
    events, ``cooking.py`` l.1086-1098)."""

    name: str
    cut: str | None
    cook: str | None


@dataclass(frozen=True)
class Recipe:
    """The ingredients in the cookbook's order, and every direction line as printed."""

    ingredients: tuple[Ingredient, ...]
    directions: tuple[str, ...]

    def ingredient(self, name: str) -> Ingredient | None:
        return next((i for i in self.ingredients if i.name == name), None)


_RECIPE = re.compile(
    r"Ingredients:[ \t]*\n(?P<ingredients>.*?)\n[ \t]*\n[ \t]*Directions:[ \t]*\n"
    r"(?P<directions>.*?)(?:\n[ \t]*\n|\Z)",
    re.S,
)
_DIRECTION = re.compile(r"(?P<verb>[a-z]+) the (?P<name>.+)")


def parse_recipe(text: str) -> Recipe | None:
    """The recipe of a cookbook text; None when the text holds no ingredient list."""
    match = _RECIPE.search(text)
    if match is None:
        return None
    names = _lines(match.group("ingredients"))
    directions = _lines(match.group("directions"))
    if not names:
        return None
    cut: dict[str, str] = {}
    cook: dict[str, str] = {}
    for line in directions:
        if (step := _DIRECTION.fullmatch(line)) is None or step.group("name") not in names:
            continue  # "prepare meal", or a line this grammar does not know
        verb, name = step.group("verb"), step.group("name")
        if verb in CUT_BY_VERB:
            cut[name] = CUT_BY_VERB[verb]
        elif verb in COOKED_BY_VERB:
            cook[name] = COOKED_BY_VERB[verb]
    ingredients = tuple(Ingredient(n, cut.get(n), cook.get(n)) for n in names)
    return Recipe(ingredients, directions)


def _lines(block: str) -> tuple[str, ...]:
    # The generator's dedent leaves every line but the first indented by two spaces.
    return tuple(line.strip() for line in block.splitlines() if line.strip())
