"""ALFWorld's receptacle and item classes (from train games, `vocabulary_build`)."""

from __future__ import annotations

import json
from functools import cache
from importlib import resources


@cache
def _load() -> dict:
    path = resources.files("llmdp.envs.alfworld").joinpath("data", "vocabulary.json")
    return json.loads(path.read_text())


def receptacle_types() -> frozenset[str]:
    """Classes of fixed receptacles (``cabinet``, ``sinkbasin``): the places the agent goes to."""
    return frozenset(_load()["receptacles"])


def item_types() -> frozenset[str]:
    """Classes of objects that sit in or on receptacles (``mug``, ``desklamp``)."""
    return frozenset(_load()["items"])


def openable_types() -> frozenset[str]:
    """Receptacle classes that open and close (``fridge``, ``drawer``)."""
    return frozenset(_load()["openable"])


def light_types() -> frozenset[str]:
    """Item classes that are light sources for examine tasks (``desklamp``, ``floorlamp``)."""
    return frozenset(_load()["lights"])


def class_of(name: str) -> str:
    """The class of a name: ``"alarmclock 1"`` or ``"alarmclock_1"`` -> ``alarmclock``."""
    return name.replace("_", " ").split(" ")[0]
