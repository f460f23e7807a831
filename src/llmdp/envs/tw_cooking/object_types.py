"""The PDDL type of each CookingWorld name: what the planner and the goal validator see."""

from __future__ import annotations

from llmdp.envs.tw_cooking.vocabulary import (
    COOKBOOK,
    DIRECTIONS,
    DOOR_NAMES,
    FOODS,
    FURNITURE,
    KNIFE,
    ROOMS,
    class_of,
    to_pddl,
)

_TYPES = {
    **{to_pddl(f): "food" for f in FOODS},
    KNIFE: "tool",
    COOKBOOK: "book",
    **{to_pddl(h): f.kind for h, f in FURNITURE.items()},
    **{r: "room" for r in ROOMS},
    **{to_pddl(d): "door" for d in DOOR_NAMES},
    **{d: "dir" for d in DIRECTIONS},
    **{s: "cutting" for s in ("sliced", "diced", "chopped", "uncut")},
    **{s: "cooking" for s in ("roasted", "fried", "grilled", "raw")},
}


def constant_type(name: str) -> str | None:
    """The type of a constant a goal names (a food, the knife, a room...); None if unknown."""
    return _TYPES.get(name)


def item_type(name: str) -> str:
    """The type of a portable thing or its placeholder: food, tool, book, or item (the meal)."""
    return _TYPES.get(class_of(name), "item")
