"""The checked alternative ("bfsf-pddl"): PDDL text, Tarski's parser and clingo grounding, BFS(f).

This is the path a plain LAPKT user takes (what ``lapkt_cmd.py BFS_f_Planner`` does), run in
process: the full domain with no relevance pruning, so it also checks `ground`'s shortcuts.
The ``exists`` goal is compiled into hidden ``reach-goal-<k>`` actions in a per-problem copy of
the domain, because LAPKT's Tarski front end needs a quantifier-free goal.
"""

from __future__ import annotations

import copy
import re

from llmdp.errors import PlannerError
from llmdp.pddl.domain import PlanningDomain
from llmdp.pddl.model import Atom, Not, Problem
from llmdp.pddl.printer import formula_text, problem_text
from llmdp.planners._lapkt import import_lapkt, new_bfsf, solve_in_process
from llmdp.planners.base import DEFAULT_TIMEOUT_S, PlanResult
from llmdp.planners.compile import GOAL_ACTION, GOAL_PREDICATE, Disjunct, goal_disjuncts

_PREDICATES_BLOCK = re.compile(r"^  \(:predicates\n(?:(?!  \)$).*\n)*  \)$", re.MULTILINE)


def _reach_goal_action(k: int, d: Disjunct) -> str:
    params = " ".join(f"{v} - {t}" for v, t in d.variables)
    literals = [lit.atom if lit.positive else Not(lit.atom) for lit in d.literals]
    pre = " ".join(formula_text(f) for f in literals)
    precondition = f"\n    :precondition (and {pre})" if literals else ""
    return (f"  (:action {GOAL_ACTION}-{k}\n    :parameters ({params}){precondition}\n"
            f"    :effect ({GOAL_PREDICATE}))\n")


def compiled_pddl(problem: Problem, domain: PlanningDomain) -> tuple[str, str] | None:
    """(domain, problem) texts with the goal compiled away; None if no disjunct can hold."""
    objects = dict(problem.objects)
    disjuncts = goal_disjuncts(problem.goal, objects, domain.is_subtype)
    if not disjuncts:
        return None
    text = domain.pddl_text(set(objects.values()))
    match = _PREDICATES_BLOCK.search(text)
    if match is None:
        raise PlannerError(f"the {domain.name} domain's PDDL has no (:predicates ...) block")
    end = match.end() - 1  # the block's closing parenthesis
    text = text[:end] + f"  ({GOAL_PREDICATE})\n  " + text[end:]
    actions = "".join(_reach_goal_action(k, d) for k, d in enumerate(disjuncts))
    text = text.rstrip()[:-1] + "\n" + actions + ")\n"  # before the final ")" of define
    # Objects a goal names (tw-cooking's foods) appear in the reach-goal actions, so the
    # domain must declare them: they move from the problem's objects to the domain's constants.
    named = {t for d in disjuncts for lit in d.literals for t in lit.terms()
             if not t.startswith("?") and t in objects and t not in domain.constants}
    if named:
        text = _declare_constants(text, {t: objects[t] for t in named})
    kept = tuple(o for o in problem.objects if o[0] not in named)
    compiled = Problem(problem.name, kept, problem.init, Atom(GOAL_PREDICATE))
    return text, problem_text(compiled, domain)


def _declare_constants(text: str, constants: dict[str, str]) -> str:
    """The domain text with more ``(:constants ...)``, in its block or a new one."""
    declared = " ".join(f"{c} - {t}" for c, t in sorted(constants.items()))
    if "(:constants " in text:
        return text.replace("(:constants ", f"(:constants {declared} ", 1)
    match = _PREDICATES_BLOCK.search(text)
    assert match is not None
    return text[:match.start()] + f"  (:constants {declared})\n" + text[match.start():]


def _tarski_to_lapkt(domain: str, instance: str, name: str, domain_name: str):
    """Parse with Tarski, ground with clingo, instantiate in LAPKT (lapkt's own recipe, quiet).

    Returns the loaded planner and the objects to keep alive, or None when clingo finds
    ``goal-reached`` unreachable (LAPKT would call exit() on such a goal).
    """
    from lapkt.pddl.tarski.tarski_util import convert_to_TI_formula, process_problem
    from tarski.grounding import LPGroundingStrategy
    from tarski.grounding.errors import ReachabilityLPUnsolvable
    from tarski.io import FstripsReader

    _, ti = import_lapkt()
    reader = FstripsReader(raise_on_error=True, theories=None)
    reader.parse_domain_string(domain)
    reader.parse_instance_string(instance)
    tproblem = reader.problem
    process_problem(tproblem)
    grounding = LPGroundingStrategy(tproblem)
    try:
        reachable = copy.deepcopy(grounding.ground_actions())
        fluents = sorted(str(f) for f in grounding.ground_state_variables())
    except ReachabilityLPUnsolvable:
        return None
    if f"{GOAL_PREDICATE}()" not in fluents:
        return None
    bfsf = new_bfsf(domain_name, problem=name)
    inst = ti.Tarski_Instantiator(bfsf)
    inst.add_fluents(fluents)
    inst.add_init([str(atom) for atom in tproblem.init_bk])
    goal = convert_to_TI_formula(tproblem.goal)
    keep = [goal]
    inst.add_goal(goal)
    inst.add_functions(tproblem.fvals)
    for action_name, action in tproblem.actions.items():
        ti_action = _ti_action(ti, action_name, action, keep)
        inst.instantiate_action(ti_action, sorted(reachable.get(action_name, ())))
    inst.finalize_actions()
    inst.set_init()
    inst.set_goal()
    return bfsf, keep


def _ti_action(ti, action_name: str, action, keep: list):
    """One Tarski action schema as LAPKT's instantiator takes it (its formulas kept alive)."""
    from lapkt.pddl.tarski.tarski_util import convert_to_TI_formula
    from tarski.fstrips import AddEffect, DelEffect
    from tarski.syntax import CompoundTerm, Constant, Variable

    def ti_atom(atom):
        return ti.TI_Atom(atom.symbol.symbol, [
            ti.TI_Identifier("v" if isinstance(t, Variable) else "c", t.symbol)
            for t in atom.subterms])

    pre = convert_to_TI_formula(action.precondition)
    keep.append(pre)
    by_condition: dict[str, list] = {}
    conditions = {}
    for effect in action.effects:
        if not isinstance(effect, (AddEffect, DelEffect)):
            raise TypeError(f"unexpected effect {effect}: only add/delete effects")
        key = str(effect.condition)
        by_condition.setdefault(key, []).append(
            (ti_atom(effect.atom), isinstance(effect, DelEffect)))
        conditions[key] = effect.condition
    effects = [(convert_to_TI_formula(conditions[k]), atoms)
               for k, atoms in by_condition.items()]
    cost = action.cost
    if isinstance(cost, CompoundTerm):
        cost_pair = (ti_atom(cost), -1)
    else:
        value = cost.symbol if isinstance(cost, Constant) else cost
        cost_pair = (ti.TI_Atom("", []), value)
    parameters = [ti.TI_Identifier("v", p.symbol) for p in action.parameters]
    return ti.TI_Action(action_name, parameters, pre, effects, cost_pair)


class BfsfPddlPlanner:
    """In-process BFS(f) through PDDL text, Tarski and clingo (slow; the reference path).

    Like `BfsfPlanner`, it cannot interrupt the C++ search; the pool enforces timeouts.
    """

    name = "bfsf-pddl"

    def __init__(self, domain: PlanningDomain) -> None:
        self.domain = domain

    def solve(self, problem: Problem, timeout: float = DEFAULT_TIMEOUT_S) -> PlanResult:
        """Plan for ``problem`` in this process."""
        return solve_in_process(problem, self.domain, self._load)

    def _load(self, problem: Problem) -> tuple[object, object] | str:
        texts = compiled_pddl(problem, self.domain)
        loaded = texts and _tarski_to_lapkt(*texts, problem.name or "problem", self.domain.name)
        return loaded or "clingo finds the goal unreachable even ignoring deletes"
