"""One chat answer as llmdp keeps it: the text apart from the reasoning, usage, how it ended."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from llmdp.llm.answers import message_reasoning, split_reasoning
from llmdp.llm.usage import (
    checked_reasoning_tokens,
    checked_usage,
    count_message_tokens,
    count_tokens,
)
from llmdp.redact import clean_text


class MalformedAnswer(Exception):
    """The body is not an OpenAI chat completion; the message says why."""


@dataclass(frozen=True)
class Completion:
    """One answer: its text (reasoning set aside), token usage (0 tokens when it came from the
    cache) and why it ended (``length``: cut at the token limit)."""

    text: str
    prompt_tokens: int
    completion_tokens: int
    cached: bool = False
    estimated: bool = False  # usage counted offline because the server reported none
    attempts: int = 1
    reasoning: str = ""  # think blocks and reasoning_content: kept for the trace, never parsed
    reasoning_tokens: int = 0  # part of completion_tokens (billed as output)
    finish_reason: str | None = None
    max_tokens: int | None = None  # the limit the request carried

    @property
    def tokens(self) -> int:
        """Prompt plus completion tokens."""
        return self.prompt_tokens + self.completion_tokens

    @property
    def cut(self) -> bool:
        """Whether the answer stopped at the token limit rather than where the model ended it."""
        return self.finish_reason == "length"

    def cut_message(self) -> str:
        """What to say of a cut answer."""
        limit = f" ({self.max_tokens} tokens)" if self.max_tokens else ""
        return f"the answer was cut at the token limit{limit}: raise --max-tokens"


def read_completion(response: Any, messages: list[dict[str, Any]], n: int,
                    params: Mapping[str, Any]) -> Completion:
    """The answer of one chat completion response, its reasoning set aside (`answers`) and its
    usage checked (`usage`, estimated offline when the server sent none); MalformedAnswer if
    the body is no chat completion. ``params`` are the request's (its token limit)."""
    if isinstance(response, str):
        raise MalformedAnswer(f"plain text body {response[:60]!r}")
    try:
        choice = response.choices[0]
        message = choice.message
        text = message.content
    except (AttributeError, IndexError, KeyError, TypeError) as exc:
        raise MalformedAnswer("no choices[0].message") from exc
    if text is None:
        text = ""
    if not isinstance(text, str):
        raise MalformedAnswer("message content is not text")
    answer, thought = split_reasoning(clean_text(text))
    beside = clean_text(message_reasoning(message))
    reasoning = "\n".join(r for r in (beside, thought) if r)
    finish = getattr(choice, "finish_reason", None)
    shaped = {"reasoning": reasoning, "finish_reason": finish if isinstance(finish, str)
              else None, "max_tokens": _limit(params), "attempts": n}
    raw_usage = getattr(response, "usage", None)
    usage = checked_usage(raw_usage)
    if usage is not None:
        told = checked_reasoning_tokens(raw_usage)
        thinking = told if told is not None else count_tokens(reasoning)
        return Completion(answer, *usage, reasoning_tokens=min(thinking, usage[1]),
                          **shaped)
    thinking = count_tokens(reasoning)
    return Completion(
        answer,
        count_message_tokens(messages),
        count_tokens(answer) + thinking,
        estimated=True,
        reasoning_tokens=thinking,
        **shaped,
    )


def _limit(params: Mapping[str, Any]) -> int | None:
    value = params.get("max_completion_tokens", params.get("max_tokens"))
    return value if type(value) is int else None
