"""The default planner ("bfsf"): the domain's own grounding fed straight to LAPKT's C++ BFS(f).

No PDDL text, no Tarski parse and no clingo: the domain's `ground` (ALFWorld's is
`envs.alfworld.grounding`) computes the reachable actions and
LAPKT's ``Tarski_Instantiator`` (which only needs strings and small formula objects) builds the
STRIPS task. Calling the planner's own ``add_action``/``add_precondition`` segfaults in lapkt
0.2.1, and so does an instantiator action whose precondition object Python has already freed
(it keeps a raw pointer), hence ``keep`` below.
"""

from __future__ import annotations

from llmdp.pddl.domain import PlanningDomain
from llmdp.pddl.model import Problem
from llmdp.planners._lapkt import import_lapkt, new_bfsf, solve_in_process
from llmdp.planners.base import DEFAULT_TIMEOUT_S, PlanResult
from llmdp.planners.compile import GOAL_PREDICATE
from llmdp.planners.ground_task import GroundTask, Unreachable


def load_task(task: GroundTask, domain: str, name: str = "problem") -> tuple[object, list]:
    """A BFS_f_Planner holding ``task``, ready for `run_bfsf`, and the formulas to keep alive."""
    _, ti = import_lapkt()

    def ident(term: str):
        return ti.TI_Identifier("v" if term.startswith("?") else "c", term)

    def atom(predicate: str, args: tuple[str, ...]):
        return ti.TI_Atom(predicate, [ident(a) for a in args])

    true = ti.TI_Formula("T", [], [], True)
    keep = [true]  # the instantiator stores raw pointers to precondition formulas
    bfsf = new_bfsf(domain, problem=name)
    inst = ti.Tarski_Instantiator(bfsf)
    inst.add_fluents(task.fluents)
    inst.add_init(task.init)
    goal = ti.TI_Formula("and", [atom(GOAL_PREDICATE, ())], [], True)
    keep.append(goal)
    inst.add_goal(goal)
    inst.add_functions([])
    cost = (ti.TI_Atom("", []), 1)
    for schema in task.schemas:
        positive = [atom(c.predicate, c.args) for c in schema.pre if c.positive]
        negative = [ti.TI_Formula("not", [atom(c.predicate, c.args)], [], True)
                    for c in schema.pre if not c.positive]
        pre = ti.TI_Formula("and", positive, negative, True) if schema.pre else true
        keep.append(pre)
        plain = [(atom(e.predicate, e.args), e.delete) for e in schema.effects if not e.unless]
        effects = [(true, plain)] if plain else []
        for e in schema.effects:
            if e.unless:
                same = ti.TI_Formula("not", [ti.TI_Atom("=", [ident(x) for x in e.unless])],
                                     [], True)
                effects.append((same, [(atom(e.predicate, e.args), e.delete)]))
        action = ti.TI_Action(schema.name, [ident(p) for p in schema.params], pre, effects, cost)
        inst.instantiate_action(action, schema.bindings)
    inst.finalize_actions()
    inst.set_init()
    inst.set_goal()
    return bfsf, keep


class BfsfPlanner:
    """In-process BFS(f) on the domain's own grounding (the fast default).

    The C++ search cannot be interrupted, so ``timeout`` is not enforced here; use
    `llmdp.planners.pool.PlannerPool` for hard timeouts and to keep crashes out of the caller.
    """

    name = "bfsf"

    def __init__(self, domain: PlanningDomain) -> None:
        self.domain = domain

    def solve(self, problem: Problem, timeout: float = DEFAULT_TIMEOUT_S) -> PlanResult:
        """Plan for ``problem`` in this process."""
        return solve_in_process(problem, self.domain, self._load)

    def _load(self, problem: Problem) -> tuple[object, list] | str:
        try:
            task = self.domain.ground(problem)
        except Unreachable as e:
            return str(e)
        return load_task(task, self.domain.name, problem.name or "problem")
