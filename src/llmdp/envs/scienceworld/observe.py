"""Read what ScienceWorld prints to the player: rooms and doors, nested contents, the
inventory, ``look at`` / ``look in``, thermometer readings, states, the ambiguity prompt, and
the kind of each answer. Pure functions of the text; nothing else is read.

The text is a small grammar (`tests/envs/scienceworld/fixtures/observations.jsonl` holds real
samples). A room is ``This room is called the kitchen. In it, you see:`` (outdoors: ``This
outside location is called the outside. Here you see:``), one tab-indented entry per line, then
``You also see:`` and ``A door to the hallway (that is closed)`` lines. An entry is a head
(article, name, ``(containing LIST)``, state clauses after commas: ``which is turned off``,
``currently reading a temperature of 10 degrees celsius``) and sentences: ``The cupboard door is
open.``, ``On the table is: LIST.``, ``In the sink is: nothing.``, ``On the peach tree you see:
LIST.``, ``The time reads 40 ticks.``. Commas also separate list items, so lists are split only
outside brackets, and a piece that starts with a state clause joins the item before it.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from dataclasses import dataclass, field
from enum import StrEnum

MAX_TEXT = 200_000  # longer text is cut: the game never prints this much
MAX_DEPTH = 12  # nesting deeper than this is read as plain names
ARTICLES = ("a ", "an ", "the ", "A ", "An ", "The ")
STATE_STARTS = ("which ", "currently ", "with:", "that ")
_ROOM = re.compile(r"(?:This room is called the (?P<room>.+?)\. In it, you see:|"
                   r"This outside location is called the (?P<out>.+?)\. Here you see:)[ \t]*")
_DOOR = re.compile(r"A door to the (?P<room>.+?) \(that is (?P<state>open|closed)\)")
_LIST = re.compile(r"(?:On|In) the (?P<holder>.+?) (?:is|you see): ?(?P<items>.*)", re.S)
_INSIDE = re.compile(r"Inside the (?P<holder>.+?) is: ?(?P<items>.*)", re.S)
_DOOR_STATE = re.compile(r"The (?P<holder>.+?) door is (?P<state>open|closed)")
_TICKS = re.compile(r"The time reads (?P<ticks>\d+) ticks?")
_NUMBER = r"-?\d+(?:\.\d+)?"
_READING = re.compile(rf"currently reading a temperature of (?P<t>{_NUMBER}) degrees celsius")
_MEASURES = re.compile(rf"the thermometer measures a temperature of (?P<t>{_NUMBER}) degrees "
                       r"celsius")
#: "apple tree in the adult stage (that looks unwell)": the game's name is "apple tree"
_STAGE = re.compile(r"(?P<name>.+?) in the (?P<stage>[\w -]+?) stage(?: with .+)?"
                    r"(?: \(that looks [\w -]+\))?$")
_CALLED = re.compile(r"substance called (?P<name>.+)$")
_TITLED = re.compile(r"(?P<name>book \(.+?\)) titled .+ by .+$")  # the game's name: book (X)
CONTAINING = "(containing "
_OPTION = re.compile(r"^(?P<n>\d+):\t(?P<text>.+)$", re.M)
AMBIGUOUS = "Ambiguous request:"
INVENTORY = "In your inventory, you see:"


@dataclass(frozen=True)
class Thing:
    """One object as the game printed it, with what the text says of it."""

    name: str  # "counter", "air" (a substance called air), "peach tree", "orange wire"
    text: str  # the entry as printed (stripped)
    substance: bool = False  # "a substance called X"
    states: tuple[str, ...] = ()  # the state clauses: "turned off", "off", "deactivated"
    is_open: bool | None = None  # "The X door is open/closed"; None when not said
    contents: tuple[Thing, ...] | None = None  # None: not shown; (): shown empty ("nothing")
    relation: str | None = None  # "in" or "on": how the contents are held
    temperature: float | None = None  # a thermometer's reading
    stage: str | None = None  # a life stage: "reproducing", "seedling"
    ticks: int | None = None  # a stopwatch's time

    @property
    def on(self) -> bool | None:
        """A device's state as printed (on / turned on / activated), None if not said."""
        for state in self.states:
            if state in ("on", "turned on", "activated"):
                return True
            if state in ("off", "turned off", "deactivated"):
                return False
        return None

    def walk(self, depth: int = 0) -> Iterator[tuple[Thing, int]]:
        """This thing and everything it holds, with its depth (0 for this one)."""
        yield self, depth
        for inner in self.contents or ():
            yield from inner.walk(depth + 1)


@dataclass(frozen=True)
class Room:
    """A ``look around``: the room, what is in it, and its doors (room -> open)."""

    name: str
    outside: bool
    things: tuple[Thing, ...]
    doors: dict[str, bool] = field(default_factory=dict)

    def walk(self) -> Iterator[tuple[Thing, int]]:
        for thing in self.things:
            yield from thing.walk()


class Kind(StrEnum):
    """What an answer says, by its fixed wording."""

    ROOM = "room"  # a look around
    INVENTORY = "inventory"
    TASK = "task"  # "Task description:"
    MOVED_TO = "moved to"  # "You move to the kitchen."
    MOVED = "moved"  # "You move the lead to the metal pot."
    OPENED = "opened"
    CLOSED = "closed"
    ACTIVATED = "activated"
    DEACTIVATED = "deactivated"
    ALREADY = "already"  # "The door is already open."
    FOCUS = "focus"  # "You focus on the crocodile egg."
    POURED = "poured"
    WAITED = "waited"  # "You decide to wait for 10 iterations."
    MEASURED = "measured"  # a thermometer's answer
    CONNECTED = "connected"  # "anode on battery is now connected to terminal 1 on wire"
    AMBIGUOUS = "ambiguous"  # the numbered prompt: answer with a number
    UNKNOWN = "unknown"  # "No known action matches that input." / "Unknown action. ..."
    REFUSED = "refused"  # "The door is not open." / "The stove is not moveable." / broken
    OTHER = "other"  # a look at, an examine, an eaten banana, ...


_KINDS: tuple[tuple[Kind, re.Pattern[str]], ...] = tuple(
    (kind, re.compile(pattern)) for kind, pattern in (
    (Kind.ROOM, _ROOM.pattern),
    (Kind.INVENTORY, re.escape(INVENTORY)),
    (Kind.TASK, r"Task description:"),
    (Kind.AMBIGUOUS, re.escape(AMBIGUOUS)),
    (Kind.UNKNOWN, r"No known action matches that input\.|Unknown action\."),
    (Kind.MOVED_TO, r"You (?:move|teleport) to the .+\.$"),
    (Kind.MOVED, r"(?:\(disconnecting .+?\))?You move the .+ to the .+\.$"),
    (Kind.ALREADY, r"The .+ is already (?:open|closed|activated|deactivated)\.$"),
    (Kind.OPENED, r"The .+ is now open\.$"),
    (Kind.CLOSED, r"The .+ is now closed\.$"),
    (Kind.ACTIVATED, r"The .+ is now activated\.$"),
    (Kind.DEACTIVATED, r"The .+ is now deactivated\.$"),
    (Kind.FOCUS, r"You focus on the .+\.$"),
    (Kind.POURED, r"You pour the contents of the .+ into the .+\.$"),
    (Kind.WAITED, r"You decide to wait for \d+ iterations?\.$"),
    (Kind.MEASURED, _MEASURES.pattern),
    (Kind.CONNECTED, r".+ is now connected to .+$"),
    (Kind.REFUSED, r"The .+ is not (?:open|moveable)\.$|.+ appears broken|You can't "),
))
NO_EFFECT = frozenset({Kind.UNKNOWN, Kind.REFUSED, Kind.ALREADY, Kind.AMBIGUOUS})


def kind_of(text: str) -> Kind:
    """The kind of one answer of the game."""
    text = _clip(text).strip()
    for kind, pattern in _KINDS:
        if pattern.match(text):
            return kind
    return Kind.OTHER


def no_effect(text: str) -> bool:
    """The command did nothing (unknown, refused, already so, or waiting on the prompt)."""
    return kind_of(text) in NO_EFFECT


def _clip(text: str) -> str:
    return text[:MAX_TEXT] if isinstance(text, str) else ""


def split_top(text: str, sep: str) -> list[str]:
    """``text`` split at ``sep`` outside brackets."""
    parts, depth, start, at = [], 0, 0, 0
    while at < len(text):
        char = text[at]
        if char == "(":
            depth += 1
        elif char == ")":
            depth = max(depth - 1, 0)
        elif depth == 0 and text.startswith(sep, at):
            parts.append(text[start:at])
            at += len(sep)
            start = at
            continue
        at += 1
    parts.append(text[start:])
    return parts


def _opens_list(item: str) -> bool:
    """The item ends in an open ``X is: LIST`` at its top level (a list inside its brackets,
    ``flower pot 1 (containing a tree. On the tree you see: a flower. , soil)``, is closed)."""
    top = "".join(split_top_text(item))
    return bool(re.search(r"(?:is|you see): ", top))


def split_top_text(text: str) -> list[str]:
    """The parts of ``text`` outside brackets."""
    parts, depth, start = [], 0, 0
    for at, char in enumerate(text):
        if char == "(":
            if depth == 0:
                parts.append(text[start:at])
            depth += 1
        elif char == ")" and depth:
            depth -= 1
            if depth == 0:
                start = at + 1
    if depth == 0:
        parts.append(text[start:])
    return parts


def split_items(text: str) -> list[str]:
    """The items of a printed list: newline-tab separated, else comma separated outside
    brackets, with state clauses and nested lists kept with their item."""
    text = text.strip()
    if "\n" in text:
        pieces = [line.strip() for line in text.split("\n")]
    else:
        pieces = split_top(text, ", ")
    items: list[str] = []
    for piece in pieces:
        piece = piece.strip()
        if not piece:
            continue
        joins = items and (piece.startswith(STATE_STARTS) or
                           (_opens_list(items[-1]) and not items[-1].rstrip().endswith(".")))
        if joins:
            items[-1] = f"{items[-1]}, {piece}"
        else:
            items.append(piece)
    return items


def parse_list(text: str, depth: int = 0) -> tuple[Thing, ...]:
    """The things of a printed list (``nothing`` is the empty list)."""
    text = text.strip().rstrip(".").strip()
    if text in ("", "nothing"):
        return ()
    return tuple(thing for item in split_items(text)
                 if (thing := parse_entry(item, depth)) is not None)


def _strip_article(text: str) -> str:
    for article in ARTICLES:
        if text.startswith(article):
            return text[len(article):]
    return text


def _containing(name: str) -> tuple[str, str] | None:
    """``X (containing LIST)`` as X and LIST (the last bracket and its match), else None."""
    if not name.endswith(")"):
        return None
    depth = 0
    for at in range(len(name) - 1, -1, -1):
        depth += {")": 1, "(": -1}.get(name[at], 0)
        if depth == 0:
            if name.startswith(CONTAINING, at):
                return name[:at].strip(), name[at + len(CONTAINING):-1]
            return None
    return None


def parse_entry(text: str, depth: int = 0) -> Thing | None:
    """One printed object (a room's line, a list's item, a ``look at``; a ``look in`` reads
    as its holder), or None if empty."""
    text = _clip(text).strip()
    if not text:
        return None
    inside = _INSIDE.match(text)
    if inside and depth < MAX_DEPTH:  # a `look in`: the holder and what it holds
        return Thing(inside["holder"], text, contents=parse_list(inside["items"], depth + 1),
                     relation="in")
    sentences = split_top(text, ". ")
    head, rest = sentences[0].strip().rstrip("."), sentences[1:]
    contents: tuple[Thing, ...] | None = None
    relation = is_open = ticks = None
    for at, sentence in enumerate(rest):
        sentence = sentence.strip()
        listed = _LIST.match(sentence) or _INSIDE.match(sentence)
        if listed:  # the list runs to the end of the entry
            tail = ". ".join([listed["items"], *rest[at + 1:]])
            relation = "on" if sentence.startswith("On ") else "in"
            contents = parse_list(tail, depth + 1) if depth < MAX_DEPTH else ()
            break
        if match := _DOOR_STATE.match(sentence):
            is_open = match["state"] == "open"
        elif match := _TICKS.match(sentence):
            ticks = int(match["ticks"])
    name_part, *clauses = [part.strip() for part in split_top(head, ", ")]
    states, temperature = [], None
    for clause in clauses:
        if match := _READING.match(clause):
            temperature = float(match["t"])
        states.append(re.sub(r"^which is ", "", clause))
    name = _strip_article(name_part)
    if (held := _containing(name)) is not None:
        name, items = held
        contents = parse_list(items, depth + 1) if depth < MAX_DEPTH else ()
        relation = "in"
    stage = None
    if match := _STAGE.match(name):
        name, stage = match["name"], match["stage"]
    if match := _TITLED.match(name):
        name = match["name"]
    substance = False
    if match := _CALLED.match(name):
        name, substance = match["name"], True
    return Thing(name.strip(), text, substance, tuple(states), is_open, contents, relation,
                 temperature, stage, ticks)


def parse_room(text: str) -> Room | None:
    """A ``look around``'s room, or None if the text is no room description."""
    text = _clip(text)
    match = _ROOM.search(text)
    if not match:
        return None
    body = text[match.end():]
    seen, _, also = body.partition("You also see:")
    things = tuple(thing for line in seen.split("\n")
                   if (thing := parse_entry(line)) is not None)
    doors = {door["room"]: door["state"] == "open" for door in _DOOR.finditer(also)}
    return Room(match["room"] or match["out"], match["out"] is not None, things, doors)


def parse_inventory(text: str) -> tuple[Thing, ...] | None:
    """What the inventory holds, or None if the text is no inventory."""
    text = _clip(text)
    at = text.find(INVENTORY)
    if at < 0:
        return None
    return parse_list(text[at + len(INVENTORY):])


def temperature(text: str) -> float | None:
    """A thermometer's answer (``use thermometer on X``) in degrees Celsius, else None."""
    match = _MEASURES.search(_clip(text))
    return float(match["t"]) if match else None


def ambiguity_options(text: str) -> dict[int, str] | None:
    """The numbered prompt's options (number -> action), or None if it is no such prompt.
    While it waits, the game takes only a number (or a blank line to cancel)."""
    text = _clip(text)
    if not text.lstrip().startswith(AMBIGUOUS):
        return None
    return {int(m["n"]): m["text"].strip() for m in _OPTION.finditer(text)}


def task_text(text: str) -> str | None:
    """The task sentence of a ``task`` answer (or of the first observation)."""
    text = _clip(text).strip()
    if text.startswith("Task description:"):
        return text[len("Task description:"):].strip()
    return text.split("\n\n", 1)[0].strip() if text.startswith("Your task is") else None
