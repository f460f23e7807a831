"""The generic PDDL functions bound to ALFWorld's domain, for tests that speak only ALFWorld."""

from __future__ import annotations

from functools import partial

from llmdp.envs.alfworld.planning import DOMAIN
from llmdp.pddl import goal as _goal
from llmdp.pddl import printer as _printer
from llmdp.pddl import reader as _reader
from llmdp.pddl import simulate as _simulate
from llmdp.planners import compile as _compile
from llmdp.selection import polish as _polish


def parse_goal(text: str, **kw) -> _goal.Goal:
    return _goal.parse_goal(text, DOMAIN, **kw)


def applicable(state, action, objects) -> bool:
    return _simulate.applicable(state, action, objects, DOMAIN)


def apply(state, action, objects):
    return _simulate.apply(state, action, objects, DOMAIN)


def satisfied(formula, state, objects) -> bool:
    return _simulate.satisfied(formula, state, objects, DOMAIN)


def trajectory(state, plan, objects):
    return _simulate.trajectory(state, plan, objects, DOMAIN)


def validate_plan(problem, plan) -> bool:
    return _simulate.validate_plan(problem, plan, DOMAIN)


def problem_text(problem) -> str:
    return _printer.problem_text(problem, DOMAIN)


def parse_problem(text: str):
    return _reader.parse_problem(text, DOMAIN)


def read_problem(path):
    return _reader.read_problem(path, DOMAIN)


def eliminate_actions(problem, plan):
    return _polish.eliminate_actions(problem, plan, DOMAIN)


goal_disjuncts = partial(lambda goal, objects: _compile.goal_disjuncts(goal, objects,
                                                                      DOMAIN.is_subtype))

__all__ = ["DOMAIN", "applicable", "apply", "eliminate_actions", "goal_disjuncts",
           "parse_goal", "parse_problem", "problem_text", "read_problem", "satisfied",
           "trajectory", "validate_plan"]
