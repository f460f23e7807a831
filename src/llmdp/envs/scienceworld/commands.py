"""Plan steps as ScienceWorld commands, and the answer to the game's ambiguity prompt.

A thing is named as the game names it now (``orange box``, ``water``); a room by its name. When
several things share a name the game asks which one is meant, listing each with where it is
(``0:\tfocus on water (in metal pot, in kitchen)``): the world model keeps that prompt, and the
same plan step is then answered with the number of the option for the thing the plan meant.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.families import FAMILIES
from llmdp.pddl.model import Action

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.world import ScienceWorldModel

#: The families' own: action name -> (world, action) -> command.
SPELLINGS: dict[str, Callable[[ScienceWorldModel, Action], str]] = {
    name: spelling for family in FAMILIES for name, spelling in family.spellings.items()}

_TEMPLATES = {
    "go": "go to {1}", "open-door": "open door to {1}", "teleport": "teleport to {1}",
    "find": "look around", "find-in": "look around", "look-around": "look around",
    "look-in": "look around",
    "open": "open {0}", "pick-up": "pick up {0}", "pick-up-from": "pick up {0}",
    "put": "move {0} to {1}", "put-answer": "move {0} to {1}", "move": "move {0} to {1}",
    "move-from": "move {0} to {2}", "move-answer": "move {0} to {1}",
    "move-answer-from": "move {0} to {2}", "put-carrier-answer": "move {1} to {2}",
    "activate": "activate {0}",
    "deactivate": "deactivate {0}", "focus": "focus on {0}", "focus-held": "focus on {0}",
}
_PLACE = re.compile(r"\(([^()]*)\)")


def spell(world: ScienceWorldModel, const: str) -> str:
    """The game's name for a constant: a thing's name, a room's name."""
    item = world.items.get(const)
    if item is not None:
        return item.name
    return world.room_name(const)


def to_command(world: ScienceWorldModel, action: Action) -> str:
    """The command for one plan step (a number when the game waits for one; a look first
    when the game did not understand the last command)."""
    if world.stale:  # the plan step is not sent: the world replans after this look
        world.looked_instead = True
        held = bool(action.args) and any(
            (item := world.items.get(a)) is not None and item.room is None for a in action.args)
        return "inventory" if held else "look around"
    if action.name in SPELLINGS:
        command = SPELLINGS[action.name](world, action)
    else:
        template = _TEMPLATES.get(action.name)
        if template is None:
            raise ValueError(f"no ScienceWorld command for plan step {action}")
        command = template.format(*(spell(world, a) for a in action.args))
    options = world.house.pending
    if options:
        asked = getattr(world, "asked", None)  # a replan may put another step first
        if asked is not None:
            action, command = asked
        return str(choose_option(world, action, command, options))
    return command


def choose_option(world: ScienceWorldModel, action: Action, command: str,
                  options: dict[int, str]) -> int:
    """The option of the ambiguity prompt that names the plan's things where W has them."""
    def score(text: str) -> tuple[int, int, int]:
        places = _PLACE.findall(text)
        hits = extra = 0
        for const, place in zip(action.args, places, strict=False):
            where = _where(world, const)
            hits += sum(1 for w in where if w in place)
            if where:  # places the option names that W does not have the thing in
                extra += sum(1 for part in place.split(", ")
                             if not any(w in part for w in where))
        return (int(text.startswith(command.split(" ", 1)[0])), hits, -extra)

    return max(sorted(options), key=lambda n: score(options[n]))


def _where(world: ScienceWorldModel, const: str) -> list[str]:
    item = world.items.get(const)
    if item is None:
        return []
    chain = [a.name for a in world.items.ancestors(const)]
    chain.append("inventory" if item.room is None else item.room)
    return chain
