"""Worlds from a location prior: where things usually start, learned from train games only.

The prior is the environment's (`Environment.location_prior`, a `LocationModel`; ALFWorld's is
fitted by `llmdp prior fit` into `envs/alfworld/data/priors.json`); the sampling here is
generic: a weighted draw without replacement over the joint of the placeholders' places.
"""

from __future__ import annotations

import itertools
import math
import random
from collections import Counter
from collections.abc import Mapping
from typing import TYPE_CHECKING, Protocol

from llmdp.sampling.base import Beliefs, BeliefSampler, Sample

if TYPE_CHECKING:
    from llmdp.parts import Parts
    from llmdp.pddl.goal import Goal


class LocationModel(Protocol):
    """What the prior sampler needs of a location prior."""

    def class_of(self, name: str) -> str:
        """The class of a placeholder or place name."""
        ...

    def weights(self, item: str, places: Mapping[str, str], world: object = None
                ) -> dict[str, float]:
        """Unnormalised per-place weights for an item class, over place -> class (the
        episode's world model, when the prior depends on what is already known)."""
        ...

    def goal_factor(self, goal: Goal) -> float:
        """How much likelier (below 1: rarer) a target starts in a place of the goal's class."""
        ...


JOINT_LIMIT = 20_000  # joint worlds enumerated exactly; beyond, draws are made one at a time


class PriorSampler(BeliefSampler):
    """Worlds drawn in proportion to the train-fitted location prior, without replacement.

    Each placeholder's place has probability proportional to the prior's per-instance rate for
    its class; placeholders are independent, and copies of one class (two mugs) are unordered,
    so "mug_h1 in A, mug_h2 in B" and its swap are one world. The N worlds are a weighted draw
    without replacement (Gumbel top-N over the enumerated joint), so the likely places are
    tried first but every candidate keeps a chance.
    """

    name = "prior"
    greedy = False  # PriorTopSampler: the N most probable worlds instead of a weighted draw

    def __init__(self, prior: LocationModel) -> None:
        self.prior = prior
        self._goal: tuple[frozenset[str], frozenset[str], float] | None = None
        self._world: object = None

    @classmethod
    def build(cls, parts: Parts) -> PriorSampler:
        """The environment's shipped location prior (fitted on its train games)."""
        return cls(parts.environment.location_prior())

    def start_episode(self, world: object, goal: Goal) -> None:
        """Condition on the task: a target rarely starts where the goal wants it (see priors)."""
        self._world = world
        required = goal.required_items()
        factor = self.prior.goal_factor(goal)
        self._goal = (frozenset(required), frozenset(goal.receptacle_types()), factor)

    def marginals(self, beliefs: Beliefs) -> dict[str, dict[str, float]]:
        """Placeholder -> place -> probability, normalised over its candidates."""
        class_of = self.prior.class_of
        marginals = {}
        for obj, cands in sorted(beliefs.items()):
            if not cands:
                continue
            cls = class_of(obj)
            weights = self.prior.weights(cls, {r: class_of(r) for r in sorted(cands)},
                                         self._world)
            if self._goal is not None and cls in self._goal[0]:
                _, places, factor = self._goal
                weights = {r: w * factor if class_of(r) in places else w
                           for r, w in weights.items()}
            total = math.fsum(weights.values())
            marginals[obj] = {r: w / total for r, w in weights.items()}
        return marginals

    def sample(self, beliefs: Beliefs, n: int, rng: random.Random) -> list[Sample]:
        if not beliefs:
            return [{}]
        marginals = self.marginals(beliefs)
        if not marginals:
            return [{}]
        groups: dict[tuple, list[str]] = {}  # copies of one class with the same candidates
        for obj, dist in marginals.items():
            key = (self.prior.class_of(obj), tuple(sorted(dist.items())))
            groups.setdefault(key, []).append(obj)
        options = [_group_options(objs, marginals[objs[0]]) for _, objs in sorted(groups.items())]
        size = math.prod(len(o) for o in options)
        if size <= JOINT_LIMIT:
            joint = [
                (math.fsum(math.log(w) for _, w in parts), parts)
                for parts in itertools.product(*options)
            ]
            noise = (lambda: 0.0) if self.greedy else (lambda: _gumbel(rng))
            keyed = [(logw + noise(), -i) for i, (logw, _) in enumerate(joint)]
            top = sorted(keyed, reverse=True)[:n]
            return [_merge(joint[-i][1]) for _, i in top]
        return _draw_one_at_a_time(options, n, rng)


def _group_options(
    objs: list[str], dist: Mapping[str, float]
) -> list[tuple[tuple[tuple[str, str], ...], float]]:
    """Unordered placements of same-class placeholders, each with its probability."""
    options = []
    receptacles = sorted(r for r, p in dist.items() if p > 0)
    for combo in itertools.combinations_with_replacement(receptacles, len(objs)):
        counts = Counter(combo)
        arrangements = math.factorial(len(objs))
        for c in counts.values():
            arrangements //= math.factorial(c)
        weight = arrangements * math.prod(dist[r] for r in combo)
        options.append((tuple(zip(objs, combo, strict=True)), weight))
    return options


def _merge(parts) -> Sample:
    return {obj: r for placement, _ in parts for obj, r in placement}


def _gumbel(rng: random.Random) -> float:
    u = rng.random()
    while u <= 0.0:
        u = rng.random()
    return -math.log(-math.log(u))


def _draw_one_at_a_time(options, n: int, rng: random.Random) -> list[Sample]:
    """For huge joints: independent weighted draws per group, repeats rejected."""
    worlds: list[Sample] = []
    seen: set[tuple] = set()
    for _ in range(20 * n):
        parts = [rng.choices(opts, weights=[w for _, w in opts])[0] for opts in options]
        key = tuple(p for placement, _ in parts for p in placement)
        if key not in seen:
            seen.add(key)
            worlds.append(_merge(parts))
        if len(worlds) == n:
            break
    return worlds


class PriorTopSampler(PriorSampler):
    """The N most probable worlds under the prior (no randomness): exploitation only."""

    name = "prior-top"
    greedy = True
