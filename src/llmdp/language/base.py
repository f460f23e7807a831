"""The language module's contract: a task sentence in, a PDDL goal out; and the name registry.

Implementations: ``offline`` (rule-based, no network, `llmdp.language.offline`) and ``llm`` (an
OpenAI-compatible chat model with the paper's prompt, `llmdp.language.llm`). Each registry entry
is a factory ``(config, console=None) -> LanguageModel``, imported only when asked for, so a
missing optional part fails only when chosen.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

from llmdp.errors import ConfigError


@dataclass(frozen=True)
class GoalAnswer:
    """A goal in PDDL text, with the LLM tokens it cost (0 for the offline translator)."""

    goal_text: str
    prompt_tokens: int = 0
    completion_tokens: int = 0

    @property
    def tokens(self) -> int:
        """Context plus generation, as the paper's table counts LLM tokens."""
        return self.prompt_tokens + self.completion_tokens


@runtime_checkable
class LanguageModel(Protocol):
    """Turns ALFWorld task sentences into PDDL goals for our domain."""

    name: str

    def goal(self, task: str) -> GoalAnswer:
        """The ``(:goal ...)`` text for a task sentence (with or without "Your task is to:")."""
        ...


LanguageFactory = Callable[..., LanguageModel]


def _offline(config: Any = None, console: Any = None) -> LanguageModel:
    from llmdp.language.offline import build_offline_language

    return build_offline_language(config, console)


def _llm(config: Any = None, console: Any = None) -> LanguageModel:
    from llmdp.language.llm import build_llm_language

    return build_llm_language(config, console)


#: Name -> factory, for ``--language`` (its choices come from these keys).
LANGUAGE: dict[str, LanguageFactory] = {"offline": _offline, "llm": _llm}


def build_language(name: str, config: Any = None, console: Any = None) -> LanguageModel:
    """The language module registered under ``name``; ConfigError naming the choices if none."""
    try:
        factory = LANGUAGE[name]
    except KeyError:
        raise ConfigError(
            f"unknown language module {name!r}; choose --language from: {', '.join(LANGUAGE)}"
        ) from None
    return factory(config, console)
