"""Build an agent from a run configuration, owning the resources it needs (planner pool, client)."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager

from rich.console import Console

from llmdp.config import RunConfig
from llmdp.errors import ConfigError
from llmdp.sampling import SAMPLERS
from llmdp.selector import SELECTORS

OFFLINE_NOTE = (
    "language: offline rule-based module (a stand-in for the LLM; set OPENAI_BASE_URL or "
    "OPENAI_API_KEY, or pass --language llm, to use a model)"
)


def build_language(config: RunConfig, console: Console | None = None):
    """The goal generator: the offline rules, or an LLM behind the OpenAI-compatible client."""
    if config.language == "offline":
        from llmdp.language.offline import OfflineLanguage

        if console is not None:
            console.print(OFFLINE_NOTE, style="dim")
        return OfflineLanguage()
    if config.language == "llm":
        from llmdp.language.llm import build_llm_language

        return build_llm_language(config, console)
    raise ConfigError(f"unknown language {config.language!r}: choose offline or llm")


@contextmanager
def build_agent(config: RunConfig, console: Console | None = None) -> Iterator[Callable]:
    """Yield `play(env, rng) -> Episode` for the configured agent; closes what it opened."""
    from llmdp.agent import LLMDPAgent
    from llmdp.planners.pool import PlannerPool

    if config.sampler not in SAMPLERS:
        raise ConfigError(f"unknown sampler {config.sampler!r}: choose one of {sorted(SAMPLERS)}")
    if config.selector not in SELECTORS:
        raise ConfigError(
            f"unknown selector {config.selector!r}: choose one of {sorted(SELECTORS)}")
    language = build_language(config, console)
    with PlannerPool(workers=min(config.n, 2), planner=config.planner) as pool:
        agent = LLMDPAgent(
            language=language,
            sampler=SAMPLERS[config.sampler](),
            selector=SELECTORS[config.selector](),
            solve_all=lambda problems: pool.solve_all(problems, timeout=config.planner_timeout),
            n=config.n,
            fallback=config.fallback,
        )
        yield agent.run
