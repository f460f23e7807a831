"""ALFWorld behind the environment contract: `ENVIRONMENT` (``--env alfworld``, the default).

The package holds everything that knows ALFWorld's text: the game files and splits (`games`),
the TextWorld engine (`engine`, with its memoised internals), the PDDL domain (`domain`,
`planning`, `simulate`, `grounding`), the observation parser (`observe`), W and B (`world`,
`world_updates`, `looking`), action <-> command (`commands`, `names`), the offline goals and the
LLM's prompt (`goals`), the location prior (`priors`) and ReAct's examples (`react_examples`);
`data_tools` fits the prior and rebuilds the shipped files from train games.
Modules are imported when first needed, so naming the environment costs nothing.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar

from llmdp.envs.alfworld.games import TASK_TYPES
from llmdp.envs.contract import Environment, Game, GameEnv, Reset

if TYPE_CHECKING:
    from llmdp.language.base import GoalPrompt
    from llmdp.pddl.goal import Goal
    from llmdp.pddl.model import Action
    from llmdp.world.base import WorldModel


STEP_LIMIT = 50  # the paper's, and ALFWorld's own evaluation's


class Alfworld(Environment):
    """The ALFWorld text engine on the game files of `--data` (else $ALFWORLD_DATA)."""

    name = "alfworld"
    title = "ALFWorld"
    splits = ("valid_unseen", "valid_seen", "valid_train", "train")
    default_split = "valid_unseen"
    task_types = TASK_TYPES
    default_step_limit = STEP_LIMIT
    example_commands = ("go to fridge 1", "open fridge 1", "take egg 1 from countertop 1",
                        "move egg 1 to garbagecan 1", "heat egg 1 with microwave 1",
                        "use desklamp 1", "look", "inventory")
    packages = ("alfworld", "textworld", "tarski", "clingo")
    memoised_engine = True
    data_default = "$ALFWORLD_DATA, else ~/.cache/alfworld"
    run_name_prefix = ""  # the default environment's run folders are runs/<split>-...
    gym_id = "llmdp/ALFWorld-v0"
    domains: ClassVar[Mapping[str, str]] = {"alfred": "llmdp.envs.alfworld.planning:DOMAIN"}

    def list_games(self, split: str, data: str | None = None, settings: str = "") -> list[Game]:
        from llmdp.envs.alfworld.games import list_games
        from llmdp.errors import ConfigError

        if settings:
            raise ConfigError(f"ALFWorld has no settings (got --settings {settings!r}): its "
                              "games are the data folder's; drop --settings")
        return list_games(split, data)

    def game_names(self, split: str, data: str | None = None,
                   settings: str = "") -> list[str] | None:
        return [game.name for game in self.list_games(split, data, settings)]

    def data_folder(self, data: str | None = None) -> Path:
        from llmdp.envs.alfworld.games import resolve_data_dir

        return resolve_data_dir(data)

    def find_game(self, game: str, data: str | None = None) -> Game:
        from llmdp.envs.alfworld.games import find_game

        return find_game(game, data)

    def make(self, game: Game, *, step_limit: int | None = None,
             fast_engine: bool = True) -> GameEnv:
        from llmdp.envs.alfworld.engine import AlfworldEnv

        return AlfworldEnv(game, step_limit=step_limit or self.default_step_limit,
                           fast_engine=fast_engine)

    def new_world(self, reset: Reset, goal: Goal) -> WorldModel:
        from llmdp.envs.alfworld.world import WorldState

        world = WorldState.from_scene(reset.info.get("scene") or reset.text, goal)
        world.put_template = reset.info.get("put_template") or world.put_template
        return world

    def to_command(self, action: Action, world: WorldModel, admissible: Sequence[str]) -> str:
        from llmdp.envs.alfworld.commands import MOVE_TEMPLATE, to_sendable_command
        from llmdp.envs.alfworld.world import WorldState

        template = world.put_template if isinstance(world, WorldState) else MOVE_TEMPLATE
        return to_sendable_command(action, template, admissible)

    def to_action(self, command: str, world: WorldModel) -> Action | None:
        from llmdp.envs.alfworld.commands import to_action

        return to_action(command, world)  # type: ignore[arg-type]

    def spell(self, constant: str) -> str:
        from llmdp.envs.alfworld.names import to_alfworld

        return to_alfworld(constant)

    def offline_goal(self, task: str) -> str:
        from llmdp.envs.alfworld.goals import translate

        return translate(task)

    def goal_prompt(self) -> GoalPrompt:
        from llmdp.envs.alfworld.goals import FEW_SHOT, INSTRUCTIONS, TASK_PREFIX
        from llmdp.language.base import GoalPrompt

        return GoalPrompt(INSTRUCTIONS, FEW_SHOT, TASK_PREFIX)

    def location_prior(self) -> Any:
        from llmdp.envs.alfworld.priors import AlfworldPrior, load

        return AlfworldPrior(load())

    def task_type_of(self, task: str) -> str:
        from llmdp.envs.alfworld.react_examples import task_type_of_task

        return task_type_of_task(task)

    # ----- ReAct -----

    def react_examples(self) -> Mapping[str, Sequence[Any]]:
        from llmdp.envs.alfworld.react_examples import load_examples

        return load_examples()

    def react_opening(self, reset: Reset) -> str:
        from llmdp.envs.alfworld.react_examples import opening

        return opening(reset.info.get("scene", ""), reset.task)

    def read_command(self, text: str, reset: Reset) -> str | None:
        from llmdp.envs.alfworld.commands import MOVE_TEMPLATE, read_command

        return read_command(text, reset.info.get("put_template") or MOVE_TEMPLATE)

    # ----- data tools (`data_tools`) -----

    rebuilds = ("react-examples", "vocabulary", "planner-problems")

    def describe_data(self, split: str | None, data: str | None = None, settings: str = "",
                      workers: int | None = None) -> str:
        from llmdp.envs.alfworld.data_tools import describe

        return describe(split, data, settings, workers)

    def fit_prior(self, split: str, data: str | None = None, settings: str = "",
                  out: Path | None = None, *, alpha: float | None = None,
                  limit: int | None = None, force: bool = False) -> list[str]:
        from llmdp.envs.alfworld.data_tools import fit_prior

        return fit_prior(split, data, out, alpha=alpha, limit=limit, force=force)

    def show_prior(self, item: str, scene: str | None = None, top: int = 10,
                   file: str | None = None) -> Any:
        from llmdp.envs.alfworld.data_tools import show_prior

        return show_prior(item, scene, top, file)

    def rebuild(self, name: str, data: str | None = None, out: Path | None = None,
                seed: int | None = None) -> list[str]:
        from llmdp.envs.alfworld.data_tools import rebuild

        return rebuild(name, data, out, seed)


#: The one instance the registry hands out.
ENVIRONMENT = Alfworld()
