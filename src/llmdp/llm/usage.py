"""Token accounting: offline cl100k_base counts and a per-episode tally of LLM calls."""

from __future__ import annotations

import warnings
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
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


def count_tokens(text: str) -> int:
    """Tokens of one text in cl100k_base, special-token strings counted as plain text."""
    return len(_encoding().encode_ordinary(text)) if text else 0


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


@dataclass(frozen=True)
class CallRecord:
    """One LLM call as it goes into an episode's trace (never a key, a header or a URL)."""

    purpose: str
    prompt_tokens: int
    completion_tokens: int
    cached: bool
    estimated: bool = False

    @property
    def tokens(self) -> int:
        """Prompt plus completion tokens (0 for a cache hit)."""
        return self.prompt_tokens + self.completion_tokens


@dataclass
class UsageTally:
    """The LLM calls of one episode: `llm_tokens` and its prompt/completion split."""

    calls: list[CallRecord] = field(default_factory=list)

    def add(
        self,
        purpose: str,
        prompt_tokens: int,
        completion_tokens: int,
        *,
        cached: bool = False,
        estimated: bool = False,
    ) -> CallRecord:
        """Record one call and return its record."""
        record = CallRecord(purpose, prompt_tokens, completion_tokens, cached, estimated)
        self.calls.append(record)
        return record

    @property
    def prompt_tokens(self) -> int:
        """Prompt tokens over all calls."""
        return sum(c.prompt_tokens for c in self.calls)

    @property
    def completion_tokens(self) -> int:
        """Completion tokens over all calls."""
        return sum(c.completion_tokens for c in self.calls)

    @property
    def total_tokens(self) -> int:
        """The episode's `llm_tokens`."""
        return self.prompt_tokens + self.completion_tokens

    @property
    def cached_calls(self) -> int:
        """Calls answered from the response cache."""
        return sum(c.cached for c in self.calls)

    def as_dict(self) -> dict[str, Any]:
        """Summary for a result record or trace (JSON-ready)."""
        return {
            "llm_calls": len(self.calls),
            "llm_cached_calls": self.cached_calls,
            "llm_prompt_tokens": self.prompt_tokens,
            "llm_completion_tokens": self.completion_tokens,
            "llm_tokens": self.total_tokens,
            "llm_estimated": any(c.estimated for c in self.calls),
        }
