"""The LLM side: an OpenAI-compatible chat client, a SQLite response cache, token counting."""

from __future__ import annotations

from llmdp.llm.cache import CachedChatClient, ResponseCache, default_cache_path, with_cache
from llmdp.llm.client import (
    DEFAULT_MODEL,
    ChatClient,
    ChatModel,
    Completion,
    RetryPolicy,
    from_env,
)
from llmdp.llm.usage import count_message_tokens, count_tokens

__all__ = [
    "DEFAULT_MODEL",
    "CachedChatClient",
    "ChatClient",
    "ChatModel",
    "Completion",
    "ResponseCache",
    "RetryPolicy",
    "count_message_tokens",
    "count_tokens",
    "default_cache_path",
    "from_env",
    "with_cache",
]
