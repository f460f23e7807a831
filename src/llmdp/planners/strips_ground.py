"""Ground a `StripsDomain` problem for LAPKT: its reachable actions, computed in Python.

Static predicates (no action changes them) are resolved here; the rest is a delete-relaxed
reachability fixpoint: an action is kept once every positive fluent precondition can hold,
and its add effects then become reachable. The goal is compiled into hidden ``reach-goal``
actions (`planners.compile`). The result, a `GroundTask`, is what `planners.lapkt_direct`
hands to LAPKT's instantiator; `tests/pddl/test_strips.py` checks it against the PDDL path.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING

from llmdp.pddl.model import Atom, Equals, Problem
from llmdp.planners.compile import GOAL_ACTION, GOAL_PREDICATE, Disjunct, Literal, goal_disjuncts
from llmdp.planners.ground_task import Cond, Effect, GroundTask, Unreachable, fluent_name
from llmdp.planners.ground_task import Schema as GroundSchema

if TYPE_CHECKING:
    from llmdp.pddl.strips import Lit, Schema, StripsDomain


def _by_type(domain: StripsDomain, objects: Mapping[str, str]) -> dict[str, list[str]]:
    types = {t for _, t in objects.items()} | set(domain.type_parents)
    return {t: sorted(o for o, c in objects.items() if domain.is_subtype(c, t)) for t in types}


@dataclass(frozen=True)
class _Compiled:
    """What grounding needs of one schema, worked out once per domain."""

    params: tuple[str, ...]
    order: tuple[int, ...]  # the enumeration order of the parameters
    ready: tuple[tuple[tuple, ...], ...]  # per position: static (template, positive) to check
    needs: tuple[tuple, ...]  # positive fluent preconditions, as templates
    adds: tuple[tuple, ...]


def _template(lit: Lit, params: Sequence[str]) -> tuple:
    """A literal as (predicate, slots): a slot is a parameter's index or a constant."""
    return (lit.predicate, *(params.index(a) if a in params else a for a in lit.args))


def _atom_of(template: tuple, binding: Sequence[str]) -> tuple:
    return (template[0], *(binding[t] if isinstance(t, int) else t for t in template[1:]))


def _order(params: Sequence[str], checked: Sequence[Lit]) -> list[int]:
    """Next, the parameter that completes the most static literals, so that they prune early."""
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
def _compile(domain: StripsDomain) -> dict[str, _Compiled]:
    fluents = domain.fluent_predicates
    out = {}
    for schema in domain.schemas:
        params = tuple(v for v, _ in schema.params)
        checked = [lit for lit in schema.pre if lit.predicate not in fluents]
        order = _order(params, checked) if params else []
        position = {params[i]: k for k, i in enumerate(order)}
        ready: list[list[tuple]] = [[] for _ in order]
        for lit in checked:
            k = max((position[a] for a in lit.args if a in position), default=0)
            if ready:
                ready[k].append((_template(lit, params), lit.positive))
        out[schema.name] = _Compiled(
            params, tuple(order), tuple(tuple(r) for r in ready),
            tuple(_template(lit, params) for lit in schema.pre
                  if lit.positive and lit.predicate in fluents),
            tuple(_template(lit, params) for lit in schema.add))
    return out


def _static_bindings(schema: Schema, compiled: _Compiled, by_type: Mapping[str, list[str]],
                     statics: set[tuple], fluents: frozenset[str]) -> list[tuple[str, ...]]:
    """Parameter tuples that satisfy every static literal (positive and negative)."""
    if not compiled.params:
        return [()] if all(((lit.predicate, *lit.args) in statics) == lit.positive
                           for lit in schema.pre if lit.predicate not in fluents) else []
    domains = [by_type.get(t, []) for _, t in schema.params]
    binding: list[str] = [""] * len(compiled.params)
    out: list[tuple[str, ...]] = []
    order, ready = compiled.order, compiled.ready

    def extend(k: int) -> None:
        if k == len(order):
            out.append(tuple(binding))
            return
        i = order[k]
        for value in domains[i]:
            binding[i] = value
            if all((_atom_of(t, binding) in statics) == positive for t, positive in ready[k]):
                extend(k + 1)

    extend(0)
    return out


def _reachable_actions(domain: StripsDomain, by_type: Mapping[str, list[str]],
                       init: frozenset[Atom]) -> tuple[dict[str, list[tuple]], set[Atom]]:
    """The delete-relaxed fixpoint: ground actions that can apply, and atoms that can hold."""
    fluents = domain.fluent_predicates
    compiled = _compile(domain)
    facts = {(a.predicate, *a.args) for a in init}
    statics = {f for f in facts if f[0] not in fluents}
    known = set(facts)
    actions: dict[str, list[tuple]] = {s.name: [] for s in domain.schemas}
    pending = {s.name: _static_bindings(s, compiled[s.name], by_type, statics, fluents)
               for s in domain.schemas}
    changed = True
    while changed:
        changed = False
        for schema in domain.schemas:
            needs, adds = compiled[schema.name].needs, compiled[schema.name].adds
            waiting = []
            for binding in pending[schema.name]:
                if not all(_atom_of(t, binding) in known for t in needs):
                    waiting.append(binding)
                    continue
                actions[schema.name].append(binding)
                for t in adds:
                    atom = _atom_of(t, binding)
                    if atom not in known:
                        known.add(atom)
                        changed = True
            pending[schema.name] = waiting
    return actions, {Atom(f[0], tuple(f[1:])) for f in known}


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
    by_type = _by_type(domain, objects)
    actions, known = _reachable_actions(domain, by_type, init)
    fluents = domain.fluent_predicates
    schemas = [_ground_schema(s, actions[s.name], fluents) for s in domain.schemas
               if actions[s.name]]
    goal_schemas = _goal_schemas(domain, disjuncts, objects, known)
    if not any(s.bindings for s in goal_schemas):
        raise Unreachable("no objects can satisfy the goal even ignoring deletes")
    mentioned = {fluent_name(a.predicate, a.args) for a in known if a.predicate in fluents}
    for schema in (*schemas, *goal_schemas):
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
