"""ScienceWorld's location prior: where each thing the game names is seen, learned on train.

Fitted by ``llmdp prior fit --env scienceworld`` (`prior_fit`) from what the game prints on
train variations: every room's ``look around``. Per task and per thing name (slugged, as the
agent's constants are: ``metal_pot``), it counts the room visits where the name was *visible*
(not inside an openable container: the cupboard, the fridge), and the instances of each
openable container class that held it. The counts ship as ``envs/scienceworld/data/priors.json``.

A place's weight for a class is a smoothed rate: for a room, the share of that room's visits
where the class was visible; for a container, the share of that container class's instances
that held it. The task's own counts come first, backed off to the counts pooled over all tasks,
backed off to the place's base rate (how likely any one counted name is there), so a place seen
rarely (6-x's paint cupboard) does not look likely for everything. A class never counted gets
the same weight everywhere (the uniform sampler's answer). A kind placeholder (``living_h1``,
``animal_h1``) aggregates the names of that kind, when a ``categories`` function (the knowledge
file's) says which names are of it; without one, kinds are unknown classes too.
"""

from __future__ import annotations

import json
import math
from collections import Counter
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import cache, cached_property
from importlib import resources
from pathlib import Path
from typing import Any

from llmdp.errors import DataError
from llmdp.versioned_json import read_versioned_json

FORMAT = "llmdp-scienceworld-priors"
VERSION = 1
FILE_NAME = "priors.json"
FIX = "rebuild it with `llmdp prior fit --env scienceworld --split train`"
ALPHA = 2.0  # pseudo-looks of the pooled rates, at the place's base rate (see `base`)
BETA = 4.0  # strength of the pooled rate in a task's own rate (pseudo-visits)
FLOOR = 1e-4  # no candidate place gets zero weight: every world keeps a chance
KINDS = ("living", "nonliving", "plant", "animal")
PLACEHOLDER_MARK = "_h"
#: What a categories function may return, by kind: a set of kinds, or kind -> True/False/None
#: (the knowledge file's ``non-living`` is read as ``nonliving``).
Categories = Callable[[str], Any]
TABLES = ("visits", "seen", "hidden", "instances", "inside")


@dataclass
class TaskCounts:
    """One task's counts (see the module docstring); names and places are slugged."""

    visits: dict[str, int] = field(default_factory=dict)  # room -> looks at it
    seen: dict[str, dict[str, int]] = field(default_factory=dict)  # name -> room -> looks
    hidden: dict[str, dict[str, int]] = field(default_factory=dict)  # ... in a container
    instances: dict[str, int] = field(default_factory=dict)  # container class -> instances
    inside: dict[str, dict[str, int]] = field(default_factory=dict)  # name -> container -> n

    def to_data(self) -> dict[str, Any]:
        return {name: _sorted(getattr(self, name)) for name in TABLES}

    @classmethod
    def from_data(cls, data: Mapping[str, Any]) -> TaskCounts:
        flat = {name: {str(k): int(v) for k, v in data[name].items()}
                for name in ("visits", "instances")}
        nested = {name: {str(t): {str(p): int(n) for p, n in c.items()}
                         for t, c in data[name].items()} for name in ("seen", "hidden", "inside")}
        return cls(**flat, **nested)


def _sorted(table: Mapping[str, Any]) -> dict[str, Any]:
    return {k: (_sorted(v) if isinstance(v, Mapping) else v) for k, v in sorted(table.items())}


def pool(tasks: Mapping[str, TaskCounts]) -> TaskCounts:
    """The counts of every task added up."""
    out = TaskCounts()
    for counts in tasks.values():
        for name in ("visits", "instances"):
            total = Counter(getattr(out, name))
            total.update(getattr(counts, name))
            setattr(out, name, dict(total))
        for name in ("seen", "hidden", "inside"):
            table = getattr(out, name)
            for thing, places in getattr(counts, name).items():
                row = Counter(table.get(thing, {}))
                row.update(places)
                table[thing] = dict(row)
    return out


def kinds_of(categories: Categories | None, name: str) -> frozenset[str]:
    """The kinds a categories function gives a name (a set, or kind -> True/False/None)."""
    if categories is None:
        return frozenset()
    answer = categories(name.replace("_", " "))
    if isinstance(answer, Mapping):
        answer = [k for k, v in answer.items() if v]
    return frozenset(str(k).replace("-", "") for k in answer or ())


@dataclass(frozen=True)
class ScienceWorldPrior:
    """Counts per task (task id -> `TaskCounts`), read by `weights` (a `LocationModel`)."""

    tasks: Mapping[str, TaskCounts]
    source: Mapping[str, Any] = field(default_factory=dict)
    categories: Categories | None = field(default=None, compare=False)

    @cached_property
    def pooled(self) -> TaskCounts:
        return pool(self.tasks)

    @cached_property
    def names(self) -> frozenset[str]:
        p = self.pooled
        return frozenset(p.seen) | frozenset(p.hidden) | frozenset(p.inside)

    @cached_property
    def base(self) -> dict[str, float]:
        """Place class -> the chance one counted name is there on a look (a room: visible;
        a container class: inside one instance)."""
        p, names = self.pooled, max(len(self.names), 1)
        out = {}
        for table, total in (("seen", p.visits), ("inside", p.instances)):
            hits: Counter[str] = Counter()
            for row in getattr(p, table).values():
                hits.update(row)
            out.update({place: hits[place] / (n * names) for place, n in total.items() if n})
        return out

    @cached_property
    def rooms(self) -> frozenset[str]:
        return frozenset(self.pooled.visits)

    @cached_property
    def containers(self) -> frozenset[str]:
        return frozenset(self.pooled.instances)

    def with_categories(self, categories: Categories | None) -> ScienceWorldPrior:
        return ScienceWorldPrior(self.tasks, self.source, categories)

    def class_of(self, name: str) -> str:
        """A placeholder's head (``thermometer_h1`` -> ``thermometer``), a duplicate's class
        (``drawer_2`` -> ``drawer``, when ``drawer`` is counted), else the name."""
        head, mark, tail = name.rpartition(PLACEHOLDER_MARK)
        if mark and tail.isdigit() and head:
            return head
        base, mark, tail = name.rpartition("_")
        if mark and tail.isdigit() and name not in self.containers | self.names \
                and base in self.containers | self.names:
            return base
        return name

    def kind_names(self, item: str) -> frozenset[str] | None:
        """For a kind class (``living``, ``animal_living``), the counted names of all its
        kinds; None if ``item`` is no kind class."""
        kinds = item.split("_")
        if not all(k in KINDS for k in kinds):
            return None
        if item not in self._kind_memo:
            self._kind_memo[item] = frozenset(
                n for n in self.names if set(kinds) <= kinds_of(self.categories, n))
        return self._kind_memo[item]

    @cached_property
    def _kind_memo(self) -> dict[str, frozenset[str]]:
        return {}

    def known(self, item: str) -> bool:
        """Whether the prior has counts for ``item`` (a name, or a kind with named members)."""
        members = self.kind_names(item)
        return bool(members) if members is not None else item in self.names

    def rate(self, item: str, place: str, task: str | None = None) -> float | None:
        """The smoothed rate of ``item`` at a place class (a room or a container class), the
        task's own counts backed off to the pooled ones; None for an unknown place."""
        if place in self.rooms:
            table, total = "seen", "visits"
        elif place in self.containers:
            table, total = "inside", "instances"
        else:
            return None
        pooled = _rate(self.pooled, table, total, item, place, self.kind_names(item))
        pooled = (pooled[0] + ALPHA * self.base.get(place, 0.0)) / (pooled[1] + ALPHA)
        counts = self.tasks.get(task or "")
        if counts is None:
            return pooled
        hits, looks = _rate(counts, table, total, item, place, self.kind_names(item))
        return (hits + BETA * pooled) / (looks + BETA)

    def weights(self, item: str, places: Mapping[str, str], world: object = None
                ) -> dict[str, float]:
        """Per-place weights (place -> its class) for ``item``: the rates, or 1.0 everywhere
        for a class never counted; a place class never counted gets the item's mean rate."""
        if not self.known(item):
            return {place: 1.0 for place in places}
        task = getattr(getattr(world, "task", None), "task_id", None)
        rates = {p: self.rate(item, self._place_class(p, c, world), task)
                 for p, c in places.items()}
        known = [r for r in rates.values() if r is not None]
        fallback = math.fsum(known) / len(known) if known else 1.0
        return {p: max(fallback if r is None else r, FLOOR) for p, r in rates.items()}

    def _place_class(self, place: str, cls: str, world: object) -> str:
        """The class as the world knows it (an item's name), else as the sampler gave it."""
        class_of = getattr(world, "class_of", None)
        if cls not in self.rooms | self.containers and callable(class_of):
            return str(class_of(place))
        return cls

    def goal_factor(self, goal: object) -> float:
        return 1.0

    def to_json(self) -> str:
        """The file's text: the header and source indented, then one line per table row."""
        head = {"format": FORMAT, "version": VERSION, "source": dict(self.source)}
        lines = [json.dumps(head, indent=1)[:-2] + ",", ' "tasks": {']
        for at, (task, counts) in enumerate(sorted(self.tasks.items())):
            lines.append(f"  {json.dumps(task)}: {{")
            data = counts.to_data()
            for i, name in enumerate(TABLES):
                rows = [f"    {json.dumps(k)}: {json.dumps(v, separators=(',', ':'))}"
                        for k, v in data[name].items()]
                end = "," if i < len(TABLES) - 1 else ""
                lines.append(f"   {json.dumps(name)}: {{" + ("\n" if rows else ""))
                lines[-1] += ",\n".join(rows) + ("\n   }" if rows else "}") + end
            lines.append("  }" + ("," if at < len(self.tasks) - 1 else ""))
        lines += [" }", "}"]
        return "\n".join(lines) + "\n"

    @classmethod
    def from_json(cls, text: str, where: str = "scienceworld prior",
                  categories: Categories | None = None) -> ScienceWorldPrior:
        data = read_versioned_json(text, where, format=FORMAT, version=VERSION, fix=FIX)
        try:
            tasks = {str(t): TaskCounts.from_data(c) for t, c in data["tasks"].items()}
            source = dict(data.get("source", {}))
        except (KeyError, TypeError, ValueError, AttributeError) as exc:
            raise DataError(f"{where} is malformed ({type(exc).__name__}: {exc}): {FIX}") from None
        return cls(tasks, source, categories)


def _rate(counts: TaskCounts, table: str, total: str, item: str, place: str,
          members: frozenset[str] | None) -> tuple[float, int]:
    """(hits, looks) of ``item`` at ``place`` in one set of counts; for a kind, the hits of
    any of its ``members``, taken as independent (1 - prod(1 - share))."""
    looks = getattr(counts, total).get(place, 0)
    rows = getattr(counts, table)
    if members is None:
        return float(rows.get(item, {}).get(place, 0)), looks
    if not looks:
        return 0.0, 0
    miss = math.prod(1.0 - min(rows.get(n, {}).get(place, 0) / looks, 1.0) for n in members)
    return looks * (1.0 - miss), looks


def default_path() -> Path:
    return Path(str(resources.files("llmdp.envs.scienceworld").joinpath("data", FILE_NAME)))


def shipped_categories() -> Categories | None:
    """The knowledge file's categories function, if this llmdp has one."""
    try:
        from llmdp.envs.scienceworld.knowledge import categories
    except ImportError:
        return None
    return categories


@cache
def read(path: str | None = None) -> ScienceWorldPrior:
    """The prior file at ``path`` (default: the shipped one), read once per process."""
    file = Path(path) if path else default_path()
    try:
        text = file.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise DataError(f"scienceworld prior {file} does not exist: {FIX}") from None
    return ScienceWorldPrior.from_json(text, where=f"scienceworld prior {file}")


def load(path: str | None = None, categories: Categories | None = None) -> ScienceWorldPrior:
    """The prior, with ``categories`` (default: the knowledge file's, if present); one per
    (file, categories), so its kind lists are worked out once per process."""
    return _with(path, categories or shipped_categories())


@cache
def _with(path: str | None, categories: Categories | None) -> ScienceWorldPrior:
    return read(path).with_categories(categories)
