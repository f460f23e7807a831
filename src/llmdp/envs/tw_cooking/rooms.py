"""A room description -> its exits and doors, furniture, what lies on and in it, the floor.

A description is a header ``-= Kitchen =-``, a decorative sentence, a paragraph of furniture,
a paragraph of exits and, when something lies there, "There is ... on the floor." The
furniture sentences are drawn at random from TextWorld's grammar
(``challenges/tw_cooking/textworld_data/text_grammars/house_room.twg``) with chatter around
them, so only the templated parts are read, and names come from the closed vocabulary:

* doors: "There is a closed|an open <door> leading <dir>." (``room_desc_(d)``, l.280);
* doorless exits: exactly four phrasings (``room_desc_(dir)``, l.281);
* a container's contents: "The <c> contains <list>" or one of five empty reactions, printed
  only while it is open (``room_desc_(c)_content``, l.109-112), so a container with neither
  is closed; its state word ("a closed fridge", "an opened fridge") appears in some phrasings;
* a supporter's contents: "On the <s> you [can] see|make out <list>" or "You see <list> on
  the <s>" (l.238-241); no list means it is empty (l.246 has the empty reactions);
* the floor: "There is <list> on the floor." (``generator/inform7/world2inform7.py`` l.588).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from llmdp.envs.tw_cooking.items import ITEM, ITEM_LIST, Item, alternation, parse_item, parse_items
from llmdp.envs.tw_cooking.vocabulary import CONTAINER, FURNITURE, SUPPORTER


@dataclass(frozen=True)
class Exit:
    """A way out: ``door`` names the door on it (None for a doorless exit), ``door_open``
    its state (None without a door)."""

    direction: str
    door: str | None = None
    door_open: bool | None = None

    @property
    def passable(self) -> bool:
        return self.door is None or bool(self.door_open)


@dataclass(frozen=True)
class Holder:
    """A piece of furniture as seen. ``is_open``: True/False for containers, None for
    supporters. ``contents``: None while not visible (a closed container)."""

    name: str
    kind: str
    is_open: bool | None = None
    contents: tuple[Item, ...] | None = None


@dataclass(frozen=True)
class RoomView:
    """What a room description shows, in the order the text names it. ``name`` is the
    vocabulary's lower-case room name; ``unplaced`` holds things the text names but does not
    put anywhere (always empty on the game's own texts: the tests check it)."""

    name: str
    exits: tuple[Exit, ...] = ()
    holders: tuple[Holder, ...] = ()
    floor: tuple[Item, ...] = ()
    unplaced: tuple[Item, ...] = ()

    def exit(self, direction: str) -> Exit | None:
        return next((e for e in self.exits if e.direction == direction), None)

    def holder(self, name: str) -> Holder | None:
        return next((h for h in self.holders if h.name == name), None)

    def items(self) -> tuple[tuple[str, Item], ...]:
        """Every visible thing with where it is: ``"floor"`` or the holder's name."""
        placed = [("floor", item) for item in self.floor]
        for holder in self.holders:
            placed += [(holder.name, item) for item in holder.contents or ()]
        return tuple(placed)


HEADER = re.compile(r"^[ \t]*-= (?P<name>[A-Za-z][A-Za-z ]*?) =-[ \t]*$", re.M)
_DIR = r"(?P<dir>north|south|east|west)"
_DOOR_EXIT = re.compile(
    rf"There is (?P<state>a closed|an open) (?P<door>[\w-]+(?: [\w-]+)*?) leading {_DIR}\."
)
_FREE_EXITS = (
    re.compile(rf"There is an exit to the {_DIR}\."),
    re.compile(rf"You should try going {_DIR}\."),
    re.compile(rf"Why not try going {_DIR}, that entranceway is not blocked by one\."),
)
_FLOOR = re.compile(r"There is (?P<list>[^\n.!?]+?) on the floor\.")
_HOLDER = alternation(list(FURNITURE))
_HOLDER_NAME = re.compile(rf"\b(?:{_HOLDER})\b")
_CONTENTS = (
    re.compile(rf"The (?P<h>{_HOLDER}) contains (?P<list>{ITEM_LIST})"),
    re.compile(rf"On the (?P<h>{_HOLDER}),? you (?:can )?(?:see|make out) (?P<list>{ITEM_LIST})"),
    re.compile(rf"You see (?P<list>{ITEM_LIST}) on the (?P<h>{_HOLDER})\b"),
)
_EMPTY_NAMED = re.compile(
    rf"The (?P<h>{_HOLDER}) is empty(?:, what a horrible day!|! What a waste of a day!"
    rf"|! This is the worst thing that could possibly happen, ever!)"
    rf"|What a letdown! The (?P<h2>{_HOLDER}) is empty!"
)
_EMPTY_UNNAMED = re.compile(r"Empty! What kind of nightmare TextWorld is this\?")
# "a closed fridge", "an opened fridge", "a closed ordinary looking fridge" just before a name.
_STATE_BEFORE = re.compile(r"\ban? (?P<state>closed|locked|opened|open) (?:[\w-]+,? ){0,2}\Z")
_ITEM_MENTION = re.compile(ITEM)


def parse_room(text: str) -> RoomView | None:
    """The room a description shows; None when the text has no ``-= Room =-`` header line."""
    header = HEADER.search(text)
    if header is None:
        return None
    body = text[header.end() :]
    exits, exit_spans = _exits(body)
    floor_match = _FLOOR.search(body)
    floor = parse_items(floor_match.group("list")) if floor_match else ()
    spans = exit_spans + ([floor_match.span()] if floor_match else [])
    # Blank out exits and the floor (same length, so positions hold) before reading furniture.
    furniture_text = _blank(body, spans)
    holders, unplaced = _furniture(furniture_text)
    return RoomView(header.group("name").lower(), exits, holders, floor, unplaced)


def _exits(body: str) -> tuple[tuple[Exit, ...], list[tuple[int, int]]]:
    """Exits in the order the text names them (doors first, as the game prints them)."""
    found: list[tuple[int, Exit]] = []
    spans = []
    for m in _DOOR_EXIT.finditer(body):
        door_open = m.group("state") == "an open"
        found.append((m.start(), Exit(m.group("dir"), m.group("door"), door_open)))
        spans.append(m.span())
    for pattern in _FREE_EXITS:
        for m in pattern.finditer(body):
            found.append((m.start(), Exit(m.group("dir"))))
            spans.append(m.span())
    exits: dict[str, Exit] = {}
    for _, exit_ in sorted(found, key=lambda pair: pair[0]):
        exits.setdefault(exit_.direction, exit_)
    return tuple(exits.values()), spans


def _blank(text: str, spans: list[tuple[int, int]]) -> str:
    chars = list(text)
    for start, end in spans:
        chars[start:end] = " " * (end - start)
    return "".join(chars)


def _furniture(text: str) -> tuple[tuple[Holder, ...], tuple[Item, ...]]:
    """The holders named in the furniture text, and things it names outside any list."""
    mentions = [(m.start(), m.group(0)) for m in _HOLDER_NAME.finditer(text)]
    contents: dict[str, tuple[Item, ...]] = {}
    list_spans = []
    for pattern in _CONTENTS:
        for m in pattern.finditer(text):
            contents[m.group("h")] = contents.get(m.group("h"), ()) + parse_items(m.group("list"))
            list_spans.append(m.span("list"))
    empty = _empty_containers(text, mentions)
    said_open = _state_words(text, mentions)
    holders = tuple(
        _holder(name, contents.get(name), name in empty, said_open.get(name))
        for name in dict.fromkeys(name for _, name in mentions)
    )
    unplaced = tuple(
        item
        for m in _ITEM_MENTION.finditer(text)
        if not any(start <= m.start() < end for start, end in list_spans)
        and (item := parse_item(m.group(0))) is not None
    )
    return holders, unplaced


def _holder(
    name: str, contents: tuple[Item, ...] | None, empty: bool, said_open: bool | None
) -> Holder:
    kind = FURNITURE[name].kind
    if kind == SUPPORTER:
        return Holder(name, kind, None, contents or ())
    if contents is not None:
        return Holder(name, kind, True, contents)
    if empty:
        return Holder(name, kind, True, ())
    # An open container always prints its contents or an empty reaction; only a phrasing
    # with its state word can say "open" without either, and then nothing is known inside.
    return Holder(name, kind, bool(said_open), None)


def _empty_containers(text: str, mentions: list[tuple[int, str]]) -> set[str]:
    empty = {m.group("h") or m.group("h2") for m in _EMPTY_NAMED.finditer(text)}
    for m in _EMPTY_UNNAMED.finditer(text):
        # This reaction names nothing: it follows the container it is about.
        before = [n for at, n in mentions if at < m.start() and FURNITURE[n].kind == CONTAINER]
        if before:
            empty.add(before[-1])
    return {name for name in empty if FURNITURE[name].kind == CONTAINER}


def _state_words(text: str, mentions: list[tuple[int, str]]) -> dict[str, bool]:
    said: dict[str, bool] = {}
    for at, name in mentions:
        if FURNITURE[name].kind != CONTAINER or name in said:
            continue
        if m := _STATE_BEFORE.search(text, max(0, at - 60), at):
            said[name] = m.group("state").startswith("open")
    return said
