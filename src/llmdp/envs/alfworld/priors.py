"""ALFWorld's location prior: scenes read from game files, task kinds, and the shipped file.

The model and its fitting math are generic (`llmdp.sampling.location_prior`); here is what
ALFWorld adds: a game's starting layout from its ``pddl_problem`` (``(:init`` only), the floor
plan a game is set in (held-out folds), how often a target starts in its goal receptacle's class
per task kind, and `AlfworldPrior`, the `LocationModel` the prior sampler uses.
"""

from __future__ import annotations

import re
from collections import Counter, defaultdict
from collections.abc import Mapping, Sequence
from dataclasses import replace
from functools import cache
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

from llmdp.envs.alfworld import vocabulary
from llmdp.errors import DataError
from llmdp.sampling.location_prior import FIX, LocationPrior, Scene, fit_counts

if TYPE_CHECKING:
    from llmdp.pddl.goal import Goal

FILE_NAME = "priors.json"

_RECEPTACLE = re.compile(r"\(receptacleType (\S+) (\w+)Type\)")
_OBJECT = re.compile(r"\(objectType (\S+) (\w+)Type\)")
_IN = re.compile(r"\(inReceptacle (\S+) (\S+)\)")


def parse_scene(pddl_problem: str) -> Scene:
    """The starting layout of one game from its ``pddl_problem`` init facts.

    Only the ``(:init`` section counts: the goal uses the same predicates over variables
    (``(inReceptacle ?o ?r)``, ``(receptacleType ?r ShelfType)``), and reading it would teach
    the prior that every target already sits in its goal receptacle.
    """
    start = pddl_problem.find("(:init")
    end = pddl_problem.find("(:goal", max(start, 0))
    if start < 0:
        raise DataError("a game's pddl_problem has no (:init section: restore the game file")
    init = pddl_problem[start:end if end >= 0 else None]
    receptacles = {n: c.lower() for n, c in _RECEPTACLE.findall(init) if not n.startswith("?")}
    objects = {n: c.lower() for n, c in _OBJECT.findall(init) if not n.startswith("?")}
    placed: dict[str, set[str]] = defaultdict(set)
    for obj, where in _IN.findall(init):
        # Receptacle classes also appear as objects; only items sitting in fixed receptacles count.
        if obj in objects and where in receptacles and objects[obj] not in _receptacle_classes():
            placed[objects[obj]].add(where)
    return Scene(receptacles, {cls: frozenset(rs) for cls, rs in placed.items()})


@cache
def _receptacle_classes() -> frozenset[str]:
    return vocabulary.receptacle_types()



def scene_group(game_name: str) -> str:
    """The floor plan a game is set in (``.../pick_and_place_simple-Mug-None-Desk-308/...``)."""
    task = game_name.rstrip("/").split("/")[-2] if "/" in game_name else game_name
    return task.rsplit("-", 1)[-1]


def fit(games: Sequence[tuple[str, str]], split: str, alpha: float | None = None
        ) -> LocationPrior:
    """Fit the prior on (game name, pddl_problem) pairs; alpha by grouped held-out likelihood."""
    scenes = [(name, parse_scene(problem)) for name, problem in games]
    prior = fit_counts(scenes, [scene_group(name) for name, _ in games], split, alpha)
    return replace(prior, goal_counts=count_goal_starts(prior, scenes))


# ----- the task's own receptacle -----


def goal_kind(goal_text: str, required: Mapping[str, int]) -> str:
    """The ALFWorld task type a goal expresses (put, puttwo, clean, heat, cool, examine)."""
    if "examined" in goal_text:
        return "examine"
    for predicate, kind in (("isClean", "clean"), ("isHot", "heat"), ("isCool", "cool")):
        if predicate in goal_text:
            return kind
    return "puttwo" if any(n >= 2 for n in required.values()) else "put"


def task_of(game_name: str) -> tuple[str, str, str] | None:
    """(task kind, target item class, goal receptacle class) from a game's folder name."""
    from llmdp.envs.alfworld.games import task_type_of

    parts = game_name.split("/")
    folder = parts[-2] if len(parts) >= 2 else game_name
    fields = folder.split("-")
    if len(fields) < 5:
        return None
    try:
        kind = task_type_of(folder)
    except DataError:
        return None
    target, place = fields[1].lower(), fields[-2].lower()
    if place not in vocabulary.receptacle_types():
        return None  # examine tasks name a lamp, not a place
    return kind, target, place


def count_goal_starts(
    prior: LocationPrior, games: Sequence[tuple[str, Scene]]
) -> dict[str, tuple[float, float]]:
    """Per task kind: goal-class instances holding a target at the start, observed and expected."""
    found: Counter[str] = Counter()
    expected: dict[str, float] = defaultdict(float)
    for name, scene in games:
        task = task_of(name)
        if task is None or task[1] not in scene.placed:
            continue
        kind, target, place = task
        goal_instances = [r for r, c in scene.receptacles.items() if c == place]
        found[kind] += sum(1 for r in goal_instances if r in scene.placed[target])
        expected[kind] += len(goal_instances) * prior.rate(target, place)
    return {k: (float(found[k]), round(expected[k], 3)) for k in expected}


# ----- the shipped file -----


def default_path() -> Path:
    """Where ``llmdp prior fit`` writes, and the sampler reads, the shipped prior."""
    return Path(str(resources.files("llmdp.envs.alfworld").joinpath("data", FILE_NAME)))


@cache
def load(path: str | None = None) -> LocationPrior:
    """The shipped prior (or the one at ``path``), read once per process."""
    file = Path(path) if path else default_path()
    try:
        text = file.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise DataError(f"location prior {file} does not exist: {FIX}") from None
    return LocationPrior.from_json(text, where=f"location prior {file}")


class AlfworldPrior:
    """The `LocationModel` of the prior sampler: the shipped rates, read with ALFWorld's names."""

    def __init__(self, prior: LocationPrior) -> None:
        self.prior = prior

    def class_of(self, name: str) -> str:
        return vocabulary.class_of(name)

    def weights(self, item: str, places: Mapping[str, str], world: object = None
                ) -> dict[str, float]:
        return self.prior.weights(item, places)

    def goal_factor(self, goal: Goal) -> float:
        return self.prior.goal_factor(goal_kind(goal.text, goal.required_items()))
