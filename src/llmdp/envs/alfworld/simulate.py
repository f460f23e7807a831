"""ALFWorld's action semantics in pure Python: which actions apply and what they change.

Written independently of the planners' groundings so that it can check their plans (the generic
`llmdp.pddl.simulate` runs plans and goals on top of `successor`). States are sets of the public
atoms; the internal ``handEmpty`` is computed from them, never stored.
"""

from __future__ import annotations

from collections.abc import Mapping

from llmdp.envs.alfworld.domain import ACTION_PARAMETERS, is_subtype
from llmdp.errors import PlannerError
from llmdp.pddl.model import Action, Atom

State = frozenset[Atom]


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


def successor(state: State, action: Action, types: Mapping[str, str]) -> State | None:
    """The state after ``action`` from a state without internal facts, or None if it does not
    apply (the successor has no internal facts either: effects never add them)."""
    if not (_well_typed(action, types) and _precondition(state, action)):
        return None
    add, delete = _effects(state, action)
    return frozenset((state - delete) | add)


