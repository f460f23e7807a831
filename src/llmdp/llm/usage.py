"""Token accounting: offline cl100k_base counts (an episode's calls are `episode.LLMCall`)."""

from __future__ import annotations

import warnings
from collections.abc import Iterable, Mapping
from functools import cache
from typing import Any

ENCODING = "cl100k_base"


@cache
def _encoding() -> Any:
    # bpe_openai bundles cl100k_base, so counting works offline (tiktoken downloads at first use).
    with warnings.catch_warnings():
        # bpe_openai 0.1.4 loads its data with a deprecated importlib.resources call.
        warnings.simplefilter("ignore", DeprecationWarning)
        import bpe_openai

        return bpe_openai.get_encoding(ENCODING)


# The counter refuses texts of a million characters or 200,000 tokens (4 bytes a character
# at worst): an answer longer than this is counted on its head and scaled, never refused.
MAX_EXACT_CHARS = 50_000


def count_tokens(text: str) -> int:
    """Tokens of one text in cl100k_base, special-token strings counted as plain text; for a
    text over MAX_EXACT_CHARS, its head's count scaled to its length (bounded work)."""
    if not text:
        return 0
    head = text[:MAX_EXACT_CHARS]
    try:
        tokens = len(_encoding().encode_ordinary(head))
    except ValueError:  # the counter's own limits: about four bytes a token
        tokens = -(-len(head.encode("utf-8", "replace")) // 4)
    if len(head) == len(text):
        return tokens
    return -(-tokens * len(text) // len(head))


def message_text(message: Mapping[str, Any]) -> str:
    """The text of one chat message (a string, or the text parts of a content list)."""
    content = message.get("content")
    if isinstance(content, str):
        return content
    if isinstance(content, list):
        return "".join(part.get("text", "") for part in content if isinstance(part, Mapping))
    return ""


def count_message_tokens(messages: Iterable[Mapping[str, Any]]) -> int:
    """Tokens of all message contents: the estimate used when a server reports no usage.

    Chat framing (roles, separators) adds a few tokens per message on real servers; they are
    left out so the estimate is a reproducible lower bound.
    """
    return sum(count_tokens(message_text(m)) for m in messages)


MAX_CALL_TOKENS = 10_000_000  # more than any context window: a count above it is garbage


def checked_usage(usage: Any) -> tuple[int, int] | None:
    """(prompt, completion) tokens if the server's ``usage`` holds two plausible counts
    (whole numbers from 0 to MAX_CALL_TOKENS), else None: the caller estimates and marks it."""
    if isinstance(usage, Mapping):
        counts = (usage.get("prompt_tokens"), usage.get("completion_tokens"))
    else:
        counts = (getattr(usage, "prompt_tokens", None), getattr(usage, "completion_tokens", None))
    if all(type(c) is int and 0 <= c <= MAX_CALL_TOKENS for c in counts):
        return counts[0], counts[1]
    return None


def checked_reasoning_tokens(usage: Any) -> int | None:
    """The reasoning tokens a server reports (``completion_tokens_details.reasoning_tokens``,
    OpenAI's; part of the completion tokens), or None when it reports no plausible count."""
    if isinstance(usage, Mapping):
        details = usage.get("completion_tokens_details")
    else:
        details = getattr(usage, "completion_tokens_details", None)
    if isinstance(details, Mapping):
        value = details.get("reasoning_tokens")
    else:
        value = getattr(details, "reasoning_tokens", None)
    return value if type(value) is int and 0 <= value <= MAX_CALL_TOKENS else None
