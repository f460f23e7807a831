"""Offline cl100k_base counts, and an episode's tally of its LLM calls."""

from __future__ import annotations

from llmdp.llm.usage import count_message_tokens, count_tokens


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


def test_an_episode_counts_its_calls_as_the_trace_records_them():
    from llmdp.episode import Episode, LLMCall

    episode = Episode()
    calls = [LLMCall("goal", 500, 40), LLMCall("belief", 300, 12, cached=False,
                                                detail={"object": "mug"}),
             LLMCall("belief", 0, 0, cached=True)]
    episode.count(calls)
    assert (episode.prompt_tokens, episode.completion_tokens, episode.llm_tokens) == (800, 52, 852)
    assert calls[0].to_dict() == {"purpose": "goal", "prompt_tokens": 500,
                                  "completion_tokens": 40}
    assert calls[1].to_dict()["object"] == "mug" and calls[2].to_dict()["cached"] is True


def test_a_text_past_the_counters_limits_is_counted_not_refused():
    """bpe_openai refuses a million characters or 200,000 tokens (ValueError): past
    MAX_EXACT_CHARS the head's count is scaled to the length."""
    exact = count_tokens("hello world " * 1000)
    assert abs(count_tokens("hello world " * 125_000) - exact * 125) <= exact  # 1.5 M chars
    assert count_tokens("\U0001f600" * 600_000) > 600_000  # four bytes each, a token or more
    assert count_tokens("a" * 10**6) > 0


def test_reasoning_tokens_are_read_only_when_plausible() -> None:
    from types import SimpleNamespace

    from llmdp.llm.usage import checked_reasoning_tokens

    assert checked_reasoning_tokens({"completion_tokens_details": {"reasoning_tokens": 64}}) == 64
    details = SimpleNamespace(reasoning_tokens=7)
    assert checked_reasoning_tokens(SimpleNamespace(completion_tokens_details=details)) == 7
    for bad in (None, {}, {"completion_tokens_details": None},
                {"completion_tokens_details": {"reasoning_tokens": -1}},
                {"completion_tokens_details": {"reasoning_tokens": True}},
                {"completion_tokens_details": {"reasoning_tokens": 10**12}},
                {"completion_tokens_details": {"reasoning_tokens": "64"}}):
        assert checked_reasoning_tokens(bad) is None
