"""The selector contract: a `Choice` (which world's plan, and why) or None when no plan is usable.

The agent passes a `SelectionContext`: W and B (the world model, which also knows how looking
works in its environment) and the sampler's belief model; the paper's shortest-plan rule
ignores it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from llmdp.pddl.model import Action
from llmdp.planners.base import PlanResult

if TYPE_CHECKING:
    from llmdp.parts import Parts
    from llmdp.sampling.base import BeliefSampler
    from llmdp.world.base import Sample, WorldModel


@dataclass(frozen=True)
class Choice:
    """The selected plan: the index of its sampled world in the batch planned, the plan, and
    why."""

    world_index: int
    plan: tuple[Action, ...]
    reason: str


@dataclass(frozen=True)
class SelectionContext:
    """What a selector may know beyond the plans: W and B, and the sampler's belief model."""

    state: WorldModel
    sampler: BeliefSampler | None = None

    def marginals(self) -> dict[str, dict[str, float]]:
        """Placeholder -> place -> probability: the sampler's, else uniform (random's)."""
        beliefs = self.state.beliefs()
        model = self.sampler.marginals(beliefs) if self.sampler is not None else None
        if model is not None:
            return model
        return {p: {r: 1 / len(c) for r in c} for p, c in beliefs.items() if c}


class ActionSelector:
    """Chooses among the plans of the sampled worlds; subclasses implement `choose`."""

    name = ""

    @classmethod
    def build(cls, parts: Parts) -> ActionSelector:
        return cls()

    def choose(
        self,
        results: Sequence[PlanResult],
        worlds: Sequence[Sample],
        context: SelectionContext | None = None,
    ) -> Choice | None:
        raise NotImplementedError
