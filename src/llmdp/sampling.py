"""Belief samplers: complete B into N plausible worlds, each a placeholder -> receptacle map.

A sampler sees only the beliefs (placeholder -> candidate receptacles) and a seeded RNG, so
the same seed gives the same worlds. Registry `SAMPLERS` feeds the CLI's choices.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Mapping
from typing import Protocol

World = dict[str, str]  # placeholder object -> receptacle it is assumed to be in


class BeliefSampler(Protocol):
    """Draws up to n distinct completions of the beliefs."""

    name: str

    def sample(
        self, beliefs: Mapping[str, frozenset[str]], n: int, rng: random.Random
    ) -> list[World]: ...


def dedupe(worlds: list[World]) -> list[World]:
    """Distinct worlds in first-seen order."""
    seen: set[tuple[tuple[str, str], ...]] = set()
    unique = []
    for world in worlds:
        key = tuple(sorted(world.items()))
        if key not in seen:
            seen.add(key)
            unique.append(world)
    return unique


class RandomSampler:
    """The paper's LLM-DP-random: each placeholder in a uniformly random candidate receptacle."""

    name = "random"

    def sample(
        self, beliefs: Mapping[str, frozenset[str]], n: int, rng: random.Random
    ) -> list[World]:
        if not beliefs:
            return [{}]
        options = {obj: sorted(candidates) for obj, candidates in sorted(beliefs.items())}
        worlds = [
            {obj: rng.choice(cands) for obj, cands in options.items() if cands} for _ in range(n)
        ]
        return dedupe(worlds)


SAMPLERS: dict[str, Callable[..., BeliefSampler]] = {"random": RandomSampler}
