"""Make ``data/knowledge.json`` from the learner's probes (`knowledge_learn`): one entry per
thing name the game printed, its categories as the game answered them, the evidence, and the
rooms it was seen in. Only what a right or wrong ``focus on`` answered is a category; the
loader (`knowledge`) derives the rest (a non-living thing is no plant)."""

from __future__ import annotations

import datetime
import json
from collections import Counter, defaultdict
from collections.abc import Iterable
from typing import Any

from llmdp.envs.scienceworld.knowledge import (
    CATEGORIES,
    FORMAT,
    VERSION,
    base_name,
)
from llmdp.envs.scienceworld.knowledge_learn import FIND_TASKS, Probe, Sighting

BUILT_BY = "llmdp data --env scienceworld --rebuild knowledge"
#: The default plan: every train variation index (0-149) played once, by one of the four
#: tasks in turn (4-1 plays 0, 4, 8, ...; 4-2 plays 1, 5, 9, ...), so 150 different houses.
DEFAULT_STRIDE = 4


def default_plan(stride: int = DEFAULT_STRIDE, offset: int = 0) -> list[tuple[str, int]]:
    """Each find task's train variations ``index % stride == (offset + task's place) %
    stride``, tasks interleaved."""
    from llmdp.envs.scienceworld.games import BY_ID

    folds = {task_id: BY_ID[task_id].fold("train") for task_id in FIND_TASKS}
    places = {task_id: at for at, task_id in enumerate(FIND_TASKS)}
    plan = [(task_id, index) for index in range(0, max(len(f) for f in folds.values()))
            for task_id, fold in folds.items() if index in fold]
    return [(task_id, index) for task_id, index in plan
            if index % stride == (offset + places[task_id]) % stride]


def _version() -> str:
    try:
        from importlib.metadata import version

        return version("scienceworld")
    except Exception:  # the package's metadata may be missing
        return "unknown"


def _verdict(outcomes: Iterable[str]) -> bool | None:
    """True if only right answers, False if only wrong ones, else None (none or mixed)."""
    found = {outcome for outcome in outcomes if outcome in ("right", "wrong")}
    return None if len(found) != 1 else found == {"right"}


def _evidence(probe: Probe) -> dict[str, Any]:
    row: dict[str, Any] = {"task": probe.task_id, "variation": probe.variation,
                           "focus": probe.outcome, "score": [probe.before, probe.after]}
    if probe.command:
        row["as"] = probe.command  # the referent the game took for this name
    if probe.outcome == "unmatched":
        row["answer"] = probe.answer
    return row


def _things(probes: list[Probe], sightings: list[tuple[str, int, Sighting]]
            ) -> dict[str, dict[str, Any]]:
    rooms: dict[str, Counter[str]] = defaultdict(Counter)
    stages: dict[str, set[str]] = defaultdict(set)
    contained: dict[str, Counter[bool]] = defaultdict(Counter)
    for _, _, sighting in sightings:
        rooms[sighting.name][sighting.room] += 1
        contained[sighting.name][sighting.depth > 0] += 1
        if sighting.stage:
            stages[sighting.name].add(sighting.stage)
    things: dict[str, dict[str, Any]] = {}
    for name in sorted(rooms):
        mine = [p for p in probes if p.name == name]
        entry: dict[str, Any] = {"base": base_name(name)}
        for task_id, (_, category) in FIND_TASKS.items():
            entry[category] = _verdict(p.outcome for p in mine if p.task_id == task_id)
        entry["evidence"] = [_evidence(p) for p in mine]
        entry["rooms"] = dict(rooms[name].most_common())
        entry["in_something"] = contained[name][True]
        entry["loose"] = contained[name][False]
        if stages[name]:
            entry["stages"] = sorted(stages[name])
        things[name] = entry
    return things


def build(probes: list[Probe], sightings: list[tuple[str, int, Sighting]],
          plan: list[tuple[str, int]], seconds: float) -> dict[str, Any]:
    """The file's payload."""
    variations: dict[str, list[int]] = defaultdict(list)
    for task_id, index in plan:
        variations[task_id].append(index)
    source = {"built_by": BUILT_BY, "split": "train",
              "variations": {task_id: sorted(v) for task_id, v in variations.items()},
              "date": datetime.date.today().isoformat(), "scienceworld": _version(),
              "probes": len(probes), "seconds": round(seconds, 1),
              "method": "each thing a room description printed, focused on after a fresh "
                        "load of the same train variation: the score up is right, -100 "
                        "wrong, unchanged ignored; nothing but the game's answers is read"}
    return {"format": FORMAT, "version": VERSION, "source": source,
            "categories": list(CATEGORIES), "things": _things(probes, sightings)}


def to_json(payload: dict[str, Any]) -> str:
    return json.dumps(payload, indent=1, sort_keys=False) + "\n"
