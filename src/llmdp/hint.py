"""The agent's suggested next action for `llmdp play`: replay what the player did into W and B,
then plan as the agent would (offline goal, default sampler and selector, one replan; the
random sampler for an environment that has no location prior yet)."""

from __future__ import annotations

import random
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from llmdp.cli.play import PlayState

NO_PLAN = "no plan found from here (the agent would look elsewhere or give up)"


def agent_suggestion(state: PlayState) -> str:
    """What the agent would do next from this point of the player's game."""
    from llmdp.build import build_agent
    from llmdp.config import RunConfig
    from llmdp.envs.contract import provides
    from llmdp.pddl.goal import parse_goal

    environment = state.environment
    sampler = RunConfig.sampler if provides(environment, "location_prior") else "random"
    config = RunConfig(out="", env=environment.name, language="offline", sampler=sampler)
    goal = parse_goal(environment.offline_goal(state.reset.task), environment.domain)
    world = environment.new_world(state.reset, goal)
    with build_agent(config) as agent:
        agent.sampler.start_episode(world, goal)
        for command, observation in state.history:
            action = environment.to_action(command, world)
            if action is not None:
                world.update(action, command, observation)
            else:
                world.observe(observation)
        command = agent.suggest(world, goal, state.admissible, random.Random(len(state.history)))
    return command or NO_PLAN
