"""Learn 7-1 / 7-2's lifespan tiers offline, from the game's answers on train variations only.

For each train variation of 7-1 (longest-lived) and 7-2 (shortest-lived) the learner goes
outside (the game's ``teleportAction`` option, to get there in one step), reads what the look
prints, and for every printed thing the find knowledge does not know to be a non-animal it
loads the variation afresh, goes outside and sends ``focus on <thing>``: the score going up
says the thing is the task's answer (7-1: the longest-lived, 7-2: the shortest-lived), -100 says
it is not. A name's tier is ``long`` if it was only ever right in 7-1 and never right in 7-2,
``short`` the other way round, ``mid`` if it was wrong in both and never right; anything mixed
stays undecided (no tier). Nothing but the game's answers is read: no object tree, no gold path,
no goal-progress text. Rebuilt by ``llmdp data --env scienceworld --rebuild lifespan``.
"""

from __future__ import annotations

import datetime
import json
from collections import defaultdict
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from llmdp.envs.scienceworld.knowledge import base_name, normal
from llmdp.envs.scienceworld.observe import parse_room

FORMAT = "llmdp-scienceworld-lifespan"
VERSION = 1
BUILT_BY = "llmdp data --env scienceworld --rebuild lifespan"
#: task id -> (simulator name, the tier a right focus proves)
TASKS = {"7-1": ("lifespan-longest-lived", "long"), "7-2": ("lifespan-shortest-lived", "short")}
TIERS = ("short", "mid", "long")  # shortest-lived first
ROOM = "outside"
FILE_NAME = "lifespan.json"


def default_path() -> Path:
    from importlib import resources

    return Path(str(resources.files("llmdp.envs.scienceworld").joinpath("data", FILE_NAME)))


def default_plan() -> list[tuple[str, int]]:
    """Every train variation of 7-1 and of 7-2."""
    from llmdp.envs.scienceworld.games import BY_ID

    return [(task_id, index) for task_id in TASKS for index in BY_ID[task_id].fold("train")]


def _score(sim: Any) -> int:
    return round(100 * float(sim.call("getScore")))


def _outside(sim: Any, task_id: str, variation: int) -> int:
    sim.load(TASKS[task_id][0], variation, "teleportAction", False)
    sim.call("step", f"teleport to {ROOM}")
    return _score(sim)


def candidates(look: str, is_animal: Callable[[str], bool | None]) -> list[str]:
    """The loose things a look printed that may be animals (all but known non-animals)."""
    room = parse_room(look)
    if room is None:
        return []
    return [normal(t.name) for t, depth in room.walk() if depth == 0
            and is_animal(t.name) is not False]


def probe_variation(sim: Any, task_id: str, variation: int,
                    is_animal: Callable[[str], bool | None]) -> dict[str, Any]:
    """One variation's look and a fresh-load focus on each candidate: name -> [before, after,
    answer]."""
    _outside(sim, task_id, variation)
    look = str(sim.call("freeActionLook"))
    answers: dict[str, list[Any]] = {}
    for name in candidates(look, is_animal):
        before = _outside(sim, task_id, variation)
        answer = str(sim.call("step", f"focus on {name}")).strip().splitlines()
        answers[name] = [before, _score(sim), answer[0][:120] if answer else ""]
    return {"task": task_id, "variation": variation, "names": list(answers),
            "focus": answers}


def learn(sim: Any, plan: Iterable[tuple[str, int]],
          log: Callable[[str], None] = lambda line: None) -> list[dict[str, Any]]:
    from llmdp.envs.scienceworld.knowledge import shipped

    knowledge = shipped()
    rows = []
    for task_id, variation in plan:
        row = probe_variation(sim, task_id, variation, knowledge.is_animal)
        rows.append(row)
        log(f"{task_id} var {variation}: " + ", ".join(
            f"{n} {a[1]}" for n, a in row["focus"].items()))
    return rows


def _tier(evidence: dict[str, dict[str, list[int]]]) -> str | None:
    right = {task for task, e in evidence.items() if e["right"]}
    wrong = {task for task, e in evidence.items() if e["wrong"]}
    if right == {"7-1"} and "7-1" not in wrong:
        return "long"
    if right == {"7-2"} and "7-2" not in wrong:
        return "short"
    if not right and wrong == set(TASKS):
        return "mid"
    return None


def build(rows: list[dict[str, Any]], seconds: float = 0.0) -> dict[str, Any]:
    """The file's payload: per base name its tier and the evidence (the variations where its
    focus scored and where it got -100, per task), and how many variations held one of each."""
    evidence: dict[str, dict[str, dict[str, list[int]]]] = defaultdict(
        lambda: {t: {"right": [], "wrong": []} for t in TASKS})
    printed: dict[str, set[str]] = defaultdict(set)
    for row in rows:
        for name, (before, after, _) in row["focus"].items():
            base = base_name(name)
            printed[base].add(name)
            outcome = "wrong" if after < 0 else "right" if after > before else None
            if outcome:
                evidence[base][row["task"]][outcome].append(row["variation"])
    animals = {base: {"tier": _tier(ev), "printed": sorted(printed[base]), "evidence": ev}
               for base, ev in sorted(evidence.items())}
    one_each = sum(1 for row in rows if sorted(
        animals[base_name(n)]["tier"] or "" for n in row["names"]) == sorted(TIERS))
    variations: dict[str, list[int]] = defaultdict(list)
    for row in rows:
        variations[row["task"]].append(row["variation"])
    source = {"built_by": BUILT_BY, "split": "train", "variations": dict(variations),
              "date": datetime.date.today().isoformat(), "probes": sum(
                  len(r["focus"]) for r in rows), "seconds": round(seconds, 1),
              "method": "each thing the outside look printed (but the find knowledge's "
                        "non-animals), focused on after a fresh load of the same train "
                        "variation (teleportAction option): the score up is right, -100 "
                        "wrong; 7-1 right only: long, 7-2 right only: short, wrong in both: mid",
              "one_of_each_tier": f"{one_each} of {len(rows)} variations"}
    return {"format": FORMAT, "version": VERSION, "source": source, "order": list(TIERS),
            "animals": animals}


def to_json(payload: dict[str, Any]) -> str:
    return json.dumps(payload, indent=1) + "\n"
