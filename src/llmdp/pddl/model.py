"""Immutable values for planning problems: built by pure functions, printed by `printer`.

Names are PDDL names (lower case, ``alarmclock_1``); variables start with ``?``. Types and their
hierarchy belong to the domain (`llmdp.pddl.domain.PlanningDomain`); in ALFWorld every receptacle
class (``cabinet``) is a subtype of ``receptacle`` and every movable or light class (``mug``,
``desklamp``) one of ``item``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass


@dataclass(frozen=True, order=True)
class Atom:
    """A predicate applied to constants or ``?variables``: ``(inReceptacle mug_1 cabinet_2)``."""

    predicate: str
    args: tuple[str, ...] = ()


@dataclass(frozen=True)
class Not:
    """Negation of a formula."""

    arg: Formula


@dataclass(frozen=True)
class And:
    """Conjunction of formulas."""

    parts: tuple[Formula, ...]


@dataclass(frozen=True)
class Equals:
    """Equality of two terms (constants or variables): ``(= ?t1 ?t2)``."""

    left: str
    right: str


@dataclass(frozen=True)
class Exists:
    """Existential quantification over typed variables: ``(exists (?t - plate) ...)``."""

    variables: tuple[tuple[str, str], ...]  # (?name, type)
    body: Formula


Formula = Atom | Not | And | Equals | Exists


@dataclass(frozen=True)
class Action:
    """One ground step of a plan: a domain action name and its constant arguments."""

    name: str
    args: tuple[str, ...]

    def __str__(self) -> str:
        return f"({' '.join((self.name, *self.args))})"


@dataclass(frozen=True)
class Problem:
    """A planning problem over one domain.

    ``objects`` maps each constant to its type (``("mug_1", "mug")``), sorted by name so that two
    equal problems print identically; ``init`` holds the true ground atoms (closed world).
    """

    name: str
    objects: tuple[tuple[str, str], ...]
    init: frozenset[Atom]
    goal: Formula


def rename(formula: Formula, names: Mapping[str, str]) -> Formula:
    """The formula with constants renamed (a goal's thing not seen yet becomes its
    placeholder); variables and unnamed constants are kept."""
    if isinstance(formula, Atom):
        return Atom(formula.predicate, tuple(names.get(a, a) for a in formula.args))
    if isinstance(formula, Equals):
        return Equals(names.get(formula.left, formula.left),
                      names.get(formula.right, formula.right))
    if isinstance(formula, Not):
        return Not(rename(formula.arg, names))
    if isinstance(formula, And):
        return And(tuple(rename(p, names) for p in formula.parts))
    if isinstance(formula, Exists):
        return Exists(formula.variables, rename(formula.body, names))
    raise TypeError(f"not a formula: {formula!r}")
