"""Build a ready agent from a run configuration, owning what it needs (planner pool, client).

`build_agent` looks the environment and the agent up in their registries and hands every part
the same `Parts`; the LLM-DP agent's own recipe is `llmdp_agent` (ReAct's is in
`baselines.react`). Each yields an object with ``run(env, rng) -> Episode``.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Protocol

from llmdp.parts import Parts
from llmdp.registry import AGENTS, ENVIRONMENTS, LANGUAGES, SAMPLERS, SELECTORS

if TYPE_CHECKING:
    import random

    from rich.console import Console

    from llmdp.agent import LLMDPAgent
    from llmdp.config import RunConfig
    from llmdp.envs.contract import GameEnv
    from llmdp.episode import Episode


class Agent(Protocol):
    """What the run loop plays episodes with."""

    def run(self, env: GameEnv, rng: random.Random) -> Episode: ...


@contextmanager
def build_agent(config: RunConfig, console: Console | None = None) -> Iterator[Agent]:
    """The configured agent on the configured environment; closes what it opened."""
    parts = Parts(config, ENVIRONMENTS.get(config.env), console)
    with AGENTS.get(config.agent)(parts) as agent:
        yield agent


@contextmanager
def llmdp_agent(parts: Parts) -> Iterator[LLMDPAgent]:
    """LLM-DP: the configured language module, sampler and selector, and a planner pool."""
    from llmdp.agent import LLMDPAgent
    from llmdp.planners.pool import PlannerPool

    config = parts.config
    SAMPLERS.check(config.sampler)
    SELECTORS.check(config.selector)
    language = LANGUAGES.get(config.language).build(parts)
    sampler = SAMPLERS.get(config.sampler).build(parts)
    selector = SELECTORS.get(config.selector).build(parts)
    domain = parts.environment.domain
    with PlannerPool(workers=min(config.n, 2), planner=config.planner,
                     domain=domain.name) as pool:
        yield LLMDPAgent(
            parts.environment, language, sampler, selector,
            solve_all=lambda problems: pool.solve_all(problems, timeout=config.planner_timeout),
            n=config.n, fallback=config.fallback,
        )
