"""The mix family's schemas: pour a liquid into the mixing container, mix what it holds.

``mix2``/``mix3``/``mix4`` make a product (``unmade``) out of exactly its two to four parts
(``part-a``..``part-d``, static: the recipe) inside a clean mixing container
(``mixer``: it holds nothing but parts); the parts are used up and the product is in the
container. A product whose recipe asks for a focused part first (6-3's tertiary paint is made of
the secondary, which the game wants focused before) is made by ``mix2-after``. ``pour`` moves a
liquid (``pourable``: paint in a cup) from its cup into the mixer, the cup on the floor or in
hand. ``read-recipe`` reads a recipe knowledge lacks.
"""

from __future__ import annotations

from llmdp.envs.scienceworld.domain_core import DomainPart
from llmdp.pddl.strips import Schema, lits

T, R = "thing", "room"
SIGNATURES: dict[str, tuple[str, ...]] = {
    "mixer": (T,), "pourable": (T,), "unmade": (T,), "two-parts": (T,), "three-parts": (T,),
    "four-parts": (T,), "part-d": (T, T),
    "after-focus": (T,), "part-a": (T, T), "part-b": (T, T), "part-c": (T, T),
    "unread": (T,), "recipe-of": (T, T),
}
_MIXER = ("at ?r", "in-room ?c ?r", "mixer ?c", "is-open ?c")


def _pours() -> tuple[Schema, ...]:
    args = (("?x", T), ("?c", T), ("?o", T), ("?r", R))  # ?x, ?c first: the prompt's order
    return (
        Schema("pour", args, lits(*_MIXER, "in-room ?x ?r", "inside ?x ?o", "pourable ?x"),
               add=lits("inside ?x ?c"), delete=lits("inside ?x ?o")),
        Schema("pour-held", args, lits(*_MIXER, "held ?o", "inside ?x ?o", "pourable ?x"),
               add=lits("inside ?x ?c", "in-room ?x ?r", "contained ?x"),
               delete=lits("inside ?x ?o", "held ?x")),
    )


def _mix(name: str, parts: str, extra: tuple[str, ...]) -> Schema:
    letters = {"a": "?a", "b": "?b", "c": "?d", "d": "?e"}
    used = [letters[p] for p in parts]
    pre = [*_MIXER, "unmade ?p", *extra]
    pre += [f"part-{p} ?p {v}" for p, v in zip(parts, used, strict=True)]
    pre += [f"inside {v} ?c" for v in used]
    gone = [f"inside {v} ?c" for v in used] + [f"in-room {v} ?r" for v in used]
    args = (("?c", T), *((v, T) for v in used), ("?p", T), ("?r", R))
    return Schema(name, args, lits(*pre),
                  add=lits("inside ?p ?c", "in-room ?p ?r", "contained ?p"),
                  delete=lits("unmade ?p", *gone))


def _read() -> Schema:
    """A recipe no knowledge has is read where it lies (the game prints it); its effect is a
    promise kept by the replan its answer forces: the product's real recipe joins W."""
    return Schema("read-recipe", (("?x", T), ("?p", T), ("?r", R)),
                  lits("at ?r", "in-room ?x ?r", "recipe-of ?x ?p", "unread ?p"),
                  add=lits("in-room ?p ?r"), delete=lits("unread ?p"))


PART = DomainPart(SIGNATURES, (
    *_pours(), _read(),
    _mix("mix2", "ab", ("two-parts ?p", "not after-focus ?p")),
    _mix("mix2-after", "ab", ("two-parts ?p", "after-focus ?p", "focused ?a")),
    _mix("mix3", "abc", ("three-parts ?p",)),
    _mix("mix4", "abcd", ("four-parts ?p",)),  # none on train or dev: a recipe may ask it
))
MIXES = ("mix2", "mix2-after", "mix3", "mix4")
