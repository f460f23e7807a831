"""The grow family's share of the domain (5-1 grow a plant, 5-2 grow a fruit).

A plant is told by the flower pot it grows in (``flowerpot``): its printed name changes with its
life stage (``apple seed``, ``apple tree in the seedling stage``), the pot's does not. A pot needs
soil (``has-soil``: printed in it, or moved in: loose soil, or soil dug outside with a shovel,
``dig``), a seed from the seed jar (``plant-held`` / ``plant-here``: ``seeded``, ``st-seed``)
and water (``watered``: printed in it, or the pot stands in a running sink). The life stages are
time effects (``wait-seedling``, ``wait-adult``, ``wait-reproducing``), sent as ``wait``; what
really happened is read from the next look. 5-1 focuses on the planted seed first
(``focus-seed``). 5-2's fruit needs a reproducing plant and a second growing one, the bee hive
open (``open-hive-n``, once both are set) with the room's ``n`` known doors closed
(``exits-n``, ``shut-door``); after ``wait-fruit-n`` the fruit, never seen yet, may be in the
room: ``find-fruit`` is a look. Predicate names are not thing names (``soil-load``, not
``soil``): the PDDL path refuses an object and a predicate of one name.
"""

from __future__ import annotations

from llmdp.envs.scienceworld.domain_core import DomainPart
from llmdp.pddl.strips import Schema, lits

T, R = "thing", "room"
STAGES = ("seed", "seedling", "adult", "reproducing")
MAX_DOORS = 3

SIGNATURES: dict[str, tuple[str, ...]] = {
    "flowerpot": (T,), "has-soil": (T,), "soil-load": (T,), "undug": (T,), "digging-tool": (T,),
    "diggable": (R,), "seed-jar": (T,), "task-seed": (T,), "seeded": (T,), "watered": (T,),
    "water-tap": (T,), "seed-focused": (T,), "focus-spent": (), "beehive": (T,), "distinct": (T, T),
    "task-fruit": (T,), "unripe": (T,), "fruit-time": (R,),
    **{f"st-{s}": (T,) for s in STAGES},
    **{f"exits-{n}": (R,) * (n + 1) for n in range(MAX_DOORS + 1)},
}
GOAL_PREDICATES = ("seed-focused", "st-reproducing", "task-fruit", "focused")

P, Q, S, J, K, L, H, F, X, HERE = (("?p", T), ("?q", T), ("?s", T), ("?j", T), ("?k", T),
                                   ("?o", T), ("?h", T), ("?f", T), ("?x", T), ("?r", R))


def _soil() -> tuple[Schema, ...]:
    pot_here = ("at ?r", "flowerpot ?p", "in-room ?p ?r", "not has-soil ?p")
    into = dict(add=lits("has-soil ?p", "inside ?o ?p", "contained ?o", "in-room ?o ?r"),
                delete=lits("movable ?o"))
    return (
        Schema("add-soil-here", (L, P, HERE),
               lits(*pot_here, "soil-load ?o", "in-room ?o ?r", "not contained ?o"), **into),
        Schema("add-soil-held", (L, P, HERE), lits(*pot_here, "soil-load ?o", "held ?o"),
               add=into["add"], delete=lits("held ?o", "movable ?o")),
        Schema("dig", (X, L, HERE),
               lits("at ?r", "diggable ?r", "digging-tool ?x", "held ?x", "undug ?o"),
               add=lits("in-room ?o ?r", "soil-load ?o"), delete=lits("undug ?o")),
    )


def _planting() -> tuple[Schema, ...]:
    pot = ("at ?r", "flowerpot ?p", "in-room ?p ?r", "has-soil ?p", "not seeded ?p",
           "task-seed ?s", "seed-jar ?j", "inside ?s ?j")
    add = lits("inside ?s ?p", "in-room ?s ?r", "seeded ?p", "st-seed ?p")
    return (
        Schema("plant-held", (S, P, J, HERE), lits(*pot, "held ?j"), add=add,
               delete=lits("inside ?s ?j", "held ?s")),
        Schema("plant-here", (S, P, J, HERE), lits(*pot, "in-room ?j ?r"), add=add,
               delete=lits("inside ?s ?j")),
        Schema("focus-seed", (S, P, HERE),
               lits("at ?r", "in-room ?p ?r", "flowerpot ?p", "inside ?s ?p", "task-seed ?s",
                    "st-seed ?p", "not focus-spent"),
               add=lits("focused ?s", "seed-focused ?p", "focus-spent")),
    )


def _water() -> tuple[Schema, ...]:
    """A pot moved into a running sink is watered for good; a sink turned on waters the pots
    standing in it. A sink is turned on (these schemas only: W withdraws its ``switch``) once a
    pot is planted."""
    sink = ("at ?r", "water-tap ?k", "in-room ?k ?r")
    return (
        Schema("move-pot-wet", (P, K, HERE),
               lits(*sink, "active ?k", "flowerpot ?p", "seeded ?p", "in-room ?p ?r",
                    "not contained ?p"),
               add=lits("inside ?p ?k", "contained ?p", "watered ?p")),
        Schema("activate-sink-0", (K, P, HERE),
               lits(*sink, "not active ?k", "flowerpot ?p", "seeded ?p", "in-room ?p ?r"),
               add=lits("active ?k")),
        Schema("activate-sink-1", (K, P, HERE),
               lits(*sink, "not active ?k", "flowerpot ?p", "seeded ?p", "inside ?p ?k"),
               add=lits("active ?k", "watered ?p")),
        Schema("activate-sink-2", (K, P, Q, HERE),
               lits(*sink, "not active ?k", "flowerpot ?p", "seeded ?p", "inside ?p ?k",
                    "flowerpot ?q", "seeded ?q", "inside ?q ?k", "distinct ?p ?q"),
               add=lits("active ?k", "watered ?p", "watered ?q")),
    )


def _stages() -> tuple[Schema, ...]:
    out = []
    for before, after in zip(STAGES, STAGES[1:], strict=False):
        out.append(Schema(f"wait-{after}", (P,),
                          lits(f"st-{before} ?p", "has-soil ?p", "watered ?p"),
                          add=lits(f"st-{after} ?p"), delete=lits(f"st-{before} ?p")))
    return tuple(out)


def _sealed(n: int) -> tuple[tuple[tuple[str, str], ...], tuple[str, ...]]:
    """A room's ``n`` known doors (``exits-n``), each closed."""
    doors = tuple((f"?d{i}", R) for i in range(n))
    names = " ".join(d for d, _ in doors)
    return doors, (f"exits-{n} ?r {names}".strip(),
                   *(f"not door-open ?r {d}" for d, _ in doors))


def _fruit() -> tuple[Schema, ...]:
    """The hive is opened, and the fruit waited for, with every door of the room closed (the
    bees stay in): one schema per number of doors the room has."""
    planted = ("flowerpot ?p", "in-room ?p ?r", "seeded ?p", "watered ?p", "has-soil ?p",
               "flowerpot ?q", "in-room ?q ?r", "seeded ?q", "watered ?q", "has-soil ?q",
               "distinct ?p ?q")  # the hive is opened last: the plants are set
    grown = (*planted, "st-reproducing ?p")
    # a door of the pots' room is shut once the plants are set (not to and fro while
    # travelling)
    ready = tuple(c.replace("?r", "?a") for c in planted)
    out = [Schema("shut-door", (P, Q, ("?a", R), ("?b", R)),
                  lits("at ?a", "door ?a ?b", "door-open ?a ?b", *ready),
                  delete=lits("door-open ?a ?b", "door-open ?b ?a"))]
    for n in range(MAX_DOORS + 1):
        doors, sealed = _sealed(n)
        out.append(Schema(f"open-hive-{n}", (H, P, Q, HERE, *doors),
                          lits("at ?r", "beehive ?h", "in-room ?h ?r", "not is-open ?h", *planted,
                               *sealed),
                          add=lits("is-open ?h")))
        out.append(Schema(f"wait-fruit-{n}", (P, Q, H, HERE, *doors),
                          lits("not fruit-time ?r", *grown, "beehive ?h", "in-room ?h ?r",
                               "is-open ?h", *sealed),
                          add=lits("fruit-time ?r")))
    # the fruit, never seen yet, may be there: a look tells (a step on a placeholder is a look)
    out.append(Schema("find-fruit", (F, HERE),
                      lits("at ?r", "fruit-time ?r", "task-fruit ?f", "unripe ?f"),
                      add=lits("in-room ?f ?r"), delete=lits("unripe ?f")))
    return tuple(out)


PART = DomainPart(SIGNATURES, (*_soil(), *_planting(), *_water(), *_stages(), *_fruit()),
                  GOAL_PREDICATES)
