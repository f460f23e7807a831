"""The world model the core plans with: W (what is known) and B (where unseen things may be).

An environment's world model answers the agent loop (beliefs, one planning problem per sampled
world, updates from observations), the samplers (classes, known facts for an LLM, whether
anything was learned since the last replan) and the selectors (what it costs to look somewhere,
and the environment's rules for putting a plan's look first). Unseen objects the goal needs are
placeholders named ``<class>_h<k>`` (`is_placeholder`); the game knows no such object, so a plan
step on one is never sent: the agent looks where the sampled world put it instead.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Protocol

from llmdp.pddl.model import Action, Problem

PLACEHOLDER_MARK = "_h"

Sample = Mapping[str, str]  # placeholder -> the place a sampled world puts it


def is_placeholder(constant: str) -> bool:
    """Whether a PDDL constant names a hypothetical object (``mug_h1``), not a seen one."""
    head, sep, tail = constant.rpartition(PLACEHOLDER_MARK)
    return bool(head) and bool(sep) and tail.isdigit()


class WorldModel(Protocol):
    """W and B for one episode, as the agent core uses them."""

    location: str | None
    #: The predicate that places an object (``inReceptacle``), as an LLM is asked about it.
    location_predicate: str

    # ----- the loop -----

    def beliefs(self) -> dict[str, frozenset[str]]:
        """Placeholder -> places where it may be (empty: nowhere left to look)."""
        ...

    def to_problem(self, goal: object, sample: Sample) -> Problem:
        """One planning problem: W, one completion of B, and the goal."""
        ...

    def update(self, action: Action, command: str, observation: str) -> bool:
        """After a plan step was sent as ``command``: its effects and what the game said;
        True if anything new was learned (then the agent replans)."""
        ...

    def observe(self, observation: str) -> bool:
        """What an observation shows, without any action's effects; True if facts are new."""
        ...

    def take_pending_task(self) -> str | None:
        """A task the game revealed since the last call (a recipe read in the cookbook), once;
        None when there is none (ALFWorld states its task at the start)."""
        ...

    def set_goal(self, goal: object) -> None:
        """The goal of a revealed task replaces the current one."""
        ...

    # ----- for samplers -----

    def class_of(self, name: str) -> str:
        """The class of an object, place or placeholder (``mug_h1`` -> ``mug``)."""
        ...

    def known_facts(self) -> str:
        """W in a few PDDL facts, for an LLM asked where unseen things are."""
        ...

    def fingerprint(self) -> tuple:
        """What W knows, to tell a replan that learned something from one that did not."""
        ...

    # ----- for selectors: looking -----

    def here(self) -> frozenset[str]:
        """The places the agent can act on now (none before its first move)."""
        ...

    def spot(self, place: str) -> frozenset[str]:
        """The places known to share ``place``'s spot (itself included)."""
        ...

    def look_cost(self, place: str, at: frozenset[str]) -> int:
        """Actions to see inside ``place`` from spot ``at``."""
        ...

    def look_step(self, place: str) -> Action:
        """The next step that shows what ``place`` holds."""
        ...

    def look_first(self, plan: tuple[Action, ...], first: int, where: str) -> tuple[Action, ...]:
        """``plan`` with the look its step ``first`` (the first on an unseen object, assumed in
        ``where``) skipped put back in front of it."""
        ...

    def defer_opening(self, plan: Sequence[Action]) -> tuple[Action, ...]:
        """``plan`` with openings moved to a later visit where that saves a step."""
        ...

    def is_bare_move(self, action: Action) -> bool:
        """Whether ``action`` only moves the agent or opens/closes something."""
        ...

    def approaches(self, action: Action, place: str) -> bool:
        """Whether ``action`` is part of looking at ``place`` (going there, opening it)."""
        ...

    def is_walk(self, action: Action) -> bool:
        """Whether ``action`` walks somewhere."""
        ...
