"""The ALFWorld planning domain: its predicates, actions, type hierarchy and PDDL text.

The domain file ``domain.pddl`` beside this module is the source of truth for the actions; this
module names its parts for the goal validator, the simulator and the planners, and rebuilds its
``:types`` section for problems that mention classes outside the vocabulary. `planning.DOMAIN`
puts them behind the generic `PlanningDomain` interface.
"""

from __future__ import annotations

import re
import textwrap
from collections.abc import Iterable
from functools import cache
from importlib import resources

from llmdp.envs.alfworld import vocabulary
from llmdp.pddl.model import Atom

DOMAIN_NAME = "alfred"

#: The paper's predicates (appendix, Table 3) with our argument types; the LLM prompt shows these.
PREDICATES: dict[str, tuple[str, ...]] = {
    "atReceptacleLocation": ("receptacle",),
    "inReceptacle": ("item", "receptacle"),
    "openable": ("receptacle",),
    "opened": ("receptacle",),
    "isReceptacle": ("receptacle",),
    "isLight": ("item",),
    "examined": ("item", "item"),
    "holds": ("item",),
    "isClean": ("item",),
    "isHot": ("item",),
    "isCool": ("item",),
    "isSink": ("receptacle",),
    "isMicrowave": ("receptacle",),
    "isFridge": ("receptacle",),
}

#: Predicates the planners derive (see `derived_facts`); goals and callers never use them.
INTERNAL_PREDICATES: dict[str, tuple[str, ...]] = {"handEmpty": ()}

#: Intrinsic properties that no action changes.
STATIC_PREDICATES: frozenset[str] = frozenset(
    {"openable", "isReceptacle", "isLight", "isSink", "isMicrowave", "isFridge"}
)

#: Action names exactly as plans spell them, with their parameter types.
ACTION_PARAMETERS: dict[str, tuple[str, ...]] = {
    "GotoReceptacle": ("receptacle",),
    "OpenReceptacle": ("receptacle",),
    "CloseReceptacle": ("receptacle",),
    "PickupObjectFromReceptacle": ("item", "receptacle"),
    "PutObject": ("item", "receptacle"),
    "CleanObject": ("item", "receptacle"),
    "HeatObject": ("item", "receptacle"),
    "CoolObject": ("item", "receptacle"),
    "examineObjectInLight": ("item", "item", "receptacle"),
}
ACTION_NAMES: tuple[str, ...] = tuple(ACTION_PARAMETERS)

ROOT_TYPES: tuple[str, ...] = ("object", "item", "receptacle")


def is_receptacle_class(cls: str) -> bool:
    """Whether a class is a fixed receptacle; any class outside the vocabulary counts as an item."""
    return cls == "receptacle" or cls in vocabulary.receptacle_types()


def parent_type(cls: str) -> str:
    """``receptacle`` or ``item`` for a class, ``object`` for the two, nothing above ``object``."""
    if cls == "object":
        return ""
    if cls in ("item", "receptacle"):
        return "object"
    return "receptacle" if is_receptacle_class(cls) else "item"


def is_subtype(cls: str, ancestor: str) -> bool:
    """Whether objects of ``cls`` may fill a slot typed ``ancestor`` (reflexive)."""
    while cls:
        if cls == ancestor:
            return True
        cls = parent_type(cls)
    return False


def known_types(extra: Iterable[str] = ()) -> frozenset[str]:
    """Every type name a goal may use: the roots, the vocabulary classes and ``extra``."""
    return frozenset(
        (*ROOT_TYPES, *vocabulary.receptacle_types(), *vocabulary.item_types(), *extra)
    )


def derived_facts(init: Iterable[Atom]) -> frozenset[Atom]:
    """``init`` with the internal facts recomputed: ``(handEmpty)`` iff nothing is held."""
    public = frozenset(a for a in init if a.predicate not in INTERNAL_PREDICATES)
    if any(a.predicate == "holds" for a in public):
        return public
    return public | {Atom("handEmpty")}


def type_facts(objects: Iterable[tuple[str, str]]) -> frozenset[Atom]:
    """The intrinsic facts the vocabulary implies for typed objects (isReceptacle, openable, ...).

    A convenience for problem builders: the fridge is a fridge and opens, a desklamp is a light.
    """
    openable = vocabulary.openable_types()
    lights = vocabulary.light_types()
    facts: set[Atom] = set()
    for name, cls in objects:
        if is_receptacle_class(cls):
            facts |= receptacle_facts(name, cls, cls in openable)
        elif cls in lights:
            facts.add(Atom("isLight", (name,)))
    return frozenset(facts)


_SPECIAL_RECEPTACLES = {"sinkbasin": "isSink", "microwave": "isMicrowave", "fridge": "isFridge"}


def receptacle_facts(name: str, cls: str, openable: bool) -> set[Atom]:
    """A receptacle's intrinsic facts: it is one, whether it opens, and the three classes the
    domain's actions single out (a sink cleans, a microwave heats, a fridge cools)."""
    facts = {Atom("isReceptacle", (name,))}
    if openable:
        facts.add(Atom("openable", (name,)))
    if cls in _SPECIAL_RECEPTACLES:
        facts.add(Atom(_SPECIAL_RECEPTACLES[cls], (name,)))
    return facts


@cache
def _domain_file_text() -> str:
    return resources.files("llmdp.envs.alfworld").joinpath("domain.pddl").read_text()


def _wrap(names: Iterable[str], parent: str) -> str:
    body = " ".join((*sorted(set(names)), "-", parent))
    return textwrap.fill(body, width=94, initial_indent="    ", subsequent_indent="    ")


def types_section(types: Iterable[str] = ()) -> str:
    """The ``(:types ...)`` block: the roots, the vocabulary classes and any extra classes."""
    extra = set(types) - set(ROOT_TYPES)
    receptacles = vocabulary.receptacle_types() | {t for t in extra if is_receptacle_class(t)}
    items = vocabulary.item_types() | {t for t in extra if not is_receptacle_class(t)}
    lines = ["  (:types", "    receptacle item - object", _wrap(receptacles, "receptacle"),
             _wrap(items, "item"), "  )"]
    return "\n".join(lines)


_TYPES_BLOCK = re.compile(r"^  \(:types\n(?:(?!  \)$).*\n)*  \)$", re.MULTILINE)


def domain_text(types: Iterable[str] = ()) -> str:
    """The domain as PDDL text whose ``:types`` cover the vocabulary plus the given classes."""
    text, count = _TYPES_BLOCK.subn(lambda _: types_section(types), _domain_file_text(), count=1)
    assert count == 1, "domain.pddl lost its (:types ...) block"
    return text
