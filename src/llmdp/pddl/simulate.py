"""Run plans and check goals in pure Python, for any `PlanningDomain`.

The domain supplies the semantics of one action (`PlanningDomain.successor`, written apart from
the planners so that it can check their plans); this module chains them into trajectories and
evaluates goal formulas in a state (closed world, ``exists`` over the problem's objects).
States are sets of public atoms; internal facts are derived by the domain when a goal is read.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence

from llmdp.errors import PlannerError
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


def _holds(f: Formula, state: State, types: Mapping[str, str], env: dict[str, str],
           sub: Subtype) -> bool:
    if isinstance(f, Atom):
        return Atom(f.predicate, tuple(env.get(a, a) for a in f.args)) in state
    if isinstance(f, Equals):
        return env.get(f.left, f.left) == env.get(f.right, f.right)
    if isinstance(f, Not):
        return not _holds(f.arg, state, types, env, sub)
    if isinstance(f, And):
        return all(_holds(p, state, types, env, sub) for p in f.parts)
    if isinstance(f, Exists):
        return any(True for _ in _bindings(f, state, types, env, sub))
    raise TypeError(f"not a formula: {f!r}")


def _bindings(f: Exists, state: State, types: Mapping[str, str], env: dict[str, str],
              sub: Subtype) -> Iterator[dict[str, str]]:
    """Satisfying bindings of ``f``'s variables, checking each conjunct once its vars are bound."""
    variables = list(f.variables)
    parts = _conjuncts(f.body)
    if not variables:
        if all(_holds(p, state, types, env, sub) for p in parts):
            yield dict(env)
        return
    bound_after: list[list[Formula]] = []
    seen: set[str] = set(env)
    checked: set[int] = set()
    for var, _ in variables:
        seen.add(var)
        ready = [i for i, p in enumerate(parts) if i not in checked and _free(p) <= seen]
        checked.update(ready)
        bound_after.append([parts[i] for i in ready])

    def extend(i: int, current: dict[str, str]) -> Iterator[dict[str, str]]:
        if i == len(variables):
            yield current
            return
        var, type_ = variables[i]
        for name, cls in types.items():
            if not sub(cls, type_):
                continue
            current[var] = name
            if all(_holds(p, state, types, current, sub) for p in bound_after[i]):
                yield from extend(i + 1, current)
            del current[var]

    yield from extend(0, dict(env))


def satisfied(formula: Formula, state: State, objects: Objects, domain: PlanningDomain) -> bool:
    """Whether ``formula`` holds in ``state`` (closed world; exists ranges over ``objects``);
    the domain's internal facts (ALFWorld's ``handEmpty``) are derived from the public ones."""
    return _holds(formula, domain.derived_facts(state), _types(objects), {}, domain.is_subtype)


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
