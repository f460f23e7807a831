"""The contract's Step.score: the game's score out of 100, or None without one."""

from __future__ import annotations

import pytest

from llmdp.envs.contract import Step, score_percent


def _step(info: dict) -> Step:
    return Step("ok", False, False, (), 1, {"won": False, "no_effect": False, **info})


def test_the_score_is_a_percentage_of_the_maximum() -> None:
    assert _step({"score": 3, "max_score": 4}).score == 75.0
    assert _step({"score": -100, "max_score": 100}).score == -100.0
    assert _step({}).score is None


@pytest.mark.parametrize("info", [{"score": 1}, {"score": 1, "max_score": 0},
                                  {"score": True, "max_score": 1},
                                  {"score": float("nan"), "max_score": 1},
                                  {"score": 1, "max_score": float("inf")},
                                  {"score": "1", "max_score": 1}])
def test_no_score_without_a_number_out_of_a_positive_maximum(info: dict) -> None:
    assert score_percent(info) is None
