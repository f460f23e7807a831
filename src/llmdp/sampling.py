"""Belief samplers: complete B into N plausible worlds, each a placeholder -> receptacle map.

A sampler sees only the beliefs (placeholder -> candidate receptacles) and a seeded RNG, so
the same seed gives the same worlds. Registry `SAMPLERS` feeds the CLI's choices. A sampler
that also has `marginals(beliefs)` (placeholder -> receptacle -> probability) tells the action
selector how likely its worlds are; one without it is taken as uniform.
"""

from __future__ import annotations

import itertools
import math
import random
from collections import Counter
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Protocol

from llmdp.pddl import vocabulary

if TYPE_CHECKING:
    from llmdp.priors import LocationPrior


class GoalLike(Protocol):
    """What goal-aware samplers read of a goal (``llmdp.pddl.goal.Goal``)."""

    text: str

    def required_items(self) -> dict[str, int]: ...

    def receptacle_types(self) -> set[str]: ...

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


# ----- learned priors -----

JOINT_LIMIT = 20_000  # joint worlds enumerated exactly; beyond, draws are made one at a time


class PriorSampler:
    """Worlds drawn in proportion to the train-fitted location prior, without replacement.

    Each placeholder's receptacle has probability proportional to the prior's per-instance rate
    for its class; placeholders are independent, and copies of one class (two mugs) are
    unordered, so "mug_h1 in A, mug_h2 in B" and its swap are one world. The N worlds are a
    weighted draw without replacement (Gumbel top-N over the enumerated joint), so the likely
    places are tried first but every candidate keeps a chance.
    """

    name = "prior"
    greedy = False  # PriorTopSampler: the N most probable worlds instead of a weighted draw

    def __init__(self, prior: LocationPrior | None = None) -> None:
        self._prior = prior
        self._goal: tuple[frozenset[str], frozenset[str], float] | None = None

    def start_episode(self, world: object, goal: GoalLike) -> None:
        """Condition on the task: a target rarely starts where the goal wants it (see priors)."""
        from llmdp.priors import goal_kind

        required = goal.required_items()
        factor = self.prior.goal_factor(goal_kind(goal.text, required))
        self._goal = (frozenset(required), frozenset(goal.receptacle_types()), factor)

    @property
    def prior(self) -> LocationPrior:
        if self._prior is None:
            from llmdp.priors import load

            self._prior = load()
        return self._prior

    def marginals(self, beliefs: Mapping[str, frozenset[str]]) -> dict[str, dict[str, float]]:
        """Placeholder -> receptacle -> probability, normalised over its candidates."""
        marginals = {}
        for obj, cands in sorted(beliefs.items()):
            if not cands:
                continue
            cls = vocabulary.class_of(obj)
            weights = self.prior.weights(cls, sorted(cands))
            if self._goal is not None and cls in self._goal[0]:
                _, places, factor = self._goal
                weights = {r: w * factor if vocabulary.class_of(r) in places else w
                           for r, w in weights.items()}
            total = math.fsum(weights.values())
            marginals[obj] = {r: w / total for r, w in weights.items()}
        return marginals

    def sample(
        self, beliefs: Mapping[str, frozenset[str]], n: int, rng: random.Random
    ) -> list[World]:
        if not beliefs:
            return [{}]
        marginals = self.marginals(beliefs)
        if not marginals:
            return [{}]
        groups: dict[tuple, list[str]] = {}  # copies of one class with the same candidates
        for obj, dist in marginals.items():
            key = (vocabulary.class_of(obj), tuple(sorted(dist.items())))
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


def _merge(parts) -> World:
    return {obj: r for placement, _ in parts for obj, r in placement}


def _gumbel(rng: random.Random) -> float:
    u = rng.random()
    while u <= 0.0:
        u = rng.random()
    return -math.log(-math.log(u))


def _draw_one_at_a_time(options, n: int, rng: random.Random) -> list[World]:
    """For huge joints: independent weighted draws per group, repeats rejected."""
    worlds: list[World] = []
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


SAMPLERS["prior"] = PriorSampler
SAMPLERS["prior-top"] = PriorTopSampler


def _llm_sampler(*args, **kwargs) -> BeliefSampler:
    # Imported only when chosen: the LLM sampler needs a chat client (built by agent_factory).
    from llmdp.sampling_llm import LLMSampler

    return LLMSampler(*args, **kwargs)


SAMPLERS["llm"] = _llm_sampler
