"""The join-based reachability (`planners.strips_reach`) finds what a plain fixpoint finds, and
the grounding built on it hands LAPKT the task it always had on problems that ScienceWorld
episodes produced: the same fluents, init and ground actions in the same order (a digest the
earlier, candidate-enumerating grounding recorded), so the search is the same."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest

from llmdp.envs.scienceworld.domain import DOMAIN as SW
from llmdp.envs.tw_cooking.domain import DOMAIN as COOKING
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Atom, Problem
from llmdp.pddl.simulate import validate_plan
from llmdp.pddl.strips import StripsDomain
from llmdp.planners.ground_task import Unreachable
from llmdp.planners.pool import PlannerPool
from llmdp.planners.strips_ground import _by_type, ground
from llmdp.planners.strips_reach import reachable_actions

FIXTURES = Path(__file__).parent / "fixtures" / "scienceworld_problems.json"


def recorded() -> list[tuple[dict, Problem]]:
    out = []
    for case in json.loads(FIXTURES.read_text()):
        init = frozenset(Atom(a[0], tuple(a[1:])) for a in case["init"])
        objects = tuple(tuple(o) for o in case["objects"])
        out.append((case, Problem("scienceworld", objects, init,
                                  parse_goal(case["goal"], SW).formula)))
    return out


def task_digest(domain: StripsDomain, problem: Problem) -> str:
    """sha256 of the grounded task as LAPKT receives it (order included), or of the reason
    the goal is unreachable."""
    try:
        task = ground(domain, problem)
    except Unreachable as e:
        return hashlib.sha256(f"unreachable: {e}".encode()).hexdigest()
    parts = [task.fluents, task.init, [(s.name, s.params, s.pre, s.effects, s.bindings)
                                       for s in task.schemas]]
    return hashlib.sha256(repr(parts).encode()).hexdigest()


def plain_fixpoint(domain: StripsDomain, problem: Problem) -> tuple[dict, set]:
    """Sweep every schema over every typed binding (pruned as soon as a literal is bound)
    until no new atom appears: slow, and obviously the delete-relaxed fixpoint."""
    objects = dict(problem.objects)
    fluents = domain.fluent_predicates
    statics = {(a.predicate, *a.args) for a in problem.init if a.predicate not in fluents}
    known = {(a.predicate, *a.args) for a in problem.init}
    fired: dict[str, set] = {s.name: set() for s in domain.schemas}

    def holds(lit, env) -> bool:
        atom = (lit.predicate, *(env.get(a, a) for a in lit.args))
        if lit.positive:
            return atom in known
        return lit.predicate in fluents or atom not in statics

    grew = True
    while grew:
        grew = False
        for schema in domain.schemas:
            names = [v for v, _ in schema.params]
            values = [[o for o, t in objects.items() if domain.is_subtype(t, type_)]
                      for _, type_ in schema.params]
            env: dict[str, str] = {}

            def extend(i: int, schema=schema, names=names, values=values, env=env) -> None:
                if i == len(names):
                    binding = tuple(env[n] for n in names)
                    if binding not in fired[schema.name]:
                        fired[schema.name].add(binding)
                        for lit in schema.add:
                            known.add((lit.predicate, *(env.get(a, a) for a in lit.args)))
                    return
                # the literals this parameter completes (at the first: those with none)
                done = [lit for lit in schema.pre if set(lit.args) & set(names) <= set(
                    names[:i + 1]) and (names[i] in lit.args or i == 0)]
                for value in values[i]:
                    env[names[i]] = value
                    if all(holds(lit, env) for lit in done):
                        extend(i + 1)
                env.pop(names[i], None)

            before = len(known), sum(len(v) for v in fired.values())
            if not names:
                if all(holds(lit, {}) for lit in schema.pre) and () not in fired[schema.name]:
                    fired[schema.name].add(())
                    known.update((lit.predicate, *lit.args) for lit in schema.add)
            else:
                extend(0)
            grew = grew or before != (len(known), sum(len(v) for v in fired.values()))
    return fired, {Atom(f[0], tuple(f[1:])) for f in known}


def cooking_problems() -> list[Problem]:
    from tests.envs.tw_cooking.test_domain import CASES, problem

    return [problem(case) for case in sorted(CASES)]


@pytest.mark.parametrize("index", range(len(json.loads(FIXTURES.read_text()))))
def test_the_joins_find_the_plain_fixpoint_on_scienceworld_problems(index: int) -> None:
    _, p = recorded()[index]
    by_type = _by_type(SW, frozenset(p.objects))
    assert reachable_actions(SW, by_type, p.init) == plain_fixpoint(SW, p)


def test_the_joins_find_the_plain_fixpoint_on_cooking_problems() -> None:
    for p in cooking_problems():
        by_type = _by_type(COOKING, frozenset(p.objects))
        assert reachable_actions(COOKING, by_type, p.init) == plain_fixpoint(COOKING, p), p.name


def test_the_recorded_scienceworld_problems_ground_to_the_tasks_they_always_did() -> None:
    for case, p in recorded():
        assert task_digest(SW, p) == case["task_sha256"], case["task"]


def test_the_recorded_scienceworld_problems_keep_their_status_and_valid_plans() -> None:
    cases = recorded()
    with PlannerPool(1, "bfsf", domain="scienceworld") as pool:
        results = pool.solve_all([p for _, p in cases], timeout=60.0)
    for (case, p), result in zip(cases, results, strict=True):
        assert result.status.value == case["status"], case["task"]
        assert not result.solved or validate_plan(p, result.plan, SW), case["task"]
