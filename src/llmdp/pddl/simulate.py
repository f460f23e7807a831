"""Run plans and check goals in pure Python, for any `PlanningDomain`.

The domain supplies the semantics of one action (`PlanningDomain.successor`, written apart from
the planners so that it can check their plans); this module chains them into trajectories and
evaluates goal formulas in a state (closed world, ``exists`` over the problem's objects).
States are sets of public atoms; internal facts are derived by the domain when a goal is read.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence

from llmdp.errors import GoalTooHard, PlannerError
from llmdp.pddl.domain import PlanningDomain
from llmdp.pddl.model import Action, And, Atom, Equals, Exists, Formula, Not, Problem

State = frozenset[Atom]
Objects = Mapping[str, str] | Iterable[tuple[str, str]]
Subtype = Callable[[str, str], bool]


def _types(objects: Objects) -> Mapping[str, str]:
    return objects if isinstance(objects, Mapping) else dict(objects)


def applicable(state: State, action: Action, objects: Objects, domain: PlanningDomain) -> bool:
    """Whether ``action`` is well typed for ``objects`` and its precondition holds in ``state``."""
    return domain.successor(domain.public_facts(state), action, _types(objects)) is not None


def apply(state: State, action: Action, objects: Objects, domain: PlanningDomain) -> State:
    """The state after ``action``; raises `PlannerError` if it does not apply (check first)."""
    successor = domain.successor(domain.public_facts(state), action, _types(objects))
    if successor is None:
        raise PlannerError(f"{action} does not apply in this state (wrong types or a false "
                           f"precondition); call applicable() before apply()")
    return successor


def _conjuncts(f: Formula) -> list[Formula]:
    return [q for p in f.parts for q in _conjuncts(p)] if isinstance(f, And) else [f]


def _free(f: Formula) -> set[str]:
    if isinstance(f, Atom):
        return {a for a in f.args if a.startswith("?")}
    if isinstance(f, Equals):
        return {a for a in (f.left, f.right) if a.startswith("?")}
    if isinstance(f, Not):
        return _free(f.arg)
    if isinstance(f, And):
        return set().union(*(_free(p) for p in f.parts))
    if isinstance(f, Exists):
        return _free(f.body) - {v for v, _ in f.variables}
    raise TypeError(f"not a formula: {f!r}")


MAX_BINDINGS = 50_000  # candidate bindings one goal check may try (ALFWorld's: at most hundreds)


class _GoalCheck:
    """Evaluates one goal in one state, trying at most ``budget`` candidate bindings.

    A variable the body never mentions only needs some object of its type, checked once, so
    unused variables cost nothing; the others are bound in the order the conjuncts use them,
    each conjunct checked as soon as its variables are bound.
    """

    def __init__(self, state: State, types: Mapping[str, str], sub: Subtype,
                 budget: int = MAX_BINDINGS) -> None:
        self.state, self.types, self.sub, self.budget = state, types, sub, budget
        self._of_type: dict[str, list[str]] = {}

    def holds(self, f: Formula, env: dict[str, str]) -> bool:
        if isinstance(f, Atom):
            return Atom(f.predicate, tuple(env.get(a, a) for a in f.args)) in self.state
        if isinstance(f, Equals):
            return env.get(f.left, f.left) == env.get(f.right, f.right)
        if isinstance(f, Not):
            return not self.holds(f.arg, env)
        if isinstance(f, And):
            return all(self.holds(p, env) for p in f.parts)
        if isinstance(f, Exists):
            return any(True for _ in self.bindings(f, env))
        raise TypeError(f"not a formula: {f!r}")

    def bindings(self, f: Exists, env: dict[str, str]) -> Iterator[dict[str, str]]:
        """Satisfying bindings of ``f``'s used variables (unused ones only need an object)."""
        parts = _conjuncts(f.body)
        free = [_free(p) for p in parts]
        mentioned = set().union(*free)
        if not all(self._inhabited(t) for v, t in f.variables if v not in mentioned):
            return
        declared = dict(f.variables)
        order = list(dict.fromkeys(v for p in free for v in sorted(p) if v in declared))
        variables = [(v, declared[v]) for v in order]
        seen: set[str] = set(env) - set(declared)
        checked: set[int] = set()
        bound_after: list[list[Formula]] = []
        for var, _ in [("", ""), *variables]:
            seen.add(var)
            ready = [i for i, p in enumerate(parts) if i not in checked and free[i] <= seen]
            checked.update(ready)
            bound_after.append([parts[i] for i in ready])
        current = {k: v for k, v in env.items() if k not in declared}
        if all(self.holds(p, current) for p in bound_after[0]):
            yield from self._extend(variables, bound_after[1:], 0, current)

    def _extend(self, variables: list[tuple[str, str]], bound_after: list[list[Formula]],
                i: int, current: dict[str, str]) -> Iterator[dict[str, str]]:
        if i == len(variables):
            yield current
            return
        var, type_ = variables[i]
        for name in self._objects(type_):
            self.budget -= 1
            if self.budget < 0:
                raise GoalTooHard(f"checking the goal would try over {MAX_BINDINGS} bindings of "
                                  "its variables; a goal needs few variables, each used by an atom")
            current[var] = name
            if all(self.holds(p, current) for p in bound_after[i]):
                yield from self._extend(variables, bound_after, i + 1, current)
            del current[var]

    def _objects(self, type_: str) -> list[str]:
        """The objects of ``type_`` (or a subtype), in the problem's order; once per check."""
        if type_ not in self._of_type:
            self._of_type[type_] = [n for n, cls in self.types.items() if self.sub(cls, type_)]
        return self._of_type[type_]

    def _inhabited(self, type_: str) -> bool:
        return bool(self._objects(type_))


def satisfied(formula: Formula, state: State, objects: Objects, domain: PlanningDomain) -> bool:
    """Whether ``formula`` holds in ``state`` (closed world; exists ranges over ``objects``);
    the domain's internal facts (ALFWorld's ``handEmpty``) are derived from the public ones.
    GoalTooHard when checking it would take more than MAX_BINDINGS candidate bindings."""
    check = _GoalCheck(domain.derived_facts(state), _types(objects), domain.is_subtype)
    return check.holds(formula, {})


def trajectory(state: State, plan: Sequence[Action], objects: Objects,
               domain: PlanningDomain) -> list[State] | None:
    """The states before each step and after the last (len(plan) + 1), or None if a step
    does not apply in turn."""
    types = _types(objects)
    successor_of = domain.successor
    states = [domain.public_facts(state)]
    for action in plan:
        successor = successor_of(states[-1], action, types)
        if successor is None:
            return None
        states.append(successor)
    return states


def validate_plan(problem: Problem, plan: Sequence[Action], domain: PlanningDomain) -> bool:
    """Whether every step applies in turn from ``problem.init`` and the goal holds at the end."""
    states = trajectory(problem.init, plan, problem.objects, domain)
    return states is not None and satisfied(problem.goal, states[-1], problem.objects, domain)
