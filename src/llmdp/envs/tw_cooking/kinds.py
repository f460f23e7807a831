"""What a tw-cooking observation is: one kind per message of the game, and what each means.

Every kind except ``LOST`` and ``UNKNOWN`` was recorded in real games
(``tests/envs/tw_cooking/fixtures/messages.jsonl``); the texts are TextWorld's Inform 7 code
(``generator/inform7/world2inform7.py``, ``challenges/tw_cooking/textworld_data/logic_drop``)
and Inform's own library messages.
"""

from __future__ import annotations

from enum import StrEnum


class Kind(StrEnum):
    """The message an observation carries (an example of each in the comment)."""

    INTRO = "intro"  # the banner, the objective and the start room (reset)
    ROOM = "room"  # "-= Kitchen =-\n..." after moving
    LOOK = "look"  # the same description, answering "look"
    GOAL = "goal"  # "You are hungry! Let's cook a delicious meal. ..."
    READ_COOKBOOK = "read_cookbook"  # 'You open the copy of "Cooking: A Modern Approach ...'
    INVENTORY = "inventory"  # "You are carrying: a knife and a raw red potato."
    INVENTORY_EMPTY = "inventory_empty"  # "You are carrying nothing."
    GO_NO_EXIT = "go_no_exit"  # "You can't go that way."
    GO_DOOR_CLOSED = "go_door_closed"  # "You have to open the barn door first."
    OPEN_DOOR = "open_door"  # "You open barn door." (no article)
    CLOSE_DOOR = "close_door"  # "You close barn door."
    OPEN_CONTAINER = "open_container"  # "You open the oven." (it is empty)
    OPEN_CONTAINER_REVEALING = "open_container_revealing"  # "You open the fridge, revealing ..."
    CLOSE_CONTAINER = "close_container"  # "You close the fridge."
    ALREADY_OPEN = "already_open"  # "That's already open."
    ALREADY_CLOSED = "already_closed"  # "That's already closed."
    CONTAINER_CLOSED = "container_closed"  # "The oven is closed." (insert into it)
    TAKE_FLOOR = "take_floor"  # "You pick up the knife from the ground."
    TAKE_FROM = "take_from"  # "You take the knife from the counter."
    TAKE_FULL = "take_full"  # "You're carrying too many things already."
    TAKE_ALREADY_HELD = "take_already_held"  # "You already have that."
    TAKE_ALL = "take_all"  # "You have to be more specific!"
    FIXED_IN_PLACE = "fixed_in_place"  # "That's fixed in place."
    DROP = "drop"  # "You drop the red apple on the ground."
    DROP_ALL = "drop_all"  # "red apple: You drop the red apple on the ground.\n..."
    DROP_NOT_HELD = "drop_not_held"  # "You haven't got that."
    PUT_ON = "put_on"  # "You put the red apple on the counter."
    INSERT_INTO = "insert_into"  # "You put the red apple into the fridge."
    CUT_OK = "cut_ok"  # "You slice the red bell pepper."
    CUT_ALREADY = "cut_already"  # "The red bell pepper is already sliced."
    CUT_NOT_CUTTABLE = "cut_not_cuttable"  # "Can only cut cuttable food."
    CUT_NEEDS_KNIFE = "cut_needs_knife"  # "Cutting something requires a knife."
    CUT_GENERIC_VERB = "cut_generic_verb"  # "I only understood you as far as wanting to cut ..."
    MISSING_SECOND_NOUN = "missing_second_noun"  # "What do you want to slice the X with?"
    PARSER_QUESTION = "parser_question"  # "What do you want to drop those things in?"
    DISAMBIGUATION = "disambiguation"  # "Which do you mean, the red potato or the ...?"
    NEED_TAKE_FIRST = "need_take_first"  # "You need to take the knife first."
    COOK_OK = "cook_ok"  # "You roasted the red potato."
    COOK_BURNED = "cook_burned"  # "You burned the red apple!" (not a recipe ingredient)
    COOK_NOT_HEAT_SOURCE = "cook_not_heat_source"  # "Cooking requires a source of heat."
    COOK_NOT_FOOD = "cook_not_food"  # "Can only cook food."
    PREPARE_OK = "prepare_ok"  # "Adding the meal to your inventory."
    PREPARE_MISSING = "prepare_missing"  # "You still miss something."
    PREPARE_UNCOOKED = "prepare_uncooked"  # "Something still needs to be cooked."
    PREPARE_UNCUT = "prepare_uncut"  # "Something still needs to be cut."
    PREPARE_WRONG_ROOM = "prepare_wrong_room"  # "Can only prepare meal in the -= Kitchen =-."
    EAT_OK = "eat_ok"  # "You eat the red apple. Not bad." (not a recipe ingredient)
    EAT_NEEDS_COOKING = "eat_needs_cooking"  # "You should cook the red potato first."
    EAT_INEDIBLE = "eat_inedible"  # "That's plainly inedible."
    DRINK_NOT_DRINKABLE = "drink_not_drinkable"  # "You cannot drink the knife."
    EXAMINE_CONTAINER = "examine_container"  # "The fridge looks grand. It is closed."
    EXAMINE_SUPPORTER = "examine_supporter"  # "The counter is solidly built.\n\nOn the ..."
    EXAMINE_DOOR = "examine_door"  # "It is what it is, a sliding patio door. It is open."
    EXAMINE_FOOD = "examine_food"  # "That's a raw red potato!"
    EXAMINE_OBJECT = "examine_object"  # "The knife is unremarkable."
    EXAMINE_MEAL = "examine_meal"  # "You see nothing special about the meal."
    EXAMINE_SELF = "examine_self"  # "As good-looking as ever."
    SCORE_CMD = "score_cmd"  # "You have so far scored 2 out of a possible 10, in 20 turns."
    HELP = "help"  # "Available commands:\n  look: ..."
    WAIT = "wait"  # "Time passes."
    UNKNOWN_VERB = "unknown_verb"  # "That's not a verb I recognise."
    UNKNOWN_OBJECT = "unknown_object"  # "You can't see any such thing."
    NO_UNDO = "no_undo"  # 'Your interpreter does not provide "undo". Sorry!'
    GAME_OVER_PROMPT = "game_over_prompt"  # "Please give one of the answers above." (game over)
    WON = "won"  # "*** The End ***" after "eat meal"
    LOSE_BURNED = "lose_burned"  # a recipe ingredient cooked a second time
    LOSE_WRONG_COOKING = "lose_wrong_cooking"  # ... cooked with another heat source
    LOSE_WRONG_CUT = "lose_wrong_cut"  # ... cut another way than the recipe's
    LOSE_EAT_INGREDIENT = "lose_eat_ingredient"  # ... eaten before the meal was prepared
    LOSE_MEAL_BURNED = "lose_meal_burned"  # the meal cooked a second time
    LOST = "lost"  # "*** You lost! ***" after any other message
    UNKNOWN = "unknown"  # text no rule knows


# The game refused or did not understand the command: nothing changed but the move counter.
NO_EFFECT: frozenset[Kind] = frozenset({
    Kind.GO_NO_EXIT, Kind.GO_DOOR_CLOSED, Kind.ALREADY_OPEN, Kind.ALREADY_CLOSED,
    Kind.CONTAINER_CLOSED, Kind.TAKE_FULL, Kind.TAKE_ALREADY_HELD, Kind.TAKE_ALL,
    Kind.FIXED_IN_PLACE, Kind.DROP_NOT_HELD, Kind.CUT_ALREADY, Kind.CUT_NOT_CUTTABLE,
    Kind.CUT_NEEDS_KNIFE, Kind.CUT_GENERIC_VERB, Kind.MISSING_SECOND_NOUN,
    Kind.PARSER_QUESTION, Kind.DISAMBIGUATION, Kind.NEED_TAKE_FIRST, Kind.COOK_NOT_HEAT_SOURCE,
    Kind.COOK_NOT_FOOD, Kind.PREPARE_MISSING, Kind.PREPARE_UNCOOKED, Kind.PREPARE_UNCUT,
    Kind.PREPARE_WRONG_ROOM, Kind.EAT_NEEDS_COOKING, Kind.EAT_INEDIBLE,
    Kind.DRINK_NOT_DRINKABLE, Kind.UNKNOWN_VERB, Kind.UNKNOWN_OBJECT, Kind.NO_UNDO,
    Kind.GAME_OVER_PROMPT,
})
# Answers that only report (the world is unchanged) but tell something worth reading.
REPORTS: frozenset[Kind] = frozenset({
    Kind.LOOK, Kind.GOAL, Kind.READ_COOKBOOK, Kind.INVENTORY, Kind.INVENTORY_EMPTY,
    Kind.EXAMINE_CONTAINER, Kind.EXAMINE_SUPPORTER, Kind.EXAMINE_DOOR, Kind.EXAMINE_FOOD,
    Kind.EXAMINE_OBJECT, Kind.EXAMINE_MEAL, Kind.EXAMINE_SELF, Kind.SCORE_CMD, Kind.HELP,
    Kind.WAIT,
})
# Why each losing kind lost, as the agent reports it ("lost: <reason>").
_LOST_REASONS: dict[Kind, str] = {
    Kind.LOSE_BURNED: "burned the {thing}: a recipe ingredient cooked a second time",
    Kind.LOSE_WRONG_COOKING: "{done} the {thing}: a recipe ingredient cooked the wrong way",
    Kind.LOSE_WRONG_CUT: "{done} the {thing}: a recipe ingredient cut the wrong way",
    Kind.LOSE_EAT_INGREDIENT: "ate the {thing}: a recipe ingredient eaten before the meal",
    Kind.LOSE_MEAL_BURNED: "burned the meal: cooked a second time",
    Kind.LOST: "the game was lost",
}
LOSING: frozenset[Kind] = frozenset(_LOST_REASONS)


def is_lost_kind(kind: Kind) -> bool:
    """Whether a message of this kind ends the game as lost."""
    return kind in LOSING


def lost_reason(kind: Kind, target: str | None = None, result: str | None = None) -> str | None:
    """Why the game was lost, in words: the thing (``target``) and what was done to it
    (``result``, "fried") fill in the rule; None for a kind that does not lose."""
    template = _LOST_REASONS.get(kind)
    if template is None:
        return None
    return template.format(thing=target or "ingredient", done=result or "processed")
