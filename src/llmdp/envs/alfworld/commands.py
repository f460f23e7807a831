"""Plan actions <-> ALFWorld commands, both ways, with the game's spelling quirks.

Names convert with `names` (``cabinet_2`` <-> ``cabinet 2``). The quirks live here and only
here: PutObject is "move O to R" in this release and "put O in/on R" in older data (the game's
command templates say which, `put_template`); a "go to" a receptacle that shares the agent's
spot answers "Nothing happens.", so it is sent as "examine R" (as the paper's code does); and
chat models write puts in many ways, normalised to the game's own (`normalise_put`).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from typing import Protocol

from llmdp.envs.alfworld.names import to_alfworld, to_pddl
from llmdp.pddl.model import Action

MOVE_TEMPLATE = "move {o} to {r}"  # this release's PutObject spelling
OLD_PUT_TEMPLATE = "put {o} in/on {r}"  # the older releases'

_NAME = r"[a-z]+ \d+"
# Chat models write "put X in R" or "on R" where the game wants its own spelling: any of them
# is rewritten to it (the paper's fix for ReAct).
_PUT = re.compile(
    rf"^(?:put|move|place) ({_NAME}) (?:in/on|in|on|into|onto|inside|to|in to|on to|on top of) "
    rf"(?:the )?({_NAME})$"
)


class HeldAndLocated(Protocol):
    """What `to_action` needs of W for "use L": what the agent holds and where it is."""

    held: str | None
    location: str | None


def put_template(templates: Iterable[str]) -> str:
    """Pick the PutObject template among a game's command templates."""
    templates = list(templates)
    for template in templates:
        if template.startswith(MOVE_TEMPLATE):
            return MOVE_TEMPLATE
    for template in templates:
        if template.startswith("put {o} in") and "{r}" in template:
            return template
    return OLD_PUT_TEMPLATE


def to_command(action: Action, template: str = MOVE_TEMPLATE) -> str:
    """The ALFWorld command for one plan step; ``template`` is the game's PutObject spelling."""
    args = [to_alfworld(a) for a in action.args]
    name = action.name.lower()
    if name == "gotoreceptacle":
        return f"go to {args[-1]}"
    if name == "openreceptacle":
        return f"open {args[0]}"
    if name == "closereceptacle":
        return f"close {args[0]}"
    if name == "pickupobjectfromreceptacle":
        return f"take {args[0]} from {args[1]}"
    if name == "putobject":
        return template.format(o=args[0], r=args[1])
    if name in ("cleanobject", "heatobject", "coolobject"):
        return f"{name[: -len('object')]} {args[0]} with {args[1]}"
    if name == "examineobjectinlight":
        return f"use {args[1]}"
    raise ValueError(f"no ALFWorld command for plan action {action}")


def to_sendable_command(action: Action, template: str, admissible: Sequence[str]) -> str:
    """`to_command`, except that a "go to" the game would refuse because the agent already
    stands at that spot becomes "examine R", which shows R from here."""
    command = to_command(action, template)
    if command.startswith("go to ") and command not in admissible:
        target = command[len("go to "):]
        if f"examine {target}" in admissible:
            return f"examine {target}"
    return command


_COMMANDS = [
    (re.compile(r"^go to (.+)$"), lambda m, w: Action("GotoReceptacle", (to_pddl(m[1]),))),
    # "examine R" is how a "go to" where the agent stands is sent (`to_sendable_command`)
    (re.compile(r"^examine (.+)$"), lambda m, w: Action("GotoReceptacle", (to_pddl(m[1]),))),
    (re.compile(r"^open (.+)$"), lambda m, w: Action("OpenReceptacle", (to_pddl(m[1]),))),
    (re.compile(r"^close (.+)$"), lambda m, w: Action("CloseReceptacle", (to_pddl(m[1]),))),
    (re.compile(r"^take (.+) from (.+)$"),
     lambda m, w: Action("PickupObjectFromReceptacle", (to_pddl(m[1]), to_pddl(m[2])))),
    (re.compile(r"^(?:move|put) (.+?) (?:to|in/on|in|on) (.+)$"),
     lambda m, w: Action("PutObject", (to_pddl(m[1]), to_pddl(m[2])))),
    (re.compile(r"^(clean|heat|cool) (.+) with (.+)$"),
     lambda m, w: Action(f"{m[1].capitalize()}Object", (to_pddl(m[2]), to_pddl(m[3])))),
    (re.compile(r"^use (.+)$"),
     lambda m, w: Action("examineObjectInLight",
                         (w.held or "", to_pddl(m[1]), w.location or "")) if w.held else None),
]


def to_action(command: str, world: HeldAndLocated) -> Action | None:
    """The domain action a player's command stands for, or None (look, inventory, ...);
    "examine R" stands for the "go to R" it is sent for (`WorldState.update` reads it so)."""
    text = " ".join(command.lower().split())
    for pattern, build in _COMMANDS:
        match = pattern.match(text)
        if match:
            return build(match, world)
    return None


def normalise_put(command: str, template: str = MOVE_TEMPLATE) -> str:
    """Any spelling of a put ("put X in R", "place X on the R") in the game's own; other
    commands unchanged."""
    match = _PUT.match(command)
    return template.format(o=match.group(1), r=match.group(2)) if match else command


# First words of ALFWorld's commands; a model's answer starting otherwise is no command.
VERBS = frozenset({
    "go", "open", "close", "take", "move", "put", "clean", "heat", "cool", "slice", "use",
    "examine", "look", "inventory", "help", "toggle",
})


def normalise_command(text: str, template: str = MOVE_TEMPLATE) -> str:
    """Lower case, single spaces, no quotes or final period, and the game's put spelling."""
    command = " ".join(text.strip().strip("`'\"").split()).lower().rstrip(".").strip()
    return normalise_put(command, template)


def read_command(text: str, template: str = MOVE_TEMPLATE) -> str | None:
    """A model's command (`normalise_command`), or None if it does not start like one."""
    command = normalise_command(text, template)
    words = command.split()
    if words and words[0] in VERBS and (words[0] != "go" or words[1:2] == ["to"]):
        return command
    return None
