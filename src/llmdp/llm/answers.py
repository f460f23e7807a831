"""A model's answer apart from its reasoning: think blocks and reasoning fields set aside.

Open reasoning models (DeepSeek-R1 distills, Qwen3, gpt-oss behind vLLM, Ollama or llama.cpp)
write ``<think>...</think>`` before the answer, or the server moves the thinking into
``reasoning_content`` (vLLM's reasoning parsers, DeepSeek) or ``reasoning`` (Ollama, newer
vLLM). Chat templates that open the block in the prompt leave only its ``</think>`` in the
answer. The reasoning is kept for the trace; only the rest is ever parsed.
"""

from __future__ import annotations

import re
from typing import Any

_BLOCK = re.compile(r"<(think|thinking|reasoning)>(.*?)</\1>", re.IGNORECASE | re.DOTALL)
_OPEN = re.compile(r"<(think|thinking|reasoning)>", re.IGNORECASE)
_CLOSE = re.compile(r"</(?:think|thinking|reasoning)>", re.IGNORECASE)
MAX_REASONING_CHARS = 4000  # what the trace keeps of one answer's reasoning


def split_reasoning(text: str) -> tuple[str, str]:
    """(answer, reasoning) of a text answer: closed think blocks are reasoning, so is an
    unclosed one (the answer was cut while thinking: no answer), and everything before a lone
    closing tag (the template opened the block)."""
    reasoning: list[str] = []

    def keep(match: re.Match[str]) -> str:
        reasoning.append(match.group(2).strip())
        return ""

    rest = _BLOCK.sub(keep, text)
    closes = list(_CLOSE.finditer(rest))
    if closes:
        close = closes[-1]
        reasoning.insert(0, rest[: close.start()].strip())
        rest = rest[close.end():]
    opened = _OPEN.search(rest)
    if opened is not None:
        reasoning.append(rest[opened.end():].strip())
        rest = rest[: opened.start()]
    return rest.strip(), "\n".join(r for r in reasoning if r)


def message_reasoning(message: Any) -> str:
    """The reasoning a server sent beside the content (``reasoning_content`` or
    ``reasoning``), if it is text."""
    for name in ("reasoning_content", "reasoning"):
        value = getattr(message, name, None)
        if value is None and isinstance(message, dict):
            value = message.get(name)
        if isinstance(value, str) and value.strip():
            return value.strip()
    return ""


def trace_reasoning(text: str) -> str:
    """The reasoning as a trace keeps it: at most MAX_REASONING_CHARS, the cut said."""
    if len(text) <= MAX_REASONING_CHARS:
        return text
    return text[:MAX_REASONING_CHARS] + f" [... {len(text) - MAX_REASONING_CHARS} more chars]"
