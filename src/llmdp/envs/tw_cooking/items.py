"""Things as the game lists them ("a sliced roasted red bell pepper") -> name + state words.

Names are matched against the closed vocabulary, longest first, so "red hot pepper" is never
read as "red" + "hot pepper" and "block of cheese" stays whole; the state words Inform prints
before a food's name ("raw", the cut, then the cooking or "burned") are split off.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from llmdp.envs.tw_cooking.vocabulary import (
    BURNED,
    COOK_STATES,
    CUT_STATES,
    ITEM_NAMES,
    RAW,
    STATE_WORDS,
)


@dataclass(frozen=True)
class Item:
    """A portable thing: its vocabulary ``name`` and the state words printed with it."""

    name: str
    states: tuple[str, ...] = ()

    @property
    def cut(self) -> str | None:
        """"sliced", "diced" or "chopped"; None while uncut."""
        return next((s for s in self.states if s in CUT_STATES), None)

    @property
    def cooked(self) -> str | None:
        """"roasted", "fried" or "grilled"; None while uncooked (or once burned)."""
        return next((s for s in self.states if s in COOK_STATES), None)

    @property
    def burned(self) -> bool:
        return BURNED in self.states

    @property
    def raw(self) -> bool:
        """Printed only for foods that must be cooked before they can be eaten."""
        return RAW in self.states


def alternation(names: tuple[str, ...] | list[str]) -> str:
    """A regex alternation of literal names, longest first (so the longest name wins)."""
    return "|".join(re.escape(n) for n in sorted(set(names), key=lambda n: (-len(n), n)))


STATE = alternation(list(STATE_WORDS))
NAME = alternation(ITEM_NAMES)
# Inform lists things with indefinite articles: "a knife", "an orange bell pepper".
ITEM = rf"\b(?:[Aa]n?|[Ss]ome)\s+(?:(?:{STATE})\s+)*(?:{NAME})\b"
ITEM_LIST = rf"{ITEM}(?:,\s+{ITEM})*(?:,?\s+and\s+{ITEM})?"
_ITEM = re.compile(ITEM)
_ONE = re.compile(
    rf"(?:(?:[Aa]n?|[Ss]ome|[Tt]he)\s+)?(?P<states>(?:(?:{STATE})\s+)*)(?P<name>{NAME})"
)
_MENTION = re.compile(rf"\b(?P<states>(?:(?:{STATE})\s+)*)(?P<name>{NAME})\b")
_ARTICLE = re.compile(r"(?:an?|some|the)\s+", re.I)
_STATE_WORD = re.compile(rf"(?:{STATE})\s+")
_SEPARATOR = re.compile(r",\s+(?:and\s+)?|\s+and\s+")


def parse_item(text: str) -> Item | None:
    """One thing, with or without article and state words: ``"a raw red potato"``,
    ``"the knife"``; a name outside the vocabulary is kept as written; None for no name."""
    text = text.strip()
    if match := _ONE.fullmatch(text):
        return Item(match.group("name"), tuple(match.group("states").split()))
    article = _ARTICLE.match(text)
    rest = text[article.end() :] if article else text
    states = []
    while state := _STATE_WORD.match(rest):
        states.append(state.group(0).strip())
        rest = rest[state.end() :]
    return Item(rest, tuple(states)) if rest else None


def find_items(text: str) -> tuple[Item, ...]:
    """Every vocabulary thing named with an indefinite article anywhere in ``text``."""
    return tuple(
        item for m in _ITEM.finditer(text) if (item := parse_item(m.group(0))) is not None
    )


def mentioned_items(text: str) -> tuple[Item, ...]:
    """Every vocabulary thing named anywhere in free text, article or not ("You couldn't pay
    me to eat that raw red potato." -> the raw red potato)."""
    return tuple(
        Item(m.group("name"), tuple(m.group("states").split())) for m in _MENTION.finditer(text)
    )


def parse_items(text: str) -> tuple[Item, ...]:
    """An Inform list, ``"a raw red potato, a red apple and an egg"``, in the game's order.

    Vocabulary names are found wherever they are; when the list holds none (a name the
    vocabulary lacks) it is split at its commas and "and"s instead."""
    if found := find_items(text):
        return found
    parts = (parse_item(part) for part in _SEPARATOR.split(text.strip().rstrip(".")))
    return tuple(item for item in parts if item is not None)
