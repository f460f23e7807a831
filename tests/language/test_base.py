"""The language modules as the registry builds them, and the answer record."""

from __future__ import annotations

import dataclasses
import io

import pytest
from rich.console import Console

from llmdp.config import RunConfig
from llmdp.envs.alfworld import ENVIRONMENT
from llmdp.language.base import GoalAnswer, LanguageModel
from llmdp.language.offline import OfflineLanguage
from llmdp.parts import Parts
from llmdp.registry import LANGUAGES


def test_registry_names_the_modules() -> None:
    assert LANGUAGES.names() == ["offline", "llm"]


def test_building_offline_says_it_stands_in_for_the_llm() -> None:
    out = io.StringIO()
    parts = Parts(RunConfig(), ENVIRONMENT, Console(file=out, width=200, soft_wrap=True))
    language = LANGUAGES.get("offline").build(parts)
    assert isinstance(language, OfflineLanguage) and isinstance(language, LanguageModel)
    assert "stand-in for the LLM" in out.getvalue()
    assert language.goal("put a mug in cabinet.").tokens == 0


def test_goal_answer_is_frozen_and_counts_tokens() -> None:
    answer = GoalAnswer("(:goal (holds mug_1))", prompt_tokens=120, completion_tokens=30)
    assert answer.tokens == 150
    with pytest.raises(dataclasses.FrozenInstanceError):
        answer.goal_text = "x"  # type: ignore[misc]
