"""Topic 10, Mendelian genetics: is the task's trait value dominant or recessive in a plant
(10-1 the pea, 10-2 an unknown plant)? Focus on the box the task names for the answer.

The experiment (what the game printed on train variations, `data/genetics.json`): the seed
jar in the greenhouse holds the two parents' seeds. Both are planted (grow's ``plant-here``),
watered by the running sink (``activate-sink-0``, ``move-pot-wet``), the doors shut and the
hive opened (``shut-door``, ``open-hive-n``); after some ``wait`` the F1 seeds sit on the
parents (``wait-f1-n``). A seed trait is read from them (``read-seeds``: a look); a plant
trait needs two F1 plants: ``look-f1`` (a look shows the seeds), ``move-f1-seed`` into two
more pots, ``move-pot-wet``, ``wait-grown``, ``read-plants``. Each reading is optimistic in
the plan (``gen-decided``: "this look settles it"); W decides for real (`genetics_observe`):
before the decision both boxes are ``gen-box`` and only ``gen-decided`` reaches the goal, so a
plan ends in a wait or a look, never in a focus; once decided only the right box is.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.domain_core import DomainPart
from llmdp.envs.scienceworld.families.base import Family
from llmdp.envs.scienceworld.families.genetics_observe import (
    NAME,
    Genetics,
    active,
    decide,
    is_plant_seed,
    knowledge,
    observe,
    seed_trait,
    state,
)
from llmdp.envs.scienceworld.families.grow import _hide, _rooms_for
from llmdp.envs.scienceworld.families.grow_domain import MAX_DOORS, STAGES, _sealed
from llmdp.envs.scienceworld.families.grow_observe import (
    holder,
    is_hive,
    is_pot,
    is_sink,
    is_soil,
    is_watered,
    plant_in,
    stage_of,
)
from llmdp.envs.scienceworld.items import slug
from llmdp.pddl.model import Atom
from llmdp.pddl.strips import Schema, lits

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.items import Item
    from llmdp.envs.scienceworld.problem import Builder
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

T, R = "thing", "room"
SIGNATURES: dict[str, tuple[str, ...]] = {
    "gen-seed-trait": (), "gen-plant-trait": (), "gen-f1-due": (), "gen-grown-due": (),
    "gen-decided": (), "gen-told": (), "gen-f1-seed": (T,), "gen-f1-ghost": (T,),
    "gen-f1-pot": (T,), "gen-box": (T,),
}
P, Q, S, U, H, B, HERE = (("?p", T), ("?q", T), ("?s", T), ("?u", T), ("?h", T), ("?b", T),
                          ("?r", R))
_HIVE_HERE = ("at ?r", "beehive ?h", "in-room ?h ?r")


def _planted(p: str) -> tuple[str, ...]:
    return (f"flowerpot {p}", f"in-room {p} ?r", f"seeded {p}", f"watered {p}",
            f"has-soil {p}")


def _offspring() -> list[Schema]:
    """The F1 seeds come on the parents after waiting with the hive open and the doors shut
    (one schema per number of doors); a look reads them (seed traits) or shows them."""
    out = []
    for n in range(MAX_DOORS + 1):
        doors, sealed = _sealed(n)
        out.append(Schema(f"wait-f1-{n}", (P, Q, H, HERE, *doors),
                          lits("not gen-f1-due", *_planted("?p"), *_planted("?q"),
                               "distinct ?p ?q", "beehive ?h", "in-room ?h ?r", "is-open ?h",
                               *sealed),
                          add=lits("gen-f1-due")))
    out.append(Schema("read-seeds", (H, HERE),
                      lits(*_HIVE_HERE, "gen-seed-trait", "gen-f1-due"),
                      add=lits("gen-decided")))
    out.append(Schema("look-f1", (S, U, H, HERE),
                      lits(*_HIVE_HERE, "gen-plant-trait", "gen-f1-due", "gen-f1-ghost ?s",
                           "gen-f1-ghost ?u", "distinct ?s ?u"),
                      add=lits("gen-f1-seed ?s", "gen-f1-seed ?u", "in-room ?s ?r",
                               "in-room ?u ?r"),
                      delete=lits("gen-f1-ghost ?s", "gen-f1-ghost ?u")))
    return out


def _grown() -> list[Schema]:
    """Two F1 seeds planted and watered grow; a look reads the plant trait on them."""
    return [
        Schema("move-f1-seed", (S, P, HERE),
               lits("at ?r", "gen-plant-trait", "gen-f1-seed ?s", "in-room ?s ?r",
                    "flowerpot ?p", "in-room ?p ?r", "has-soil ?p", "not seeded ?p"),
               add=lits("seeded ?p", "gen-f1-pot ?p", "inside ?s ?p"),
               delete=lits("gen-f1-seed ?s")),
        Schema("wait-grown", (P, Q),
               lits("not gen-grown-due", "gen-f1-pot ?p", "gen-f1-pot ?q", "distinct ?p ?q",
                    "watered ?p", "watered ?q"),
               add=lits("gen-grown-due")),
        Schema("read-plants", (H, HERE),
               lits(*_HIVE_HERE, "gen-plant-trait", "gen-grown-due"),
               add=lits("gen-decided")),
        Schema("focus-trait-box", (B, HERE),
               lits("at ?r", "in-room ?b ?r", "gen-box ?b", "gen-decided"),
               add=lits("focused ?b", "gen-told")),
    ]


PART = DomainPart(SIGNATURES, (*_offspring(), *_grown()), ("gen-told",))


def _boxes(slots: dict[str, str]) -> tuple[str, str]:
    return slug(f"{slots['dominant']} box"), slug(f"{slots['recessive']} box")


def write_goal(slots: dict[str, str]) -> str:
    dominant, recessive = _boxes(slots)
    return f"(:goal (and (answer-box {dominant}) (answer-box {recessive}) (gen-told)))"


# ----- which things -----

def _f1_seeds(world: ScienceWorldModel) -> list[Item]:
    """Seeds on a parent plant (the F1), for a plant trait."""
    parents = set(state(world).parent_pots)
    out = []
    for item in world.items:
        up = holder(world, item)
        pot = holder(world, up) if up is not None else None
        if is_plant_seed(world, item) and up is not None and not is_pot(up) \
                and pot is not None and pot.const in parents:
            out.append(item)
    return out


def _pots(world: ScienceWorldModel) -> set[str]:
    """The pots the experiment uses: those planted, and as many empty ones with soil as it
    still needs (more only widen the search)."""
    st = state(world)
    pots = sorted((i for i in world.items if is_pot(i)), key=lambda i: i.name)
    used = {p.const for p in pots if plant_in(world, p) is not None}
    used |= set(st.parent_pots) | set(st.f1_pots)
    free = [p.const for p in pots if p.const not in used
            and any(is_soil(x) for x in world.items.descendants(p.const))]
    return used | set(free[:max(0, _pots_wanted(world) - len(used))])


def relevant(world: ScienceWorldModel, item: Item) -> bool:
    if not active(world):
        return False
    if is_pot(item):
        return item.const in _pots(world)
    if is_sink(item) or is_hive(item) or item.name == "seed jar":
        return True
    up = holder(world, item)
    if is_plant_seed(world, item) and up is not None and up.name == "seed jar":
        return True
    return not seed_trait(world) and item in _f1_seeds(world)


# ----- facts -----

def _pots_wanted(world: ScienceWorldModel) -> int:
    return 2 if seed_trait(world) else 4


def _jar_facts(b: Builder, world: ScienceWorldModel) -> None:
    jar_seeds = [i for i in world.items if i.const in b.objects and is_plant_seed(world, i)
                 and (up := holder(world, i)) is not None and up.name == "seed jar"]
    for item in world.items:
        if item.const in b.objects and item.name == "seed jar":
            b.add("seed-jar", item.const)
    for seed in jar_seeds:
        b.add("task-seed", seed.const)
        b.atoms.discard(Atom("movable", (seed.const,)))
    if jar_seeds or state(world).parent_pots:
        return
    jar = "seed_jar_h1"
    _hide(b, jar, _rooms_for(world, knowledge()["rooms"]), "seed-jar", "movable",
          "container", "is-open", "contents-known", world=world)
    for k in (1, 2):
        seed = f"parent_seed_h{k}"
        b.objects[seed] = "thing"
        b.add("task-seed", seed)
        b.add("contained", seed)
        b.add("inside", seed, jar)


def _pot_facts(b: Builder, world: ScienceWorldModel) -> None:
    st = state(world)
    pots = [i for i in world.items if i.const in b.objects and is_pot(i)]
    for pot in pots:
        c = pot.const
        b.add("flowerpot", c)
        for x in world.items.descendants(c):
            b.atoms.discard(Atom("movable", (x.const,)))
        if any(is_soil(x) for x in world.items.descendants(c)):
            b.add("has-soil", c)
        if is_watered(world, pot) or c in st.self_wet:
            b.add("watered", c)
        if plant_in(world, pot) is not None or c in st.f1_pots:
            b.add("seeded", c)
        stage = stage_of(world, pot)
        if stage is not None:
            b.add(f"st-{STAGES[stage]}", c)
        if c in st.f1_pots:
            b.add("gen-f1-pot", c)
    consts = [p.const for p in pots]
    if not pots:
        for k in range(1, _pots_wanted(world) + 1):
            consts.append(f"flower_pot_h{k}")
            _hide(b, consts[-1], _rooms_for(world, knowledge()["rooms"]), "flowerpot",
                  "has-soil", "watered", "movable", "contents-known", world=world)
    for a in consts:
        for c in consts:
            if a != c:
                b.add("distinct", a, c)


def _hive_facts(b: Builder, world: ScienceWorldModel) -> None:
    hives = [i for i in world.items if i.const in b.objects and is_hive(i)]
    for item in hives:
        b.add("beehive", item.const)
        b.atoms.discard(Atom("openable", (item.const,)))
    if not hives:
        _hide(b, "bee_hive_h1", _rooms_for(world, knowledge()["rooms"]), "beehive",
              world=world)
    for room in [r for r, t in b.objects.items() if t == "room"]:
        doors = sorted(slug(d) for d in world.house.neighbours(world.room_name(room)))
        if world.teleport or room not in {slug(r) for r in world.looked}:
            doors = []
        if len(doors) <= MAX_DOORS:
            b.add(f"exits-{len(doors)}", room, *doors)


def _experiment_facts(b: Builder, world: ScienceWorldModel) -> None:
    st, k = state(world), knowledge()
    b.add("gen-seed-trait" if seed_trait(world) else "gen-plant-trait")
    seeds = _f1_seeds(world) if not seed_trait(world) else []
    enough = len(seeds) + len(st.f1_pots) >= 2  # F1 seeds enough for two F1 plants
    if st.hive_waits >= k["waits_to_f1"] and (st.look_waits > 0 or enough):
        b.add("gen-f1-due")
    for seed in seeds if enough else ():
        b.add("gen-f1-seed", seed.const)
        b.atoms.discard(Atom("movable", (seed.const,)))
    if not seed_trait(world) and not enough:
        for ghost in ("f1_seed_g1", "f1_seed_g2"):
            b.objects[ghost] = "thing"
            b.add("gen-f1-ghost", ghost)
        b.add("distinct", "f1_seed_g1", "f1_seed_g2")
    if len(st.f1_pots) >= 2 and st.f1_waits >= k["waits_to_grown"] and st.look_waits > 0:
        b.add("gen-grown-due")
    decision = decide(world)
    if decision is not None:
        b.add("gen-decided")
    slots = world.task.slots
    for side in ("dominant", "recessive"):
        if decision in (None, side):
            b.add("gen-box", world.goal_name(slug(f"{slots[side]} box")))


def facts(b: Builder, world: ScienceWorldModel) -> None:
    if not active(world):
        return
    for item in world.items:
        if item.const in b.objects and is_sink(item):
            b.add("water-tap", item.const)
            b.atoms.discard(Atom("switch", (item.const,)))
        if item.const in b.objects and (is_sink(item) or is_pot(item) or is_hive(item)):
            b.atoms.discard(Atom("container", (item.const,)))
    _jar_facts(b, world)
    _pot_facts(b, world)
    _hive_facts(b, world)
    _experiment_facts(b, world)
    for const, kind in list(b.objects.items()):  # the focus rule: focus-trait-box only
        if kind == "thing":
            b.add("focused", const)
    if world.teleport:
        rooms = [r for r, kind in b.objects.items() if kind == "room"]
        for a in rooms:
            for c in rooms:
                if a != c:
                    b.add("door", a, c)


def room_hints(world: ScienceWorldModel) -> dict[str, str]:
    if not active(world):
        return {}
    room = slug(knowledge()["rooms"][0])
    return {box: room for box in _boxes(world.task.slots)}


# ----- commands -----

def _name(world: ScienceWorldModel, const: str) -> str:
    from llmdp.envs.scienceworld.commands import spell

    return spell(world, const)


def _focus(world: ScienceWorldModel, action: Action) -> str:
    """The box W's decision chose, and only that one (else a look: the plan was wrong)."""
    decision = decide(world)
    box = _name(world, action.args[0])
    right = f"{world.task.slots.get(decision or '', '')} box"
    return f"focus on {box}" if decision is not None and box == right else "look around"


def _move(world: ScienceWorldModel, action: Action) -> str:
    return f"move {_name(world, action.args[0])} to {_name(world, action.args[1])}"


SPELLINGS = {
    **{f"wait-f1-{n}": (lambda world, action: "wait") for n in range(MAX_DOORS + 1)},
    "wait-grown": lambda world, action: "wait",
    "read-seeds": lambda world, action: "look around",
    "look-f1": lambda world, action: "look around",
    "read-plants": lambda world, action: "look around",
    "move-f1-seed": _move,
    "focus-trait-box": _focus,
}

FAMILY = Family(NAME, part=PART, goals={"10-1": write_goal, "10-2": write_goal}, facts=facts,
                relevant=relevant, observe=observe, spellings=SPELLINGS,
                room_hints=room_hints, start_state=Genetics)
