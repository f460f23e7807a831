"""A task family's share of the ScienceWorld agent, in one value the core reads.

The core (`domain_core`, `world`, `problem`, `commands`, `goals`) knows rooms, doors, finding,
carrying, containers, devices and focus. A family (the find tasks, heating, thermometers,
circuits, growing) adds its schemas, the facts its schemas read, the things its problems need,
what counts as news in an answer, how its plan steps are spelled as commands, and the goal
writers of its tasks. `families.FAMILIES` lists them; nothing in the core names one.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from llmdp.envs.scienceworld.domain_core import DomainPart

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.items import Item
    from llmdp.envs.scienceworld.problem import Builder
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

GoalWriter = Callable[[dict[str, str]], str]


def _no_facts(b: Builder, world: ScienceWorldModel) -> None:
    return None


def _no_slots(task_id: str, slots: Mapping[str, str]) -> dict[str, str]:
    return {}


def _nothing(world: ScienceWorldModel, item: Item) -> bool:
    return False


def _no_hints(world: ScienceWorldModel) -> dict[str, str]:
    return {}


def _no_stand_ins(world: ScienceWorldModel) -> dict[str, str]:
    return {}


def _no_news(world: ScienceWorldModel, action: Action, command: str, text: str) -> bool:
    return False


def _untold(world: ScienceWorldModel) -> None:
    return None


@dataclass(frozen=True)
class Family:
    """One family of tasks (see the module's docstring)."""

    name: str
    part: DomainPart = field(default_factory=lambda: DomainPart({}, ()))
    #: task id -> the goal writer of its task sentence's slots
    goals: Mapping[str, GoalWriter] = field(default_factory=dict)
    #: the init facts its schemas read, added to each problem
    facts: Callable[[Builder, ScienceWorldModel], None] = _no_facts
    #: whether a seen thing belongs in a problem besides what the goal names
    relevant: Callable[[ScienceWorldModel, Item], bool] = _nothing
    #: take in a step's answer (its own W, e.g. readings); True if it is news (replan)
    observe: Callable[[ScienceWorldModel, Action, str, str], bool] = _no_news
    #: plan step name -> (world, action) -> command
    spellings: Mapping[str, Callable[[ScienceWorldModel, Action], str]] = field(
        default_factory=dict)
    #: goal constant -> the room knowledge puts it in (a hint like the task sentence's)
    room_hints: Callable[[ScienceWorldModel], dict[str, str]] = _no_hints
    #: (task id, the sentence's slots) -> slots its sentence leaves unsaid but knowledge
    #: gives (the room its things are in on every train variation); the sentence's win
    known_slots: Callable[[str, Mapping[str, str]], dict[str, str]] = _no_slots
    #: goal constant -> the constant that stands for it while it is unseen and is no
    #: placeholder to look for: it is made, not found (the tap's water, `tap.TAP`)
    stand_ins: Callable[[ScienceWorldModel], dict[str, str]] = _no_stand_ins
    #: what the task sentence tells W before any look (4-x's box in the room it names), run
    #: after every observation
    told: Callable[[ScienceWorldModel], None] = _untold
    #: what its W starts as (`world.state[name]`)
    start_state: Callable[[], Any] = dict


def shipped_json(file_name: str, file_format: str | None = None) -> dict:
    """A family's shipped knowledge file (``data/<file_name>``); ValueError if it does not
    declare ``file_format`` (when one is given)."""
    from importlib import resources
    from json import loads

    path = resources.files("llmdp.envs.scienceworld").joinpath("data", file_name)
    data = loads(path.read_text(encoding="utf-8"))
    if file_format is not None and data.get("format") != file_format:
        raise ValueError(f"{path}: not the {file_format} file")
    return data
