"""ALFWorld's domain behind the generic `PlanningDomain` interface: `DOMAIN`, used everywhere."""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from llmdp.envs.alfworld import vocabulary
from llmdp.envs.alfworld.domain import (
    ACTION_PARAMETERS,
    DOMAIN_NAME,
    INTERNAL_PREDICATES,
    PREDICATES,
    ROOT_TYPES,
    STATIC_PREDICATES,
    derived_facts,
    domain_text,
    is_receptacle_class,
    is_subtype,
    known_types,
    parent_type,
    type_facts,
)
from llmdp.envs.alfworld.grounding import ground
from llmdp.envs.alfworld.simulate import successor
from llmdp.pddl.domain import PlanningDomain, State
from llmdp.pddl.model import Action, Atom, Exists, Problem


class AlfredDomain(PlanningDomain):
    """ALFWorld at LLM-DP's level of abstraction: receptacles are places, items sit in them."""

    name = DOMAIN_NAME
    predicates = PREDICATES
    internal_predicates = INTERNAL_PREDICATES
    static_predicates = STATIC_PREDICATES
    action_parameters = ACTION_PARAMETERS
    root_types = ROOT_TYPES
    type_examples = "an ALFWorld class such as mug, countertop or desklamp (or item / receptacle)"

    def parent_type(self, cls: str) -> str:
        return parent_type(cls)

    def known_types(self, extra: Iterable[str] = ()) -> frozenset[str]:
        return known_types(extra)

    def constant_type(self, name: str, known: frozenset[str]) -> str | None:
        cls = vocabulary.class_of(name)
        return cls if cls in known else None

    def is_findable(self, cls: str) -> bool:
        return not is_receptacle_class(cls)

    def derived_facts(self, init: Iterable[Atom]) -> State:
        return derived_facts(init)

    def is_subtype(self, cls: str, ancestor: str) -> bool:
        return is_subtype(cls, ancestor)

    def successor(self, state: State, action: Action, types: Mapping[str, str]) -> State | None:
        return successor(state, action, types)

    def pddl_text(self, types: Iterable[str] = ()) -> str:
        return domain_text(types)

    def ground(self, problem: Problem) -> object:
        return ground(problem)

    def warm_up_problem(self) -> Problem:
        objects = (("apple_1", "apple"), ("countertop_1", "countertop"), ("fridge_1", "fridge"))
        init = type_facts(objects) | {Atom("inReceptacle", ("apple_1", "countertop_1"))}
        goal = Exists((("?t", "apple"), ("?r", "fridge")), Atom("inReceptacle", ("?t", "?r")))
        return Problem("warm-up", objects, init, goal)

    def param_names(self, predicate: str) -> tuple[str, ...]:
        if predicate == "examined":
            return ("?o", "?l")
        return tuple("?o" if t == "item" else "?r" for t in self.predicates[predicate])

    def type_hint(self, expected: str, type_: str, atom: str) -> str | None:
        if expected == "receptacle" and type_ not in ("object", "receptacle"):
            return (f"receptacles are the fixed places (countertop, fridge, cabinet, "
                    f"...) and a {type_} is a movable item, so drop `{atom}` or "
                    f"use a variable of a receptacle class")
        if expected == "item" and type_ not in ("object", "item"):
            return (f"{type_} is a receptacle (a fixed place), so use a variable of an "
                    f"item class such as mug here")
        return None


#: The one instance every part of llmdp uses for ALFWorld.
DOMAIN = AlfredDomain()
