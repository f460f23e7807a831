"""Hostile goals: refused by the validator in milliseconds, or, once valid, cheap everywhere
(checking, polishing, compiling) and never mistaken for a goal that holds."""

from __future__ import annotations

import time

import pytest

from llmdp.envs.alfworld.domain import type_facts
from llmdp.envs.alfworld.planning import DOMAIN
from llmdp.errors import GoalError, GoalTooHard
from llmdp.pddl.model import Action, Atom, Problem
from llmdp.planners.base import PlanResult, PlanStatus
from llmdp.planners.compile import goal_disjuncts
from llmdp.selection.polish import eliminate_actions
from tests.support.alfred import parse_goal, satisfied

# A big room: 40 receptacles, an alarm clock in hand, two lamps.
OBJECTS = {f"cabinet_{i}": "cabinet" for i in range(1, 41)}
OBJECTS |= {"alarmclock_1": "alarmclock", "desklamp_1": "desklamp", "desklamp_2": "desklamp"}
STATE = type_facts(OBJECTS.items()) | {
    Atom("holds", ("alarmclock_1",)), Atom("atLocation", ("cabinet_1",)),
    Atom("inReceptacle", ("desklamp_1", "cabinet_2")),
}
UNUSED = ("(:goal (exists (?o - alarmclock ?l - desklamp) (and (holds ?o) (exists (?u0 - "
          "receptacle ?u1 - receptacle ?u2 - receptacle ?u3 - receptacle ?m - desklamp) "
          "(examined ?o ?m)))))")


def quick(seconds: float = 0.5):
    """A context that fails the test if its block takes longer than ``seconds``."""
    class _Quick:
        def __enter__(self):
            self.start = time.perf_counter()

        def __exit__(self, *exc):
            elapsed = time.perf_counter() - self.start
            assert elapsed < seconds, f"took {elapsed:.2f} s"
    return _Quick()


@pytest.mark.parametrize(("text", "message"), [
    ("(:goal " + "(not " * 10_000 + "(holds ?x)" + ")" * 10_001, "characters long"),
    ("(:goal " + "(and " * 300 + "(exists (?x - mug) (holds ?x))" + ")" * 301, "nests"),
    ("(:goal " + "".join(f"(exists (?v{i} - mug) " for i in range(50)) + "(holds ?v0)"
     + ")" * 51, "nests"),
    ("(:goal (exists (" + " ".join(f"?v{i} - mug" for i in range(9)) + ") (holds ?v0)))",
     "over 8 variables"),
    ("(:goal (exists (?x - mug) (and " + "(holds ?x) " * 200 + ")))", "over 400 symbols"),
])
def test_the_validator_refuses_oversized_goals_at_once(text, message):
    with quick(0.2), pytest.raises(GoalError, match=message):
        parse_goal(text)


def test_unused_existential_variables_cost_nothing():
    goal = parse_goal(UNUSED).formula  # 7 variables, 5 of them unused: valid
    with quick():  # before: 40^4 bindings of the unused receptacles, for every check
        assert not satisfied(goal, STATE, OBJECTS)
        examined = STATE | {Atom("examined", ("alarmclock_1", "desklamp_1"))}
        assert satisfied(goal, examined, OBJECTS)
    problem = Problem("p", tuple(sorted(OBJECTS.items())), STATE, goal)
    plan = (Action("GotoReceptacle", ("cabinet_2",)),
            Action("examineObjectInLight", ("alarmclock_1", "desklamp_1", "cabinet_2")))
    with quick():
        assert eliminate_actions(problem, plan, DOMAIN) == plan


def test_an_unused_variable_of_an_empty_type_still_makes_the_goal_false():
    goal = parse_goal("(:goal (exists (?o - alarmclock ?m - mug) (holds ?o)))").formula
    assert not satisfied(goal, STATE, OBJECTS)  # no mug in the room: nothing to bind ?m to


def test_a_goal_too_costly_to_check_is_refused_and_left_unpolished():
    # One conjunct needs all four variables at once and is never true: 40^4 bindings.
    goal = parse_goal("(:goal (exists (?a - cabinet ?b - cabinet ?c - cabinet ?d - cabinet) "
                      "(not (and (= ?a ?a) (= ?b ?b) (= ?c ?c) (= ?d ?d)))))").formula
    with quick(5.0), pytest.raises(GoalTooHard, match="bindings"):
        satisfied(goal, STATE, OBJECTS)
    problem = Problem("p", tuple(sorted(OBJECTS.items())), STATE, goal)
    plan = (Action("GotoReceptacle", ("cabinet_2",)),)
    with quick(5.0):
        assert eliminate_actions(problem, plan, DOMAIN) == plan


@pytest.mark.parametrize("body", [
    "(and " + " ".join(f"(not (and (isClean ?o{i % 4}) (isHot ?o{i % 4})))" for i in range(20))
    + ")",
    "(not (exists (?r - cabinet) (and (inReceptacle ?o0 ?r) (opened ?r))))",
])
def test_a_goal_whose_normal_form_explodes_is_refused_by_the_compiler(body):
    text = f"(:goal (exists (?o0 - alarmclock ?o1 - alarmclock ?o2 - alarmclock " \
           f"?o3 - alarmclock) {body}))"
    goal = parse_goal(text).formula  # before: 2^20 (or 2^40) disjuncts, built one by one
    with quick(), pytest.raises(GoalTooHard, match="over"):
        goal_disjuncts(goal, OBJECTS, DOMAIN.is_subtype)


def test_planner_timeouts_are_never_read_as_the_goal_holding():
    from llmdp.envs.alfworld.world import WorldState
    from llmdp.selection.looks import verify_choice

    world = WorldState(["drawer 1", "shelf 1"], {"book": 1})
    worlds = [{"book_h1": "shelf_1"}, {"book_h1": "drawer_1"}]
    for status in (PlanStatus.TIMEOUT, PlanStatus.ERROR, PlanStatus.UNSOLVABLE):
        results = [PlanResult(status, ()), PlanResult(status, ())]
        assert verify_choice(world, results, worlds, str) is None
