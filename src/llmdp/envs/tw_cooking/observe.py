"""tw-cooking observation text -> what the game said: pure functions, tested on real games.

Every feedback ends with a status line (``>  -= Kitchen =-2/20``: room, score, moves), which
is split off first. The message is then a room description (the reset's intro, after a move,
or answering "look"), one of the game's fixed answers (``answers.py``), or a free-form
"examine" answer, told apart by the command. Things are read with the closed vocabulary
(``items.py``); room names are given in the vocabulary's lower case (``"livingroom"``).

``parse_observation`` never raises on a string: text it does not know comes back as
``Kind.UNKNOWN``. It reads only what the game prints to the player (never TextWorld's facts).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from llmdp.envs.tw_cooking.answers import match_answer
from llmdp.envs.tw_cooking.items import Item, mentioned_items, parse_item, parse_items
from llmdp.envs.tw_cooking.kinds import (
    LOSING,
    NO_EFFECT,
    REPORTS,
    Kind,
    is_lost_kind,
    lost_reason,
)
from llmdp.envs.tw_cooking.recipe import Recipe, parse_recipe
from llmdp.envs.tw_cooking.rooms import HEADER, RoomView, parse_room
from llmdp.envs.tw_cooking.vocabulary import (
    CONTAINER,
    CUT_BY_VERB,
    DOOR_NAMES,
    FOODS,
    FURNITURE,
    MEAL,
)
from llmdp.numbers import is_whole_number

__all__ = [
    "LOSING", "NO_EFFECT", "REPORTS", "Item", "Kind", "Observation", "Recipe", "RoomView",
    "ScoreReport", "Status", "is_lost_kind", "parse_observation", "score_delta", "split_status",
]

WON_MARK = "*** The End ***"
LOST_MARK = "*** You lost! ***"


@dataclass(frozen=True)
class Status:
    """The status line: where the player is, the score and the moves so far. It is not
    refreshed on the turn that ends the game (``Observation.scored`` has the final score)."""

    room: str
    score: int
    moves: int


@dataclass(frozen=True)
class ScoreReport:
    """ "You scored 9 out of a possible 10, in 39 turns." (game over, or the "score" command)."""

    score: int
    out_of: int
    turns: int


@dataclass(frozen=True)
class Observation:
    """One parsed observation; fields the message does not tell are None (or empty).

    ``target`` is the one thing, door, container or room the answer names ("You take the
    knife from the counter." -> ``"knife"``, ``source`` ``"counter"``); ``items`` the things
    it lists (revealed by opening, dropped by "drop all", offered by a disambiguation
    question, named by an examine answer); ``result`` the state an action gave or found
    ("sliced", "roasted", "burned"); ``opened`` the state an examine answer tells.
    """

    kind: Kind
    text: str  # the message, without the status line
    command: str | None = None
    status: Status | None = None
    score_delta: int = 0
    won: bool = False
    lost: bool = False
    room: RoomView | None = None
    recipe: Recipe | None = None
    inventory: tuple[Item, ...] | None = None
    items: tuple[Item, ...] = ()
    target: str | None = None
    source: str | None = None
    result: str | None = None
    opened: bool | None = None
    objective: str | None = None
    scored: ScoreReport | None = None

    @property
    def no_effect(self) -> bool:
        """Whether the game refused the command (nothing changed but the move counter)."""
        return self.kind in NO_EFFECT

    @property
    def lost_reason(self) -> str | None:
        """Why this message lost the game ("burned the red potato: ..."); None otherwise."""
        return lost_reason(self.kind, self.target, self.result) if is_lost_kind(self.kind) else None


# Digits are bounded: a status line is short, and int() refuses thousands of digits.
_STATUS = re.compile(
    r"\n*>[ \t]*-= (?P<room>[^=\n]+?) =-(?P<score>-?\d{1,9})/(?P<moves>\d{1,9})\s*\Z"
)
_SCORE_CHANGE = re.compile(r"Your score has just gone (?P<way>up|down) by (?P<n>\w+) points?\.")
_NUMBERS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7}
_SCORED = re.compile(
    r"You (?:have so far )?scored (?P<score>-?\d{1,9}) out of a possible (?P<out_of>\d{1,9}), "
    r"in (?P<turns>\d{1,9}) turns?\."
)
_BANNER = re.compile(r"\${4,}")
_DROPPED = re.compile(r"You drop the ([^\n]+?) on the ground\.")
_ALTERNATIVES = re.compile(r",\s+(?:or\s+)?|\s+or\s+")
_HOLDER_CONTENTS = re.compile(r"(?:In|On) the (?P<h>[^.\n]+?) (?:is|are) (?P<list>[^\n]+?)\.")
_SAYS_CLOSED = re.compile(r"\bIt is closed\b|You can't see inside it")
_SAYS_OPEN = re.compile(r"\bIt is open\b|You can see inside it")
_DOOR_WORD = re.compile(r"\bdoor\b")
_FURNITURE_BY_LOWER = {name.lower(): name for name in FURNITURE}


def split_status(text: str) -> tuple[str, Status | None]:
    """The message and its status line (None when the text has none)."""
    if (m := _STATUS.search(text)) is None:
        return text, None
    status = Status(m.group("room").strip().lower(), int(m.group("score")), int(m.group("moves")))
    return text[: m.start()], status


def score_delta(text: str) -> int:
    """The score change a message announces ("Your score has just gone up by one point.")."""
    if (m := _SCORE_CHANGE.search(text)) is None:
        return 0
    word = m.group("n").lower()
    # Inform spells small numbers out; an unknown word still means a change of at least one.
    n = int(word) if is_whole_number(word, max_digits=9) else _NUMBERS.get(word, 1)
    return n if m.group("way") == "up" else -n


def parse_observation(text: str, command: str | None = None) -> Observation:
    """Read one tw-cooking observation (the env's feedback to ``command``; None at reset).

    The command only names kinds the text cannot tell: "look" vs a move, and what an
    "examine" answer is about. Unknown text gives ``Kind.UNKNOWN``, never an exception."""
    if not isinstance(text, str):
        raise TypeError(f"an observation is a str, not {type(text).__name__}")
    message, status = split_status(text)
    body = message.strip()
    won, lost = WON_MARK in body, LOST_MARK in body
    kind, fields = _read(body, command)
    if lost:
        kind = _losing_kind(kind, fields.get("target"))
    elif won:
        kind = Kind.WON
    return Observation(
        kind, body, command, status, score_delta(body), won, lost, scored=_scored(body), **fields
    )


def _read(body: str, command: str | None) -> tuple[Kind, dict]:
    """The kind of a message and the fields it fills."""
    verb, _, rest = (command or "").strip().partition(" ")
    verb = verb.lower()
    if (header := HEADER.search(body)) and _is_intro(body[: header.start()]):
        before = body[: header.start()]
        objective = before[before.rfind("$") + 1 :].strip()
        return Kind.INTRO, {"room": parse_room(body), "objective": objective or None}
    if HEADER.match(body):
        return (Kind.LOOK if verb in ("look", "l") else Kind.ROOM), {"room": parse_room(body)}
    if (answer := match_answer(body)) is not None:
        return answer[0], _answer_fields(answer[0], answer[1], body)
    if verb in ("examine", "x") and rest.strip() and body:
        return _examine(body, rest.strip())
    return Kind.UNKNOWN, {}


def _is_intro(before_header: str) -> bool:
    """Whether the text before a room header is the reset's: the banner, or (as the engine
    hands it over, banner cut) the objective alone."""
    if _BANNER.search(before_header):
        return True
    answer = match_answer(before_header.strip()) if before_header.strip() else None
    return answer is not None and answer[0] is Kind.GOAL


def _answer_fields(kind: Kind, groups: dict[str, str], body: str) -> dict:
    """What a fixed answer names, as Observation fields."""
    fields: dict = {}
    if target := groups.get("t", "").strip():
        if kind is Kind.PREPARE_WRONG_ROOM:
            fields["target"] = target.lower()  # a room: the vocabulary's spelling
        else:
            item = parse_item(target)  # drops an article or state words
            fields["target"] = item.name if item else target
    if source := groups.get("s", "").strip():
        fields["source"] = source
    if verb := groups.get("v"):
        fields["result"] = CUT_BY_VERB.get(verb, verb)
    listed = groups.get("list", "")
    if kind is Kind.INVENTORY:
        fields["inventory"] = parse_items(listed)
    elif kind is Kind.INVENTORY_EMPTY:
        fields["inventory"] = ()
    elif kind is Kind.OPEN_CONTAINER_REVEALING:
        fields["items"] = parse_items(listed)
    elif kind is Kind.DISAMBIGUATION:
        options = (parse_item(part) for part in _ALTERNATIVES.split(listed))
        fields["items"] = tuple(item for item in options if item is not None)
    elif kind is Kind.DROP_ALL:
        dropped = (parse_item(name) for name in _DROPPED.findall(body))
        fields["items"] = tuple(item for item in dropped if item is not None)
    elif kind is Kind.COOK_BURNED:
        fields["result"] = "burned"
    elif kind is Kind.READ_COOKBOOK:
        fields["recipe"] = parse_recipe(body)
    elif kind is Kind.GOAL:
        fields["objective"] = body.split("\n\n")[0].strip()
    return fields


def _examine(body: str, target: str) -> tuple[Kind, dict]:
    """A free-form "examine" answer: its kind comes from what was examined."""
    name = _FURNITURE_BY_LOWER.get(target.lower(), target)
    if _DOOR_WORD.search(target) or target in DOOR_NAMES:
        kind = Kind.EXAMINE_DOOR
    elif name in FURNITURE:
        is_container = FURNITURE[name].kind == CONTAINER
        kind = Kind.EXAMINE_CONTAINER if is_container else Kind.EXAMINE_SUPPORTER
    elif target in FOODS:
        kind = Kind.EXAMINE_FOOD
    else:
        kind = Kind.EXAMINE_OBJECT
    fields: dict = {"target": name, "items": mentioned_items(body)}
    if m := _HOLDER_CONTENTS.search(body):
        fields["source"] = m.group("h")
        fields["items"] = parse_items(m.group("list"))
    if kind in (Kind.EXAMINE_CONTAINER, Kind.EXAMINE_DOOR):
        fields["opened"] = _said_open(body)
    return kind, fields


def _said_open(body: str) -> bool | None:
    # Checked closed first: "You can't see inside it" must not read as "can see inside".
    if _SAYS_CLOSED.search(body):
        return False
    return True if _SAYS_OPEN.search(body) else None


def _losing_kind(kind: Kind, target: str | None) -> Kind:
    """Which rule lost the game, from the answer that came with "*** You lost! ***"."""
    if kind is Kind.COOK_BURNED:
        return Kind.LOSE_MEAL_BURNED if target == MEAL else Kind.LOSE_BURNED
    losing = {
        Kind.COOK_OK: Kind.LOSE_WRONG_COOKING,
        Kind.CUT_OK: Kind.LOSE_WRONG_CUT,
        Kind.EAT_OK: Kind.LOSE_EAT_INGREDIENT,
    }
    return losing.get(kind, Kind.LOST)


def _scored(body: str) -> ScoreReport | None:
    if (m := _SCORED.search(body)) is None:
        return None
    return ScoreReport(int(m.group("score")), int(m.group("out_of")), int(m.group("turns")))
