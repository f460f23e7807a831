"""Hand-built problems of the six task types (imported by the planner tests)."""

from __future__ import annotations

from pathlib import Path

from llmdp.envs.alfworld.domain import type_facts
from llmdp.pddl.model import Atom, Problem
from tests.support.alfred import parse_goal

REPO = Path(__file__).resolve().parents[2]
SAVED_DIR = REPO / "benchmarks" / "planner_problems"

ROOM = {
    "bed_1": "bed", "cabinet_1": "cabinet", "cabinet_2": "cabinet", "countertop_1": "countertop",
    "countertop_2": "countertop", "desk_1": "desk", "diningtable_1": "diningtable",
    "drawer_1": "drawer", "fridge_1": "fridge", "garbagecan_1": "garbagecan",
    "microwave_1": "microwave", "shelf_1": "shelf", "sidetable_1": "sidetable",
    "sinkbasin_1": "sinkbasin",
    "alarmclock_1": "alarmclock", "apple_1": "apple", "cellphone_1": "cellphone",
    "cellphone_2": "cellphone", "desklamp_1": "desklamp", "knife_1": "knife", "mug_1": "mug",
    "plate_1": "plate",
}
WHERE = {"alarmclock_1": "shelf_1", "apple_1": "fridge_1", "cellphone_1": "bed_1",
         "cellphone_2": "drawer_1", "desklamp_1": "sidetable_1", "knife_1": "countertop_2",
         "mug_1": "countertop_1", "plate_1": "cabinet_1"}

TASKS = {
    "put": "(:goal (exists (?t - mug ?r - cabinet) (inReceptacle ?t ?r)))",
    "clean": "(:goal (exists (?t - plate ?r - diningtable) (and (inReceptacle ?t ?r) "
             "(isClean ?t))))",
    "heat": "(:goal (exists (?t - apple ?r - countertop) (and (inReceptacle ?t ?r) (isHot ?t))))",
    "cool": "(:goal (exists (?t - mug ?r - cabinet) (and (inReceptacle ?t ?r) (isCool ?t))))",
    "puttwo": "(:goal (exists (?t1 - cellphone ?t2 - cellphone ?r - desk) (and "
              "(inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r) (not (= ?t1 ?t2)))))",
    "examine": "(:goal (exists (?t - alarmclock ?l - desklamp) (and (examined ?t ?l) "
               "(holds ?t))))",
}


def room_problem(goal: str, *, extra: set[Atom] = frozenset(), drop: set[Atom] = frozenset(),
                 name: str = "room") -> Problem:
    """The hand-built room (all doors closed, agent nowhere yet) with ``goal``."""
    init = set(type_facts(ROOM.items()))
    init |= {Atom("inReceptacle", (o, r)) for o, r in WHERE.items()}
    init = (init - set(drop)) | set(extra)
    return Problem(name, tuple(sorted(ROOM.items())), frozenset(init), parse_goal(goal).formula)
