"""The environment contract: what the agent core, samplers, selectors, runner and report may use.

One package per environment (`envs/alfworld/`, ...) provides an `Environment`: its games and
splits, its PDDL domain, one playable `GameEnv` per game, its world model (W and B) and the
translation between plan actions and the game's commands. Nothing outside the package looks
past this interface; `check_env` is its conformance test (in the spirit of Gymnasium's).

Results are Gymnasium-style: `Step.terminated` (won or lost), `Step.truncated` (the step limit)
and an ``info`` mapping; ``info["won"]`` and ``info["no_effect"]`` (the command changed
nothing, ALFWorld's "Nothing happens.") are always present.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar, Protocol

if TYPE_CHECKING:
    from llmdp.language.base import GoalPrompt
    from llmdp.pddl.domain import PlanningDomain
    from llmdp.pddl.goal import Goal
    from llmdp.pddl.model import Action
    from llmdp.world.base import WorldModel


@dataclass(frozen=True, order=True)
class Game:
    """One game: ``name`` is unique in its environment (e.g. ``split/task/trial``)."""

    name: str
    path: Path
    task_type: str

    @property
    def split(self) -> str:
        return self.name.split("/", 1)[0]


@dataclass(frozen=True)
class Reset:
    """The start of an episode: the first observation and the task sentence it holds."""

    text: str
    task: str
    admissible: tuple[str, ...]
    info: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Step:
    """What one command brought (Gymnasium's ``step`` results, plus the admissible commands)."""

    observation: str
    terminated: bool  # the game ended: won or lost
    truncated: bool  # the step limit ended it
    admissible: tuple[str, ...]
    steps: int
    info: Mapping[str, Any] = field(default_factory=dict)

    @property
    def won(self) -> bool:
        return bool(self.info.get("won"))

    @property
    def done(self) -> bool:
        """The episode is over (terminated or truncated)."""
        return self.terminated or self.truncated

    @property
    def score(self) -> float | None:
        """The game's score as a percentage of its maximum (``info["score"]`` out of
        ``info["max_score"]``), or None for a game that keeps no score."""
        return score_percent(self.info)

    @property
    def best_score(self) -> float | None:
        """The highest score the episode reached so far (TALES reports it), as a percentage;
        the score itself for a game that does not say (its best is then the running maximum
        `Episode.record_step` keeps)."""
        best = self.info.get("best_score", self.info.get("score"))
        return score_percent({**self.info, "score": best})

    @property
    def no_effect(self) -> bool:
        """The command did not apply (ALFWorld's "Nothing happens.")."""
        return bool(self.info.get("no_effect"))


def score_percent(info: Mapping[str, Any]) -> float | None:
    """``info``'s score out of 100, if it has a score and a positive maximum."""
    score, top = info.get("score"), info.get("max_score")
    numbers = all(isinstance(v, int | float) and not isinstance(v, bool) for v in (score, top))
    if not numbers or not (math.isfinite(score) and math.isfinite(top) and top > 0):  # type: ignore[arg-type, operator]
        return None
    return round(100.0 * score / top, 2)  # type: ignore[operator]


class GameEnv(Protocol):
    """One playable game: `reset()`, then `step(command)` until terminated or truncated."""

    game: Game
    step_limit: int
    walkthrough: tuple[str, ...]  # the expert's commands: for replay and tests, never for acting

    def reset(self) -> Reset: ...

    def step(self, command: str) -> Step: ...

    def close(self) -> None: ...


class Environment(ABC):
    """Everything one environment knows, behind one interface (`llmdp.registry.ENVIRONMENTS`)."""

    name: str = ""
    #: How tables and reports name it ("ALFWorld").
    title: str = ""
    #: Splits by name, and the one `llmdp eval` plays when none is given.
    splits: tuple[str, ...] = ()
    default_split: str = ""
    #: Task types in the order of the paper's table columns.
    task_types: tuple[str, ...] = ()
    #: Column groups of the tables: label -> its task types (labels other than the task
    #: types), in table order. The console's tables then give each group one column (the mean
    #: over its played task types) and a per-task table where the console is wide enough;
    #: summary.json and the HTML report give both. Default: none, each task type its own column.
    task_groups: ClassVar[Mapping[str, tuple[str, ...]]] = {}
    #: The tables give every task type a column, played or not (the paper's fixed columns);
    #: False: only the task types (and groups) the report's runs played.
    every_task_column: bool = True
    default_step_limit: int = 0  # each environment's own (`--step-limit`)
    #: A few commands in the game's own spelling, for `llmdp play`'s help.
    example_commands: tuple[str, ...] = ()
    #: Distributions whose versions a run records in its summary.json (provenance).
    packages: tuple[str, ...] = ()
    #: The engine memoises the game's internals and the goal translations (`--no-fast-engine`
    #: plays it as shipped): `llmdp bench eval` then also times the engine as shipped.
    memoised_engine: bool = False
    #: Games are generated when first used (`llmdp data` makes a split ahead of time).
    made_on_first_use: bool = False
    #: For `--help`: where its data folder is by default, and its `--settings` (if any).
    data_default: str = ""
    settings_help: str = ""
    #: How default run folder names start (None: the --env name and a dash).
    run_name_prefix: str | None = None
    #: Its Gymnasium id (`llmdp.gym` registers it), if it has one.
    gym_id: str = ""
    #: Its PDDL domains: PDDL name -> "module:attr" (planner workers find a pool's domain by
    #: its PDDL name in `llmdp.registry.DOMAINS`, made of the built-in environments' domains;
    #: a plugin registers its domain with an ``llmdp.domains`` entry point).
    domains: ClassVar[Mapping[str, str]] = {}

    @property
    def domain(self) -> PlanningDomain:
        """The PDDL domain plans are made in (default: the one of `domains`)."""
        from llmdp.errors import ConfigError
        from llmdp.registry import load

        if len(self.domains) != 1:
            raise ConfigError(f"the {self.name} environment states {len(self.domains)} PDDL "
                              "domains in Environment.domains: override Environment.domain")
        return load(next(iter(self.domains.values())))

    @abstractmethod
    def list_games(self, split: str, data: str | None = None, settings: str = "") -> list[Game]:
        """Every game of a split (for the environment's ``settings``, e.g. tw-cooking's preset),
        sorted by name; `DataError` naming the fix if unavailable."""

    def game_names(self, split: str, data: str | None = None,
                   settings: str = "") -> list[str] | None:
        """The names of a split's games (as `find_game` takes them), known without making or
        reading any game; None when only `list_games` knows them."""
        return None

    def list_split(self, split: str, data: str | None = None, settings: str = "") -> list[Game]:
        """Every game of a split by name, making none: an environment that generates its games
        lists the missing ones with ``task_type`` "" until `make_games` (default: `list_games`).
        """
        return self.list_games(split, data, settings)

    def make_games(self, games: Sequence[Game], data: str | None = None, settings: str = "",
                   workers: int | None = None) -> list[Game]:
        """Games of `list_split`, made where missing (with ``workers`` processes), with their
        task types; the default has nothing to make."""
        return list(games)

    @abstractmethod
    def data_folder(self, data: str | None = None) -> Path:
        """The resolved data folder (`--data`, else the environment's own default)."""

    @abstractmethod
    def find_game(self, game: str, data: str | None = None) -> Game:
        """A game by path, or by its name as results.jsonl records it; `DataError` if neither."""

    @abstractmethod
    def make(self, game: Game, *, step_limit: int | None = None,
             fast_engine: bool = True) -> GameEnv:
        """A playable game (reset it before the first step)."""

    @abstractmethod
    def new_world(self, reset: Reset, goal: Goal) -> WorldModel:
        """W and B at the start of an episode."""

    @abstractmethod
    def to_command(self, action: Action, world: WorldModel, admissible: Sequence[str]) -> str:
        """The game command for one plan step (the game's spelling quirks live here)."""

    @abstractmethod
    def to_action(self, command: str, world: WorldModel) -> Action | None:
        """The plan action a player's command stands for, or None (look, inventory, ...)."""

    @abstractmethod
    def offline_goal(self, task: str) -> str:
        """The offline language module's goal text for a task; `TaskParseError` if unreadable."""

    def task_type_of(self, task: str) -> str:
        """The task type of a task sentence, for a game that does not say."""
        return self.task_types[0] if self.task_types else ""

    def spell(self, constant: str) -> str:
        """The game's spelling of a PDDL constant (for reasons shown to people)."""
        return constant.replace("_", " ")

    def anchors_path(self) -> Path | None:
        """A JSON file of published agents' scores per task type (`report.anchors`), which
        the tables put beside a run's; None: nothing published to compare with."""
        return None

    # ----- optional parts: an environment without them refuses the options that need them -----

    def goal_prompt(self) -> GoalPrompt:
        """What the LLM goal writer is shown (``--language llm``)."""
        raise self._lacks("LLM goal prompt", "--language offline")

    def location_prior(self) -> Any:
        """The location prior of ``--sampler prior`` (a `sampling.prior.LocationModel`)."""
        raise self._lacks("location prior", "--sampler random")

    def react_examples(self) -> Mapping[str, Sequence[Any]]:
        """Task type -> ReAct's worked examples (each with ``game`` and ``messages()``)."""
        raise self._lacks("ReAct examples", "--agent llmdp")

    def react_opening(self, reset: Reset) -> str:
        """The first user message of a ReAct episode."""
        raise self._lacks("ReAct examples", "--agent llmdp")

    def read_command(self, text: str, reset: Reset) -> str | None:
        """A model's command in the game's spelling, or None if it is no game command."""
        raise self._lacks("ReAct examples", "--agent llmdp")

    def _lacks(self, what: str, instead: str) -> Exception:
        from llmdp.errors import ConfigError

        return ConfigError(f"the {self.name} environment has no {what}: use {instead}")

    # ----- data tools (`llmdp data`, `llmdp prior fit`): the defaults say there is none -----

    #: Shipped data files `llmdp data --rebuild NAME` remakes, each from train games only.
    rebuilds: tuple[str, ...] = ()

    def describe_data(self, split: str | None, data: str | None = None, settings: str = "",
                      workers: int | None = None) -> str:
        """`llmdp data`: make what is missing of ``split`` (if the environment makes its
        games), and one line saying what the data folder holds."""
        raise self._no_tool("describe_data", "games to make or check")

    def fit_prior(self, split: str, data: str | None = None, settings: str = "",
                  out: Path | None = None, *, alpha: float | None = None,
                  limit: int | None = None, force: bool = False) -> list[str]:
        """`llmdp prior fit`: the location prior of a split's games (train only, unless
        ``force``), written to ``out`` (default: the shipped file); the lines to print."""
        raise self._no_tool("fit_prior", "location prior to fit")

    def show_prior(self, item: str, scene: str | None = None, top: int = 10,
                   file: str | None = None) -> Any:
        """`llmdp prior show`: a table of where the prior (``file``, default the shipped one)
        looks for ``item`` in ``scene`` (comma-separated places; default one of each class)."""
        raise self._no_tool("show_prior", "location prior to show")

    def rebuild(self, name: str, data: str | None = None, out: Path | None = None,
                seed: int | None = None) -> list[str]:
        """`llmdp data --rebuild NAME`: remake one of `rebuilds` (default: over the shipped
        file) from train games; the lines to print."""
        from llmdp.errors import ConfigError

        if not self.rebuilds:
            raise self._no_tool("rebuild", "shipped data to rebuild")
        raise ConfigError(f"the {self.name} environment rebuilds no {name!r}: choose one of "
                          f"{', '.join(self.rebuilds)}")

    def _no_tool(self, method: str, what: str) -> Exception:
        from llmdp.errors import ConfigError

        have = [e.name for e in _environments() if provides(e, method)]
        which = f"{', '.join(have)} {'has' if len(have) == 1 else 'have'} one" if have else \
            "no environment has one"
        return ConfigError(f"the {self.name} environment has no {what}: {which}")


def _environments() -> list[Environment]:
    """Every registered environment that loads (a broken plugin is left out here)."""
    from llmdp.errors import ConfigError
    from llmdp.registry import ENVIRONMENTS

    out = []
    for name in ENVIRONMENTS.names():
        try:
            out.append(ENVIRONMENTS.get(name))
        except ConfigError:
            continue
    return out


def provides(environment: Environment, method: str) -> bool:
    """Whether ``environment`` has its own ``method`` (a data tool), not the contract's
    default that says it has none."""
    return getattr(type(environment), method, None) is not getattr(Environment, method)


def check_env(env: GameEnv, probe_command: str = "look") -> None:
    """Raise AssertionError where `env` breaks the contract the agents rely on."""
    start = env.reset()
    assert isinstance(start, Reset), "reset() must return a Reset"
    assert start.text and start.task, "reset() must give the first observation and the task"
    step = env.step(probe_command)
    assert isinstance(step, Step) and isinstance(step.observation, str)
    assert step.steps == 1 and not step.won and not step.done
    assert "won" in step.info and "no_effect" in step.info, "info must say won and no_effect"
    bad = env.step("fly to the moon")
    assert bad.no_effect, "an inapplicable command must report no_effect"
    while not bad.done:
        bad = env.step(probe_command)
    assert bad.truncated and not bad.terminated, "the step limit must truncate the episode"
    assert bad.steps == env.step_limit and not bad.won, "the step limit must end the episode"
    again = env.reset()
    assert again.task == start.task, "reset() must restart the same game"
