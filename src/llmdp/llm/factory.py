"""Build the run's chat model (client + cache) from a RunConfig, or say how to configure one."""

from __future__ import annotations

from typing import Any

from llmdp.errors import ConfigError
from llmdp.llm.cache import ResponseCache, with_cache
from llmdp.llm.client import ChatModel, RetryPolicy, from_env

NO_ENDPOINT = (
    "--language llm / --sampler llm need an LLM endpoint: set OPENAI_API_KEY (OpenAI), or "
    "OPENAI_BASE_URL / --base-url for a local OpenAI-compatible server (e.g. "
    "http://localhost:8000/v1 for vLLM, http://localhost:11434/v1 for Ollama); "
    "or run offline (--language offline, --sampler random)"
)


def build_chat(config: Any) -> ChatModel:
    """The configured chat model behind the response cache (unless --no-cache).

    Reads ``model`` and ``base_url`` from the config, and, where the config has them,
    ``cache`` (a path), ``no_cache``, ``llm_timeout`` and ``llm_retries``.
    """
    options: dict[str, Any] = {}
    timeout = getattr(config, "llm_timeout", None)
    if timeout is not None:
        options["timeout_s"] = float(timeout)
    retries = getattr(config, "llm_retries", None)
    if retries is not None:
        options["retry"] = RetryPolicy(max_retries=int(retries))
    client = from_env(getattr(config, "model", None), getattr(config, "base_url", None), **options)
    if client is None:
        raise ConfigError(NO_ENDPOINT)
    if getattr(config, "no_cache", False):
        return client
    return with_cache(client, ResponseCache(getattr(config, "cache", None)))


def describe(chat: ChatModel) -> str:
    """One line for the console: model, endpoint and cache (never the key)."""
    cache = getattr(chat, "cache", None)
    where = getattr(chat, "endpoint", "")
    stored = "off" if cache is None else str(cache.path)
    return f"model {chat.model} at {where}; response cache: {stored}"
