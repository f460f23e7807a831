"""The core of ScienceWorld's planning domain: rooms and doors, finding, carrying, containers,
devices and focus. Task families add their own parts (`domain`), each a `DomainPart`.

Things are one type (``thing``); what a thing can do is static facts the world model asserts
from what the game printed (``container``, ``openable``, ``switch``) or refused (``movable``
is withdrawn when the game says "not moveable"). A thing never seen is a placeholder hidden in
a room never looked at (``hidden-in-room``) or in a container whose inside was never seen
(``hidden-in``): finding it is a ``look around`` (``find``), which the agent never sends as a
plan step on a placeholder (it looks instead, `WorldModel.look_step`) . ``focus`` is planned
only where the goal wants a thing focused, and the goal's conditions on that thing (``living``,
an answer box) are facts the world asserts only with certainty: the focus rule. ``may-focus``
holds while fewer focuses were made than the goal names, so no renamed or forgotten thing is
ever focused a second time.
"""

from __future__ import annotations

from dataclasses import dataclass

from llmdp.pddl.strips import Schema, lits


@dataclass(frozen=True)
class DomainPart:
    """One family's share of the domain: predicates (name -> argument types) and schemas."""

    signatures: dict[str, tuple[str, ...]]
    schemas: tuple[Schema, ...]
    goal_predicates: tuple[str, ...] = ()


T, R = "thing", "room"

SIGNATURES: dict[str, tuple[str, ...]] = {
    "at": (R,), "door": (R, R), "door-open": (R, R), "teleport-ok": (),
    "in-room": (T, R), "held": (T,), "inside": (T, T), "contained": (T,),
    "hidden-in-room": (T, R), "hidden-in": (T, T), "looked": (R,), "contents-known": (T,),
    "container": (T,), "openable": (T,), "is-open": (T,), "movable": (T,),
    "switch": (T,), "active": (T,), "focused": (T,), "answer-box": (T,),
    "carried-by": (T, T), "boxed": (T, T), "may-focus": (), "focus-in-hand": (),
    "living": (T,), "nonliving": (T,), "plant": (T,), "animal": (T,),
}

_WAY = (("?a", R), ("?b", R))
_HERE = (("?r", R),)


def _moves() -> tuple[Schema, ...]:
    step = dict(add=lits("at ?b"), delete=lits("at ?a"))
    return (
        Schema("go", _WAY, lits("at ?a", "door ?a ?b", "door-open ?a ?b"), **step),
        Schema("open-door", _WAY, lits("at ?a", "door ?a ?b", "not door-open ?a ?b"),
               add=lits("door-open ?a ?b", "door-open ?b ?a")),
        Schema("teleport", _WAY, lits("teleport-ok", "at ?a", "door ?a ?b"), **step),
    )


def _finding() -> tuple[Schema, ...]:
    return (
        # a look shows the room (and what open containers hold): the replan after it finds
        # or misses what the sampled world hid there
        Schema("look-around", _HERE, lits("at ?r", "not looked ?r"), add=lits("looked ?r")),
        Schema("look-in", (("?c", T), *_HERE),
               lits("at ?r", "in-room ?c ?r", "is-open ?c", "not contents-known ?c"),
               add=lits("contents-known ?c")),
        Schema("find", (("?x", T), *_HERE), lits("at ?r", "looked ?r", "hidden-in-room ?x ?r"),
               add=lits("in-room ?x ?r"), delete=lits("hidden-in-room ?x ?r")),
        Schema("find-in", (("?x", T), ("?c", T), *_HERE),
               lits("at ?r", "in-room ?c ?r", "contents-known ?c", "hidden-in ?x ?c"),
               add=lits("in-room ?x ?r", "inside ?x ?c", "contained ?x"),
               delete=lits("hidden-in ?x ?c")),
        Schema("open", (("?c", T), *_HERE),
               lits("at ?r", "in-room ?c ?r", "openable ?c", "not is-open ?c"),
               add=lits("is-open ?c")),
    )


def _carrying() -> tuple[Schema, ...]:
    x, c, o = ("?x", T), ("?c", T), ("?o", T)
    held = dict(add=lits("held ?x"), delete=lits("in-room ?x ?r"))
    into = ("in-room ?c ?r", "container ?c", "is-open ?c")
    put_add = lits("inside ?x ?c", "in-room ?x ?r", "contained ?x")
    boxed = (*put_add, *lits("boxed ?x ?c"))
    return (
        Schema("pick-up", (x, *_HERE),
               lits("at ?r", "in-room ?x ?r", "movable ?x", "not contained ?x"), **held),
        Schema("pick-up-from", (x, o, *_HERE),
               lits("at ?r", "in-room ?x ?r", "inside ?x ?o", "is-open ?o", "movable ?x"),
               add=lits("held ?x"), delete=lits("in-room ?x ?r", "inside ?x ?o", "contained ?x")),
        Schema("put", (x, c, *_HERE),
               lits("at ?r", "held ?x", *into, "not answer-box ?c"),
               add=put_add, delete=lits("held ?x")),
        # an answer box takes only what was focused first (the task's order)
        Schema("put-answer", (x, c, *_HERE),
               lits("at ?r", "held ?x", "focused ?x", "in-room ?c ?r", "answer-box ?c"),
               add=boxed, delete=lits("held ?x")),
        # a plant goes to the box in its pot: the pot is carried, the plant was focused
        Schema("put-carrier-answer", (x, o, c, *_HERE),
               lits("at ?r", "held ?o", "carried-by ?x ?o", "focused ?x", "in-room ?c ?r",
                    "answer-box ?c"),
               add=lits("inside ?o ?c", "in-room ?o ?r", "contained ?o", "boxed ?x ?c"),
               delete=lits("held ?o")),
        # "move X to Y" needs no pick-up when both are in the room
        Schema("move", (x, c, *_HERE),
               lits("at ?r", "in-room ?x ?r", "movable ?x", "not contained ?x", *into,
                    "not answer-box ?c"), add=put_add),
        Schema("move-from", (x, o, c, *_HERE),
               lits("at ?r", "in-room ?x ?r", "movable ?x", "inside ?x ?o", "is-open ?o",
                    *into, "not answer-box ?c"), add=put_add, delete=lits("inside ?x ?o")),
        Schema("move-answer", (x, c, *_HERE),
               lits("at ?r", "in-room ?x ?r", "movable ?x", "not contained ?x", "focused ?x",
                    "in-room ?c ?r", "answer-box ?c"), add=boxed),
        Schema("move-answer-from", (x, o, c, *_HERE),
               lits("at ?r", "in-room ?x ?r", "movable ?x", "inside ?x ?o", "is-open ?o",
                    "focused ?x", "in-room ?c ?r", "answer-box ?c"),
               add=boxed, delete=lits("inside ?x ?o")),
    )


def _devices_and_focus() -> tuple[Schema, ...]:
    d = (("?d", T), *_HERE)
    return (
        Schema("activate", d, lits("at ?r", "in-room ?d ?r", "switch ?d", "not active ?d"),
               add=lits("active ?d")),
        Schema("deactivate", d, lits("at ?r", "in-room ?d ?r", "switch ?d", "active ?d"),
               delete=lits("active ?d")),
        Schema("focus", (("?x", T), *_HERE),
               lits("may-focus", "not focus-in-hand", "at ?r", "in-room ?x ?r",
                    "not focused ?x"),
               add=lits("focused ?x")),
        Schema("focus-held", (("?x", T),), lits("may-focus", "held ?x", "not focused ?x"),
               add=lits("focused ?x")),
    )


CORE = DomainPart(SIGNATURES, (*_moves(), *_finding(), *_carrying(), *_devices_and_focus()),
                  goal_predicates=("at", "held", "inside", "is-open", "active", "focused",
                                   "living", "nonliving", "plant", "animal", "answer-box",
                                   "boxed"))
