"""ScienceWorld's planning domain: the core (`domain_core`) and the task families' parts.

A STRIPS domain written as data (`llmdp.pddl.strips`), so the PDDL text, the simulator of plans
and the fast grounding for LAPKT all come from the same schemas. Each task family
(`families`) adds its `DomainPart`; the world model fills in the facts each part's schemas read.
"""

from __future__ import annotations

from llmdp.envs.scienceworld.domain_core import CORE, DomainPart
from llmdp.envs.scienceworld.families import FAMILIES
from llmdp.pddl.model import Atom, Exists, Problem
from llmdp.pddl.strips import StripsDomain

NAME = "scienceworld"
PARTS: tuple[DomainPart, ...] = (CORE, *(family.part for family in FAMILIES))
TYPES = {"object": "", "room": "object", "thing": "object"}


def _merged() -> tuple[dict[str, tuple[str, ...]], tuple, tuple[str, ...]]:
    signatures: dict[str, tuple[str, ...]] = {}
    schemas, goals = [], []
    for part in PARTS:
        for name, args in part.signatures.items():
            if signatures.setdefault(name, args) != args:
                raise ValueError(f"two ScienceWorld domain parts type {name!r} differently")
        schemas += part.schemas
        goals += part.goal_predicates
    return signatures, tuple(schemas), tuple(dict.fromkeys(goals))


_SIGNATURES, _SCHEMAS, _GOALS = _merged()


class ScienceWorldDomain(StripsDomain):
    """ScienceWorld at a planner's level of abstraction (see `domain_core`)."""

    name = NAME
    type_parents = TYPES
    signatures = _SIGNATURES
    predicates = {p: _SIGNATURES[p] for p in _GOALS}
    static_predicates = frozenset(_SIGNATURES) - {
        lit.predicate for s in _SCHEMAS for lit in (*s.add, *s.delete)}
    schemas = _SCHEMAS
    root_types = ("object",)
    type_examples = "a type: thing or room"

    def constant_type(self, name: str, known: frozenset[str]) -> str | None:
        return "thing"

    def is_findable(self, cls: str) -> bool:
        return cls == "thing"

    def param_names(self, predicate: str) -> tuple[str, ...]:
        return tuple(f"?{t[0]}{i}" for i, t in enumerate(self.signatures[predicate]))

    def ground(self, problem: Problem) -> object:
        """The fast grounding every STRIPS domain gets (`llmdp.planners.strips_ground`)."""
        from llmdp.planners.strips_ground import ground

        return ground(self, problem)

    def warm_up_problem(self) -> Problem:
        objects = (("hallway", "room"), ("kitchen", "room"))
        init = frozenset({Atom("at", ("hallway",)), Atom("door", ("hallway", "kitchen")),
                          Atom("door-open", ("hallway", "kitchen"))})
        return Problem("warm-up", objects, init, Exists((("?r", "room"),),
                                                        Atom("at", ("kitchen",))))


#: The one instance every part of llmdp uses for ScienceWorld.
DOMAIN = ScienceWorldDomain()
