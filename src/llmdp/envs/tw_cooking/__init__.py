"""TextWorld's CookingWorld behind the environment contract: `ENVIRONMENT` (``--env tw-cooking``).

Games come from TextWorld's own generator (`generate`, by seed, cached under
``~/.cache/llmdp/tw-cooking/``), in splits of the hardest setting (`settings`, `games`); the
engine plays the .z8 (`engine`); the package also holds the PDDL domain (`domain`), the
observation parser (`observe`), W and B for a house not known at the start (`world`,
`house_map`, `world_updates`, `world_looks`, `problem`, `recipe_goal`), action <-> command
(`commands`), the offline recipe reader and the LLM's prompt (`goals`), the location prior
(`priors`) and ReAct's example (`react_examples`); `data_tools` makes splits ahead of time, fits
the prior and rebuilds the example from train seeds. The agent acts only on what the game says.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar

from llmdp.envs.contract import Environment, Game, GameEnv, Reset

if TYPE_CHECKING:
    from llmdp.language.base import GoalPrompt
    from llmdp.pddl.goal import Goal
    from llmdp.pddl.model import Action
    from llmdp.world.base import WorldModel

STEP_LIMIT = 100  # the anchor's turn limit for this benchmark


class TwCooking(Environment):
    """CookingWorld games made by TextWorld's generator, by seed and settings."""

    name = "tw-cooking"
    title = "TextWorld's CookingWorld"
    splits = ("test", "dev", "train")
    default_split = "test"
    task_types = ("kitchen", "1 room", "2 rooms", "3 rooms")
    default_step_limit = STEP_LIMIT
    example_commands = ("go north", "open fiberglass door", "examine cookbook",
                        "take red potato from fridge", "slice red potato with knife",
                        "cook red potato with oven", "prepare meal", "eat meal", "look",
                        "inventory")
    data_default = "$LLMDP_TW_COOKING, else ~/.cache/llmdp/tw-cooking"
    settings_help = ("hard, the default, medium, small, or e.g. "
                     "recipe=2,take=1,go=6,open,cook,cut,drop")
    gym_id = "llmdp/TWCooking-v0"
    domains: ClassVar[Mapping[str, str]] = {"tw-cooking": "llmdp.envs.tw_cooking.domain:DOMAIN"}

    def list_games(self, split: str, data: str | None = None, settings: str = "") -> list[Game]:
        from llmdp.envs.tw_cooking.games import list_games
        from llmdp.envs.tw_cooking.settings import DEFAULT_PRESET

        return list_games(split, data, settings or DEFAULT_PRESET)

    made_on_first_use = True

    def game_names(self, split: str, data: str | None = None,
                   settings: str = "") -> list[str] | None:
        from llmdp.envs.tw_cooking.settings import (
            DEFAULT_PRESET,
            parse_settings,
            settings_name,
            split_seeds,
        )

        name = settings_name(parse_settings(settings or DEFAULT_PRESET))
        return [f"{name}/seed-{seed}" for seed in split_seeds(split)]

    def list_split(self, split: str, data: str | None = None, settings: str = "") -> list[Game]:
        from llmdp.envs.tw_cooking.games import list_split
        from llmdp.envs.tw_cooking.settings import DEFAULT_PRESET

        return list_split(split, data, settings or DEFAULT_PRESET)

    def make_games(self, games: Sequence[Game], data: str | None = None, settings: str = "",
                   workers: int | None = None) -> list[Game]:
        from llmdp.envs.tw_cooking.games import make_games
        from llmdp.envs.tw_cooking.settings import DEFAULT_PRESET

        return make_games(games, data, settings or DEFAULT_PRESET, workers=workers)

    def data_folder(self, data: str | None = None) -> Path:
        from llmdp.envs.tw_cooking.games import data_folder

        return data_folder(data)

    def find_game(self, game: str, data: str | None = None) -> Game:
        from llmdp.envs.tw_cooking.games import find_game

        return find_game(game, data)

    def make(self, game: Game, *, step_limit: int | None = None,
             fast_engine: bool = True) -> GameEnv:
        from llmdp.envs.tw_cooking.engine import CookingEnv

        return CookingEnv(game, step_limit=step_limit or self.default_step_limit)

    def new_world(self, reset: Reset, goal: Goal) -> WorldModel:
        from llmdp.envs.tw_cooking.world import KitchenWorld

        world = KitchenWorld(goal, capacity_rule=bool(reset.info.get("limited_inventory", True)))
        world.observe(reset.text, "")
        return world

    def to_command(self, action: Action, world: WorldModel, admissible: Sequence[str]) -> str:
        from llmdp.envs.tw_cooking.commands import to_command

        return to_command(action)

    def to_action(self, command: str, world: WorldModel) -> Action | None:
        from llmdp.envs.tw_cooking.commands import to_action

        return to_action(command, world)  # type: ignore[arg-type]

    def spell(self, constant: str) -> str:
        from llmdp.envs.tw_cooking.vocabulary import to_game

        return to_game(constant)

    def offline_goal(self, task: str) -> str:
        from llmdp.envs.tw_cooking.goals import translate

        return translate(task)

    def goal_prompt(self) -> GoalPrompt:
        from llmdp.envs.tw_cooking.goals import FEW_SHOT, INSTRUCTIONS
        from llmdp.language.base import GoalPrompt

        return GoalPrompt(INSTRUCTIONS, FEW_SHOT)

    def location_prior(self) -> Any:
        from llmdp.envs.tw_cooking.priors import load

        return load()

    def task_type_of(self, task: str) -> str:
        return self.task_types[0]

    def react_examples(self) -> Mapping[str, Sequence[Any]]:
        from llmdp.envs.tw_cooking.react_examples import load_examples

        return load_examples(self.task_types)

    def react_opening(self, reset: Reset) -> str:
        return reset.text.strip()

    def read_command(self, text: str, reset: Reset) -> str | None:
        from llmdp.envs.tw_cooking.react_examples import read_command

        return read_command(text)

    # ----- data tools (`data_tools`) -----

    rebuilds = ("react-examples",)

    def describe_data(self, split: str | None, data: str | None = None, settings: str = "",
                      workers: int | None = None) -> str:
        from llmdp.envs.tw_cooking.data_tools import describe

        return describe(split, data, settings, workers)

    def fit_prior(self, split: str, data: str | None = None, settings: str = "",
                  out: Path | None = None, *, alpha: float | None = None,
                  limit: int | None = None, force: bool = False) -> list[str]:
        from llmdp.envs.tw_cooking.data_tools import fit_prior

        return fit_prior(split, data, settings, out, limit=limit, force=force)

    def rebuild(self, name: str, data: str | None = None, out: Path | None = None,
                seed: int | None = None) -> list[str]:
        from llmdp.envs.tw_cooking.data_tools import rebuild

        return rebuild(name, data, out, seed)


#: The one instance the registry hands out.
ENVIRONMENT = TwCooking()
