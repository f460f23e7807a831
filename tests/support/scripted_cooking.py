"""Scripted "models" for tw-cooking, for the scripted OpenAI-compatible server.

`RecipeReader` answers goal requests as a model that reads recipes right would: the objective
gets the read-the-cookbook goal, a cookbook's text the recipe's goal, read here with a few lines
of our own (not llmdp's reader). `WalkthroughCook` plays ReAct for games whose opening and
walkthrough it is given: one thought first, then the next walkthrough command per turn,
counted from the conversation. Neither says anything about a real model's quality.
"""

from __future__ import annotations

import re
import threading
from collections import Counter
from collections.abc import Mapping, Sequence
from typing import Any

STYLE = {"slice": "sliced", "dice": "diced", "chop": "chopped",
         "roast": "roasted", "fry": "fried", "grill": "grilled"}
READ_GOAL = "(:goal (exists (?b - book) (read ?b)))"


def recipe_goal(text: str) -> str:
    """The goal of a cookbook's text: each ingredient cut and cooked as directed, then eaten."""
    ingredients = text.split("Ingredients:")[1].split("Directions:")[0]
    foods = [line.strip() for line in ingredients.splitlines() if line.strip()]
    wanted = {food: {"cut": "uncut", "cooked": "raw"} for food in foods}
    for verb, food in re.findall(r"^\s*(\w+) the (.+?)\s*$", text.split("Directions:")[1], re.M):
        style = STYLE[verb]
        wanted[food]["cut" if style in ("sliced", "diced", "chopped") else "cooked"] = style
    parts = [f"(cut {f.replace(' ', '_')} {w['cut']}) (cooked {f.replace(' ', '_')} {w['cooked']})"
             for f, w in wanted.items()]
    return f"(:goal (and {' '.join(parts)} (meal-eaten)))"


class _Counting:
    def __init__(self) -> None:
        self.asked: Counter[str] = Counter()
        self._lock = threading.Lock()

    def _count(self, kind: str) -> None:
        with self._lock:
            self.asked[kind] += 1


class RecipeReader(_Counting):
    """``handler(messages) -> str``: the goal of the last user message."""

    def __call__(self, messages: list[dict[str, Any]]) -> str:
        last = str(messages[-1].get("content", "")) if messages else ""
        if "Ingredients:" in last and "Directions:" in last:
            self._count("recipe")
            return recipe_goal(last)
        if "cookbook" in last:
            self._count("objective")
            return READ_GOAL
        self._count("other")
        return "I do not understand the question."


class WalkthroughCook(_Counting):
    """ReAct for known games: ``openings`` maps each game's opening text to its walkthrough."""

    def __init__(self, openings: Mapping[str, Sequence[str]]) -> None:
        super().__init__()
        self.openings = {text.strip(): list(commands) for text, commands in openings.items()}

    def __call__(self, messages: list[dict[str, Any]]) -> str:
        starts = [i for i, m in enumerate(messages)
                  if m.get("role") == "user" and str(m.get("content", "")).strip() in self.openings]
        if not starts:
            self._count("other")
            return "I do not know this game."
        opening = messages[starts[-1]]
        walkthrough = self.openings[str(opening["content"]).strip()]
        answers = [str(m.get("content", "")) for m in messages[starts[-1] + 1:]
                   if m.get("role") == "assistant"]
        if not answers:
            self._count("think")
            return "> think: I check what I carry, then I look for the kitchen and its cookbook."
        done = sum(1 for a in answers if not a.startswith("> think:"))
        self._count("act")
        return f"> {walkthrough[min(done, len(walkthrough) - 1)]}"
