"""Compile a goal formula into quantifier-free disjuncts, the way FF compiles ADL goals.

Each disjunct becomes one hidden ``reach-goal`` action whose parameters are the existential
variables and whose precondition is a conjunction of literals; the planners then aim at the
nullary ``goal-reached``. Negated ``exists`` is expanded over the problem's objects. The normal
form can be exponential in the goal (every ``not (and ...)`` doubles it), so its size is counted
first and a goal over MAX_DISJUNCTS is refused (`GoalTooHard`, an ERROR plan status).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping
from dataclasses import dataclass

from llmdp.errors import GoalTooHard
from llmdp.pddl.model import And, Atom, Equals, Exists, Formula, Not

Subtype = Callable[[str, str], bool]

MAX_DISJUNCTS = 256  # one hidden goal action each: more is no goal anyone meant
MAX_INSTANCES = 10_000  # objects^variables of one negated exists, expanded over the objects
GOAL_ACTION = "reach-goal"
GOAL_PREDICATE = "goal-reached"


@dataclass(frozen=True)
class Literal:
    """An atom or equality, possibly negated."""

    positive: bool
    atom: Atom | Equals

    def terms(self) -> tuple[str, ...]:
        a = self.atom
        return a.args if isinstance(a, Atom) else (a.left, a.right)


@dataclass(frozen=True)
class Disjunct:
    """``exists variables: and(literals)``, one way the goal can be true."""

    variables: tuple[tuple[str, str], ...]
    literals: tuple[Literal, ...]


def _substitute(f: Formula, env: Mapping[str, str]) -> Formula:
    if isinstance(f, Atom):
        return Atom(f.predicate, tuple(env.get(a, a) for a in f.args))
    if isinstance(f, Equals):
        return Equals(env.get(f.left, f.left), env.get(f.right, f.right))
    if isinstance(f, Not):
        return Not(_substitute(f.arg, env))
    if isinstance(f, And):
        return And(tuple(_substitute(p, env) for p in f.parts))
    if isinstance(f, Exists):
        inner = {k: v for k, v in env.items() if k not in {n for n, _ in f.variables}}
        return Exists(f.variables, _substitute(f.body, inner))
    raise TypeError(f"not a formula: {f!r}")


Conjunction = tuple[list[tuple[str, str]], list[Literal]]  # (variables, literals)


class _Compiler:
    def __init__(self, objects: Mapping[str, str], is_subtype: Subtype) -> None:
        self.objects = objects
        self.is_subtype = is_subtype
        self.used: set[str] = set()

    def fresh(self, name: str) -> str:
        candidate, k = name, 1
        while candidate in self.used:
            k += 1
            candidate = f"{name}_{k}"
        self.used.add(candidate)
        return candidate

    def dnf(self, f: Formula, positive: bool) -> list[Conjunction]:
        """Disjunctive normal form of ``f`` (or its negation); exists lifted to the top."""
        if isinstance(f, (Atom, Equals)):
            return [([], [Literal(positive, f)])]
        if isinstance(f, Not):
            return self.dnf(f.arg, not positive)
        if isinstance(f, And):
            parts = [self.dnf(p, positive) for p in f.parts]
            if positive:  # a conjunction of DNFs: the cross product of their disjuncts
                return [(sum((c[0] for c in combo), []), sum((c[1] for c in combo), []))
                        for combo in itertools.product(*parts)]
            return [d for p in parts for d in p]  # not(and) = or(not ...)
        if isinstance(f, Exists):
            if positive:
                env = {}
                variables = []
                for name, type_ in f.variables:
                    env[name] = self.fresh(name)
                    variables.append((env[name], type_))
                return [(variables + vs, lits)
                        for vs, lits in self.dnf(_substitute(f.body, env), True)]
            # not exists = forall not: one conjunct per binding of the variables
            domains = [[o for o, t in self.objects.items() if self.is_subtype(t, type_)]
                       for _, type_ in f.variables]
            names = [n for n, _ in f.variables]
            instances = [_substitute(f.body, dict(zip(names, values, strict=True)))
                         for values in itertools.product(*domains)]
            if not instances:
                return [([], [])]
            return self.dnf(And(tuple(Not(i) for i in instances)), True)
        raise TypeError(f"not a formula: {f!r}")


def _saturating(value: int) -> int:
    return min(value, MAX_DISJUNCTS + 1)


class _Size:
    """How many disjuncts (and negated-exists instances) the normal form would have, counted
    without building it, so that a goal that would blow up is refused in microseconds."""

    def __init__(self, objects: Mapping[str, str], is_subtype: Subtype) -> None:
        self.objects, self.is_subtype = objects, is_subtype

    def disjuncts(self, f: Formula, positive: bool) -> int:
        if isinstance(f, (Atom, Equals)):
            return 1
        if isinstance(f, Not):
            return self.disjuncts(f.arg, not positive)
        if isinstance(f, And):
            counts = [self.disjuncts(p, positive) for p in f.parts]
            total = 1 if positive else 0
            for count in counts:
                total = _saturating(total * count if positive else total + count)
            return total
        if isinstance(f, Exists):
            if positive:
                return self.disjuncts(f.body, True)
            instances = 1
            for _, type_ in f.variables:
                size = sum(1 for t in self.objects.values() if self.is_subtype(t, type_))
                instances = min(instances * size, MAX_INSTANCES + 1)
            if instances > MAX_INSTANCES:
                raise GoalTooHard(f"a negated exists of the goal stands for over {MAX_INSTANCES} "
                                  "cases; negate single facts instead")
            each = self.disjuncts(f.body, False)
            return 1 if each == 1 or not instances else _saturating(each ** min(instances, 64))
        raise TypeError(f"not a formula: {f!r}")


def _simplify(literals: list[Literal]) -> list[Literal] | None:
    """Drop duplicates and ground equalities; None when the conjunction is contradictory."""
    out: list[Literal] = []
    seen: set[Literal] = set()
    for lit in literals:
        a = lit.atom
        if isinstance(a, Equals) and not a.left.startswith("?") and not a.right.startswith("?"):
            if (a.left == a.right) != lit.positive:
                return None
            continue
        if isinstance(a, Equals) and a.left == a.right:
            if not lit.positive:
                return None
            continue
        if Literal(not lit.positive, a) in seen:
            return None
        if lit not in seen:
            seen.add(lit)
            out.append(lit)
    return out


def goal_disjuncts(goal: Formula, objects: Mapping[str, str],
                   is_subtype: Subtype) -> list[Disjunct]:
    """The goal as a list of disjuncts, none contradictory; empty if it can never hold.

    ``is_subtype`` is the domain's type test (`PlanningDomain.is_subtype`).
    """
    if _Size(objects, is_subtype).disjuncts(goal, True) > MAX_DISJUNCTS:
        raise GoalTooHard(f"the goal has over {MAX_DISJUNCTS} ways to be true once its negations "
                          "are spread out; state one conjunction of facts")
    result = []
    for variables, conjunction in _Compiler(objects, is_subtype).dnf(goal, True):
        literals = _simplify(conjunction)
        if literals is None:
            continue
        mentioned = {t for lit in literals for t in lit.terms()}
        # an unused variable still needs some object of its type
        if all(name in mentioned or any(is_subtype(t, type_) for t in objects.values())
               for name, type_ in variables):
            kept = tuple((n, t) for n, t in variables if n in mentioned)
            result.append(Disjunct(kept, tuple(literals)))
    return result
