"""Task sentence -> PDDL goal: the contract, the registry, and its implementations."""

from llmdp.language.base import LANGUAGE, GoalAnswer, LanguageModel, build_language

__all__ = ["LANGUAGE", "GoalAnswer", "LanguageModel", "build_language"]
