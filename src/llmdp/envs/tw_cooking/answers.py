"""The game's fixed answers to commands, each matched at the start of a message.

One row per sentence of TextWorld's Inform 7 code and Inform's library messages, in the order
they must be tried (a longer sentence before its prefix: "You open the fridge, revealing ..."
before "You open the fridge."). Named groups say what the answer names: ``t`` the thing acted on,
``s`` the holder it went to or came from, ``list`` several things, ``v`` the cut or cooking.
"""

from __future__ import annotations

import re

from llmdp.envs.tw_cooking.kinds import Kind

_T = r"(?P<t>[^.!?\n]+?)"  # a name, within one sentence
_ANSWERS: tuple[tuple[Kind, str], ...] = (
    (Kind.READ_COOKBOOK, r"You open the copy of [\"']Cooking: A Modern Approach"),
    (Kind.GAME_OVER_PROMPT, r"Please give one of the answers above\."),
    (Kind.NO_UNDO, r"Your interpreter does not provide \"undo\""),
    (Kind.UNKNOWN_VERB, r"That's not a verb I recognise\."),
    (Kind.UNKNOWN_OBJECT, r"You can't see any such thing\."),
    (Kind.GO_NO_EXIT, r"You can't go that way\."),
    (Kind.GO_DOOR_CLOSED, rf"You have to open the {_T} first\."),
    (Kind.ALREADY_OPEN, r"That's already open\."),
    (Kind.ALREADY_CLOSED, r"That's already closed\."),
    (Kind.CONTAINER_CLOSED, rf"The {_T} is closed\.\s*\Z"),
    (Kind.OPEN_CONTAINER_REVEALING, rf"You open the {_T}, revealing (?P<list>[^\n]+)\."),
    (Kind.OPEN_CONTAINER, rf"You open the {_T}\."),
    (Kind.OPEN_DOOR, rf"You open {_T}\."),
    (Kind.CLOSE_CONTAINER, rf"You close the {_T}\."),
    (Kind.CLOSE_DOOR, rf"You close {_T}\."),
    (Kind.TAKE_FLOOR, rf"You pick up the {_T} from the ground\."),
    (Kind.TAKE_FROM, rf"You take the {_T} from the (?P<s>[^.!?\n]+?)\."),
    (Kind.TAKE_FULL, r"You're carrying too many things already\."),
    (Kind.FIXED_IN_PLACE, r"(?:That's|The [^.!?\n]+ is) fixed in place\."),
    (Kind.TAKE_ALREADY_HELD, r"You already have that\."),
    (Kind.TAKE_ALL, r"You have to be more specific!"),
    # "drop all" answers once per held thing: "red apple: You drop ..." or "(the red apple)\n..."
    (Kind.DROP_ALL, r"(?:\([^)\n]+\)\n|[\w -]+: )You drop the [^\n]+ on the ground\."),
    (Kind.DROP, rf"You drop the {_T} on the ground\."),
    (Kind.DROP_NOT_HELD, r"You haven't got that\."),
    (Kind.INSERT_INTO, rf"You put the {_T} into the (?P<s>[^.!?\n]+?)\."),
    (Kind.PUT_ON, rf"You put the {_T} on the (?P<s>[^.!?\n]+?)\."),
    (Kind.INVENTORY_EMPTY, r"You are carrying:? nothing\."),
    (Kind.INVENTORY, r"You are carrying: (?P<list>[^\n]+?)\.\s*\Z"),
    (Kind.CUT_OK, rf"You (?P<v>slice|dice|chop) the {_T}\."),
    (Kind.CUT_ALREADY, rf"The {_T} is already (?P<v>sliced|diced|chopped)\."),
    (Kind.CUT_ALREADY, rf"The {_T} has already been cut\."),
    (Kind.CUT_NOT_CUTTABLE, r"Can only cut cuttable food\."),
    (Kind.CUT_NEEDS_KNIFE, r"Cutting something requires a knife\."),
    (Kind.CUT_GENERIC_VERB, rf"I only understood you as far as wanting to cut(?: the {_T}\.)?"),
    (Kind.CUT_GENERIC_VERB, rf"You need to specify how you want to cut(?: the {_T}\.)?"),
    (Kind.MISSING_SECOND_NOUN, rf"What do you want to (?:slice|dice|chop|cook) the {_T} with\?"),
    (Kind.PARSER_QUESTION, r"What do you want to [^\n]+\?"),
    (Kind.DISAMBIGUATION, r"Which do you mean, (?P<list>[^\n]+)\?"),
    (Kind.NEED_TAKE_FIRST, rf"You need to take the {_T} first\."),
    (Kind.COOK_BURNED, rf"You burned the {_T}!"),
    (Kind.COOK_OK, rf"You (?P<v>roasted|fried|grilled) the {_T}\."),
    (Kind.COOK_NOT_HEAT_SOURCE, r"Cooking requires a source of heat\."),
    (Kind.COOK_NOT_FOOD, r"Can only cook food\."),
    (Kind.PREPARE_OK, r"Adding the meal to your inventory\."),
    (Kind.PREPARE_MISSING, r"You still miss something\."),
    (Kind.PREPARE_UNCOOKED, r"Something still needs to be cooked\."),
    (Kind.PREPARE_UNCUT, r"Something still needs to be cut\."),
    (Kind.PREPARE_WRONG_ROOM, r"Can only prepare meal in the -= (?P<t>[^=\n]+?) =-\."),
    (Kind.EAT_OK, rf"You eat the {_T}\. Not bad\."),
    (Kind.EAT_NEEDS_COOKING, rf"You should cook the {_T} first\."),
    (Kind.EAT_INEDIBLE, r"That's plainly inedible\."),
    (Kind.DRINK_NOT_DRINKABLE, rf"You cannot drink the {_T}\."),
    (Kind.EXAMINE_MEAL, r"You see nothing special about the meal\."),
    (Kind.SCORE_CMD, r"You have so far scored -?\d+ out of a possible \d+, in \d+ turns?\."),
    (Kind.HELP, r"Available commands:"),
    (Kind.WAIT, r"Time passes\."),
    (Kind.EXAMINE_SELF, r"As good-looking as ever\."),
    (Kind.GOAL, r"You are hungry! Let's cook a delicious meal\."),
)
_COMPILED = tuple((kind, re.compile(pattern)) for kind, pattern in _ANSWERS)


def match_answer(message: str) -> tuple[Kind, dict[str, str]] | None:
    """The kind of a fixed answer at the start of ``message`` (stripped) and its named groups
    that matched; None when no answer of the game starts the message."""
    for kind, pattern in _COMPILED:
        if match := pattern.match(message):
            return kind, {k: v for k, v in match.groupdict().items() if v is not None}
    return None
