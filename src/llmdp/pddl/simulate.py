"""Pure-Python semantics of the domain: which actions apply, what they change, which goals hold.

Written independently of the planners' groundings so that it can check their plans. States are
sets of the public atoms; the internal ``handEmpty`` is computed from them, never stored.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence

from llmdp.errors import PlannerError
from llmdp.pddl.domain import ACTION_PARAMETERS, is_subtype, public_facts
from llmdp.pddl.model import Action, And, Atom, Equals, Exists, Formula, Not, Problem

State = frozenset[Atom]
Objects = Mapping[str, str] | Iterable[tuple[str, str]]


def _types(objects: Objects) -> Mapping[str, str]:
    return objects if isinstance(objects, Mapping) else dict(objects)


def _open_or_fixed(state: State, r: str) -> bool:
    return Atom("openable", (r,)) not in state or Atom("opened", (r,)) in state


def _holds_any(state: State) -> bool:
    return any(a.predicate == "holds" for a in state)


def _precondition(state: State, action: Action) -> bool:
    name, args = action.name, action.args
    at = Atom("atReceptacleLocation", (args[-1],)) in state
    if name == "GotoReceptacle":
        return not at
    if name == "OpenReceptacle":
        (r,) = args
        return at and Atom("openable", (r,)) in state and Atom("opened", (r,)) not in state
    if name == "CloseReceptacle":
        (r,) = args
        return at and Atom("openable", (r,)) in state and Atom("opened", (r,)) in state
    if name == "PickupObjectFromReceptacle":
        o, r = args
        return (at and Atom("inReceptacle", (o, r)) in state and Atom("isLight", (o,)) not in state
                and not _holds_any(state) and _open_or_fixed(state, r))
    if name == "PutObject":
        o, r = args
        return at and Atom("holds", (o,)) in state and _open_or_fixed(state, r)
    if name in _DEVICE:
        o, r = args
        return at and Atom(_DEVICE[name], (r,)) in state and Atom("holds", (o,)) in state
    if name == "examineObjectInLight":
        o, light, r = args
        return (at and Atom("isLight", (light,)) in state and Atom("holds", (o,)) in state
                and Atom("inReceptacle", (light, r)) in state and _open_or_fixed(state, r))
    return False


_DEVICE = {"CleanObject": "isSink", "HeatObject": "isMicrowave", "CoolObject": "isFridge"}


def _well_typed(action: Action, types: Mapping[str, str]) -> bool:
    signature = ACTION_PARAMETERS.get(action.name)
    if signature is None or len(signature) != len(action.args):
        return False
    return all(a in types and is_subtype(types[a], t)
               for a, t in zip(action.args, signature, strict=True))


def applicable(state: State, action: Action, objects: Objects) -> bool:
    """Whether ``action`` is well typed for ``objects`` and its precondition holds in ``state``."""
    return _well_typed(action, _types(objects)) and _precondition(frozenset(state), action)


def _effects(state: State, action: Action) -> tuple[set[Atom], set[Atom]]:
    name, args = action.name, action.args
    if name == "GotoReceptacle":
        gone = {a for a in state if a.predicate == "atReceptacleLocation"}
        return {Atom("atReceptacleLocation", args)}, gone - {Atom("atReceptacleLocation", args)}
    if name == "OpenReceptacle":
        return {Atom("opened", args)}, set()
    if name == "CloseReceptacle":
        return set(), {Atom("opened", args)}
    if name == "PickupObjectFromReceptacle":
        o, r = args
        return {Atom("holds", (o,))}, {Atom("inReceptacle", (o, r))}
    if name == "PutObject":
        o, r = args
        return {Atom("inReceptacle", (o, r))}, {Atom("holds", (o,))}
    o = args[0]
    if name == "CleanObject":
        return {Atom("isClean", (o,))}, set()
    if name == "HeatObject":
        return {Atom("isHot", (o,))}, {Atom("isCool", (o,))}
    if name == "CoolObject":
        return {Atom("isCool", (o,))}, {Atom("isHot", (o,))}
    if name == "examineObjectInLight":
        return {Atom("examined", (o, args[1]))}, set()
    raise PlannerError(f"unknown action {name}; plans use the domain's actions {ACTION_PARAMETERS}")


def _successor(state: State, action: Action, types: Mapping[str, str]) -> State | None:
    """The state after ``action`` from a state without internal facts, or None if it does not
    apply (the successor has no internal facts either: effects never add them)."""
    if not (_well_typed(action, types) and _precondition(state, action)):
        return None
    add, delete = _effects(state, action)
    return frozenset((state - delete) | add)


def apply(state: State, action: Action, objects: Objects) -> State:
    """The state after ``action``; raises `PlannerError` if it does not apply (check first)."""
    successor = _successor(public_facts(state), action, _types(objects))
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


def _holds(f: Formula, state: State, types: Mapping[str, str], env: dict[str, str]) -> bool:
    if isinstance(f, Atom):
        ground = Atom(f.predicate, tuple(env.get(a, a) for a in f.args))
        if ground.predicate == "handEmpty":
            return not _holds_any(state)
        return ground in state
    if isinstance(f, Equals):
        return env.get(f.left, f.left) == env.get(f.right, f.right)
    if isinstance(f, Not):
        return not _holds(f.arg, state, types, env)
    if isinstance(f, And):
        return all(_holds(p, state, types, env) for p in f.parts)
    if isinstance(f, Exists):
        return any(True for _ in _bindings(f, state, types, env))
    raise TypeError(f"not a formula: {f!r}")


def _bindings(f: Exists, state: State, types: Mapping[str, str],
              env: dict[str, str]) -> Iterator[dict[str, str]]:
    """Satisfying bindings of ``f``'s variables, checking each conjunct once its vars are bound."""
    variables = list(f.variables)
    parts = _conjuncts(f.body)
    if not variables:
        if all(_holds(p, state, types, env) for p in parts):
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
            if not is_subtype(cls, type_):
                continue
            current[var] = name
            if all(_holds(p, state, types, current) for p in bound_after[i]):
                yield from extend(i + 1, current)
            del current[var]

    yield from extend(0, dict(env))


def satisfied(formula: Formula, state: State, objects: Objects) -> bool:
    """Whether ``formula`` holds in ``state`` (closed world; exists ranges over ``objects``)."""
    return _holds(formula, frozenset(state), _types(objects), {})


def trajectory(state: State, plan: Sequence[Action], objects: Objects) -> list[State] | None:
    """The states before each step and after the last (len(plan) + 1), or None if a step
    does not apply in turn."""
    types = _types(objects)
    states = [public_facts(state)]
    for action in plan:
        successor = _successor(states[-1], action, types)
        if successor is None:
            return None
        states.append(successor)
    return states


def validate_plan(problem: Problem, plan: Sequence[Action]) -> bool:
    """Whether every step applies in turn from ``problem.init`` and the goal holds at the end."""
    states = trajectory(problem.init, plan, problem.objects)
    return states is not None and satisfied(problem.goal, states[-1], problem.objects)
