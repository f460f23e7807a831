"""Build -> print -> parse with independent parsers (tarski, the `pddl` package) -> the same."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from pddl.logic.base import And as PAnd
from pddl.logic.base import ExistsCondition
from pddl.logic.base import Not as PNot
from pddl.logic.predicates import EqualTo, Predicate
from pddl.parser.domain import DomainParser
from tarski.io import FstripsReader
from tarski.syntax import Atom as TAtom
from tarski.syntax import CompoundFormula, QuantifiedFormula

from llmdp.envs.alfworld.domain import PREDICATES, derived_facts, domain_text
from llmdp.envs.alfworld.planning import DOMAIN
from llmdp.pddl.model import And, Atom, Equals, Exists, Formula, Not, Problem
from llmdp.pddl.printer import formula_text
from tests.support.alfred import parse_problem, problem_text, read_problem

REPO = Path(__file__).resolve().parents[2]
SAVED = sorted((REPO / "benchmarks" / "planner_problems").glob("*.pddl"))

OBJECTS = (("apple_1", "apple"), ("countertop_1", "countertop"), ("desklamp_1", "desklamp"),
           ("fridge_1", "fridge"), ("mug_1", "mug"), ("mug_2", "mug"))
CLASSES = ("mug", "apple", "desklamp", "item", "countertop", "fridge", "receptacle")


# ----- converters from the independent parsers' structures to our model -----

def _from_tarski(f) -> Formula:
    if isinstance(f, QuantifiedFormula):
        variables = tuple((v.symbol, v.sort.name) for v in f.variables)
        return Exists(variables, _from_tarski(f.formula))
    if isinstance(f, CompoundFormula):
        parts = tuple(_from_tarski(p) for p in f.subformulas)
        return Not(parts[0]) if str(f.connective) == "not" else And(parts)
    if isinstance(f, TAtom):
        terms = tuple(t.symbol for t in f.subterms)
        if f.predicate.symbol == "=" or str(f.predicate.symbol) == "=":
            return Equals(*terms)
        return Atom(DOMAIN.canonical_predicate(f.predicate.name), terms)
    raise TypeError(f)


def _collapse(f: Formula) -> Formula:
    """Both parsers read ``(and X)`` as ``X``; compare modulo that."""
    if isinstance(f, And):
        parts = tuple(_collapse(p) for p in f.parts)
        return parts[0] if len(parts) == 1 else And(parts)
    if isinstance(f, Not):
        return Not(_collapse(f.arg))
    if isinstance(f, Exists):
        return Exists(f.variables, _collapse(f.body))
    return f


def _flat(f: Formula) -> Formula:
    """The `pddl` package also flattens nested ``and``, drops repeated parts and may reorder the
    variables of an ``exists``."""
    if isinstance(f, And):
        parts: list[Formula] = []
        for p in (_flat(q) for q in f.parts):
            for q in (p.parts if isinstance(p, And) else (p,)):
                if q not in parts:
                    parts.append(q)
        return parts[0] if len(parts) == 1 else And(tuple(parts))
    if isinstance(f, Not):
        return Not(_flat(f.arg))
    if isinstance(f, Exists):
        return Exists(tuple(sorted(f.variables)), _flat(f.body))
    return f


def _tarski_problem(problem: Problem) -> Problem:
    reader = FstripsReader(raise_on_error=True, theories=None)
    reader.parse_domain_string(domain_text({t for _, t in problem.objects}))
    reader.parse_instance_string(problem_text(problem))
    parsed = reader.problem
    objects = tuple(sorted((c.symbol, c.sort.name) for c in parsed.language.constants()))
    init = frozenset(Atom(DOMAIN.canonical_predicate(a.predicate.name),
                          tuple(t.symbol for t in a.subterms)) for a in parsed.init.as_atoms())
    return Problem(parsed.name, objects, init, _from_tarski(parsed.goal))


def _from_pddl(f) -> Formula:
    if isinstance(f, ExistsCondition):
        variables = tuple((f"?{v.name}", str(sorted(v.type_tags)[0])) for v in f.variables)
        return Exists(variables, _from_pddl(f.condition))
    if isinstance(f, PAnd):
        return And(tuple(_from_pddl(p) for p in f.operands))
    if isinstance(f, PNot):
        return Not(_from_pddl(f.argument))
    if isinstance(f, EqualTo):
        return Equals(*(_term(t) for t in (f.left, f.right)))
    if isinstance(f, Predicate):
        return Atom(str(f.name), tuple(_term(t) for t in f.terms))
    raise TypeError(f)


def _term(t) -> str:
    return f"?{t.name}" if type(t).__name__ == "Variable" else str(t.name)


_DOMAIN_PARSER = DomainParser()  # building its grammar takes a second; parse with one


def _pddl_goal(goal: Formula, objects: tuple[tuple[str, str], ...]) -> Formula:
    """The `pddl` package reads `exists` only in domains, so the goal becomes a precondition."""
    constants = " ".join(f"{name} - {type_}" for name, type_ in objects)
    check = (f"  (:action check\n    :parameters ()\n"
             f"    :precondition {formula_text(goal)}\n    :effect (handEmpty))\n)\n")
    text = domain_text().replace("  (:predicates", f"  (:constants {constants})\n  (:predicates", 1)
    text = text.rstrip()[:-1] + check
    (action,) = [a for a in _DOMAIN_PARSER(text).actions if str(a.name) == "check"]
    return _from_pddl(action.precondition)


# ----- random problems -----

def _compatible(scope: dict[str, str], expected: str) -> list[str]:
    from llmdp.envs.alfworld.domain import is_subtype

    names = [v for v, t in scope.items() if is_subtype(t, expected)]
    return names + [o for o, t in OBJECTS if is_subtype(t, expected)]


def _draw_formula(draw, scope: dict[str, str], depth: int, counter: list[int]) -> Formula:
    kinds = ["atom", "equals"] + (["and", "not", "exists"] if depth > 0 else [])
    kind = draw(st.sampled_from(kinds))
    if kind == "atom":
        predicate = draw(st.sampled_from(sorted(PREDICATES)))
        args = tuple(draw(st.sampled_from(_compatible(scope, t))) for t in PREDICATES[predicate])
        return Atom(predicate, args)
    if kind == "equals":
        left, right = (draw(st.sampled_from(_compatible(scope, "object"))) for _ in range(2))
        return Equals(left, right)
    if kind == "not":
        return Not(_draw_formula(draw, scope, depth - 1, counter))
    if kind == "and":
        n = draw(st.integers(1, 3))
        return And(tuple(_draw_formula(draw, scope, depth - 1, counter) for _ in range(n)))
    variables = []
    for _ in range(draw(st.integers(1, 3))):
        counter[0] += 1
        variables.append((f"?v{counter[0]}", draw(st.sampled_from(CLASSES))))
    inner = {**scope, **dict(variables)}
    return Exists(tuple(variables), _draw_formula(draw, inner, depth - 1, counter))


@st.composite
def problems(draw) -> Problem:
    ground = []
    for predicate, types in PREDICATES.items():
        for args in _ground_args(types):
            ground.append(Atom(predicate, args))
    init = draw(st.sets(st.sampled_from(ground), max_size=12))
    goal = _draw_formula(draw, {}, 3, [0])
    return Problem("random", OBJECTS, frozenset(init), goal)


def _ground_args(types: tuple[str, ...]) -> list[tuple[str, ...]]:
    from itertools import product

    from llmdp.envs.alfworld.domain import is_subtype

    pools = [[o for o, t in OBJECTS if is_subtype(t, expected)] for expected in types]
    return list(product(*pools))


# ----- tests -----

@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(problems())
def test_random_problems_survive_tarski(problem: Problem) -> None:
    parsed = _tarski_problem(problem)
    expected = Problem(problem.name, problem.objects, derived_facts(problem.init),
                       _collapse(problem.goal))
    assert parsed == expected


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(problems())
def test_random_goals_survive_the_pddl_package(problem: Problem) -> None:
    assert _flat(_pddl_goal(problem.goal, problem.objects)) == _flat(problem.goal)


@settings(max_examples=60, deadline=None)
@given(problems())
def test_our_reader_reads_back_what_we_print(problem: Problem) -> None:
    assert parse_problem(problem_text(problem)) == problem


@pytest.mark.parametrize("path", SAVED, ids=[p.stem for p in SAVED])
def test_saved_benchmark_problems_survive_tarski(path: Path) -> None:
    problem = read_problem(path)
    expected = Problem(problem.name, problem.objects, derived_facts(problem.init), problem.goal)
    assert _tarski_problem(problem) == expected
    assert _flat(_pddl_goal(problem.goal, problem.objects)) == _flat(problem.goal)


def test_printed_problem_layout() -> None:
    problem = Problem("demo", (("fridge_1", "fridge"), ("mug_1", "mug"), ("mug_2", "mug")),
                      frozenset({Atom("inReceptacle", ("mug_1", "fridge_1"))}),
                      Exists((("?t", "mug"),), Atom("isCool", ("?t",))))
    assert problem_text(problem) == (
        "(define (problem demo)\n"
        "  (:domain alfred)\n"
        "  (:requirements :typing :negative-preconditions :equality :existential-preconditions)\n"
        "  (:objects\n    fridge_1 - fridge\n    mug_1 mug_2 - mug\n  )\n"
        "  (:init\n    (handEmpty)\n    (inReceptacle mug_1 fridge_1)\n  )\n"
        "  (:goal (exists (?t - mug) (isCool ?t)))\n"
        ")\n"
    )
