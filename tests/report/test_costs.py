"""The cost line: tokens times the prices the user gives, reasoning apart; no prices, no cost."""

from __future__ import annotations

from llmdp.report.costs import run_cost, token_line
from llmdp.run.records import EpisodeResult


def result(prompt: int, completion: int, reasoning: int = 0, repairs: int = 0) -> EpisodeResult:
    return EpisodeResult(game="g", task_type="put", success=True, steps=1,
                         llm_tokens=prompt + completion, prompt_tokens=prompt,
                         completion_tokens=completion, reasoning_tokens=reasoning,
                         goal_repairs=repairs)


def test_the_cost_is_tokens_times_the_given_prices_per_million() -> None:
    done = [result(1_000_000, 200_000, 50_000), result(500_000, 100_000)]
    cost = run_cost(done, {"price_in": 0.15, "price_out": 0.6})
    assert cost == {"total": 0.405, "per_episode": 0.2025, "price_in": 0.15, "price_out": 0.6}
    assert run_cost(done, {"price_in": 2.0})["total"] == 3.0  # no output price: output free
    assert run_cost(done, {}) is None and run_cost(done, {"price_in": None}) is None
    assert run_cost(done, {"price_in": "1", "price_out": float("nan")}) is None


def test_the_line_shows_reasoning_repairs_and_cost() -> None:
    done = [result(1000, 300, 120, repairs=2)]
    assert token_line(done, {"price_in": 1, "price_out": 4}) == (
        "LLM tokens: 1,000 prompt, 300 completion (120 of them reasoning); 2 goal repairs; "
        "cost 0.0022 at 1 in / 4 out per million tokens")
    assert token_line([result(0, 0)], {}) is None
