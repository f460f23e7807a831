"""Translate plan actions into the game's commands (names both ways: `llmdp.world.names`)."""

from __future__ import annotations

from llmdp.pddl.model import Action
from llmdp.world.names import to_alfworld


def to_command(action: Action, put_template: str = "move {o} to {r}") -> str:
    """The ALFWorld command for one plan step; `put_template` is the game's PutObject spelling."""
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
        return put_template.format(o=args[0], r=args[1])
    if name in ("cleanobject", "heatobject", "coolobject"):
        return f"{name[: -len('object')]} {args[0]} with {args[1]}"
    if name == "examineobjectinlight":
        return f"use {args[1]}"
    raise ValueError(f"no ALFWorld command for plan action {action}")
