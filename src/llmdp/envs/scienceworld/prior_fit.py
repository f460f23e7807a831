"""Fit ScienceWorld's location prior from what the game prints on TRAIN variations.

Only `llmdp prior fit --env scienceworld` plays these variations, and only train ones: the
agent never does. Each variation is loaded with ``teleportAction,openContainers`` (so every
room is one ``teleport to`` away and every container shows what it holds; it is still the game's
own text), then every room reachable through the doors printed is visited with ``teleport to``
and ``look around``. Each printed name counts once per room visit: as visible, or as inside
each openable container that holds it (an entry that says ``The X door is open``). A spread of
each task's train variations is played (all of them would take hours for 9-2's 692).
"""

from __future__ import annotations

import datetime
from collections import Counter
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any

from llmdp.envs.scienceworld.items import slug
from llmdp.envs.scienceworld.observe import Room, Thing, parse_room
from llmdp.envs.scienceworld.priors import ScienceWorldPrior, TaskCounts, default_path
from llmdp.errors import DataError

SIMPLIFICATIONS = "teleportAction,openContainers"
PER_TASK = 12  # train variations played per task, spread over its train range
SKIP = frozenset({"agent"})
MAX_ROOMS = 30  # a guard: ScienceWorld's house has 10 locations


def spread(indices: Sequence[int], k: int) -> list[int]:
    """``k`` of ``indices`` evenly spread (all of them if there are no more than ``k``)."""
    if k <= 0:
        return []
    if len(indices) <= k:
        return list(indices)
    step = (len(indices) - 1) / (k - 1) if k > 1 else 0
    return sorted({indices[round(i * step)] for i in range(k)})


def _walk(thing: Thing, holders: tuple[str, ...]) -> Iterator[tuple[str, tuple[str, ...]]]:
    """(name, the openable containers around it) for a thing and what it holds."""
    yield slug(thing.name), holders
    inner = (*holders, slug(thing.name)) if thing.is_open is not None else holders
    for held in thing.contents or ():
        yield from _walk(held, inner)


def sightings(room: Room) -> tuple[set[str], dict[str, set[str]], Counter[str]]:
    """What one look shows: the names visible, container class -> names inside its
    instances, and how many instances of each openable container class there are."""
    visible: set[str] = set()
    inside: dict[str, set[str]] = {}
    instances: Counter[str] = Counter()
    for thing in room.things:
        for name, holders in _walk(thing, ()):
            if name in SKIP:
                continue
            if not holders:
                visible.add(name)
            for holder in set(holders):
                inside.setdefault(holder, set()).add(name)
        for inner, _ in thing.walk():
            if inner.is_open is not None:
                instances[slug(inner.name)] += 1
    return visible, inside, instances


def add_room(counts: TaskCounts, room: Room) -> None:
    """Count one look at a room into a task's counts."""
    where = slug(room.name)
    visible, inside, instances = sightings(room)
    counts.visits[where] = counts.visits.get(where, 0) + 1
    for name in visible:
        row = counts.seen.setdefault(name, {})
        row[where] = row.get(where, 0) + 1
    for holder, names in inside.items():
        for name in names:
            row = counts.inside.setdefault(name, {})
            row[holder] = row.get(holder, 0) + 1
            hidden = counts.hidden.setdefault(name, {})
            hidden[where] = hidden.get(where, 0) + 1
    for holder, n in instances.items():
        counts.instances[holder] = counts.instances.get(holder, 0) + n


def tour(step: Callable[[str], str]) -> list[Room]:
    """Every room reachable from the start through printed doors, looked at once each."""
    first = parse_room(step("look around"))
    if first is None:
        raise DataError("the ScienceWorld simulator printed no room for `look around`")
    rooms, queue = {first.name: first}, list(first.doors)
    while queue and len(rooms) < MAX_ROOMS:
        name = queue.pop(0)
        if name in rooms:
            continue
        step(f"teleport to {name}")
        room = parse_room(step("look around"))
        if room is None or room.name != name:
            continue
        rooms[name] = room
        queue.extend(d for d in room.doors if d not in rooms)
    return list(rooms.values())


def play(pairs: Sequence[tuple[object, int]], sim: object | None = None) -> dict[str, TaskCounts]:
    """Task id -> counts over the (task, variation) pairs, played in one simulator."""
    from llmdp.envs.scienceworld import jvm

    sim = sim or jvm.shared()
    tasks: dict[str, TaskCounts] = {}
    for task, index in pairs:
        sim.load(task.name, index, SIMPLIFICATIONS, False)  # type: ignore[attr-defined]
        counts = tasks.setdefault(task.id, TaskCounts())  # type: ignore[attr-defined]
        for room in tour(lambda command: str(sim.call("step", command))):  # type: ignore
            add_room(counts, room)
    return tasks


def chosen(split: str, per_task: int) -> list[tuple[object, int]]:
    """A split's (task, variation) pairs, at most ``per_task`` of each task, spread."""
    from llmdp.envs.scienceworld.games import split_variations

    by_task: dict[str, list] = {}
    for task, index in split_variations(split):
        by_task.setdefault(task.id, [task]).append(index)
    return [(row[0], index) for row in by_task.values() for index in spread(row[1:], per_task)]


def is_train(split: str) -> bool:
    from llmdp.envs.scienceworld.games import split_variations

    return all(index in task.fold("train") for task, index in split_variations(split))


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("scienceworld")
    except PackageNotFoundError:
        return "unknown"


def fit_prior(split: str, settings: str = "", out: Path | None = None, *,
              limit: int | None = None, force: bool = False) -> list[str]:
    """`llmdp prior fit --env scienceworld`: play the split's variations (``limit`` per task,
    default `PER_TASK`), count, and write the prior; the lines to print."""
    from llmdp.errors import ConfigError
    from llmdp.files import write_text_atomically
    from llmdp.sampling.location_prior import check_fit_split

    if settings:
        raise ConfigError(f"the scienceworld prior is always fitted with {SIMPLIFICATIONS} "
                          "(the same text, every container shown): drop --settings")
    check_fit_split(split, force, is_train=is_train(split))
    per_task = PER_TASK if limit is None else limit
    pairs = chosen(split, per_task)
    if not pairs:
        raise DataError(f"no variations to fit the scienceworld prior on in split {split!r}")
    tasks = play(pairs)
    source = {"split": split, "variations": {t.id: [] for t, _ in pairs},  # type: ignore
              "date": datetime.date.today().isoformat(), "scienceworld": _version(),
              "simplifications": SIMPLIFICATIONS, "per_task": per_task}
    for task, index in pairs:
        source["variations"][task.id].append(index)  # type: ignore[attr-defined]
    prior = ScienceWorldPrior(tasks, source)
    out = out or default_path()
    write_text_atomically(out, prior.to_json())
    looks = sum(sum(c.visits.values()) for c in tasks.values())
    return [f"wrote {out}: {len(prior.names)} names from {len(pairs)} {split} variations of "
            f"{len(tasks)} tasks ({looks} room looks)"]


def show_prior(item: str, scene: str | None = None, top: int = 10,
               file: str | None = None) -> Any:
    """`llmdp prior show --env scienceworld thermometer`: where the prior looks for a class
    (a name, or a kind: living, plant, animal, nonliving), over ``scene`` (comma-separated
    rooms and containers; default: every room and container class counted), pooled over tasks."""
    from rich.table import Table

    from llmdp.envs.scienceworld import priors

    prior = priors.load(file)
    cls = prior.class_of(slug(item))
    if scene:
        places = [slug(p) for p in scene.split(",") if p.strip()]
    else:
        places = sorted(prior.rooms) + sorted(prior.containers)
    weights = prior.weights(cls, {p: prior.class_of(p) for p in places})
    total = sum(weights.values()) or 1.0
    note = "" if prior.known(cls) else " (never counted: uniform)"
    table = Table(title=f"where to look for {cls}{note}")
    for column, justify in (("place", "left"), ("sort", "left"), ("weight", "right"),
                            ("P(here)", "right")):
        table.add_column(column, justify=justify)  # type: ignore[arg-type]
    for place, weight in sorted(weights.items(), key=lambda kv: (-kv[1], kv[0]))[:top]:
        sort = ("room" if place in prior.rooms else
                "container" if prior.class_of(place) in prior.containers else "unknown")
        table.add_row(place, sort, f"{weight:.3g}", f"{weight / total:.3g}")
    return table
