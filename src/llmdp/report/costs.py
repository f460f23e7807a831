"""What a run's tokens cost at the prices the user gives (`--price-in/--price-out`).

Prices are per million tokens, in whatever currency the user thinks in; llmdp ships no price
list (it would go stale without a word). Reasoning tokens are billed as completion tokens,
which already include them.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from llmdp.run.records import EpisodeResult

PER = 1_000_000


def _price(config: Mapping[str, Any], name: str) -> float | None:
    value = config.get(name)
    if isinstance(value, bool) or not isinstance(value, int | float) or value != value:
        return None
    return float(value) if value >= 0 else None


def token_counts(results: Sequence[EpisodeResult]) -> dict[str, int]:
    """Prompt, completion and (of the completion) reasoning tokens, summed."""
    return {"prompt": sum(r.prompt_tokens for r in results),
            "completion": sum(r.completion_tokens for r in results),
            "reasoning": sum(r.reasoning_tokens for r in results)}


def run_cost(results: Sequence[EpisodeResult], config: Mapping[str, Any]) -> dict[str, Any] | None:
    """``{"total", "per_episode", "price_in", "price_out"}`` at the configured prices, or None
    when no price is given (a missing one counts as 0)."""
    price_in, price_out = _price(config, "price_in"), _price(config, "price_out")
    if price_in is None and price_out is None:
        return None
    counts = token_counts(results)
    total = (counts["prompt"] * (price_in or 0.0) + counts["completion"] * (price_out or 0.0)) / PER
    return {"total": round(total, 6),
            "per_episode": round(total / len(results), 6) if results else None,
            "price_in": price_in, "price_out": price_out}


def token_line(results: Sequence[EpisodeResult], config: Mapping[str, Any]) -> str | None:
    """One line under the tables: tokens by kind, reasoning apart, repairs, and the cost if
    prices were given; None for a run that asked no LLM."""
    counts = token_counts(results)
    if not (counts["prompt"] or counts["completion"]):
        return None
    line = f"LLM tokens: {counts['prompt']:,} prompt, {counts['completion']:,} completion"
    if counts["reasoning"]:
        line += f" ({counts['reasoning']:,} of them reasoning)"
    repairs = sum(r.goal_repairs for r in results)
    if repairs:
        line += f"; {repairs} goal repair{'s' if repairs != 1 else ''}"
    cost = run_cost(results, config)
    if cost is not None:
        line += (f"; cost {cost['total']:.4f} at {cost['price_in'] or 0:g} in / "
                 f"{cost['price_out'] or 0:g} out per million tokens")
    return line
