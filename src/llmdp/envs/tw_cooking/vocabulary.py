"""The closed vocabulary of tw-cooking games, and the game names <-> PDDL constants mapping.

Every name a CookingWorld game can print comes from TextWorld's generator source
(``textworld/challenges/tw_cooking/cooking.py`` of TextWorld 1.7: ``FOODS_COMPACT`` l.238-349,
``ENTITIES`` l.361-523, ``NEIGHBORS`` l.525-538, ``ROOMS`` l.540-545, ``DOORS`` l.547-576,
``TYPES_OF_*`` l.55-59; printed state words: ``textworld_data/logic_drop/food.twl``
l.152-153 and l.221-227). This is public, game-independent knowledge, not a game's hidden facts;
``tests/envs/tw_cooking/test_vocabulary.py`` checks it against the installed source.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass

FOODS: tuple[str, ...] = (
    "egg", "milk", "water", "vegetable oil", "peanut oil", "olive oil", "chicken wing",
    "chicken leg", "chicken breast", "pork chop", "red tuna", "white tuna", "carrot",
    "red onion", "white onion", "yellow onion", "lettuce", "red potato", "yellow potato",
    "purple potato", "red apple", "yellow apple", "green apple", "banana", "tomato",
    "red hot pepper", "green hot pepper", "red bell pepper", "yellow bell pepper",
    "green bell pepper", "orange bell pepper", "black pepper", "flour", "salt", "sugar",
    "block of cheese", "cilantro", "parsley",
)
# Property needs_cooking: printed "raw X" until cooked, and "eat X" is refused until then.
NEEDS_COOKING: frozenset[str] = frozenset({
    "egg", "chicken wing", "chicken leg", "chicken breast", "pork chop", "red tuna",
    "white tuna", "red potato", "yellow potato", "purple potato",
})
# Cookable and cuttable: with --cook --cut (every preset studied) the only foods in a game.
COOK_CUT_FOODS: frozenset[str] = frozenset({
    "pork chop", "red tuna", "white tuna", "carrot", "red onion", "white onion",
    "yellow onion", "lettuce", "red potato", "yellow potato", "purple potato", "red apple",
    "yellow apple", "green apple", "banana", "tomato", "red hot pepper", "green hot pepper",
    "red bell pepper", "yellow bell pepper", "green bell pepper", "orange bell pepper",
    "block of cheese",
})
# Portable things that are not food; the meal exists once "prepare meal" succeeded.
OBJECTS: tuple[str, ...] = ("knife", "cookbook", "meal")
COOKBOOK = "cookbook"
KNIFE = "knife"
MEAL = "meal"


@dataclass(frozen=True)
class Furniture:
    """A fixed holder: ``kind`` is "container" (opens, closed at start with --open) or
    "supporter" (always shows what lies on it); ``room`` is the only room it is placed in."""

    kind: str
    room: str


CONTAINER = "container"
SUPPORTER = "supporter"
# Only the first name of each entity is ever used (``place_entity`` uses the key).
FURNITURE: Mapping[str, Furniture] = {
    "fridge": Furniture(CONTAINER, "kitchen"),
    "oven": Furniture(CONTAINER, "kitchen"),
    "counter": Furniture(SUPPORTER, "kitchen"),
    "table": Furniture(SUPPORTER, "kitchen"),
    "stove": Furniture(SUPPORTER, "kitchen"),
    "shelf": Furniture(SUPPORTER, "pantry"),
    "BBQ": Furniture(CONTAINER, "backyard"),  # TextWorld type "toaster", an Inform container
    "patio table": Furniture(SUPPORTER, "backyard"),
    "patio chair": Furniture(SUPPORTER, "backyard"),
    "showcase": Furniture(SUPPORTER, "supermarket"),
    "sofa": Furniture(SUPPORTER, "livingroom"),
    "bed": Furniture(SUPPORTER, "bedroom"),
    "toilet": Furniture(SUPPORTER, "bathroom"),
    "workbench": Furniture(SUPPORTER, "shed"),
    "toolbox": Furniture(CONTAINER, "shed"),
}

# The cooking style each heat source gives (logic_drop/oven.twl, stove.twl, toaster.twl).
HEAT_SOURCES: Mapping[str, str] = {"oven": "roasted", "stove": "fried", "BBQ": "grilled"}
HEAT_SOURCE_FOR: Mapping[str, str] = {style: h for h, style in HEAT_SOURCES.items()}
CUT_STATES: tuple[str, ...] = ("sliced", "diced", "chopped")
COOK_STATES: tuple[str, ...] = ("roasted", "fried", "grilled")
RAW = "raw"  # printed for needs-cooking foods not cooked yet (not for every uncooked food)
BURNED = "burned"  # a food cooked twice; it replaces the cooking word when printed
STATE_WORDS: tuple[str, ...] = CUT_STATES + COOK_STATES + (RAW, BURNED)
# The recipe's direction verbs and command verbs (TYPES_OF_*_VERBS): state -> verb.
CUT_VERBS: Mapping[str, str] = {"sliced": "slice", "diced": "dice", "chopped": "chop"}
COOK_VERBS: Mapping[str, str] = {"roasted": "roast", "fried": "fry", "grilled": "grill"}
CUT_BY_VERB: Mapping[str, str] = {verb: state for state, verb in CUT_VERBS.items()}
COOKED_BY_VERB: Mapping[str, str] = {verb: state for state, verb in COOK_VERBS.items()}

ROOMS: tuple[str, ...] = (
    "kitchen", "pantry", "livingroom", "corridor", "bedroom", "bathroom", "shed", "garden",
    "backyard", "driveway", "street", "supermarket",
)
KITCHEN = "kitchen"
# Rooms a room may border (the map is a random walk over these pairs).
NEIGHBORS: Mapping[str, tuple[str, ...]] = {
    "kitchen": ("livingroom", "backyard", "corridor", "pantry"),
    "pantry": ("kitchen",),
    "livingroom": ("kitchen", "bedroom", "driveway", "corridor"),
    "bathroom": ("corridor",),
    "bedroom": ("livingroom", "corridor"),
    "backyard": ("kitchen", "garden", "shed", "corridor"),
    "garden": ("backyard",),
    "shed": ("backyard",),
    "driveway": ("livingroom", "street", "corridor"),
    "street": ("driveway", "supermarket"),
    "corridor": ("livingroom", "kitchen", "bedroom", "bathroom", "driveway", "backyard"),
    "supermarket": ("street",),
}
# The only connections with a door, and the names it may get (one name per door per game).
DOORS: Mapping[frozenset[str], tuple[str, ...]] = {
    frozenset({"pantry", "kitchen"}): ("frosted-glass door", "plain door"),
    frozenset({"kitchen", "backyard"}): ("sliding patio door", "patio door", "screen door"),
    frozenset({"corridor", "backyard"}): ("sliding patio door", "patio door", "screen door"),
    frozenset({"backyard", "shed"}): ("barn door", "wooden door"),
    frozenset({"livingroom", "driveway"}): ("front door", "fiberglass door"),
    frozenset({"corridor", "driveway"}): ("front door", "fiberglass door"),
    frozenset({"supermarket", "street"}): ("sliding door", "commercial glass door"),
}
DOOR_NAMES: tuple[str, ...] = tuple(dict.fromkeys(n for names in DOORS.values() for n in names))
DIRECTIONS: tuple[str, ...] = ("north", "south", "east", "west")
OPPOSITE: Mapping[str, str] = {"north": "south", "south": "north", "east": "west", "west": "east"}

ITEM_NAMES: tuple[str, ...] = FOODS + OBJECTS
NAMES: tuple[str, ...] = ITEM_NAMES + tuple(FURNITURE) + ROOMS + DOOR_NAMES + DIRECTIONS

_NOT_PDDL = re.compile(r"[^a-z0-9]+")
_PLACEHOLDER = re.compile(r"(?P<name>.+)_h\d+")
FRONTIER = "frontier"


def to_pddl(name: str) -> str:
    """A game name as a PDDL constant: ``"red hot pepper"`` -> ``red_hot_pepper``,
    ``"BBQ"`` -> ``bbq``, ``"frosted-glass door"`` -> ``frosted_glass_door``."""
    return _NOT_PDDL.sub("_", name.lower()).strip("_")


# Spellings that lower-casing and "_" cannot restore (case, hyphens), keyed by constant.
_GAME_NAME: Mapping[str, str] = {to_pddl(name): name for name in NAMES}


def to_game(constant: str) -> str:
    """The game's spelling of a PDDL constant (the inverse of ``to_pddl`` on the vocabulary):
    ``bbq`` -> ``"BBQ"``; constants outside it only get their spaces back."""
    return _GAME_NAME.get(constant, constant.replace("_", " "))


def class_of(constant: str) -> str:
    """The class of a PDDL constant, for typing and priors: a name is its own class, a
    placeholder ``red_potato_h2`` is a ``red_potato``, ``frontier_kitchen_north`` a frontier."""
    if constant == FRONTIER or constant.startswith(FRONTIER + "_"):
        return FRONTIER
    if match := _PLACEHOLDER.fullmatch(constant):
        return match.group("name")
    return constant
