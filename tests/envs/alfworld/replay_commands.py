"""Game commands -> the domain actions they stand for, to replay real episodes through W."""

from __future__ import annotations

import re

from llmdp.envs.alfworld.names import to_pddl
from llmdp.pddl.model import Action

_COMMANDS = (
    (r"go to (\S+ \d+)", "GotoReceptacle"),
    (r"open (\S+ \d+)", "OpenReceptacle"),
    (r"close (\S+ \d+)", "CloseReceptacle"),
    (r"take (\S+ \d+) from (\S+ \d+)", "PickupObjectFromReceptacle"),
    (r"move (\S+ \d+) to (\S+ \d+)", "PutObject"),
    (r"put (\S+ \d+) in/on (\S+ \d+)", "PutObject"),
    (r"clean (\S+ \d+) with (\S+ \d+)", "CleanObject"),
    (r"heat (\S+ \d+) with (\S+ \d+)", "HeatObject"),
    (r"cool (\S+ \d+) with (\S+ \d+)", "CoolObject"),
)


def command_action(command: str, held: str | None, location: str | None) -> Action | None:
    """The domain action a game command stands for (None for look, examine, inventory, ...)."""
    for pattern, name in _COMMANDS:
        if m := re.fullmatch(pattern, command):
            return Action(name, tuple(to_pddl(g) for g in m.groups()))
    if (m := re.fullmatch(r"use (\S+ \d+)", command)) and held and location:
        return Action("examineObjectInLight", (held, to_pddl(m.group(1)), location))
    return None
