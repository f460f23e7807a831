"""The agent's suggested next action for `llmdp play`: replay what the player did into W and B,
then plan as the agent would (offline goal, default sampler and selector, one replan)."""

from __future__ import annotations

import random
import re
from types import SimpleNamespace

from llmdp.pddl.model import Action
from llmdp.world.names import to_pddl as pddl_name

_COMMANDS = [
    (re.compile(r"^go to (.+)$"), lambda m, w: Action("GotoReceptacle", (pddl_name(m[1]),))),
    (re.compile(r"^open (.+)$"), lambda m, w: Action("OpenReceptacle", (pddl_name(m[1]),))),
    (re.compile(r"^close (.+)$"), lambda m, w: Action("CloseReceptacle", (pddl_name(m[1]),))),
    (re.compile(r"^take (.+) from (.+)$"),
     lambda m, w: Action("PickupObjectFromReceptacle", (pddl_name(m[1]), pddl_name(m[2])))),
    (re.compile(r"^(?:move|put) (.+?) (?:to|in/on|in|on) (.+)$"),
     lambda m, w: Action("PutObject", (pddl_name(m[1]), pddl_name(m[2])))),
    (re.compile(r"^(clean|heat|cool) (.+) with (.+)$"),
     lambda m, w: Action(f"{m[1].capitalize()}Object", (pddl_name(m[2]), pddl_name(m[3])))),
    (re.compile(r"^use (.+)$"),
     lambda m, w: Action("examineObjectInLight",
                         (w.held or "", pddl_name(m[1]), w.location or "")) if w.held else None),
]


def command_to_action(command: str, world) -> Action | None:
    """The domain action a player's command stands for, or None (look, inventory, examine...)."""
    text = " ".join(command.lower().split())
    for pattern, build in _COMMANDS:
        match = pattern.match(text)
        if match:
            return build(match, world)
    return None


def agent_suggestion(state) -> str:
    """What the agent would do next from this point of the player's game (a `play.PlayState`)."""
    from llmdp.agent import Episode, LLMDPAgent
    from llmdp.agent_factory import build_sampler
    from llmdp.config import RunConfig
    from llmdp.language.offline import OfflineLanguage
    from llmdp.pddl.goal import parse_goal
    from llmdp.planners.pool import PlannerPool
    from llmdp.selector import SELECTORS
    from llmdp.world.state import WorldState

    config = RunConfig(out="")
    goal = parse_goal(OfflineLanguage().goal(state.reset.task).goal_text)
    world = WorldState.from_scene(state.reset.receptacles, goal)
    sampler = build_sampler(config)
    if hasattr(sampler, "start_episode"):
        sampler.start_episode(world, goal)
    for command, observation in state.history:
        action = command_to_action(command, world)
        if action is not None:
            world.apply(action, observation)
        elif command.lower().startswith("examine "):
            world.observe_examine(pddl_name(command[len("examine "):]), observation)
        else:
            world.observe(observation)
    with PlannerPool(workers=1) as pool:
        agent = LLMDPAgent(OfflineLanguage(), sampler, SELECTORS[config.selector](),
                           lambda problems: pool.solve_all(problems, timeout=10.0), n=config.n)
        choice = agent._replan(world, goal, random.Random(len(state.history)), Episode(), {})
    if choice is None or not choice.plan:
        return "no plan found from here (the agent would look elsewhere or give up)"
    env = SimpleNamespace(put_template="move {o} to {r}")
    return agent._command(choice.plan[0], world, env, tuple(state.admissible))
