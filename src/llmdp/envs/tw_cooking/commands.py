"""Plan actions <-> CookingWorld commands, both ways.

The game's own spellings (TextWorld's tw-cooking grammar): ``go north``, ``open fridge``,
``open sliding patio door``, ``take red potato`` (from the floor) or ``take red potato from
counter``, ``drop knife``, ``examine cookbook``, ``slice red potato with knife``, ``cook red
potato with oven``, ``prepare meal``, ``eat meal``. Names convert with `vocabulary.to_game`.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from llmdp.envs.tw_cooking.vocabulary import to_game, to_pddl
from llmdp.pddl.model import Action

if TYPE_CHECKING:
    from llmdp.envs.tw_cooking.world import KitchenWorld

CUT_VERB = {"sliced": "slice", "diced": "dice", "chopped": "chop"}
VERB_CUT = {v: k for k, v in CUT_VERB.items()}
HEAT_STYLE = {"oven": "roasted", "stove": "fried", "bbq": "grilled"}


def to_command(action: Action) -> str:
    """The game command for one plan step."""
    name, args = action.name, action.args
    if name in ("go", "go-through"):
        return f"go {args[1]}"
    if name in ("open-door", "open-container"):
        return f"open {to_game(args[-1] if name == 'open-door' else args[0])}"
    if name == "take-floor":
        return f"take {to_game(args[0])}"
    if name in ("take-supporter", "take-container"):
        return f"take {to_game(args[0])} from {to_game(args[1])}"
    if name in ("drop", "drop-spare"):
        return f"drop {to_game(args[0])}"
    if name.startswith("read-"):
        return f"examine {to_game(args[0])}"
    if name == "cut":
        return f"{CUT_VERB[args[1]]} {to_game(args[0])} with {to_game(args[2])}"
    if name == "cook":
        return f"cook {to_game(args[0])} with {to_game(args[2])}"
    if name.startswith("prepare-meal"):
        return "prepare meal"
    if name == "eat-meal":
        return "eat meal"
    if name == "look":
        return "look"
    if name == "check-inventory":
        return "inventory"
    raise ValueError(f"no tw-cooking command for plan action {action}")


_GO = re.compile(r"^(?:go )?(north|south|east|west)$")
_TAKE = re.compile(r"^take (.+?)(?: from (.+))?$")
_CUT = re.compile(r"^(slice|dice|chop) (.+) with (.+)$")
_COOK = re.compile(r"^cook (.+) with (.+)$")


def to_action(command: str, world: KitchenWorld) -> Action | None:
    """The plan action a player's command stands for, or None (look, inventory, ...)."""
    text = " ".join(command.lower().split())
    here = world.location or ""
    count = f"n{len(world.held)}"
    if m := _GO.match(text):
        exit_ = world.map.exits.get(here, {}).get(m[1])
        if exit_ is None:
            return None
        target = world.map.neighbour(here, m[1]) or f"frontier_{here}_{m[1]}"
        if exit_.door is None:
            return Action("go", (here, m[1], target))
        return Action("go-through", (here, m[1], target, exit_.door))
    if m := _CUT.match(text):
        return Action("cut", (to_pddl(m[2]), VERB_CUT[m[1]], to_pddl(m[3])))
    if m := _COOK.match(text):
        holder = to_pddl(m[2])
        return Action("cook", (to_pddl(m[1]), HEAT_STYLE.get(holder, "raw"), holder, here))
    if m := _TAKE.match(text):
        item, source = to_pddl(m[1]), to_pddl(m[2]) if m[2] else None
        more = f"n{len(world.held) + 1}"
        if source is None:
            return Action("take-floor", (item, here, count, more))
        kind = "take-container" if world.kinds.get(source) == "container" else "take-supporter"
        return Action(kind, (item, source, here, count, more))
    if text.startswith("drop "):
        return Action("drop", (to_pddl(text[5:]), here, count, f"n{max(len(world.held) - 1, 0)}"))
    if text.startswith("open "):
        return _open(to_pddl(text[5:]), world)
    if text in ("prepare meal", "eat meal"):
        return Action("eat-meal" if text == "eat meal" else "prepare-meal", ())
    if text in ("inventory", "i"):
        return Action("check-inventory", ())
    if text in ("examine cookbook", "read cookbook"):
        return Action("read-held", ("cookbook",))
    return None


def _open(name: str, world: KitchenWorld) -> Action | None:
    here = world.location or ""
    if name in world.holders:
        return Action("open-container", (name, here))
    for d, exit_ in world.map.exits.get(here, {}).items():
        if exit_.door == name:
            return Action("open-door", (here, d, name))
    return None
