"""The circuit family's share of the domain (3-1..3-4): powering a device, and testing whether
a thing conducts.

Powering (3-1, 3-2): a source straight on the device, two connects (no wires needed): the
source's anode to the device's cathode (``wire-first``), then its cathode to the device's anode
(``wire-second``, which powers it). A source must be ready: a battery is; a generator once
activated; a solar panel or wind generator once dropped on the ground outdoors (knowledge,
`data/circuit.json`); such a source is picked up only with the device in hand (the core's
pick-up does not take it: `circuit.facts` withdraws its ``movable``), so no plan walks out with
the source alone. The device is focused first (the task's order).

Testing (3-3, 3-4): the battery, a light bulb and the focused subject in series (three
connects), then a look at the bulb: a sensing step with two outcomes, one schema each
(``test-conductive``: the bulb lit, ``test-nonconductive``: it stayed off). Each adds the box
its outcome asks for as the right one and as an answer box, so a plan reaches the goal only
through the test; W asserts ``right-box`` only once the bulb was seen, and until then the boxes
are no answer boxes and no containers (`circuit.facts`), so no step puts the subject in a box
before the test.

Water (3-3's test variations) is the tap's (`tap`: ``fill``), in a vessel: the vessel is
carried with it (``take-subject``), the water is focused and wired in the carried vessel
(``focus-carried``, ``-carried``) and goes in the box in it (the core's ``put-carrier-answer``).
"""

from __future__ import annotations

from llmdp.envs.scienceworld.domain_core import DomainPart
from llmdp.pddl.strips import Schema, lits

T, R = "thing", "room"

SIGNATURES: dict[str, tuple[str, ...]] = {
    "device": (T,), "power-source": (T,), "source-ready": (T,), "renewable": (T,),
    "nonrenewable": (T,), "needs-outdoors": (T,), "generator": (T,), "outdoors": (R,),
    "outdoor-mark": (T,), "half-wired": (T, T), "both-wired": (T, T), "powered-by": (T, T),
    "test-subject": (T,), "test-bulb": (T,), "bulb-wired": (T, T, T),
    "subject-wired": (T, T, T), "circuit-closed": (T, T, T), "box-if-conductive": (T, T),
    "box-if-nonconductive": (T, T), "right-box": (T, T), "tested": (T,),
    "subject-carried": (T,), "liquid-subject": (T,),
}
GOAL_PREDICATES = ("powered-by", "renewable", "nonrenewable", "right-box",
                   "box-if-conductive", "box-if-nonconductive", "tested", "test-subject")

S, D, X, L, B, G, P, HERE = (("?s", T), ("?d", T), ("?x", T), ("?l", T), ("?b", T), ("?g", T),
                             ("?p", T), ("?r", R))


def _both_reaches(name: str, var: str, params, pre: tuple[str, ...], add: tuple[str, ...],
                  vessel: bool = False):
    """The schema with ``var`` in the room (``name``) or carried (``name-held``); a subject
    also in a carried vessel (``name-carried``: the tap's water in a cup)."""
    reaches = [("", f"in-room {var} ?r"), ("-held", f"held {var}")]
    if vessel:
        reaches.append(("-carried", f"subject-carried {var}"))
    return tuple(Schema(name + suffix, params, lits(*pre, reach), add=lits(*add))
                 for suffix, reach in reaches)


def _sources() -> tuple[Schema, ...]:
    dropped = dict(add=lits("in-room ?s ?r", "source-ready ?s"), delete=lits("held ?s"))
    return (
        Schema("activate-generator", (G, HERE),
               lits("at ?r", "in-room ?g ?r", "generator ?g", "not source-ready ?g"),
               add=lits("source-ready ?g")),
        # the device first: a plan that leaves with the source alone comes back for it
        Schema("pick-up-source", (S, D, HERE),
               lits("at ?r", "in-room ?s ?r", "needs-outdoors ?s", "held ?d", "device ?d"),
               add=lits("held ?s"), delete=lits("in-room ?s ?r")),
        Schema("drop-outdoors", (S, HERE),
               lits("at ?r", "held ?s", "needs-outdoors ?s", "outdoors ?r"), **dropped),
        # outdoors not known yet: a room never looked at may be it (the mark is found there)
        Schema("drop-found-outdoors", (S, P, HERE),
               lits("at ?r", "held ?s", "needs-outdoors ?s", "in-room ?p ?r", "outdoor-mark ?p"),
               **dropped),
        Schema("wait-powered", (S, D), lits("both-wired ?s ?d", "not powered-by ?d ?s"),
               add=lits("powered-by ?d ?s")),
    )


def _powering() -> tuple[Schema, ...]:
    source = ("at ?r", "in-room ?s ?r", "power-source ?s", "source-ready ?s")
    return (
        *_both_reaches("wire-first", "?d", (S, D, HERE),
                       (*source, "device ?d", "focused ?d", "not half-wired ?s ?d"),
                       ("half-wired ?s ?d",)),
        *_both_reaches("wire-second", "?d", (S, D, HERE),
                       (*source, "half-wired ?s ?d", "not powered-by ?d ?s"),
                       ("powered-by ?d ?s",)),
    )


def _testing() -> tuple[Schema, ...]:
    args = (X, S, L, HERE)
    bulb = ("at ?r", "test-bulb ?l", "in-room ?l ?r")
    tests = []
    for outcome in ("conductive", "nonconductive"):
        tests.append(Schema(
            f"test-{outcome}", (X, S, L, B, HERE),
            lits(*bulb, "circuit-closed ?x ?s ?l", f"box-if-{outcome} ?x ?b", "not tested ?x"),
            add=lits("tested ?x", "right-box ?x ?b", "answer-box ?b")))
    return (
        Schema("wire-bulb", args,
               lits(*bulb, "test-subject ?x", "focused ?x", "power-source ?s", "source-ready ?s",
                    "in-room ?s ?r", "not bulb-wired ?x ?s ?l"),
               add=lits("bulb-wired ?x ?s ?l")),
        *_both_reaches("wire-subject", "?x", args,
                       (*bulb, "bulb-wired ?x ?s ?l", "not subject-wired ?x ?s ?l"),
                       ("subject-wired ?x ?s ?l",), vessel=True),
        *_both_reaches("close-circuit", "?x", args,
                       ("at ?r", "in-room ?s ?r", "subject-wired ?x ?s ?l",
                        "not circuit-closed ?x ?s ?l"), ("circuit-closed ?x ?s ?l",),
                       vessel=True),
        *tests,
    )


def _vessels() -> tuple[Schema, ...]:
    """A liquid subject (``liquid-subject``: the tap's water) is reached through its vessel:
    picking the vessel up (off a holder, or off the floor) carries the subject too
    (``subject-carried``; the core's ``pick-up`` leaves what a thing holds where it was), and it
    is focused and wired only so. The world asserts no ``held``, ``in-room`` or ``movable`` for
    a seen one, so no step moves the liquid itself (the game refuses: "You can't pick up a
    liquid directly") and no plan leaves it behind to look for the kit first; the core's
    ``put-carrier-answer`` puts the vessel in the box."""
    c, o = ("?c", T), ("?o", T)
    reach = ("at ?r", "in-room ?c ?r", "movable ?c", "liquid-subject ?x", "inside ?x ?c")
    carried = ("held ?c", "subject-carried ?x", "carried-by ?x ?c")
    return (
        Schema("take-subject-from", (c, X, o, HERE),
               lits(*reach, "inside ?c ?o", "is-open ?o"), add=lits(*carried),
               delete=lits("in-room ?c ?r", "in-room ?x ?r", "inside ?c ?o", "contained ?c")),
        Schema("take-subject", (c, X, HERE), lits(*reach, "not contained ?c"),
               add=lits(*carried), delete=lits("in-room ?c ?r", "in-room ?x ?r")),
        Schema("focus-carried", (X,), lits("may-focus", "subject-carried ?x", "not focused ?x"),
               add=lits("focused ?x")),
    )


PART = DomainPart(SIGNATURES, (*_sources(), *_powering(), *_testing(), *_vessels()),
                  GOAL_PREDICATES)
