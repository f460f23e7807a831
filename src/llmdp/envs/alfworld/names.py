"""ALFWorld names ("alarmclock 1") and PDDL constants ("alarmclock_1"): one rule, both ways."""

from __future__ import annotations


def to_pddl(name: str) -> str:
    """``"alarmclock 1"`` -> ``"alarmclock_1"`` (lower case, spaces to underscores)."""
    return "_".join(name.lower().split())


def to_alfworld(constant: str) -> str:
    """``"alarmclock_1"`` -> ``"alarmclock 1"``: the spelling the game's commands expect."""
    return constant.replace("_", " ")
