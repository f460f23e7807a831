"""The paper's LLM-DP-random: each placeholder in a uniformly random candidate place."""

from __future__ import annotations

import random

from llmdp.sampling.base import Beliefs, BeliefSampler, Sample, dedupe


class RandomSampler(BeliefSampler):
    """N independent uniform draws per placeholder, zipped into worlds and deduplicated."""

    name = "random"

    def sample(self, beliefs: Beliefs, n: int, rng: random.Random) -> list[Sample]:
        if not beliefs:
            return [{}]
        options = {obj: sorted(candidates) for obj, candidates in sorted(beliefs.items())}
        worlds = [
            {obj: rng.choice(cands) for obj, cands in options.items() if cands} for _ in range(n)
        ]
        return dedupe(worlds)
