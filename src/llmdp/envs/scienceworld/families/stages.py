"""Topic 8, life stages: focus on the life stages of an animal (8-1) or of a fruit plant in the
pots outside (8-2), earliest to latest. A focus out of order, or on a stage already gone, loses
the game; a focus spelled with the stage ("focus on hatchling turtle", "focus on apple tree in
the adult stage in self watering flower pot 6") is refused harmlessly when the thing is no
longer in that stage. W and the answers are in `stages_observe`; the stage order, the stage
words and the clock are knowledge learned on train variations (``data/stages.json``).

Schemas: ``focus-stage-k ?x ?r`` (the k-th stage, once the (k-1)-th was focused, on a thing
W shows in stage k: ``shows-k``) and the time effect ``wait-stage-k ?x ?r`` (stage k comes) on
a thing that may still show stage k (``may-show-k``: stages only go on; an animal whose probe
shows that a stage passed unseen shows none, so a lost game ends instead of waiting to the
step limit), spelled by the waiting protocol: 8-1 probes the animal with ``look at <animal>``
and waits ``wait``/``wait1`` between probes; 8-2 waits ``wait1`` and looks around. Every such
step is news: the plan is made again from what the game printed, so no focus follows a wait unseen.
8-1's animal is ``stage_animal``, in the room knowledge puts it (outside on every train
variation); 8-2's pots, until seen, are a placeholder outside (the task sentence's room).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.domain_core import DomainPart
from llmdp.envs.scienceworld.families.base import Family
from llmdp.envs.scienceworld.families.grow import teleport_to
from llmdp.envs.scienceworld.families.stages_observe import (
    MAX_STAGES,
    NAME,
    Stages,
    active,
    animal,
    animal_lost,
    is_pot,
    knowledge,
    observe,
    plant_of,
    pot_stage,
    shown_animal_stage,
    since_probe,
    state,
    wait_budget,
)
from llmdp.envs.scienceworld.items import slug
from llmdp.pddl.strips import Schema, lits

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.items import Item
    from llmdp.envs.scienceworld.problem import Builder
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

T, R = "thing", "room"
ANIMAL = "stage_animal"
KS = range(1, MAX_STAGES + 1)
SIGNATURES: dict[str, tuple[str, ...]] = {
    "stage-target": (T,), **{f"shows-{k}": (T,) for k in KS},
    **{f"may-show-{k}": (T,) for k in KS}, **{f"stage-done-{k}": () for k in KS},
}


def _schemas() -> tuple[Schema, ...]:
    out = []
    here = ("at ?r", "in-room ?x ?r", "stage-target ?x")
    for k in KS:
        before = (f"stage-done-{k - 1}",) if k > 1 else ()
        out.append(Schema(f"focus-stage-{k}", (("?x", T), ("?r", R)),
                          lits(*here, f"shows-{k} ?x", *before, f"not stage-done-{k}"),
                          add=lits(f"stage-done-{k}")))
        out.append(Schema(f"wait-stage-{k}", (("?x", T), ("?r", R)),
                          lits(*here, *before, f"not stage-done-{k}", f"may-show-{k} ?x",
                               f"not shows-{k} ?x"),
                          add=lits(f"shows-{k} ?x")))
    return tuple(out)


PART = DomainPart(SIGNATURES, _schemas(), tuple(f"stage-done-{k}" for k in KS))


def _writer(slots: dict[str, str]) -> str:
    if "animal" in slots:
        n = min(MAX_STAGES, int(slots.get("stages", "0") or 0))
    else:
        n = len(knowledge()["plant_stages"])
    return "(:goal (and " + " ".join(f"(stage-done-{k})" for k in range(1, n + 1)) + "))"


def _known_slots(task_id: str, slots) -> dict[str, str]:
    room = knowledge()["rooms"].get(task_id)
    return {"room": room} if room and "room" not in slots else {}


# ----- facts -----

def _room(b: Builder, world: ScienceWorldModel) -> str:
    room = slug(world.task.slots.get("room", "outside"))
    teleport_to(b, world, room)
    b.objects.setdefault(room, "room")
    return room


def _done(b: Builder, world: ScienceWorldModel) -> int:
    done = len(state(world).focused)
    for k in range(1, done + 1):
        b.add(f"stage-done-{k}")
    return done


def _animal_facts(b: Builder, world: ScienceWorldModel) -> None:
    room, done = _room(b, world), _done(b, world)
    b.objects[ANIMAL] = "thing"
    b.add("stage-target", ANIMAL)
    if not animal_lost(world):  # a stage passed unseen: no later focus can win
        for later in range(done + 1, MAX_STAGES + 1):
            b.add(f"may-show-{later}", ANIMAL)
    if room in {slug(r) for r in world.known_rooms()} or world.teleport \
            or world.location == room:
        b.add("in-room", ANIMAL, room)
    else:  # the room is not known yet: behind the rooms never looked at
        for other in sorted(world.unlooked_rooms()):
            b.add("hidden-in-room", ANIMAL, other)
    if shown_animal_stage(world) is not None and done < MAX_STAGES:
        b.add(f"shows-{done + 1}", ANIMAL)


def _pot_facts(b: Builder, world: ScienceWorldModel) -> None:
    room, done = _room(b, world), _done(b, world)
    order = knowledge()["plant_stages"]
    pots = [i for i in world.items if is_pot(i) and i.const in b.objects]
    for pot in pots:
        stage = pot_stage(world, pot)
        if stage is None:
            continue
        b.add("stage-target", pot.const)
        k = order.index(stage) + 1
        if k > done:
            b.add(f"shows-{k}", pot.const)
        for later in range(max(k, done + 1), MAX_STAGES + 1):  # stages only go on: a plant
            b.add(f"may-show-{later}", pot.const)  # past stage k never shows it again
    if not any(is_pot(i) for i in world.items):  # not seen yet: looked for where the task says
        ph = f"{slug(world.task.slots.get('plant', 'plant'))}_pot_h1"
        b.objects[ph] = "thing"
        b.add("stage-target", ph)
        b.add("hidden-in-room", ph, room)
        b.add(f"shows-{done + 1}", ph)
        for later in range(done + 1, MAX_STAGES + 1):
            b.add(f"may-show-{later}", ph)


def facts(b: Builder, world: ScienceWorldModel) -> None:
    if not active(world):
        return
    if world.task.task_id == "8-1":
        _animal_facts(b, world)
    else:
        _pot_facts(b, world)


def relevant(world: ScienceWorldModel, item: Item) -> bool:
    return world.task.task_id == "8-2" and is_pot(item) and pot_stage(world, item) is not None


# ----- commands -----

def _focus(world: ScienceWorldModel, action: Action) -> str:
    if world.task.task_id == "8-1":
        shown = shown_animal_stage(world)  # never a bare "focus on <animal>"
        return f"focus on {shown}" if shown else f"look at {animal(world)}"
    pot = world.items.get(action.args[0])
    plant = plant_of(world, pot) if pot is not None else None
    if pot is None or plant is None:
        return "look around"
    return f"focus on {plant.name} in the {pot_stage(world, pot)} stage in {pot.name}"


def _wait(world: ScienceWorldModel, action: Action) -> str:
    """8-1: ``wait`` or ``wait1`` while the budget since the last probe allows, else the probe;
    8-2: ``wait1`` right after a look, else a look."""
    st = state(world)
    if world.task.task_id == "8-2":
        return "wait1" if st.since_look == 0 and world.location in {
            slug(r) for r in world.looked} else "look around"
    since = since_probe(world)
    weights = knowledge()["timing"]["units"]
    if since is None:
        return f"look at {animal(world)}"
    budget = wait_budget(world)
    if since + weights["wait"] <= budget:
        return "wait"
    if since + weights["wait1"] <= budget:
        return "wait1"
    return f"look at {animal(world)}"


SPELLINGS = {**{f"focus-stage-{k}": _focus for k in KS}, **{f"wait-stage-{k}": _wait for k in KS}}

FAMILY = Family(NAME, part=PART, goals={"8-1": _writer, "8-2": _writer}, facts=facts,
                relevant=relevant, observe=observe, spellings=SPELLINGS,
                known_slots=_known_slots, start_state=Stages)
