"""Realistic planning problems from ALFWorld train scenes, saved as PDDL for the planner benchmark.

A scene comes from a game file's own PDDL (receptacles, which open, what lies where), named the
way the text engine names things (``cabinet 3`` -> ``cabinet_3``, alfworld's Demangler scheme).
Problems are what the agent would plan on mid-episode: the receptacles, what it has seen so
far, unseen goal objects placed at sampled receptacles, and the paper's goal for the task type.

    llmdp data --env alfworld --rebuild planner-problems [--data DIR] [--out DIR]
"""

from __future__ import annotations

import json
import random
import re
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from llmdp.envs.alfworld.domain import type_facts
from llmdp.envs.alfworld.games import TASK_PREFIXES
from llmdp.envs.alfworld.planning import DOMAIN
from llmdp.errors import DataError
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Atom, Problem
from llmdp.pddl.printer import problem_text

TASK_TYPES = TASK_PREFIXES  # folder-name prefix -> task type, as the game lister reads it
_STATE = {"clean": "isClean", "heat": "isHot", "cool": "isCool"}


@dataclass(frozen=True)
class Scene:
    """A game's room in PDDL names: receptacle and item classes, openables, item locations."""

    game: str
    task_type: str
    target: str  # the class to move (or examine)
    place: str  # the receptacle class to put it in, or the light class for examine
    receptacles: dict[str, str]
    items: dict[str, str]
    openable: frozenset[str]
    location: dict[str, tuple[str, ...]]  # item -> receptacles (an item can sit on two)


def _base(entity_id: str) -> str:
    return entity_id.split("_bar_", 1)[0] + ("basin" if "basin" in entity_id else "")


def _demangled_names(ids: Iterable[str]) -> dict[str, str]:
    """alfworld's Demangler numbering (on the engine's lower-case ids): per class, the sorted
    ids count down from the class size."""
    lower = {i: i.lower() for i in ids}
    ordered = sorted(lower.values())
    counts = Counter(_base(i) for i in ordered)
    number = {}
    for i in ordered:
        number[i] = f"{_base(i)}_{counts[_base(i)]}"
        counts[_base(i)] -= 1
    return {i: number[low] for i, low in lower.items()}


def task_of(game_dir: str) -> tuple[str, str, str]:
    """``pick_heat_then_place_in_recep-Apple-None-CounterTop-30`` -> (heat, apple, countertop)."""
    kind, target, _, place, _ = game_dir.split("-")
    if kind not in TASK_TYPES:
        raise DataError(f"{game_dir} is not one of the six task types {sorted(TASK_TYPES)}")
    return TASK_TYPES[kind], target.lower(), place.lower()


def load_scene(game_file: Path, data_dir: Path | None = None) -> Scene:
    """Read one ``game.tw-pddl`` into a `Scene`."""
    problem = json.loads(game_file.read_text())["pddl_problem"]
    objects_part = problem[problem.index("(:objects"): problem.index("(:init")]
    init = problem[problem.index("(:init"): problem.index("(:goal")]
    ids = [m for m in re.findall(r"(\S+_bar_\S+) - (?:object|receptacle)", objects_part)]
    names = _demangled_names(ids)
    receptacles = {names[r]: t.lower() for r, t in
                   re.findall(r"\(receptacleType (\S+) (\w+)Type\)", init) if r in names}
    items = {names[o]: t.lower() for o, t in re.findall(r"\(objectType (\S+) (\w+)Type\)", init)
             if o in names and names[o] not in receptacles}
    location: dict[str, tuple[str, ...]] = {}
    for o, r in re.findall(r"\(inReceptacle (\S+) (\S+)\)", init):
        if o in names and r in names and names[o] in items:
            location[names[o]] = tuple(sorted({*location.get(names[o], ()), names[r]}))
    openable = frozenset(names[r] for r in re.findall(r"\(openable (\S+)\)", init) if r in names)
    game_dir = game_file.parent.parent.name
    task_type, target, place = task_of(game_dir)
    rel = str(game_file.relative_to(data_dir)) if data_dir else str(game_file)
    return Scene(rel, task_type, target, place, receptacles, items, openable, location)


def paper_goal(task_type: str, target: str, place: str) -> str:
    """The goal the paper's few-shot prompt gives for a task type."""
    if task_type == "examine":
        return (f"(:goal (exists (?t - {target} ?l - {place}) "
                f"(and (examined ?t ?l) (holds ?t))))")
    if task_type == "puttwo":
        return (f"(:goal (exists (?t1 - {target} ?t2 - {target} ?r - {place}) "
                f"(and (inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r) (not (= ?t1 ?t2)))))")
    if task_type == "put":
        return f"(:goal (exists (?t - {target} ?r - {place}) (inReceptacle ?t ?r)))"
    return (f"(:goal (exists (?t - {target} ?r - {place}) "
            f"(and (inReceptacle ?t ?r) ({_STATE[task_type]} ?t))))")


def full_problem(scene: Scene, name: str = "full") -> Problem:
    """The scene with everything known (what the game's own PDDL knows), and the paper's goal."""
    objects = {**scene.receptacles, **scene.items}
    init = set(type_facts(objects.items()))
    init = {a for a in init if a.predicate != "openable"}  # the game says which ones open
    init |= {Atom("openable", (r,)) for r in scene.openable}
    init |= {Atom("inReceptacle", (o, r)) for o, rs in scene.location.items() for r in rs}
    goal = parse_goal(paper_goal(scene.task_type, scene.target, scene.place), DOMAIN)
    return Problem(name, tuple(sorted(objects.items())), frozenset(init), goal.formula)


def _needed(scene: Scene) -> list[str]:
    classes = [scene.target] * (2 if scene.task_type == "puttwo" else 1)
    return classes + ([scene.place] if scene.task_type == "examine" else [])


def agent_view(scene: Scene, rng: random.Random, seen_fraction: float, *, name: str,
               holding: bool = False, drop: Iterable[str] = ()) -> Problem:
    """What the agent knows after seeing some receptacles, unseen goal objects sampled.

    Every receptacle and its intrinsic facts are known; the contents of a ``seen_fraction`` of
    them too (the openable ones among them are open, as the agent opened them to look). Each
    goal object not yet seen gets a placeholder placed at a random unseen receptacle.
    ``holding`` puts the agent at a goal object's receptacle with the object in hand.
    """
    receptacles = {r: c for r, c in scene.receptacles.items() if c not in set(drop)}
    order = sorted(receptacles)
    rng.shuffle(order)
    seen = set(order[: round(seen_fraction * len(order))])
    unseen = [r for r in sorted(receptacles) if r not in seen]
    # an item on two receptacles (a mug on the coffeemachine on the countertop) counts as
    # being on the first one the agent looked at
    location = {}
    for o in sorted(scene.items):
        places = [r for r in scene.location.get(o, ()) if r in seen]
        if places:
            location[o] = places[0]
    items = {o: scene.items[o] for o in location}
    for cls, count in Counter(_needed(scene)).items():
        have = sum(1 for c in items.values() if c == cls)
        for k in range(1, count - have + 1):
            if not unseen:
                break
            placeholder = f"{cls}_unseen{k}"
            items[placeholder] = cls
            location[placeholder] = rng.choice(unseen)
    objects = {**receptacles, **items}
    init = {a for a in type_facts(objects.items()) if a.predicate != "openable"}
    init |= {Atom("openable", (r,)) for r in scene.openable if r in receptacles}
    init |= {Atom("opened", (r,)) for r in seen if r in scene.openable}
    held = None
    if holding:
        candidates = sorted(o for o, c in items.items() if c == scene.target)
        if candidates:
            held = rng.choice(candidates)
            init.add(Atom("atReceptacleLocation", (location.pop(held),)))
            init.add(Atom("holds", (held,)))
    elif seen:
        init.add(Atom("atReceptacleLocation", (rng.choice(sorted(seen)),)))
    init |= {Atom("inReceptacle", (o, r)) for o, r in location.items()}
    goal = parse_goal(paper_goal(scene.task_type, scene.target, scene.place), DOMAIN)
    return Problem(name, tuple(sorted(objects.items())), frozenset(init), goal.formula)


def train_games(data_dir: Path) -> list[Path]:
    """The train split's game files, sorted; a `DataError` if the folder is not there."""
    games = sorted((data_dir / "json_2.1.1" / "train").glob("*/*/game.tw-pddl"))
    if not games:
        raise DataError(f"no train games under {data_dir}/json_2.1.1/train; set ALFWORLD_DATA")
    return games


def benchmark_problems(data_dir: Path, per_type: int = 9, seed: int = 3) -> list[tuple[str, str,
                                                                                       Problem]]:
    """(file stem, provenance comment, problem) for the saved benchmark set."""
    rng = random.Random(seed)
    by_type: dict[str, list[Path]] = {}
    for game in train_games(data_dir):
        by_type.setdefault(task_of(game.parent.parent.name)[0], []).append(game)
    out = []
    variants = [("start", 0.0, False), ("early", 0.25, False), ("mid", 0.5, False),
                ("late", 0.8, False), ("holding", 0.5, True)]
    for task_type in TASK_TYPES.values():
        games = by_type[task_type]
        picks = [games[(i * len(games)) // per_type] for i in range(per_type)]
        for i, game in enumerate(picks):
            scene = load_scene(game, data_dir)
            variant, fraction, holding = variants[i % len(variants)]
            stem = f"{task_type}-{i:02d}-{variant}"
            problem = agent_view(scene, rng, fraction, name=stem, holding=holding)
            out.append((stem, f"{scene.game}, {variant}: {fraction:.0%} of receptacles seen",
                        problem))
    out += _special_problems(data_dir, by_type, rng)
    return out


def _special_problems(data_dir: Path, by_type: dict[str, list[Path]],
                      rng: random.Random) -> list[tuple[str, str, Problem]]:
    """Problems whose status is known: already satisfied, and unsolvable in three ways."""
    out = []
    put = load_scene(by_type["put"][1], data_dir)
    full = full_problem(put, "satisfied-put")
    obj = next(o for o, c in sorted(put.items.items()) if c == put.target)
    goal_place = next(r for r, c in sorted(put.receptacles.items()) if c == put.place)
    init = {a for a in full.init if not (a.predicate == "inReceptacle" and a.args[0] == obj)}
    init.add(Atom("inReceptacle", (obj, goal_place)))
    out.append(("satisfied-put", f"{put.game}, the {obj} already on the {goal_place}",
                Problem("satisfied-put", full.objects, frozenset(init), full.goal)))
    clean = load_scene(by_type["clean"][2], data_dir)
    full = full_problem(clean, "satisfied-clean")
    obj = next(o for o, c in sorted(clean.items.items()) if c == clean.target)
    goal_place = next(r for r, c in sorted(clean.receptacles.items()) if c == clean.place)
    init = {a for a in full.init if not (a.predicate == "inReceptacle" and a.args[0] == obj)}
    init |= {Atom("inReceptacle", (obj, goal_place)), Atom("isClean", (obj,))}
    out.append(("satisfied-clean", f"{clean.game}, the {obj} already clean in place",
                Problem("satisfied-clean", full.objects, frozenset(init), full.goal)))
    heat = load_scene(by_type["heat"][3], data_dir)
    out.append(("unsolvable-no-microwave", f"{heat.game}, microwaves removed from the scene",
                agent_view(heat, rng, 0.5, name="unsolvable-no-microwave", drop=["microwave"])))
    two = load_scene(by_type["puttwo"][4], data_dir)
    one = full_problem(two, "unsolvable-one-of-two")
    extra = sorted(o for o, c in two.items.items() if c == two.target)[1:]
    objects = tuple(o for o in one.objects if o[0] not in extra)
    init = frozenset(a for a in one.init if not set(a.args) & set(extra))
    out.append(("unsolvable-one-of-two", f"{two.game}, only one {two.target} in the room",
                Problem("unsolvable-one-of-two", objects, init, one.goal)))
    small = {"countertop_1": "countertop", "fridge_1": "fridge", "microwave_1": "microwave",
             "cabinet_1": "cabinet", "sinkbasin_1": "sinkbasin"}
    hot_cold = parse_goal("(:goal (exists (?t - apple) (and (isHot ?t) (isCool ?t))))", DOMAIN)
    objects = tuple(sorted({**small, "apple_1": "apple"}.items()))
    init = type_facts(objects) | {Atom("inReceptacle", ("apple_1", "countertop_1"))}
    out.append(("unsolvable-hot-and-cold", "hand-made kitchen: heating undoes cooling and back",
                Problem("unsolvable-hot-and-cold", objects, init, hot_cold.formula)))
    return out


def write_problems(out_dir: Path, problems: list[tuple[str, str, Problem]]) -> None:
    """One ``<stem>.pddl`` per problem, with its provenance as a leading comment."""
    out_dir.mkdir(parents=True, exist_ok=True)
    for old in out_dir.glob("*.pddl"):
        old.unlink()
    for stem, note, problem in problems:
        (out_dir / f"{stem}.pddl").write_text(f"; {note}\n{problem_text(problem, DOMAIN)}")
