"""ScienceWorld behind the environment contract: `ENVIRONMENT` (``--env scienceworld``).

In progress: the games and folds (`games`), the simulator (`jvm`: one capped JVM per process)
and the playable variation (`engine`) work, so `llmdp replay` and `llmdp play` do; the
observation parser (`observe`) reads what the game prints, the task reader (`tasks`) its task
sentences, and `house` keeps the rooms, doors and inventory seen so far. The planning half (a
PDDL domain, W and B, offline goals) is not built yet: the agent's parts refuse with one line
saying so. ``--settings`` names ScienceWorld's simplifications (``easy`` is SwiftSage's).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar

from llmdp.envs.contract import Environment, Game, GameEnv, Reset
from llmdp.envs.scienceworld.games import TASK_TYPES, TOPICS

if TYPE_CHECKING:
    from llmdp.language.base import GoalPrompt
    from llmdp.pddl.goal import Goal
    from llmdp.pddl.model import Action
    from llmdp.world.base import WorldModel

STEP_LIMIT = 100  # TALES's protocol: 100 commands, free ones included
NOT_YET = ("the planning agent's ScienceWorld domain is not built yet: `llmdp replay --env "
           "scienceworld` and `llmdp play --env scienceworld` work")


class ScienceWorld(Environment):
    """ScienceWorld's 30 tasks, one game per (task, variation), in the simulator's folds."""

    name = "scienceworld"
    title = "ScienceWorld"
    splits = ("test", "dev", "train")
    default_split = "test"
    task_types = TASK_TYPES  # the task ids, 1-1 ... 10-2
    task_groups: ClassVar[Mapping[str, tuple[str, ...]]] = TOPICS  # 1-x: (1-1, ..., 1-4), ...
    every_task_column = False  # a run of 4-x alone: four task columns, not thirty
    default_step_limit = STEP_LIMIT
    example_commands = ("look around", "open door to kitchen", "go to kitchen",
                        "pick up thermometer", "focus on substance in metal pot",
                        "use thermometer on ice", "wait1", "inventory")
    packages = ("scienceworld", "py4j")

    domains: ClassVar[Mapping[str, str]] = {
        "scienceworld": "llmdp.envs.scienceworld.domain:DOMAIN"}

    def list_games(self, split: str, data: str | None = None, settings: str = "") -> list[Game]:
        from llmdp.envs.scienceworld.games import list_games

        self.data_folder(data)
        return list_games(split, settings)

    def data_folder(self, data: str | None = None) -> Path:
        """The simulator's package folder: ScienceWorld's games are made by its jar."""
        from llmdp.envs.scienceworld.games import jar_path
        from llmdp.errors import ConfigError

        folder = jar_path().parent.resolve()
        if data and Path(data).expanduser().resolve() != folder:
            raise ConfigError(f"ScienceWorld has no data folder (its games come from the "
                              f"scienceworld package, {folder}): drop --data")
        return folder

    def find_game(self, game: str, data: str | None = None) -> Game:
        from llmdp.envs.scienceworld.games import find_game

        return find_game(game)

    def make(self, game: Game, *, step_limit: int | None = None,
             fast_engine: bool = True) -> GameEnv:
        from llmdp.envs.scienceworld.engine import ScienceWorldEnv

        return ScienceWorldEnv(game, step_limit or self.default_step_limit)

    def task_type_of(self, task: str) -> str:
        """The task id a task sentence states (``4-1``), or "" if it is unreadable."""
        from llmdp.envs.scienceworld.tasks import read_task
        from llmdp.errors import TaskParseError

        try:
            return read_task(task).task_id
        except TaskParseError:
            return ""

    def new_world(self, reset: Reset, goal: Goal) -> WorldModel:
        from llmdp.envs.scienceworld.families.find import kinds_for
        from llmdp.envs.scienceworld.games import EASY
        from llmdp.envs.scienceworld.house_map import shipped_doors
        from llmdp.envs.scienceworld.tasks import read_task
        from llmdp.envs.scienceworld.world import ScienceWorldModel

        simplifications = str(reset.info.get("simplifications", ""))
        teleport = simplifications == EASY or "teleportAction" in simplifications.split(",")
        task = read_task(reset.task)
        world = ScienceWorldModel(goal, task, teleport=teleport,
                                  categories=kinds_for(task.task_id),
                                  house_map=shipped_doors())
        world.observe(reset.text)
        return world

    def to_command(self, action: Action, world: WorldModel, admissible: Sequence[str]) -> str:
        from llmdp.envs.scienceworld.commands import to_command

        return to_command(world, action)  # type: ignore[arg-type]

    def to_action(self, command: str, world: WorldModel) -> Action | None:
        return None

    def spell(self, constant: str) -> str:
        return constant.replace("_", " ")

    def offline_goal(self, task: str) -> str:
        from llmdp.envs.scienceworld.goals import translate

        return translate(task)

    def react_examples(self) -> Mapping[str, Sequence[Any]]:
        from llmdp.envs.scienceworld.react_examples import load_examples

        return load_examples(self.task_types)

    def react_opening(self, reset: Reset) -> str:
        return reset.text.strip()

    def read_command(self, text: str, reset: Reset) -> str | None:
        from llmdp.envs.scienceworld.react_examples import read_command

        return read_command(text)

    def goal_prompt(self) -> GoalPrompt:
        from llmdp.envs.scienceworld.llm_prompt import goal_prompt

        return goal_prompt()

    def describe_data(self, split: str | None, data: str | None = None, settings: str = "",
                      workers: int | None = None) -> str:
        """Nothing to make or download: the simulator makes each game; count the splits'."""
        from llmdp.errors import ConfigError

        if workers is not None:
            raise ConfigError("ScienceWorld's games are made by its simulator when played, not "
                              "ahead of time: drop --workers")
        folder = self.data_folder(data)
        counts = {name: len(self.list_games(name, data, settings))
                  for name in ([split] if split else self.splits)}
        listed = ", ".join(f"{name} {n} games" for name, n in counts.items())
        return (f"scienceworld: games are made by the simulator ({folder}) when played, "
                f"nothing to make; {listed}")

    def anchors_path(self) -> Path | None:
        """The published agents' per-task scores of the issues' tables (TALES 2025's o3 and
        gpt-4o, SwiftSage's `easy` runs), with their sources, in ``data/anchors.json``."""
        from importlib import resources

        return Path(str(resources.files("llmdp.envs.scienceworld") / "data" / "anchors.json"))

    def location_prior(self) -> Any:
        """The train-fitted prior of ``--sampler prior`` (`priors`), with the knowledge
        file's categories for kind placeholders when this llmdp has it."""
        from llmdp.envs.scienceworld.priors import load

        return load()

    def fit_prior(self, split: str, data: str | None = None, settings: str = "",
                  out: Path | None = None, *, alpha: float | None = None,
                  limit: int | None = None, force: bool = False) -> list[str]:
        """Play ``limit`` train variations per task (default 12, spread) and count where
        each printed name is (`prior_fit`); ``--alpha`` is not chosen here (fixed smoothing)."""
        from llmdp.envs.scienceworld.prior_fit import fit_prior
        from llmdp.errors import ConfigError

        self.data_folder(data)
        if alpha is not None:
            raise ConfigError("the scienceworld prior's smoothing is fixed: drop --alpha")
        return fit_prior(split, settings, out, limit=limit, force=force)

    def show_prior(self, item: str, scene: str | None = None, top: int = 10,
                   file: str | None = None) -> Any:
        from llmdp.envs.scienceworld.prior_fit import show_prior

        return show_prior(item, scene, top, file)

    rebuilds = ("knowledge", "react-examples", "house-map")

    def rebuild(self, name: str, data: str | None = None, out: Path | None = None,
                seed: int | None = None) -> list[str]:
        """Remake a shipped data file from train variations (`data_tools`): the find tasks'
        knowledge, or ReAct's worked examples."""
        from llmdp.envs.scienceworld.data_tools import rebuild

        return rebuild(name, data, out, seed)

    def _not_yet(self) -> Exception:
        from llmdp.errors import ConfigError

        return ConfigError(NOT_YET)


#: The one instance the registry hands out.
ENVIRONMENT = ScienceWorld()
