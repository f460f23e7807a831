"""A STRIPS domain written as data: one model gives the PDDL text, the semantics and a grounding.

A domain defined with `StripsDomain` (typed action schemas whose preconditions are positive or
negative literals and whose effects add and delete atoms) needs no hand-written simulator or
grounder: `successor` applies a ground action, `pddl_text` prints the domain for the reference
PDDL path (Tarski + clingo), and `llmdp.planners.strips_ground.ground` computes the reachable
ground actions for LAPKT's C++ search directly, which is much faster than the PDDL path (a
domain's ``ground`` calls it: the planner layer sits above this one).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import cached_property

from llmdp.pddl.domain import PlanningDomain, State
from llmdp.pddl.model import Action, Atom


@dataclass(frozen=True)
class Lit:
    """A precondition literal over ``?parameters`` and constants."""

    predicate: str
    args: tuple[str, ...] = ()
    positive: bool = True


@dataclass(frozen=True)
class Schema:
    """One action schema: typed parameters, precondition literals, add and delete atoms."""

    name: str
    params: tuple[tuple[str, str], ...]
    pre: tuple[Lit, ...] = ()
    add: tuple[Lit, ...] = ()
    delete: tuple[Lit, ...] = ()


def lits(*specs: str) -> tuple[Lit, ...]:
    """``lits("at ?r", "not opened ?c")`` -> literals: a compact way to write schemas."""
    out = []
    for spec in specs:
        words = spec.split()
        positive = words[0] != "not"
        if not positive:
            words = words[1:]
        out.append(Lit(words[0], tuple(words[1:]), positive))
    return tuple(out)


def bind(lit: Lit, env: Mapping[str, str]) -> Atom:
    """The ground atom of a literal under a binding of its parameters."""
    return Atom(lit.predicate, tuple(env.get(a, a) for a in lit.args))


class StripsDomain(PlanningDomain):
    """A `PlanningDomain` whose actions are `Schema` values; subclasses fill in the tables."""

    #: Every type with its parent (the root's parent is "").
    type_parents: Mapping[str, str] = {"object": ""}
    #: Every predicate's argument types (`predicates` holds the public ones, for goals).
    signatures: Mapping[str, tuple[str, ...]] = {}
    #: The action schemas, in the order their ground actions are handed to the search.
    schemas: tuple[Schema, ...] = ()
    #: Where a class outside `type_parents` belongs ("" : unknown classes are refused).
    default_parent: str = ""

    @cached_property
    def schema_by_name(self) -> dict[str, Schema]:
        return {s.name: s for s in self.schemas}

    @cached_property
    def action_parameters(self) -> dict[str, tuple[str, ...]]:  # type: ignore[override]
        return {s.name: tuple(t for _, t in s.params) for s in self.schemas}

    @cached_property
    def fluent_predicates(self) -> frozenset[str]:
        """Predicates some action adds or deletes; the others are static."""
        return frozenset(lit.predicate for s in self.schemas for lit in (*s.add, *s.delete))

    def parent_type(self, cls: str) -> str:
        if cls in self.type_parents:
            return self.type_parents[cls]
        return self.default_parent

    def known_types(self, extra: Iterable[str] = ()) -> frozenset[str]:
        return frozenset((*self.type_parents, *extra))

    def successor(self, state: State, action: Action, types: Mapping[str, str]) -> State | None:
        schema = self.schema_by_name.get(action.name)
        if schema is None or len(schema.params) != len(action.args):
            return None
        env = {}
        for (var, type_), arg in zip(schema.params, action.args, strict=True):
            if arg not in types or not self.is_subtype(types[arg], type_):
                return None
            env[var] = arg
        for lit in schema.pre:
            if (bind(lit, env) in state) != lit.positive:
                return None
        removed = {bind(lit, env) for lit in schema.delete}
        added = {bind(lit, env) for lit in schema.add}
        return frozenset((state - removed) | added)

    def pddl_text(self, types: Iterable[str] = ()) -> str:
        from llmdp.pddl.strips_print import domain_text

        return domain_text(self, types)
