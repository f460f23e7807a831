"""Fit CookingWorld's location prior: where things start in TRAIN games, read from their .json.

Only `llmdp prior fit` reads a game's start facts, and only on train seeds: the agent never
does. A start place is the holder a thing is in or on (``fridge``, ``counter``), the floor of a
room (``floor_garden``), or the inventory; its room is the holder's or the floor's (none for
the inventory).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

from llmdp.envs.tw_cooking.priors import INVENTORY, CookingPrior, fit
from llmdp.envs.tw_cooking.vocabulary import to_pddl

THINGS = ("f", "o")  # TextWorld's types of portable things: food and other objects (knife...)


def _names(game_json: Mapping[str, Any]) -> dict[str, tuple[str, str]]:
    """TextWorld id -> (type, the name the player reads)."""
    out = {}
    for key, info in game_json.get("infos", []):
        if isinstance(info, Mapping) and info.get("name"):
            out[str(key)] = (str(info.get("type")), str(info["name"]))
    return out


def start_places(game_json: Mapping[str, Any]) -> dict[str, tuple[str, str | None]]:
    """Thing -> (start place, its room) at the start of one game (its .json's world facts)."""
    names = _names(game_json)
    holder_room: dict[str, str] = {}
    places: dict[str, tuple[str, str | None]] = {}
    facts = [(f["name"], [a["name"] for a in f["arguments"]]) for f in game_json["world"]]
    for name, args in facts:
        if name == "at" and len(args) == 2 and args[0] in names and args[1] in names:
            kind, thing = names[args[0]]
            room = to_pddl(names[args[1]][1])
            if kind in THINGS:
                places[to_pddl(thing)] = (f"floor_{room}", room)
            else:
                holder_room[args[0]] = room
    for name, args in facts:
        if name in ("in", "on") and len(args) == 2 and args[0] in names:
            kind, thing = names[args[0]]
            if kind not in THINGS:
                continue
            if args[1] == "I":
                places[to_pddl(thing)] = (INVENTORY, None)
            elif args[1] in names:
                places[to_pddl(thing)] = (to_pddl(names[args[1]][1]), holder_room.get(args[1]))
    return places


def fit_games(game_jsons: Iterable[Mapping[str, Any]], split: str) -> CookingPrior:
    """The prior of a split's games."""
    return fit((start_places(g) for g in game_jsons), split)
