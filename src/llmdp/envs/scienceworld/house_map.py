"""The house's doors as the game printed them on train variations: a map the agent may assume.

Every ScienceWorld variation is the same house of ten rooms; only where things are and which
room the agent starts in change. So the doors each room's description printed on train
variations (`learn`, ``llmdp data --env scienceworld --rebuild house-map``) are knowledge the
agent starts with, as a person who has been in the house before: a room the task names can be
walked to before its door is seen. W trusts what it sees over the map: a room's own description
replaces the map's doors of that room (`assumed_doors`).
"""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Iterable
from datetime import date
from functools import cache
from importlib import resources
from pathlib import Path

from llmdp.errors import DataError

FORMAT = "llmdp-scienceworld-house-map"
VERSION = 1
FILE_NAME = "house_map.json"
FIX = "rebuild it with `llmdp data --env scienceworld --rebuild house-map`"
MAX_ROOMS = 64


def default_path() -> Path:
    return Path(str(resources.files("llmdp.envs.scienceworld").joinpath("data", FILE_NAME)))


@cache
def _read(path: str) -> frozenset[frozenset[str]]:
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
        if data.get("format") != FORMAT or data.get("version") != VERSION:
            raise ValueError("not a house map of this version")
        doors = frozenset(frozenset((str(a), str(b))) for a, b in data["doors"])
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as exc:
        raise DataError(f"ScienceWorld's house map {path} is unreadable "
                        f"({type(exc).__name__}: {str(exc)[:80]}): {FIX}") from None
    if len(doors) > MAX_ROOMS * MAX_ROOMS or any(len(d) != 2 for d in doors):
        raise DataError(f"ScienceWorld's house map {path} holds no plain doors: {FIX}")
    return doors


def shipped_doors(path: str | None = None) -> frozenset[frozenset[str]]:
    """Every door of the house (pairs of room names), as the train variations printed them."""
    return _read(str(path or default_path()))


def assumed_doors(seen: dict[str, Iterable[str]],
                  doors: frozenset[frozenset[str]]) -> set[frozenset[str]]:
    """The map's doors that what W saw does not contradict: a room whose description was seen
    has exactly the doors it printed."""
    return {door for door in doors
            if all(other in seen[room] for room, other in (tuple(door), tuple(door)[::-1])
                   if room in seen)}


def learn(variations: Iterable[tuple[str, int]]) -> dict:
    """Visit every room of each (task name, variation) by teleport and count each door seen."""
    from llmdp.envs.scienceworld import jvm
    from llmdp.envs.scienceworld.observe import parse_room

    sim = jvm.shared()
    counts: Counter[tuple[str, str]] = Counter()
    played = []
    for task, index in variations:
        sim.load(task, index, "teleportAction", False)
        first = parse_room(str(sim.call("freeActionLook")))
        if first is None:
            continue
        rooms, queue = {first.name: first}, list(first.doors)
        while queue and len(rooms) < MAX_ROOMS:
            name = queue.pop(0)
            if name in rooms:
                continue
            sim.call("step", f"teleport to {name}")
            room = parse_room(str(sim.call("step", "look around")))
            if room is not None:
                rooms[room.name] = room
                queue.extend(room.doors)
        for room in rooms.values():
            counts.update(tuple(sorted((room.name, other))) for other in room.doors)
        played.append([task, index])
    from importlib.metadata import version

    doors = sorted([a, b] for (a, b) in counts)
    return {"format": FORMAT, "version": VERSION, "doors": doors,
            "source": {"variations": played, "split": "train", "date": date.today().isoformat(),
                       "scienceworld": version("scienceworld"),
                       "how": "teleport to every room reachable through printed doors, look "
                              "around, count each printed door",
                       "times_seen": {f"{a} | {b}": n for (a, b), n in sorted(counts.items())}}}
