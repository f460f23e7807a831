"""A `StripsDomain` as PDDL text, for the reference planning path (Tarski + clingo + LAPKT)."""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from llmdp.pddl.strips import Lit, Schema, StripsDomain

REQUIREMENTS = ":strips :typing :negative-preconditions :equality"


def _types(domain: StripsDomain, extra: Iterable[str]) -> str:
    children: dict[str, list[str]] = {}
    for cls, parent in domain.type_parents.items():
        if parent:
            children.setdefault(parent, []).append(cls)
    for cls in sorted(set(extra) - set(domain.type_parents)):
        if domain.default_parent:
            children.setdefault(domain.default_parent, []).append(cls)
    def depth(cls: str) -> int:
        return 0 if not domain.type_parents.get(cls) else 1 + depth(domain.type_parents[cls])

    # parents before their children: Tarski wants a type declared before it is a parent
    ordered = sorted(children.items(), key=lambda kv: (depth(kv[0]), kv[0]))
    lines = [f"    {' '.join(sorted(kids))} - {parent}" for parent, kids in ordered]
    return "  (:types\n" + "\n".join(lines) + "\n  )"


def _predicates(domain: StripsDomain) -> str:
    lines = []
    for name, types in domain.signatures.items():
        args = " ".join(f"?a{i} - {t}" for i, t in enumerate(types))
        lines.append(f"    ({name}{' ' + args if args else ''})")
    return "  (:predicates\n" + "\n".join(lines) + "\n  )"


def _lit(lit: Lit) -> str:
    atom = "(" + " ".join((lit.predicate, *lit.args)) + ")"
    return atom if lit.positive else f"(not {atom})"


def _action(schema: Schema) -> str:
    params = " ".join(f"{v} - {t}" for v, t in schema.params)
    pre = " ".join(_lit(lit) for lit in schema.pre)
    effects = " ".join([*(_lit(lit) for lit in schema.add),
                        *(f"(not {_lit(lit)})" for lit in schema.delete)])
    precondition = f"    :precondition (and {pre})\n" if schema.pre else ""
    return (f"  (:action {schema.name}\n    :parameters ({params})\n{precondition}"
            f"    :effect (and {effects}))\n")


def domain_text(domain: StripsDomain, types: Iterable[str] = ()) -> str:
    """The domain as PDDL: requirements, types (plus ``types`` outside the hierarchy),
    predicates and actions."""
    actions = "\n".join(_action(s) for s in domain.schemas)
    declared = " ".join(f"{c} - {t}" for c, t in sorted(domain.constants.items()))
    constants = f"\n  (:constants {declared})" if declared else ""
    return (f"(define (domain {domain.name})\n  (:requirements {REQUIREMENTS})\n"
            f"{_types(domain, types)}{constants}\n{_predicates(domain)}\n\n{actions})\n")
