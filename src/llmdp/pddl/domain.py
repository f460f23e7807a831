"""What the PDDL layer knows of one planning domain: its vocabulary, types and semantics.

`PlanningDomain` is the contract between an environment package (which owns its domain:
``envs/alfworld/domain.py`` for ALFWorld) and the generic parts that read, print, validate,
simulate and plan: the goal validator, the printers, the simulator and the planners. Only the
hooks marked "domain-specific" differ between domains; the rest is shared here.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from functools import cached_property

from llmdp.pddl.model import Action, Atom, Problem

State = frozenset[Atom]


class PlanningDomain:
    """A PDDL domain: subclass it and fill in the class attributes and the hooks below."""

    #: The domain's PDDL name, as in ``(define (domain NAME))`` and ``(:domain NAME)``.
    name: str = ""
    #: Public predicates with argument types: the goal vocabulary (shown to the LLM).
    predicates: Mapping[str, tuple[str, ...]] = {}
    #: Predicates the domain derives itself (see `derived_facts`); goals never use them.
    internal_predicates: Mapping[str, tuple[str, ...]] = {}
    #: Intrinsic properties that no action changes.
    static_predicates: frozenset[str] = frozenset()
    #: Action names as plans spell them, with their parameter types.
    action_parameters: Mapping[str, tuple[str, ...]] = {}
    #: Constants the domain's actions name (declared in the domain, not in problems).
    constants: Mapping[str, str] = {}
    #: Types above every class (``object`` first).
    root_types: tuple[str, ...] = ("object",)
    #: How goal errors name examples of the domain's classes.
    type_examples: str = "a type of the domain"

    # ----- shared -----

    @cached_property
    def _predicate_by_lower(self) -> dict[str, str]:
        return {n.lower(): n for n in (*self.predicates, *self.internal_predicates)}

    @cached_property
    def _action_by_lower(self) -> dict[str, str]:
        return {n.lower(): n for n in self.action_parameters}

    def canonical_predicate(self, name: str) -> str | None:
        """The domain's spelling of a predicate name given in any case, or None if unknown."""
        return self._predicate_by_lower.get(name.lower())

    def canonical_action(self, name: str) -> str | None:
        """The domain's spelling of an action name given in any case, or None if unknown."""
        return self._action_by_lower.get(name.lower())

    def is_subtype(self, cls: str, ancestor: str) -> bool:
        """Whether objects of ``cls`` may fill a slot typed ``ancestor`` (reflexive)."""
        while cls:
            if cls == ancestor:
                return True
            cls = self.parent_type(cls)
        return False

    def public_facts(self, state: Iterable[Atom]) -> State:
        """``state`` without the internal facts, as callers keep it."""
        if not self.internal_predicates and isinstance(state, frozenset):
            return state  # nothing to drop: no copy (the simulator asks at every step)
        return frozenset(a for a in state if a.predicate not in self.internal_predicates)

    def param_names(self, predicate: str) -> tuple[str, ...]:
        """Variable names that spell a predicate's signature in error messages."""
        return tuple(f"?{t[0]}{i + 1}" for i, t in enumerate(self.predicates[predicate]))

    # ----- domain-specific -----

    def parent_type(self, cls: str) -> str:
        """The parent of a type ('' above the root); any unknown class falls under a root."""
        raise NotImplementedError

    def known_types(self, extra: Iterable[str] = ()) -> frozenset[str]:
        """Every type name a goal may use: the roots, the domain's classes and ``extra``."""
        raise NotImplementedError

    def constant_type(self, name: str, known: frozenset[str]) -> str | None:
        """The class of a constant a goal names directly (None: unknown object)."""
        return None

    def is_findable(self, cls: str) -> bool:
        """Whether goal variables of this class stand for things the agent may have to find."""
        return True

    def derived_facts(self, init: Iterable[Atom]) -> State:
        """``init`` with the internal facts recomputed (none unless the domain has some)."""
        return self.public_facts(init)

    def successor(self, state: State, action: Action, types: Mapping[str, str]) -> State | None:
        """The public state after ``action`` from a public state, or None if it does not apply."""
        raise NotImplementedError

    def pddl_text(self, types: Iterable[str] = ()) -> str:
        """The domain as PDDL text whose ``:types`` cover the given classes too."""
        raise NotImplementedError

    def ground(self, problem: Problem) -> object:
        """The domain's own fast grounding (``planners.ground.GroundTask``), or raise
        `NotImplementedError` when the domain has none (then only the PDDL path plans)."""
        raise NotImplementedError

    def warm_up_problem(self) -> Problem | None:
        """A tiny problem the default planner can solve, to warm planner workers up (None: skip)."""
        return None

    def type_hint(self, expected: str, type_: str, atom: str) -> str | None:
        """A domain's advice for a goal argument of class ``type_`` where ``expected`` is
        needed, in ``atom`` as the goal wrote it (None: the generic advice)."""
        return None
