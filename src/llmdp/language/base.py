"""The language module's contract: a task sentence in, a PDDL goal out (`llmdp.registry.LANGUAGES`).

Implementations: ``offline`` (the environment's own rules, no network, `language.offline`) and
``llm`` (an OpenAI-compatible chat model with the paper's prompt design, `language.llm`). Each
is built from the run's parts with ``cls.build(parts)`` (`llmdp.parts.Parts`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable


@dataclass(frozen=True)
class GoalAnswer:
    """A goal in PDDL text, with the LLM tokens it cost (0 for the offline translator)."""

    goal_text: str
    prompt_tokens: int = 0
    completion_tokens: int = 0
    cached: bool = False
    reasoning_tokens: int = 0  # part of completion_tokens
    reasoning: str = ""  # what the model thought before answering (for the trace)
    repairs: int = 0  # invalid answers sent back with the validator's message

    @property
    def tokens(self) -> int:
        """Context plus generation, as the paper's table counts LLM tokens."""
        return self.prompt_tokens + self.completion_tokens


@dataclass(frozen=True)
class GoalPrompt:
    """What an environment gives the LLM goal writer: instructions and worked examples.

    The system message is the instructions, then the domain's predicates; ``few_shot`` are
    (task, goal) turns; tasks are phrased ``task_prefix + sentence``.
    """

    instructions: str
    few_shot: tuple[tuple[str, str], ...]
    task_prefix: str = ""


@runtime_checkable
class LanguageModel(Protocol):
    """Turns an environment's task sentences into PDDL goals for its domain."""

    name: str

    def goal(self, task: str) -> GoalAnswer:
        """The ``(:goal ...)`` text for a task sentence."""
        ...
