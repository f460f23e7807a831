"""CookingWorld's location prior: where each food (and the knife, the cookbook) starts.

Fitted on train games only (``llmdp prior fit --env tw-cooking --split train``), from each
game's own start (the facts in its .json, read once at fit time, never when playing): per
thing, how often it starts in the inventory, in a given container or on a given supporter, or
on the floor of a given room. When the agent samples where an unseen thing is, a place gets
the mass of the start places it can still hide: a container its own, the inventory its own, and
the frontiers (unexplored exits) share the mass of every start place in rooms not seen yet.
The counts ship as ``envs/tw_cooking/data/priors.json``.
"""

from __future__ import annotations

import json
from collections import Counter, defaultdict
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

from llmdp.errors import DataError
from llmdp.versioned_json import read_versioned_json

FORMAT = "llmdp-tw-cooking-priors"
VERSION = 1
FILE_NAME = "priors.json"
INVENTORY = "inventory"
FIX = "rebuild it with `llmdp prior fit --env tw-cooking --split train`"
ALPHA = 0.5  # add-alpha smoothing over the start places a thing was ever seen in


@dataclass(frozen=True)
class CookingPrior:
    """Start-place counts per thing, and the room each start place is in (None: carried)."""

    counts: Mapping[str, Mapping[str, int]]
    rooms: Mapping[str, str | None]  # start place -> its room ("fridge" -> "kitchen")
    source: Mapping[str, Any] = field(default_factory=dict)

    def class_of(self, name: str) -> str:
        from llmdp.envs.tw_cooking.house_map import is_frontier

        if is_frontier(name):
            return "frontier"
        head, mark, tail = name.rpartition("_h")
        return head if mark and tail.isdigit() else name

    def distribution(self, thing: str) -> dict[str, float]:
        """P(``thing`` starts at each start place), smoothed over the places any thing starts."""
        seen = self.counts.get(thing, {})
        places = sorted(self.rooms)
        total = sum(seen.values()) + ALPHA * len(places)
        return {p: (seen.get(p, 0) + ALPHA) / total for p in places}

    def weights(self, thing: str, places: Mapping[str, str], world: object = None
                ) -> dict[str, float]:
        """Unnormalised weights of the candidate ``places`` (place -> class) for ``thing``."""
        dist = self.distribution(thing)
        known = set(getattr(getattr(world, "map", None), "rooms", {}) or ())
        hidden = sum(p for place, p in dist.items()
                     if self.rooms.get(place) is not None and self.rooms[place] not in known)
        frontiers = sum(1 for cls in places.values() if cls == "frontier") or 1
        out = {}
        for place, cls in places.items():
            if cls == "frontier":
                out[place] = max(hidden, 1e-6) / frontiers
            else:
                out[place] = max(dist.get(cls, 0.0), 1e-6)
        return out

    def goal_factor(self, goal: object) -> float:
        return 1.0

    def to_json(self) -> str:
        data = {"format": FORMAT, "version": VERSION, "source": dict(self.source),
                "rooms": dict(sorted(self.rooms.items())),
                "counts": {t: dict(sorted(c.items())) for t, c in sorted(self.counts.items())}}
        return json.dumps(data, indent=1) + "\n"

    @classmethod
    def from_json(cls, text: str, where: str = "tw-cooking prior") -> CookingPrior:
        data = read_versioned_json(text, where, format=FORMAT, version=VERSION, fix=FIX)
        try:
            counts = {str(t): {str(p): int(n) for p, n in c.items()}
                      for t, c in data["counts"].items()}
            rooms = {str(p): (None if r is None else str(r)) for p, r in data["rooms"].items()}
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise DataError(f"{where} is malformed ({type(exc).__name__}: {exc}): {FIX}") from None
        return cls(counts, rooms, data.get("source", {}))


def fit(starts: Iterable[Mapping[str, tuple[str, str | None]]], split: str) -> CookingPrior:
    """The prior of games' start places: per game, thing -> (start place, its room)."""
    counts: dict[str, Counter[str]] = defaultdict(Counter)
    rooms: dict[str, str | None] = {}
    games = 0
    for game in starts:
        games += 1
        for thing, (place, room) in game.items():
            counts[thing][place] += 1
            rooms[place] = room
    if not games:
        raise DataError("no games to fit the tw-cooking prior on: check --split and --data")
    return CookingPrior({t: dict(c) for t, c in counts.items()}, rooms,
                        {"split": split, "games": games})


def default_path() -> Path:
    return Path(str(resources.files("llmdp.envs.tw_cooking").joinpath("data", FILE_NAME)))


@cache
def load(path: str | None = None) -> CookingPrior:
    """The shipped prior (or the one at ``path``), read once per process."""
    file = Path(path) if path else default_path()
    try:
        text = file.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise DataError(f"tw-cooking prior {file} does not exist: {FIX}") from None
    return CookingPrior.from_json(text, where=f"tw-cooking prior {file}")
