"""Ground a `StripsDomain` problem for LAPKT: its reachable actions, computed in Python.

Static predicates (no action changes them) are resolved here; the rest is a delete-relaxed
reachability fixpoint (`planners.strips_reach`): an action is kept once every positive fluent
precondition can hold, and its add effects then become reachable. The goal is compiled into
hidden ``reach-goal`` actions (`planners.compile`). The result, a `GroundTask`, is what
`planners.lapkt_direct` hands to LAPKT's instantiator; `tests/envs/tw_cooking/test_domain.py`
checks it against the PDDL path.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from functools import cache, lru_cache
from typing import TYPE_CHECKING

from llmdp.pddl.model import Atom, Equals, Problem
from llmdp.planners.compile import GOAL_ACTION, GOAL_PREDICATE, Disjunct, Literal, goal_disjuncts
from llmdp.planners.ground_task import Cond, Effect, GroundTask, Unreachable, fluent_name
from llmdp.planners.ground_task import Schema as GroundSchema
from llmdp.planners.strips_reach import reachable_actions

if TYPE_CHECKING:
    from llmdp.pddl.strips import Lit, Schema, StripsDomain


@lru_cache(maxsize=64)
def _by_type(domain: StripsDomain, objects: frozenset[tuple[str, str]]) -> dict[str, list[str]]:
    """Objects of each type (subtypes included), sorted; the same for most problems in a row.
    Callers must not change the lists."""
    types = {t for _, t in objects} | set(domain.type_parents)
    return {t: sorted(o for o, c in objects if domain.is_subtype(c, t)) for t in types}


def _template(lit: Lit, params: Sequence[str]) -> tuple:
    """A literal as (predicate, slots): a slot is a parameter's index or a constant."""
    return (lit.predicate, *(params.index(a) if a in params else a for a in lit.args))


def _atom_of(template: tuple, binding: Sequence[str]) -> tuple:
    return (template[0], *(binding[t] if isinstance(t, int) else t for t in template[1:]))


def _order(params: Sequence[str], checked: Sequence[Lit]) -> list[int]:
    """Next, the parameter that completes the most static literals (the order in which the
    static bindings were once enumerated: the search's tie-breaking depends on it)."""
    chosen: list[int] = []
    left = list(range(len(params)))
    while left:
        bound = {params[i] for i in chosen}

        def completes(i: int, bound: set[str] = bound) -> int:
            return sum(1 for lit in checked if params[i] in lit.args
                       and all(a == params[i] or a in bound or a not in params
                               for a in lit.args))

        best = max(left, key=lambda i: (completes(i), -i))
        chosen.append(best)
        left.remove(best)
    return chosen


@cache
def _orders(domain: StripsDomain) -> dict[str, tuple[int, ...]]:
    """Per schema, the parameter order its ground actions are sorted by (names compared)."""
    fluents = domain.fluent_predicates
    out = {}
    for schema in domain.schemas:
        params = tuple(v for v, _ in schema.params)
        checked = [lit for lit in schema.pre if lit.predicate not in fluents]
        out[schema.name] = tuple(_order(params, checked))
    return out


def _reachable_actions(domain: StripsDomain, by_type: Mapping[str, list[str]],
                       init: frozenset[Atom]) -> tuple[dict[str, list[tuple]], set[Atom]]:
    """The delete-relaxed fixpoint (`strips_reach`): each schema's ground actions that can
    apply, sorted by the names of their parameters in the schema's order, and the atoms
    that can hold."""
    fired, known = reachable_actions(domain, by_type, init)
    orders = _orders(domain)
    return {name: sorted(bindings, key=lambda b, o=orders[name]: tuple(b[i] for i in o))
            for name, bindings in fired.items()}, known


def _ground_schema(schema: Schema, bindings: list[tuple], fluents: frozenset[str]
                   ) -> GroundSchema:
    pre = tuple(Cond(lit.predicate, lit.args, lit.positive) for lit in schema.pre
                if lit.predicate in fluents)
    effects = (*(Effect(lit.predicate, lit.args) for lit in schema.add),
               *(Effect(lit.predicate, lit.args, delete=True) for lit in schema.delete))
    return GroundSchema(schema.name, tuple(v for v, _ in schema.params), pre, effects,
                        list(bindings))


def _goal_schemas(domain: StripsDomain, disjuncts: Sequence[Disjunct],
                  objects: Mapping[str, str], known: set[Atom]) -> list[GroundSchema]:
    """One hidden reach-goal action per disjunct, bound where its literals can hold."""
    fluents = domain.fluent_predicates
    out = []
    for k, d in enumerate(disjuncts):
        bindings = list(_goal_bindings(d, objects, domain, known))
        pre = tuple(Cond(lit.atom.predicate, lit.atom.args, lit.positive) for lit in d.literals
                    if isinstance(lit.atom, Atom) and lit.atom.predicate in fluents)
        out.append(GroundSchema(f"{GOAL_ACTION}-{k}", tuple(n for n, _ in d.variables), pre,
                                (Effect(GOAL_PREDICATE, ()),), bindings))
    return out


def _goal_bindings(d: Disjunct, objects: Mapping[str, str], domain: StripsDomain,
                   known: set[Atom]) -> Iterator[tuple]:
    fluents = domain.fluent_predicates

    def possible(lit: Literal, env: Mapping[str, str]) -> bool:
        a = lit.atom
        if isinstance(a, Equals):
            return (env.get(a.left, a.left) == env.get(a.right, a.right)) == lit.positive
        atom = Atom(a.predicate, tuple(env.get(t, t) for t in a.args))
        if lit.positive or a.predicate not in fluents:
            return (atom in known) == lit.positive
        return True  # a fluent can always be made false, relaxed

    names = [n for n, _ in d.variables]
    domains = [[o for o, t in objects.items() if domain.is_subtype(t, type_)]
               for _, type_ in d.variables]
    env: dict[str, str] = {}

    def extend(i: int) -> Iterator[tuple]:
        if i == len(names):
            if all(possible(lit, env) for lit in d.literals):
                yield tuple(env[n] for n in names)
            return
        for value in domains[i]:
            env[names[i]] = value
            yield from extend(i + 1)
        env.pop(names[i], None)

    yield from extend(0)


def ground(domain: StripsDomain, problem: Problem) -> GroundTask:
    """The reachable, relevant part of ``problem``; `Unreachable` when the goal is out of reach
    even ignoring deletes. Call only when the goal does not already hold in the start state."""
    objects = dict(problem.objects)
    init = domain.derived_facts(problem.init)
    disjuncts = goal_disjuncts(problem.goal, objects, domain.is_subtype)
    if not disjuncts:
        raise Unreachable("the goal is contradictory or needs objects the problem lacks")
    by_type = _by_type(domain, frozenset(objects.items()))
    actions, known = _reachable_actions(domain, by_type, init)
    fluents = domain.fluent_predicates
    schemas = [_ground_schema(s, actions[s.name], fluents) for s in domain.schemas
               if actions[s.name]]
    goal_schemas = _goal_schemas(domain, disjuncts, objects, known)
    if not any(s.bindings for s in goal_schemas):
        raise Unreachable("no objects can satisfy the goal even ignoring deletes")
    # Positive fluent preconditions and add effects of reachable actions are reachable atoms,
    # already in `known`; only negative preconditions and deletes may name others.
    mentioned = {fluent_name(a.predicate, a.args) for a in known if a.predicate in fluents}
    others = {s.name: [_template(lit, [v for v, _ in s.params]) for lit in (
        *(lit for lit in s.pre if not lit.positive and lit.predicate in fluents), *s.delete)]
        for s in domain.schemas}
    for name, bindings in actions.items():
        for template in others[name]:
            for binding in bindings:
                atom = _atom_of(template, binding)
                mentioned.add(fluent_name(atom[0], atom[1:]))
    for schema in goal_schemas:
        for binding in schema.bindings:
            env = dict(zip(schema.params, binding, strict=True))
            for cond in schema.pre:
                mentioned.add(fluent_name(cond.predicate, tuple(env.get(a, a) for a in cond.args)))
            for effect in schema.effects:
                mentioned.add(fluent_name(effect.predicate,
                                          tuple(env.get(a, a) for a in effect.args)))
    init_names = sorted(fluent_name(a.predicate, a.args) for a in init if a.predicate in fluents)
    return GroundTask(sorted(mentioned), init_names,
                      [*schemas, *(s for s in goal_schemas if s.bindings)])
