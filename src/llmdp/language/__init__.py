"""Task -> goal, the first stage of Algorithm 1: the contract and its two implementations."""

from llmdp.language.base import GoalAnswer, GoalPrompt, LanguageModel

__all__ = ["GoalAnswer", "GoalPrompt", "LanguageModel"]
