"""Offline cl100k_base counts and the per-episode tally of LLM calls."""

from __future__ import annotations

from llmdp.llm.usage import UsageTally, count_message_tokens, count_tokens


def test_counts_are_cl100k_base():
    assert count_tokens("hello world") == 2
    assert count_tokens("") == 0
    # special-token text is counted as plain text, not refused
    assert count_tokens("<|endoftext|>") > 1


def test_message_counts_cover_string_and_list_contents():
    messages = [
        {"role": "system", "content": "hello world"},
        {"role": "user", "content": [{"type": "text", "text": "hello world"}]},
        {"role": "assistant", "content": None},
    ]
    assert count_message_tokens(messages) == 4


def test_tally_sums_and_splits():
    tally = UsageTally()
    tally.add("goal", 500, 40)
    tally.add("belief mug_1", 300, 12)
    tally.add("belief mug_1", 0, 0, cached=True)
    summary = tally.as_dict()
    assert summary == {
        "llm_calls": 3,
        "llm_cached_calls": 1,
        "llm_prompt_tokens": 800,
        "llm_completion_tokens": 52,
        "llm_tokens": 852,
        "llm_estimated": False,
    }
    assert tally.calls[0].tokens == 540
