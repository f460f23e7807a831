"""The stages family's W and what it reads from the game's answers (see `stages`).

8-1: the task's animal is probed with ``look at <animal>`` (it prints the name it has now, "a
hatchling turtle"; a common toad prints as "a frog egg"); W keeps each probe with the time it was
made (aging units since the game started, ``data/stages.json``'s ``timing``) and the names
focused so far. A probed name is the next stage to focus only with certainty: the first one when
its stage word began every train animal's life (egg, baby) or the probe came before the first
stage can have ended; a later one when it differs from the last focused name and either train
animals went straight from the one stage word to the other (egg -> hatchling) or it was probed
within less than a stage of the last probe that still showed the focused name (no stage can have
passed unseen). 8-2: the pots' plants are read from the looks (``Item.stage``; "apple seed" is
the seed stage); their stage order is knowledge learned on train.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.families.base import shipped_json
from llmdp.envs.scienceworld.items import Item
from llmdp.envs.scienceworld.observe import ARTICLES, Kind, kind_of

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

NAME = "stages"
TASKS = ("8-1", "8-2")
MAX_STAGES = 4


@cache
def knowledge() -> dict:
    """The shipped knowledge (`data/stages.json`, with its source)."""
    return shipped_json("stages.json", "llmdp-scienceworld-stages-knowledge")


@dataclass
class Probe:
    """One ``look at <animal>`` answer: the name printed and when (aging units before it)."""

    name: str
    at: float


@dataclass
class Stages:
    """The stages family's W."""

    clock: float = 0.0  # aging units since the game started (commands weighed by `timing`)
    probes: list[Probe] = field(default_factory=list)
    fresh: bool = False  # nothing aged since the last probe
    after_focus: bool = False  # a stage was focused since the last probe
    focused: list[str] = field(default_factory=list)  # names focused, in order (8-1 and 8-2)
    since_look: float = 0.0  # aging units since the pots were last looked at (8-2)


def state(world: ScienceWorldModel) -> Stages:
    return world.state[NAME]


def active(world: ScienceWorldModel) -> bool:
    return world.task.task_id in TASKS


def stages_needed(world: ScienceWorldModel) -> int:
    if world.task.task_id == "8-1":
        return min(MAX_STAGES, int(world.task.slots.get("stages", "0") or 0))
    return len(knowledge()["plant_stages"])


def animal(world: ScienceWorldModel) -> str:
    return world.task.slots.get("animal", "")


def plant_word(world: ScienceWorldModel) -> str:
    return world.task.slots.get("plant", "")


# ----- time -----

def units(command: str, text: str) -> float:
    """How much a command aged the world (train measurements); refused ones do not."""
    weights = knowledge()["timing"]["units"]
    kind = kind_of(text)
    if kind in (Kind.UNKNOWN, Kind.AMBIGUOUS):
        return weights["refused"]
    verb = command.strip().lower()
    for key in ("wait1", "wait", "look at", "look around", "inventory"):
        if verb == key or (key == "look at" and verb.startswith("look at ")):
            return weights[key]
    return weights["other"]


# ----- 8-1: the animal's stage words -----

def _vocabulary() -> set[str]:
    known = knowledge()
    return {w for pair in known["animal_next"] for w in pair} | set(known["animal_first"])


def stage_word(world: ScienceWorldModel, name: str) -> str:
    """The stage word of a printed name: a stage word train animals printed, else the name
    without the task animal's words, else the whole name."""
    words = name.split()
    known = _vocabulary()
    hit = next((w for w in words if w in known), None)
    if hit is not None:
        return hit
    rest = [w for w in words if w not in animal(world).split()]
    return " ".join(rest) or name


def probe_name(text: str) -> str | None:
    """The name a ``look at`` printed ("a hatchling turtle" -> "hatchling turtle")."""
    line = text.strip()
    if not line or "\n" in line or not line.startswith(ARTICLES) or kind_of(line) is not Kind.OTHER:
        return None
    for article in ARTICLES:
        if line.startswith(article):
            return line[len(article):].strip().rstrip(".")
    return None


def _first_certain(world: ScienceWorldModel, probe: Probe) -> bool:
    timing, known = knowledge()["timing"], knowledge()
    word = stage_word(world, probe.name)
    later = {b for _, b in known["animal_next"]}
    if word in known["animal_first"]:
        return True
    return word not in later and probe.at <= timing["first_probe_max"]


def _next_certain(world: ScienceWorldModel, before: Probe, probe: Probe) -> bool:
    pair = [stage_word(world, before.name), stage_word(world, probe.name)]
    if pair in knowledge()["animal_next"]:
        return True
    return probe.at - before.at <= knowledge()["timing"]["gap_max"]


def shown_animal_stage(world: ScienceWorldModel) -> str | None:
    """The name to focus on now, if W is certain it is the next stage (see the docstring)."""
    st = state(world)
    if not st.probes or not st.fresh or len(st.focused) >= stages_needed(world):
        return None
    probe = st.probes[-1]
    if stage_word(world, probe.name) in knowledge()["not_goal_stages"]:
        return None
    if not st.focused:
        first = st.probes[0]
        return probe.name if first.name == probe.name and _first_certain(world, first) \
            else None
    last = st.focused[-1]
    if probe.name == last:
        return None
    before = next((p for p in reversed(st.probes[:-1]) if p.name == last), None)
    if before is None or any(p.name != last for p in st.probes[st.probes.index(before):-1]):
        return None
    return probe.name if _next_certain(world, before, probe) else None


def animal_lost(world: ScienceWorldModel) -> bool:
    """The probe shows a name that is not the focused stage and is not certainly the next: a
    stage passed unseen (or the animal died); no later focus can win, so none is planned."""
    st = state(world)
    if not st.probes or not st.fresh or len(st.focused) >= stages_needed(world):
        return False
    if st.focused and st.probes[-1].name == st.focused[-1]:
        return False
    return shown_animal_stage(world) is None


def wait_budget(world: ScienceWorldModel) -> float:
    """How long to let the animal age after its last probe before probing again. Right after
    a stage was focused: nearly a stage when train animals went on from its stage word (the
    next name is certain by that knowledge), else less than the gap that still makes the next
    name certain by time alone; otherwise (the name did not change yet) one ``wait1``."""
    st, timing = state(world), knowledge()["timing"]
    weights = timing["units"]
    if not st.after_focus or not st.focused:
        return weights["wait1"] + weights["look at"]
    word = stage_word(world, st.focused[-1])
    goes_on = any(a == word and b not in knowledge()["not_goal_stages"]
                  for a, b in knowledge()["animal_next"])
    return timing["stage_min"] + 1.0 if goes_on else timing["gap_max"]


def since_probe(world: ScienceWorldModel) -> float | None:
    st = state(world)
    return st.clock - st.probes[-1].at if st.probes else None


# ----- 8-2: the pots -----

def is_pot(item: Item) -> bool:
    return "flower pot" in item.name


def plant_of(world: ScienceWorldModel, pot: Item) -> Item | None:
    """The task's plant growing in a pot (its seed, or a tree printed with a stage)."""
    word = plant_word(world)
    for item in world.items:
        if item.parent == pot.const and word and word in item.name.split() and (
                item.stage is not None or item.name == f"{word} seed"):
            return item
    return None


def pot_stage(world: ScienceWorldModel, pot: Item) -> str | None:
    plant = plant_of(world, pot)
    if plant is None:
        return None
    stage = plant.stage or "seed"
    return stage if stage in knowledge()["plant_stages"] else None


# ----- answers -----

def observe(world: ScienceWorldModel, action: Action, command: str, text: str) -> bool:
    """Read one answer: True for news (a probe, a focus, a wait: the plan is made again)."""
    if not active(world):
        return False
    st = state(world)
    aged = units(command, text)
    st.clock += aged
    st.since_look += aged
    if aged:
        st.fresh = False
    kind = kind_of(text)
    if kind is Kind.ROOM:
        st.since_look = 0.0
    name = action.name
    if name.startswith("wait-stage") and command.startswith("look at "):
        probed = probe_name(text)
        if probed is not None:
            st.probes.append(Probe(probed, st.clock - aged))
            st.fresh, st.after_focus = True, False
        return True
    if name.startswith("focus-stage") and kind is Kind.FOCUS:
        st.focused.append(command.removeprefix("focus on ").strip())
        st.after_focus = True
        return True
    return name.startswith("wait-stage")
