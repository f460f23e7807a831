"""A grounded planning task as plain data: what a domain's own grounding hands to LAPKT.

A domain with a fast grounding of its own (`PlanningDomain.ground`) returns a `GroundTask`:
fluent and init atoms in LAPKT's spelling and action schemas with the parameter tuples to
instantiate; `lapkt_direct.load_task` builds the C++ task from it without PDDL text.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Cond:
    """A precondition literal over schema variables (``?o``) and constants."""

    predicate: str
    args: tuple[str, ...]
    positive: bool = True


@dataclass(frozen=True)
class Effect:
    """An add or delete effect; ``unless=(c, ?v)`` skips it where ``?v`` is bound to ``c``."""

    predicate: str
    args: tuple[str, ...]
    delete: bool = False
    unless: tuple[str, str] | None = None


@dataclass
class Schema:
    """One action schema and the parameter tuples to instantiate it with."""

    name: str
    params: tuple[str, ...]
    pre: tuple[Cond, ...]
    effects: tuple[Effect, ...]
    bindings: list[tuple[str, ...]] = field(default_factory=list)


@dataclass
class GroundTask:
    """Fluent and init atoms in LAPKT's ``pred(a,b)`` spelling, and the schemas to instantiate."""

    fluents: list[str]
    init: list[str]
    schemas: list[Schema]


class Unreachable(Exception):
    """The goal cannot be reached even ignoring deletes; the message says why."""


def fluent_name(predicate: str, args: tuple[str, ...]) -> str:
    """LAPKT/Tarski's spelling of a ground atom."""
    return f"{predicate}({','.join(args)})"
