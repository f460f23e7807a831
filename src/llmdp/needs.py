"""What a run needs (an LLM endpoint, ...), from what its chosen parts declare at registration.

The one place that answers "does this run use an LLM?": the configuration's checks, the
endpoint check before a run, the response cache's check and the executors' notes all ask it.
"""

from __future__ import annotations

import os
from typing import TYPE_CHECKING

from llmdp import registry

if TYPE_CHECKING:
    from llmdp.config import RunConfig

#: The need of a part that talks to an LLM endpoint.
LLM = "llm"


def part_needs(config: RunConfig) -> dict[str, frozenset[str]]:
    """Option -> what the part it chose needs (`registry.Registry.needs`); the language is
    the resolved one (`RunConfig` fills an unset --language)."""
    chosen = {"agent": (registry.AGENTS, config.agent),
              "language": (registry.LANGUAGES, config.language),
              "sampler": (registry.SAMPLERS, config.sampler),
              "selector": (registry.SELECTORS, config.selector),
              "planner": (registry.PLANNERS, config.planner),
              "executor": (registry.EXECUTORS, config.executor)}
    return {option: table.needs(name) for option, (table, name) in chosen.items()}


def endpoint_configured(config: RunConfig) -> bool:
    """Whether an LLM endpoint is set (--base-url, OPENAI_BASE_URL or OPENAI_API_KEY)."""
    return bool(config.base_url or os.environ.get("OPENAI_BASE_URL")
                or os.environ.get("OPENAI_API_KEY"))


def run_needs(config: RunConfig) -> frozenset[str]:
    """Everything the run's parts need, together."""
    return frozenset().union(*part_needs(config).values())
