"""ScienceWorld's games: one `Game` per (task, variation), in ScienceWorld's own folds.

A game's name is ``[<simplifications>/]<id>-<task>/var-<N>`` (``4-2-find-non-living-thing/
var-225``; ``easy/1-1-boil/var-21`` with ``--settings easy``), its task type the task's id
(``4-2``), so ``--limit`` spreads over tasks. The folds are those of ScienceWorld's
``PythonInterface.getSets``: a task's variations cut into four contiguous quarters of
``n // 4``; train = the first two, dev = the third, test = the rest. The variation counts below
are the simulator's (`tests/envs/scienceworld` checks them and the folds against the JVM), so
listing games needs no JVM.

Splits: ``train``, ``dev``, ``test``; a fold's tasks by id, topic or name
(``test:1-1,4-x,boil``); or chosen variations (``variations:4-2:225-229,231``, several tasks
joined by ``;``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from llmdp.envs.contract import Game
from llmdp.errors import ConfigError, DataError


@dataclass(frozen=True)
class Task:
    """One of the 30 tasks: its id (``1-1``), its simulator name and its variation count."""

    id: str
    name: str
    variations: int

    @property
    def topic(self) -> str:
        return self.id.split("-", 1)[0]

    def fold(self, split: str) -> range:
        """The variations of one fold (getSets' rule)."""
        quarter = self.variations // 4
        return {"train": range(0, 2 * quarter), "dev": range(2 * quarter, 3 * quarter),
                "test": range(3 * quarter, self.variations)}[split]


TASKS = tuple(Task(*row) for row in (
    ("1-1", "boil", 30), ("1-2", "melt", 30), ("1-3", "freeze", 30),
    ("1-4", "change-the-state-of-matter-of", 30), ("2-1", "use-thermometer", 540),
    ("2-2", "measure-melting-point-known-substance", 436),
    ("2-3", "measure-melting-point-unknown-substance", 300), ("3-1", "power-component", 20),
    ("3-2", "power-component-renewable-vs-nonrenewable-energy", 20),
    ("3-3", "test-conductivity", 900), ("3-4", "test-conductivity-of-unknown-substances", 600),
    ("4-1", "find-living-thing", 300), ("4-2", "find-non-living-thing", 300),
    ("4-3", "find-plant", 300), ("4-4", "find-animal", 300), ("5-1", "grow-plant", 126),
    ("5-2", "grow-fruit", 126), ("6-1", "chemistry-mix", 32),
    ("6-2", "chemistry-mix-paint-secondary-color", 36),
    ("6-3", "chemistry-mix-paint-tertiary-color", 36), ("7-1", "lifespan-longest-lived", 125),
    ("7-2", "lifespan-shortest-lived", 125),
    ("7-3", "lifespan-longest-lived-then-shortest-lived", 125),
    ("8-1", "identify-life-stages-1", 14), ("8-2", "identify-life-stages-2", 10),
    ("9-1", "inclined-plane-determine-angle", 168),
    ("9-2", "inclined-plane-friction-named-surfaces", 1386),
    ("9-3", "inclined-plane-friction-unnamed-surfaces", 162),
    ("10-1", "mendelian-genetics-known-plant", 120),
    ("10-2", "mendelian-genetics-unknown-plant", 480),
))
BY_ID = {task.id: task for task in TASKS}
BY_NAME = {task.name: task for task in TASKS}
TASK_TYPES = tuple(task.id for task in TASKS)
#: The tables' column groups: each topic's tasks (``4-x``: 4-1 ... 4-4), as `tasks_of` reads them.
TOPICS = {f"{topic}-x": tuple(t.id for t in TASKS if t.topic == topic)
          for topic in dict.fromkeys(t.topic for t in TASKS)}
FOLDS = ("train", "dev", "test")
VARIATIONS_PREFIX = "variations:"
SPLIT_HELP = ("train, dev or test (ScienceWorld's folds), a fold's tasks as test:1-1,4-x,boil, "
              "or variations:4-2:225-229,231")
#: What ``--settings`` may name (ScienceWorld's simplifications); ``easy`` only alone, as the
#: simulator expands it only then.
SIMPLIFICATIONS = ("teleportAction", "selfWateringFlowerPots", "openContainers", "openDoors",
                   "noElectricalAction")
EASY = "easy"
_ELECTRICAL = ("power-component", "conductivity")
_NAME = re.compile(r"(?:(?P<simple>[A-Za-z,]+)/)?(?P<id>\d+-\d+)-(?P<task>[a-z0-9-]+)"
                   r"/var-(?P<var>\d+)")
_RANGE = re.compile(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?")


@dataclass(frozen=True)
class Variation:
    """What one game is: the task, the variation and the simplifications it is played with."""

    task: Task
    index: int
    simplifications: str = ""

    @property
    def name(self) -> str:
        prefix = f"{self.simplifications}/" if self.simplifications else ""
        return f"{prefix}{self.task.id}-{self.task.name}/var-{self.index}"


def find_task(word: str) -> Task:
    """A task by id (``1-1``) or simulator name (``boil``); ConfigError naming the choices."""
    key = word.strip()
    task = BY_ID.get(key) or BY_NAME.get(key)
    if task is None:
        raise ConfigError(f"unknown ScienceWorld task {key!r}: name one by id (1-1 ... 10-2) "
                          "or name (boil, melt, find-living-thing, ...)")
    return task


def tasks_of(word: str) -> list[Task]:
    """The tasks a word names: an id, a name, or a whole topic (``4-x``)."""
    key = word.strip()
    if key.endswith("-x"):
        found = [task for task in TASKS if task.topic == key[:-2]]
        if not found:
            raise ConfigError(f"unknown ScienceWorld topic {key!r}: topics go from 1-x to 10-x")
        return found
    return [find_task(key)]


def check_simplifications(settings: str) -> str:
    """``--settings`` as the simulator's simplification string (ConfigError if unknown)."""
    text = settings.strip()
    if text in ("", EASY):
        return text
    parts = [part.strip() for part in text.split(",")]
    for part in parts:
        if part not in SIMPLIFICATIONS:
            more = " (easy only on its own)" if part == EASY else ""
            raise ConfigError(f"unknown ScienceWorld simplification {part!r}{more}: choose "
                              f"easy, or a comma list of {', '.join(SIMPLIFICATIONS)}")
    return ",".join(parts)


def split_variations(split: str) -> list[tuple[Task, int]]:
    """The (task, variation) pairs of a split, in task order; ConfigError naming the forms."""
    name = str(split).strip()
    if name.startswith(VARIATIONS_PREFIX):
        return _chosen_variations(name)
    fold, _, chosen = name.partition(":")
    if fold not in FOLDS:
        raise ConfigError(f"unknown ScienceWorld split {name!r}: choose {SPLIT_HELP}")
    tasks = list(TASKS)
    if chosen.strip():
        wanted = {task for word in chosen.split(",") if word.strip() for task in tasks_of(word)}
        tasks = [task for task in TASKS if task in wanted]
    return [(task, index) for task in tasks for index in task.fold(fold)]


def _chosen_variations(name: str) -> list[tuple[Task, int]]:
    pairs: set[tuple[str, int]] = set()
    for part in name[len(VARIATIONS_PREFIX):].split(";"):
        word, _, ranges = part.partition(":")
        task = find_task(word)
        for item in ranges.split(","):
            match = _RANGE.fullmatch(item)
            if not match:
                raise ConfigError(f"ScienceWorld split {name!r}: {item.strip()!r} is not a "
                                  "variation or a range; write variations:4-2:225-229,231")
            low, high = int(match[1]), int(match[2] or match[1])
            if low > high or high >= task.variations:
                raise ConfigError(f"ScienceWorld split {name!r}: task {task.id} has variations "
                                  f"0 to {task.variations - 1}, low to high (got "
                                  f"{item.strip()!r})")
            pairs.update((task.id, index) for index in range(low, high + 1))
    order = {task.id: at for at, task in enumerate(TASKS)}
    return [(BY_ID[tid], index) for tid, index in sorted(pairs, key=lambda p: (order[p[0]], p[1]))]


def jar_path() -> Path:
    """The simulator's jar (what plays every game), or a DataError naming the install."""
    try:
        from scienceworld.constants import JAR_PATH
    except ImportError as exc:
        raise DataError(f"the scienceworld package is missing ({exc}): install it with "
                        "`pip install scienceworld==1.2.3`") from None
    return Path(JAR_PATH)


def to_game(variation: Variation) -> Game:
    return Game(variation.name, jar_path(), variation.task.id)


def list_games(split: str, settings: str = "") -> list[Game]:
    """Every game of a split with the simplifications ``settings`` names, sorted by name."""
    simplifications = check_simplifications(settings)
    pairs = split_variations(split)
    if "noElectricalAction" in simplifications:
        electrical = sorted({t.id for t, _ in pairs if any(k in t.name for k in _ELECTRICAL)})
        if electrical:
            raise ConfigError(f"noElectricalAction removes the actions tasks "
                              f"{', '.join(electrical)} need: leave those tasks out or drop it")
    return sorted(to_game(Variation(task, index, simplifications)) for task, index in pairs)


def parse_name(game: str) -> Variation:
    """The variation a game's name stands for; DataError if it is no ScienceWorld game name."""
    match = _NAME.fullmatch(str(game).strip())
    fix = "name one like 4-2-find-non-living-thing/var-225 (or easy/1-1-boil/var-21)"
    if not match:
        raise DataError(f"ScienceWorld game {str(game)[:200]!r} is not a game name: {fix}")
    task = BY_ID.get(match["id"])
    if task is None or task.name != match["task"]:
        raise DataError(f"ScienceWorld game {game!r} names no task: {fix}")
    index = int(match["var"])
    if index >= task.variations:
        raise DataError(f"ScienceWorld game {game!r}: task {task.id} has variations 0 to "
                        f"{task.variations - 1}")
    try:
        simplifications = check_simplifications(match["simple"] or "")
    except ConfigError as exc:
        raise DataError(f"ScienceWorld game {game!r}: {exc}") from None
    return Variation(task, index, simplifications)


def find_game(game: str) -> Game:
    """A game by its name (as results.jsonl records it)."""
    return to_game(parse_name(game))
