"""Build an agent from a run configuration, owning the resources it needs (planner pool, client)."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager

from rich.console import Console

from llmdp.config import RunConfig
from llmdp.errors import ConfigError
from llmdp.sampling import SAMPLERS
from llmdp.selector import SELECTORS


def build_language(config: RunConfig, console: Console | None = None):
    """The goal generator named by `--language`, from the registry in `language.base`."""
    from llmdp.language.base import build_language as from_registry

    return from_registry(config.language, config, console)


def build_sampler(config: RunConfig, console: Console | None = None):
    """The belief sampler named by `--sampler`; the LLM one gets the configured chat model."""
    if config.sampler != "llm":
        return SAMPLERS[config.sampler]()
    from llmdp.llm.factory import build_chat, describe

    chat = build_chat(config)  # ConfigError naming OPENAI_BASE_URL/OPENAI_API_KEY/--base-url
    if console is not None:
        console.print(f"sampler: LLM, {describe(chat)}", style="dim")
    return SAMPLERS["llm"](chat, resample_every_replan=config.resample_every_replan)


@contextmanager
def build_agent(config: RunConfig, console: Console | None = None) -> Iterator[Callable]:
    """Yield `play(env, rng) -> Episode` for the configured agent; closes what it opened."""
    if config.agent == "react":
        from llmdp.baselines.react import build_react_agent

        yield build_react_agent(config, console).run
        return
    from llmdp.agent import LLMDPAgent
    from llmdp.planners.pool import PlannerPool

    if config.sampler not in SAMPLERS:
        raise ConfigError(f"unknown sampler {config.sampler!r}: choose one of {sorted(SAMPLERS)}")
    if config.selector not in SELECTORS:
        raise ConfigError(
            f"unknown selector {config.selector!r}: choose one of {sorted(SELECTORS)}")
    language = build_language(config, console)
    sampler = build_sampler(config, console)
    with PlannerPool(workers=min(config.n, 2), planner=config.planner) as pool:
        agent = LLMDPAgent(
            language=language,
            sampler=sampler,
            selector=SELECTORS[config.selector](),
            solve_all=lambda problems: pool.solve_all(problems, timeout=config.planner_timeout),
            n=config.n,
            fallback=config.fallback,
        )
        yield agent.run
