"""Ground a `StripsDomain` problem for LAPKT: its reachable actions, computed in Python.

Static predicates (no action changes them) are resolved here; the rest is a delete-relaxed
reachability fixpoint: an action is kept once every positive fluent precondition can hold,
and its add effects then become reachable. The goal is compiled into hidden ``reach-goal``
actions (`planners.compile`). The result, a `GroundTask`, is what `planners.lapkt_direct`
hands to LAPKT's instantiator; `tests/envs/tw_cooking/test_domain.py` checks it against the
PDDL path.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from functools import cache, lru_cache
from operator import itemgetter
from typing import TYPE_CHECKING

from llmdp.pddl.model import Atom, Equals, Problem
from llmdp.planners.compile import GOAL_ACTION, GOAL_PREDICATE, Disjunct, Literal, goal_disjuncts
from llmdp.planners.ground_task import Cond, Effect, GroundTask, Unreachable, fluent_name
from llmdp.planners.ground_task import Schema as GroundSchema

if TYPE_CHECKING:
    from llmdp.pddl.strips import Lit, Schema, StripsDomain


@lru_cache(maxsize=64)
def _by_type(domain: StripsDomain, objects: frozenset[tuple[str, str]]) -> dict[str, list[str]]:
    """Objects of each type (subtypes included), sorted; the same for most problems in a row.
    Callers must not change the lists."""
    types = {t for _, t in objects} | set(domain.type_parents)
    return {t: sorted(o for o, c in objects if domain.is_subtype(c, t)) for t in types}


@dataclass(frozen=True)
class _Compiled:
    """What grounding needs of one schema, worked out once per domain."""

    params: tuple[str, ...]
    order: tuple[int, ...]  # the enumeration order of the parameters
    ready: tuple[tuple[tuple, ...], ...]  # per position: static (template, positive) to check
    needs: tuple[Callable[[Sequence[str]], tuple], ...]  # positive fluent preconditions
    adds: tuple[Callable[[Sequence[str]], tuple], ...]  # add effects (atoms of a binding)


def _template(lit: Lit, params: Sequence[str]) -> tuple:
    """A literal as (predicate, slots): a slot is a parameter's index or a constant."""
    return (lit.predicate, *(params.index(a) if a in params else a for a in lit.args))


def _atom_of(template: tuple, binding: Sequence[str]) -> tuple:
    return (template[0], *(binding[t] if isinstance(t, int) else t for t in template[1:]))


def _builder(template: tuple) -> Callable[[Sequence[str]], tuple]:
    """`_atom_of` for one template, made once: the grounding's inner loop calls it ~10^6
    times a run."""
    predicate, slots = template[0], template[1:]
    if slots and all(isinstance(t, int) for t in slots):
        pick = itemgetter(*slots)
        if len(slots) == 1:
            return lambda binding: (predicate, pick(binding))
        return lambda binding: (predicate, *pick(binding))
    return lambda binding: _atom_of(template, binding)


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
            tuple(_builder(_template(lit, params)) for lit in schema.pre
                  if lit.positive and lit.predicate in fluents),
            tuple(_builder(_template(lit, params)) for lit in schema.add))
    return out


class _StaticIndex:
    """The static facts, and for each (predicate, position, the other arguments) the values
    that position takes: the candidates of a parameter come from the facts that mention it,
    not from every object of its type."""

    def __init__(self, statics: set[tuple]) -> None:
        self.facts = statics
        self.values: dict[tuple, list[str]] = {}
        for fact in statics:
            for j in range(1, len(fact)):
                key = (fact[0], j, fact[1:j] + fact[j + 1:])
                self.values.setdefault(key, []).append(fact[j])

    def candidates(self, template: tuple, i: int, binding: Sequence[str]) -> list[str]:
        """Values of parameter ``i`` that make the positive ``template`` a static fact."""
        j = template.index(i)
        rest = tuple(binding[t] if isinstance(t, int) else t
                     for t in (*template[1:j], *template[j + 1:]))
        return self.values.get((template[0], j, rest), [])


def _pivot(compiled: _Compiled) -> tuple[tuple | None, ...]:
    """Per position, a positive static literal naming that position's parameter once (its
    facts give the candidates), or None (enumerate the parameter's type)."""
    out = []
    for k, i in enumerate(compiled.order):
        usable = [t for t, positive in compiled.ready[k] if positive and t[1:].count(i) == 1]
        out.append(usable[0] if usable else None)
    return tuple(out)


def _static_bindings(schema: Schema, compiled: _Compiled, by_type: Mapping[str, list[str]],
                     index: _StaticIndex, fluents: frozenset[str]) -> list[tuple[str, ...]]:
    """Parameter tuples that satisfy every static literal (positive and negative), in the
    order of the parameters' type lists."""
    statics = index.facts
    if not compiled.params:
        return [()] if all(((lit.predicate, *lit.args) in statics) == lit.positive
                           for lit in schema.pre if lit.predicate not in fluents) else []
    domains = [by_type.get(t, []) for _, t in schema.params]
    rank = [{o: n for n, o in enumerate(d)} for d in domains]
    binding: list[str] = [""] * len(compiled.params)
    out: list[tuple[str, ...]] = []
    order, ready, pivots = compiled.order, compiled.ready, _pivot(compiled)

    def extend(k: int) -> None:
        if k == len(order):
            out.append(tuple(binding))
            return
        i = order[k]
        pivot = pivots[k]
        if pivot is None:
            values: Sequence[str] = domains[i]
        else:
            typed = rank[i]
            values = sorted((v for v in index.candidates(pivot, i, binding) if v in typed),
                            key=typed.__getitem__)
        for value in values:
            binding[i] = value
            if all((_atom_of(t, binding) in statics) == positive for t, positive in ready[k]):
                extend(k + 1)

    extend(0)
    return out


@lru_cache(maxsize=512)
def _schema_candidates(domain: StripsDomain, name: str, statics: frozenset[tuple],
                       types: tuple[tuple[str, ...], ...]) -> list[tuple]:
    """One schema's static bindings from the static facts of its own predicates and its
    parameters' type lists. Kept for the next problems: the N worlds of one replan, and the
    replans of an episode, mostly differ in facts other schemas read."""
    schema = next(s for s in domain.schemas if s.name == name)
    by_type = {t: list(v) for (_, t), v in zip(schema.params, types, strict=True)}
    return _static_bindings(schema, _compile(domain)[name], by_type, _StaticIndex(set(statics)),
                            domain.fluent_predicates)


def _candidates(domain: StripsDomain, statics: set[tuple],
                by_type: Mapping[str, list[str]]) -> dict[str, list[tuple]]:
    out = {}
    for schema in domain.schemas:
        read = _static_predicates(domain, schema.name)
        mine = frozenset(f for f in statics if f[0] in read)
        types = tuple(tuple(by_type.get(t, ())) for _, t in schema.params)
        out[schema.name] = _schema_candidates(domain, schema.name, mine, types)
    return out


@cache
def _static_predicates(domain: StripsDomain, name: str) -> frozenset[str]:
    schema = next(s for s in domain.schemas if s.name == name)
    return frozenset(lit.predicate for lit in schema.pre
                     if lit.predicate not in domain.fluent_predicates)


def _reachable_actions(domain: StripsDomain, by_type: Mapping[str, list[str]],
                       init: frozenset[Atom]) -> tuple[dict[str, list[tuple]], set[Atom]]:
    """The delete-relaxed fixpoint: ground actions that can apply, and atoms that can hold.

    Each candidate waits on its first precondition not yet reachable and is looked at again
    only when that atom becomes reachable (not at every sweep), so the work is linear in the
    candidates and their preconditions. Each schema's actions keep the candidates' order."""
    fluents = domain.fluent_predicates
    compiled = _compile(domain)
    facts = {(a.predicate, *a.args) for a in init}
    known = set(facts)
    candidates = _candidates(domain, {f for f in facts if f[0] not in fluents}, by_type)
    fired: dict[str, list[int]] = {s.name: [] for s in domain.schemas}
    waiting: dict[tuple, list[tuple[str, int, int]]] = {}
    news: list[tuple] = []

    def advance(name: str, n: int, start: int) -> None:
        binding = candidates[name][n]
        needs = compiled[name].needs
        for k in range(start, len(needs)):
            atom = needs[k](binding)
            if atom not in known:
                waiting.setdefault(atom, []).append((name, n, k + 1))
                return
        fired[name].append(n)
        for add in compiled[name].adds:
            atom = add(binding)
            if atom not in known:
                known.add(atom)
                news.append(atom)

    for schema in domain.schemas:
        for n in range(len(candidates[schema.name])):
            advance(schema.name, n, 0)
    while news:
        for name, n, k in waiting.pop(news.pop(), ()):
            advance(name, n, k)
    actions = {name: [candidates[name][n] for n in sorted(ns)] for name, ns in fired.items()}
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
