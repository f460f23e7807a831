"""Read problem files printed by `printer.problem_text` back into the immutable model."""

from __future__ import annotations

from pathlib import Path

from llmdp.errors import DataError
from llmdp.pddl.domain import PlanningDomain
from llmdp.pddl.goal import parse_formula
from llmdp.pddl.model import Atom, Problem
from llmdp.pddl.sexpr import SExprError, SList, Sym, read_all, strip_comments, text_of


def _symbols(node: SList, what: str) -> list[str]:
    if not all(isinstance(i, Sym) for i in node.items):
        raise DataError(f"{what} may hold only names, found `{text_of(node)[:60]}`")
    return [i.text for i in node.items if isinstance(i, Sym)]


def _typed_objects(node: SList) -> list[tuple[str, str]]:
    tokens = _symbols(node, "(:objects ...)")[1:]
    out: list[tuple[str, str]] = []
    pending: list[str] = []
    i = 0
    while i < len(tokens):
        if tokens[i] == "-" and i + 1 < len(tokens):
            out.extend((name.lower(), tokens[i + 1].lower()) for name in pending)
            pending = []
            i += 2
        else:
            pending.append(tokens[i])
            i += 1
    if pending:
        raise DataError(f"objects {' '.join(pending)} have no type; write `{pending[0]} - <class>`")
    return out


def parse_problem(text: str, domain: PlanningDomain) -> Problem:
    """Parse one ``(define (problem ...))``; raises `DataError` or `GoalError` when malformed."""
    try:
        nodes = read_all(strip_comments(text))
    except SExprError as e:
        raise DataError(f"problem file: {e}") from None
    if len(nodes) != 1 or not isinstance(nodes[0], SList) or nodes[0].head() != "define":
        raise DataError("a problem file holds exactly one (define (problem NAME) ...)")
    name = ""
    objects: list[tuple[str, str]] = []
    init: set[Atom] = set()
    goal_node = None
    for section in nodes[0].items[1:]:
        if not isinstance(section, SList):
            raise DataError(f"unexpected `{text_of(section)}` in the problem file")
        head = section.head()
        if head == "problem":
            name = _symbols(section, "(problem NAME)")[1]
        elif head == ":objects":
            objects = _typed_objects(section)
        elif head == ":init":
            for fact in section.items[1:]:
                if not isinstance(fact, SList):
                    raise DataError(f"init facts are atoms in parentheses, found `{text_of(fact)}`")
                words = _symbols(fact, "an init fact")
                predicate = domain.canonical_predicate(words[0])
                if predicate is None:
                    raise DataError(f"unknown predicate in init fact `{text_of(fact)}`")
                if predicate not in domain.internal_predicates:  # derived again when planning
                    init.add(Atom(predicate, tuple(w.lower() for w in words[1:])))
        elif head == ":goal":
            if len(section.items) != 2:
                raise DataError("(:goal ...) must hold exactly one formula")
            goal_node = section.items[1]
    if goal_node is None:
        raise DataError("the problem file has no (:goal ...)")
    types = dict(objects)
    goal = parse_formula(goal_node, domain, types=domain.known_types(types.values()),
                         constant_type=types.get)
    return Problem(name=name, objects=tuple(sorted(objects)), init=frozenset(init), goal=goal)


def read_problem(path: str | Path, domain: PlanningDomain) -> Problem:
    """`parse_problem` of a file."""
    return parse_problem(Path(path).read_text(), domain)
