"""The language registry and the answer record."""

from __future__ import annotations

import dataclasses
import io

import pytest
from rich.console import Console

from llmdp.errors import ConfigError
from llmdp.language.base import LANGUAGE, GoalAnswer, build_language
from llmdp.language.offline import OfflineLanguage


def test_registry_names_the_modules() -> None:
    assert set(LANGUAGE) == {"offline", "llm"}


def test_building_offline_says_it_stands_in_for_the_llm() -> None:
    out = io.StringIO()
    language = build_language("offline", None, Console(file=out, width=200))
    assert isinstance(language, OfflineLanguage)
    assert "stand-in for the LLM" in out.getvalue()


def test_unknown_name_lists_the_choices() -> None:
    with pytest.raises(ConfigError, match="offline, llm"):
        build_language("gpt9")


def test_goal_answer_is_frozen_and_counts_tokens() -> None:
    answer = GoalAnswer("(:goal (holds mug_1))", prompt_tokens=120, completion_tokens=30)
    assert answer.tokens == 150
    with pytest.raises(dataclasses.FrozenInstanceError):
        answer.goal_text = "x"  # type: ignore[misc]
