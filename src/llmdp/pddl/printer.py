"""Pure printers from the immutable model to PDDL text."""

from __future__ import annotations

from itertools import groupby

from llmdp.pddl.domain import PlanningDomain
from llmdp.pddl.model import And, Atom, Equals, Exists, Formula, Not, Problem


def atom_text(atom: Atom) -> str:
    """``(inReceptacle mug_1 cabinet_2)``; ``(handEmpty)`` for a nullary atom."""
    return "(" + " ".join((atom.predicate, *atom.args)) + ")"


def formula_text(f: Formula) -> str:
    """One formula on one line, in the domain's spelling."""
    if isinstance(f, Atom):
        return atom_text(f)
    if isinstance(f, Not):
        return f"(not {formula_text(f.arg)})"
    if isinstance(f, And):
        return "(and" + "".join(" " + formula_text(p) for p in f.parts) + ")"
    if isinstance(f, Equals):
        return f"(= {f.left} {f.right})"
    if isinstance(f, Exists):
        variables = " ".join(f"{name} - {type_}" for name, type_ in f.variables)
        return f"(exists ({variables}) {formula_text(f.body)})"
    raise TypeError(f"not a formula: {f!r}")


def goal_text(f: Formula) -> str:
    """``(:goal ...)`` around a formula."""
    return f"(:goal {formula_text(f)})"


def objects_text(objects: tuple[tuple[str, str], ...]) -> str:
    """Objects grouped by type, one type per line, in a stable order."""
    by_type = sorted(objects, key=lambda o: (o[1], o[0]))
    lines = []
    for type_, group in groupby(by_type, key=lambda o: o[1]):
        lines.append("    " + " ".join(name for name, _ in group) + f" - {type_}")
    return "\n".join(lines)


# The goal's needs, so that parsers reading the problem alone (the `pddl` package) accept it.
_REQUIREMENTS = ":typing :negative-preconditions :equality :existential-preconditions"


def _name(name: str) -> str:
    cleaned = "".join(c if c.isalnum() or c in "-_" else "_" for c in name)
    return cleaned if cleaned and cleaned[0].isalpha() else f"p_{cleaned}"


def problem_text(problem: Problem, domain: PlanningDomain) -> str:
    """The problem file: objects, init (with the domain's derived internal facts) and goal."""
    init = sorted(domain.derived_facts(problem.init))
    objects = tuple(o for o in problem.objects if o[0] not in domain.constants)
    init_lines = "\n".join("    " + atom_text(a) for a in init)
    return (
        f"(define (problem {_name(problem.name)})\n"
        f"  (:domain {domain.name})\n"
        f"  (:requirements {_REQUIREMENTS})\n"
        f"  (:objects\n{objects_text(objects)}\n  )\n"
        f"  (:init\n{init_lines}\n  )\n"
        f"  {goal_text(problem.goal)}\n"
        ")\n"
    )
