"""The heat family's share of the domain (1-1 boil, 1-2 melt, 1-3 freeze, 1-4 change state).

The task's substance (``task-substance``: asserted only for things W is sure are it) is solid,
liquid or gas as printed (``liquid lead``, ``steam``) or as knowledge says for a bare name. It
changes state only in a container on a working device: a heater (stove, oven, blast furnace)
that knowledge says is hot enough for it (``melts-in``, ``boils-in``), or the freezer
(``cooler``). The changes are time effects (``wait-melt``, ``wait-boil``, ``wait-freeze``): sent
as ``wait`` (or ``look at`` the container to see whether a non-final change happened yet,
`heat`), each adds the event the goal asks for (``melted``, ``boiled``, ``frozen``,
``changed``) once the substance was focused. A container heated in the oven or the furnace
(``scalds``) is far hotter than what it holds and keeps heating it in the freezer (``hot``): the
substance is poured into another vessel first. Water comes from a sink (`tap`'s ``fill``, shared:
a pot in a working sink fills with the tap's water; ``vessel`` is `tap`'s too).
"""

from __future__ import annotations

from llmdp.envs.scienceworld.domain_core import DomainPart
from llmdp.pddl.strips import Schema, lits

T, R = "thing", "room"

SIGNATURES: dict[str, tuple[str, ...]] = {
    "task-substance": (T,), "solid": (T,), "liquid": (T,), "gas": (T,),
    "melted": (T,), "boiled": (T,), "frozen": (T,), "changed": (T,),
    "heater": (T,), "scalds": (T,), "cooler": (T,), "heat-safe": (T,),
    "melts-in": (T, T), "boils-in": (T, T), "hot": (T,), "takes": (T,), "untested": (T,),
}
GOAL_PREDICATES = ("task-substance", "melted", "boiled", "frozen", "changed")

C, S, D, C2, HERE = ("?c", T), ("?s", T), ("?d", T), ("?c2", T), ("?r", R)
_SUBSTANCE = ("task-substance ?s", "focused ?s", "inside ?s ?c", "inside ?c ?d", "active ?d",
              "not untested ?s")


def _waits() -> tuple[Schema, ...]:
    heated = (*_SUBSTANCE, "heat-safe ?c", "heater ?d")
    melt = dict(add=lits("liquid ?s", "melted ?s", "changed ?s"), delete=lits("solid ?s"))
    return (
        Schema("wait-melt", (C, S, D),
               lits(*heated, "solid ?s", "melts-in ?s ?d", "not scalds ?d"), **melt),
        Schema("wait-melt-scald", (C, S, D),
               lits(*heated, "solid ?s", "melts-in ?s ?d", "scalds ?d"),
               add=(*melt["add"], *lits("hot ?c")), delete=melt["delete"]),
        Schema("wait-boil", (C, S, D), lits(*heated, "not gas ?s", "boils-in ?s ?d"),
               add=lits("gas ?s", "boiled ?s", "changed ?s"), delete=lits("solid ?s", "liquid ?s")),
        Schema("wait-freeze", (C, S, D),
               lits("task-substance ?s", "focused ?s", "inside ?s ?c", "inside ?c ?d", "cooler ?d",
                    "liquid ?s", "not hot ?c", "not untested ?s"),
               add=lits("solid ?s", "frozen ?s", "changed ?s"), delete=lits("liquid ?s")),
    )


def _pours() -> tuple[Schema, ...]:
    """The substance poured from one container to another, each in the room or carried."""
    out = []
    for src in ("in-room", "held"):
        for dst in ("in-room", "held"):
            reach = [f"{src} ?c ?r" if src == "in-room" else "held ?c",
                     f"{dst} ?c2 ?r" if dst == "in-room" else "held ?c2"]
            add = ["inside ?s ?c2", "in-room ?s ?r" if dst == "in-room" else "held ?s"]
            delete = ["inside ?s ?c"]
            if src != dst:
                delete.append("held ?s" if src == "held" else "in-room ?s ?r")
            out.append(Schema(
                f"pour-{src}-{dst}", (C, C2, S, HERE),
                lits("at ?r", *reach, "task-substance ?s", "inside ?s ?c", "vessel ?c",
                     "vessel ?c2", "container ?c2", "is-open ?c2", "not inside ?s ?c2",
                     "not hot ?c2", "not untested ?s"),
                add=lits(*add), delete=lits(*delete)))
    return tuple(out)


def _placing() -> tuple[Schema, ...]:
    """A container goes on a device (``takes``: no container for anything else) only with the
    substance in it, so no plan parks an empty pot in the freezer on its way to the sink; on a
    heater only a heat-safe one (a wood cup or a jug would not do)."""
    out = []
    for kind, fits in (("heat", ("heater ?d", "heat-safe ?c")), ("cool", ("cooler ?d",))):
        device = ("at ?r", "in-room ?d ?r", "takes ?d", "is-open ?d", "task-substance ?s",
                  "inside ?s ?c", *fits)
        placed = ("inside ?c ?d", "in-room ?c ?r", "contained ?c")
        o = ("?o", T)
        out += [
            Schema(f"put-{kind}", (C, S, D, HERE), lits(*device, "held ?c"),
                   add=lits(*placed), delete=lits("held ?c")),
            Schema(f"move-{kind}", (C, S, D, HERE),
                   lits(*device, "in-room ?c ?r", "movable ?c", "not contained ?c"),
                   add=lits(*placed)),
            Schema(f"move-{kind}-from", (C, S, o, D, HERE),
                   lits(*device, "in-room ?c ?r", "movable ?c", "inside ?c ?o", "is-open ?o"),
                   add=lits(*placed), delete=lits("inside ?c ?o")),
        ]
    return tuple(out)


def _heat_on() -> tuple[Schema, ...]:
    """A heater is turned on with the substance's container in it (the core's ``activate``
    has no heater: no plan walks to the furnace to turn it on before fetching the water)."""
    return (Schema("heat-on", (D, C, S, HERE),
                   lits("at ?r", "in-room ?d ?r", "heater ?d", "not active ?d", "inside ?c ?d",
                        "inside ?s ?c", "task-substance ?s"), add=lits("active ?d")),)


def _tests() -> tuple[Schema, ...]:
    """A substance knowledge does not know, printed under its bare name (``a substance called
    gallium``), is tried before anything else: carried into the pot (``move``) or picked up; a
    liquid is refused ("You can't pick up a liquid directly"), a solid goes (`heat`). Not moved
    from one pot to another: "move ice cream to metal pot" from a second pot is ambiguous and
    the game's choice left it where it was (dev 1-3/14); it is picked up instead."""
    s, o, c = S, ("?o", T), C
    into = ("in-room ?c ?r", "container ?c", "is-open ?c", "heat-safe ?c")
    tested = lits("untested ?s")
    return (
        Schema("move-test", (s, c, HERE),
               lits("at ?r", "in-room ?s ?r", "untested ?s", "not contained ?s", *into),
               add=lits("inside ?s ?c", "contained ?s"), delete=tested),
        Schema("move-test-from", (s, o, c, HERE),
               lits("at ?r", "in-room ?s ?r", "untested ?s", "inside ?s ?o", "is-open ?o",
                    "not heat-safe ?o", *into),
               add=lits("inside ?s ?c"), delete=(*tested, *lits("inside ?s ?o"))),
        Schema("pick-up-test", (s, HERE),
               lits("at ?r", "in-room ?s ?r", "untested ?s", "not contained ?s"),
               add=lits("held ?s"), delete=(*tested, *lits("in-room ?s ?r"))),
        Schema("pick-up-test-from", (s, o, HERE),
               lits("at ?r", "in-room ?s ?r", "untested ?s", "inside ?s ?o", "is-open ?o"),
               add=lits("held ?s"),
               delete=(*tested, *lits("in-room ?s ?r", "inside ?s ?o", "contained ?s"))),
    )


PART = DomainPart(SIGNATURES, (*_waits(), *_pours(), *_placing(), *_heat_on(), *_tests()),
                  GOAL_PREDICATES)
