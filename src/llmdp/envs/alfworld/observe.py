"""ALFWorld observation text -> what was seen where: pure functions, tested on real game output.

Every sentence shape below was collected from real train/valid_train games
(tests/envs/alfworld/fixtures/observations.jsonl) and is spelled by the ``grammar`` of each
game file, which is the same in every game of the data. Names keep ALFWorld's spelling
(``"cabinet 6"``); the world state converts them to PDDL constants.

``parse_observation`` never raises on a string: text it does not know comes back as
``Kind.UNKNOWN``. ``parse_scene`` and ``parse_task`` raise ``ObservationError`` when the sentence
they exist to read is missing.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import StrEnum

from llmdp.errors import ObservationError

# ALFWorld names are a class word and an instance number: "alarmclock 2", "sinkbasin 1".
_NAME = r"[a-z][a-z0-9]* \d+"
_N = f"({_NAME})"
# A listing: "nothing", or "a X 1", "a X 1, and a Y 2", "a X 1, a Y 2, and a Z 3".
_LIST = r"(nothing|an? .+?)"


NOTHING_HAPPENS = "Nothing happens."
_SCENE_PREFIX = "You are in the middle of a room."
_TASK_LINE = re.compile(r"Your task is to: (.*)")


def split_intro(text: str) -> tuple[str, str]:
    """The scene sentence and the task sentence (without "Your task is to:") of a first
    observation; empty strings where one is missing."""
    scene = next((line.strip() for line in text.splitlines() if line.startswith(_SCENE_PREFIX)), "")
    match = _TASK_LINE.search(text)
    return scene, (match.group(1).strip() if match else "")


class Kind(StrEnum):
    """What an observation is about; one value per sentence shape of the game's grammar."""

    SCENE = "scene"  # the room overview ("You are in the middle of a room ..."), + task at reset
    LOOK = "look"  # "You are facing the R1, and R2. Next to it, you see ..."
    ARRIVE = "arrive"  # "You arrive at R. <view of R>"
    OPEN = "open"  # "You open the R. <view of R>"
    EXAMINE_RECEPTACLE = "examine_receptacle"  # "<view of R>" alone (the answer to "examine R")
    CLOSE = "close"  # "You close the R."
    EXAMINE_OBJECT = "examine_object"  # "This is a hot apple 1." / "There's nothing special..."
    PICKUP = "pickup"  # "You pick up the O from the R."
    PUT = "put"  # "You move the O to the R."
    CLEAN = "clean"  # "You clean the O using the R."
    HEAT = "heat"
    COOL = "cool"
    TOGGLE = "toggle"  # "You turn on the L." / "You turn off the L."
    NO_SWITCH = "no_switch"  # "You don't see any switch on the O."
    SLICE = "slice"  # "You sliced the O with the K."
    INVENTORY = "inventory"  # "You are carrying: a O." / "You are not carrying anything."
    NOTHING = "nothing"  # "Nothing happens.": the command did not apply
    HELP = "help"  # the "Available commands:" listing
    UNKNOWN = "unknown"


@dataclass(frozen=True)
class Observation:
    """One parsed observation; fields that the sentence does not tell are None.

    ``contents`` is the full listing of ``receptacle`` (or of the receptacle object ``obj`` for
    "This is a normal bowl 1. In it, you see ..."), None when it is not visible (closed).
    ``opened`` is True for "is open", False for "is closed", None when the text says neither; a
    view "On the R, you see ..." (``opened`` None) is how the game shows a receptacle without a
    door, whatever its class (some cabinets and drawers).
    """

    kind: Kind
    text: str
    receptacle: str | None = None
    obj: str | None = None
    contents: tuple[str, ...] | None = None
    opened: bool | None = None
    inventory: tuple[str, ...] | None = None
    receptacles: tuple[str, ...] | None = None  # SCENE: every receptacle; LOOK: those at the spot
    # EXAMINE_OBJECT: hot/cool/clean/sliced/on/off; TOGGLE: on/off
    states: frozenset[str] = frozenset()
    task: str | None = None  # SCENE at reset: the "Your task is to: ..." sentence

    @property
    def seen(self) -> bool:
        """Whether the full contents of a receptacle (``receptacle``) became visible."""
        return self.receptacle is not None and self.contents is not None and self.kind in _VIEWS


_VIEWS = frozenset({Kind.ARRIVE, Kind.OPEN, Kind.EXAMINE_RECEPTACLE})


def _split_list(text: str, article: bool = True) -> tuple[str, ...] | None:
    """``"a X 1, a Y 2, and a Z 3"`` -> names; None when any part is not a name."""
    if text == "nothing":
        return ()
    parts = re.split(r", and |, | and ", text)
    names = []
    pattern = re.compile(rf"an? {_N}" if article else _N)
    for part in parts:
        m = pattern.fullmatch(part)
        if not m:
            return None
        names.append(m.group(1))
    return tuple(names)


_VIEW_ON = re.compile(rf"On the {_N}, you see {_LIST}\.")
_VIEW_IN = re.compile(rf"The {_N} is open\. In it, you see {_LIST}\.")
_VIEW_CLOSED = re.compile(rf"The {_N} is closed\.")


def _view(text: str) -> tuple[str, tuple[str, ...] | None, bool | None] | None:
    """A receptacle view -> (receptacle, contents or None if closed, opened); None if not a view."""
    if m := _VIEW_ON.fullmatch(text):
        contents = _split_list(m.group(2))
        return None if contents is None else (m.group(1), contents, None)
    if m := _VIEW_IN.fullmatch(text):
        contents = _split_list(m.group(2))
        return None if contents is None else (m.group(1), contents, True)
    if m := _VIEW_CLOSED.fullmatch(text):
        return (m.group(1), None, False)
    return None


_SCENE = re.compile(
    r"You are in the middle of a room\. Looking quickly around you, you see (.+?)\."
)
_TASK = re.compile(r"Your task is to: (.+)")
_LOOK = re.compile(rf"You are facing the (.+?)\. Next to it, you see {_LIST}\.")
_ARRIVE = re.compile(rf"You arrive at (?:loc \d+|{_NAME})\. (.+)", re.S)
_OPEN = re.compile(rf"You open the {_NAME}\. (.+)", re.S)
_STATE_WORDS = {"hot": "hot", "cool": "cool", "cold": "cool", "clean": "clean", "sliced": "sliced"}
_EXAMINE_STATE = re.compile(rf"This is an? ((?:(?:hot|cool|cold|clean|sliced)(?: and | ))+){_N}\.")
_EXAMINE_NORMAL = re.compile(rf"This is a normal {_N}\. In it, you see {_LIST}\.")
_EXAMINE_TOGGLE = re.compile(rf"This {_N} is (on|off)\.")
_EXAMINE_PLAIN = re.compile(rf"There's nothing special about {_N}\.")
# Pick-up and put spellings: this release's, the receptacle-object variants (prefixed by the
# action name, as the game's grammar spells them), and the older release's "in/on".
_PICKUP = re.compile(rf"You pick up the {_N} from the {_N}\.")
_PICKUP_OBJECT = re.compile(rf"Pickup\w*: You pick up the {_N}\.")
_PUT = re.compile(rf"You (?:move the {_N} to|put the {_N} in/on) the {_N}\.")
_PUT_PREFIXED = re.compile(rf"Put\w*: You put the {_N} in the {_N}\.")
_USE = re.compile(rf"You (clean|heat|cool) the {_N} using the {_N}\.")
_TOGGLE = re.compile(rf"You turn (on|off) the {_N}\.")
_NO_SWITCH = re.compile(rf"You don't see any switch on the {_N}\.")
_SLICE = re.compile(rf"You sliced the {_N} with the {_N}\.")
_CARRYING = re.compile(rf"You are carrying: {_LIST}\.")


def parse_scene(text: str) -> tuple[str, ...]:
    """Receptacles of the room overview ("... you see a cabinet 6, ..."), in the game's order."""
    m = _SCENE.search(text)
    names = _split_list(m.group(1)) if m else None
    if not names:
        raise ObservationError(
            "no room overview ('You are in the middle of a room. Looking quickly around you, you "
            f"see ...') with receptacles in: {text[:120]!r}; pass the text env.reset() returned"
        )
    return names


def parse_task(text: str) -> str:
    """The first observation's task sentence, as the game spells it ("Your task is to: ...")."""
    for line in reversed(text.strip().splitlines()):
        if m := _TASK.search(line):
            return "Your task is to: " + m.group(1).strip()
    raise ObservationError(
        f"no 'Your task is to: ...' sentence in: {text[:120]!r}; pass the text env.reset() returned"
    )


def parse_observation(text: str) -> Observation:
    """Read one ALFWorld observation; unknown text gives ``Kind.UNKNOWN``, never an exception."""
    if not isinstance(text, str):
        raise TypeError(f"an observation is a str, not {type(text).__name__}")
    raw = text
    text = text.strip()
    if text == NOTHING_HAPPENS:
        return Observation(Kind.NOTHING, raw)
    if m := _SCENE.search(text):
        scene = _split_list(m.group(1))
        if scene is not None:
            task = None
            for line in text.splitlines():
                if t := _TASK.fullmatch(line.strip()):
                    task = "Your task is to: " + t.group(1).strip()
            return Observation(Kind.SCENE, raw, receptacles=scene, task=task)
    for pattern, kind in ((_ARRIVE, Kind.ARRIVE), (_OPEN, Kind.OPEN)):
        if m := pattern.fullmatch(text):
            if view := _view(m.group(1)):
                r, contents, opened = view
                return Observation(kind, raw, receptacle=r, contents=contents, opened=opened)
            return Observation(Kind.UNKNOWN, raw)
    if view := _view(text):
        r, contents, opened = view
        return Observation(
            Kind.EXAMINE_RECEPTACLE, raw, receptacle=r, contents=contents, opened=opened
        )
    if obs := _action_answer(text, raw):
        return obs
    if obs := _examine_object(text, raw):
        return obs
    if m := _LOOK.fullmatch(text):
        facing = _split_list(m.group(1), article=False)
        floor = _split_list(m.group(2))
        if facing is not None and floor is not None:
            return Observation(Kind.LOOK, raw, receptacles=facing, contents=floor)
    if text.startswith("Available commands:"):
        return Observation(Kind.HELP, raw)
    return Observation(Kind.UNKNOWN, raw)


def _action_answer(text: str, raw: str) -> Observation | None:
    """The answers to close, take, put, clean/heat/cool, toggle, slice and inventory."""
    if m := re.fullmatch(rf"You close the {_N}\.", text):
        return Observation(Kind.CLOSE, raw, receptacle=m.group(1), opened=False)
    if m := _PICKUP.fullmatch(text):
        return Observation(Kind.PICKUP, raw, obj=m.group(1), receptacle=m.group(2))
    if m := _PICKUP_OBJECT.fullmatch(text):
        return Observation(Kind.PICKUP, raw, obj=m.group(1))
    if m := _PUT.fullmatch(text):
        return Observation(Kind.PUT, raw, obj=m.group(1) or m.group(2), receptacle=m.group(3))
    if m := _PUT_PREFIXED.fullmatch(text):
        return Observation(Kind.PUT, raw, obj=m.group(1), receptacle=m.group(2))
    if m := _USE.fullmatch(text):
        return Observation(Kind(m.group(1)), raw, obj=m.group(2), receptacle=m.group(3))
    if m := _TOGGLE.fullmatch(text):
        return Observation(Kind.TOGGLE, raw, obj=m.group(2), states=frozenset({m.group(1)}))
    if m := _NO_SWITCH.fullmatch(text):
        return Observation(Kind.NO_SWITCH, raw, obj=m.group(1))
    if m := _SLICE.fullmatch(text):
        return Observation(Kind.SLICE, raw, obj=m.group(1))
    if m := _CARRYING.fullmatch(text):
        held = _split_list(m.group(1))
        if held is not None:
            return Observation(Kind.INVENTORY, raw, inventory=held)
    if text == "You are not carrying anything.":
        return Observation(Kind.INVENTORY, raw, inventory=())
    return None


def _examine_object(text: str, raw: str) -> Observation | None:
    """The answers to "examine O" (its state, or the contents of a receptacle object)."""
    if m := _EXAMINE_NORMAL.fullmatch(text):
        contents = _split_list(m.group(2))
        if contents is not None:
            return Observation(Kind.EXAMINE_OBJECT, raw, obj=m.group(1), contents=contents)
    if m := _EXAMINE_STATE.fullmatch(text):
        words = m.group(1).replace(" and ", " ").split()
        return Observation(
            Kind.EXAMINE_OBJECT,
            raw,
            obj=m.group(2),
            states=frozenset(_STATE_WORDS[w] for w in words),
        )
    if m := _EXAMINE_TOGGLE.fullmatch(text):
        return Observation(Kind.EXAMINE_OBJECT, raw, obj=m.group(1), states=frozenset({m.group(2)}))
    if m := _EXAMINE_PLAIN.fullmatch(text):
        return Observation(Kind.EXAMINE_OBJECT, raw, obj=m.group(1))
    return None
