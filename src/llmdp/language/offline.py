"""``--language offline``: the environment's rule-based goals, a stand-in for the LLM.

Each environment knows its own task phrasings (ALFWorld's six task types,
`envs.alfworld.goals`); this module only wraps them in the language contract at 0 tokens.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from llmdp.language.base import GoalAnswer

if TYPE_CHECKING:
    from llmdp.envs.contract import Environment
    from llmdp.parts import Parts

STAND_IN_NOTE = "offline rule-based goal translator (a stand-in for the LLM; 0 LLM tokens)"


class OfflineLanguage:
    """`LanguageModel` without a network: the environment's rules, not an LLM."""

    name = "offline"
    description = STAND_IN_NOTE

    def __init__(self, environment: Environment) -> None:
        self.environment = environment

    @classmethod
    def build(cls, parts: Parts) -> OfflineLanguage:
        """From a run's parts; says on the console that it stands in for the LLM."""
        parts.say(f"language: {STAND_IN_NOTE}")
        return cls(parts.environment)

    def goal(self, task: str) -> GoalAnswer:
        """The goal for ``task`` at no token cost; TaskParseError suggests ``--language llm``."""
        return GoalAnswer(goal_text=self.environment.offline_goal(task))
