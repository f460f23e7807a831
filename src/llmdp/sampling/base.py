"""The sampler contract: complete B into N plausible worlds, each a placeholder -> place map.

A sampler sees the beliefs (placeholder -> candidate places) and a seeded RNG, so the same seed
gives the same worlds. Samplers with state (an LLM's rankings) start afresh in `start_episode`
and report their LLM calls through `drain_calls`; a sampler with a belief model reports it
through `marginals` (placeholder -> place -> probability), which the expected-steps selector
uses; None means uniform.
"""

from __future__ import annotations

import random
from collections.abc import Mapping
from typing import TYPE_CHECKING

from llmdp.world.base import Sample

if TYPE_CHECKING:
    from llmdp.episode import LLMCall
    from llmdp.parts import Parts
    from llmdp.pddl.goal import Goal
    from llmdp.world.base import WorldModel

Beliefs = Mapping[str, frozenset[str]]


def dedupe(worlds: list[Sample]) -> list[Sample]:
    """Distinct worlds in first-seen order."""
    seen: set[tuple[tuple[str, str], ...]] = set()
    unique = []
    for world in worlds:
        key = tuple(sorted(world.items()))
        if key not in seen:
            seen.add(key)
            unique.append(world)
    return unique


class BeliefSampler:
    """Draws up to n distinct completions of the beliefs; subclasses implement `sample`."""

    name = ""

    @classmethod
    def build(cls, parts: Parts) -> BeliefSampler:
        """The sampler for a run (stateless samplers need nothing of its parts)."""
        return cls()

    def start_episode(self, world: WorldModel, goal: Goal) -> None:
        """A new episode begins (stateful samplers forget the last one)."""

    def drain_calls(self) -> list[LLMCall]:
        """LLM calls made since the last drain, for the episode's tokens and trace."""
        return []

    def marginals(self, beliefs: Beliefs) -> dict[str, dict[str, float]] | None:
        """Placeholder -> place -> probability, or None when worlds are drawn uniformly."""
        return None

    def sample(self, beliefs: Beliefs, n: int, rng: random.Random) -> list[Sample]:
        raise NotImplementedError
