"""The agent's look-first rules: a plan step on an unseen object is never sent as is.

The game knows no placeholder (``mug_h1``): before acting on one, the agent looks where the
chosen world put it (the world model's `look_step`), then replans on what it saw. And when every
sampled world already satisfies the goal (empty plans), it goes to look where they say.
"""

from __future__ import annotations

from collections.abc import Sequence

from llmdp.pddl.model import Action
from llmdp.planners.base import PlanResult
from llmdp.selection.base import Choice
from llmdp.world.base import Sample, WorldModel, is_placeholder


def uses_placeholder(action: Action) -> bool:
    """A plan step on an object nobody has seen yet can't be sent: look first, then replan."""
    return any(is_placeholder(arg) for arg in action.args)


def look_for(action: Action, world: WorldModel, sample: Sample) -> Action:
    """Look at the place where the sampled world puts the first unseen object `action` uses."""
    obj = next(a for a in action.args if is_placeholder(a))
    return world.look_step(sample.get(obj, action.args[-1]))


def verify_choice(
    world: WorldModel, results: Sequence[PlanResult], worlds: Sequence[Sample], describe
) -> Choice | None:
    """When sampled worlds already satisfy the goal (empty plans), go and look where they say.

    Only a SOLVED empty plan means the goal holds: a timeout or an error also comes without a
    plan, and reading it as "the goal holds" would send the agent wandering. ``describe``
    spells a place for the reason (the environment's own names).
    """
    for index, (result, sample) in enumerate(zip(results, worlds, strict=True)):
        if not result.solved or result.plan or not sample:
            continue
        for obj, place in sorted(sample.items()):
            step = world.look_step(place)
            return Choice(index, (step,), f"look for {obj} at {describe(place)}")
    return None
