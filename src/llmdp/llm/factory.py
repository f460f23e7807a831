"""Build the run's chat model (client + cache) from a RunConfig, or say how to configure one."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from llmdp.errors import ConfigError
from llmdp.llm.cache import ResponseCache, with_cache
from llmdp.llm.client import ChatModel, RetryPolicy, from_env
from llmdp.llm.shaping import RequestShape

if TYPE_CHECKING:
    from llmdp.config import RunConfig

NO_ENDPOINT = (
    "--language llm / --sampler llm need an LLM endpoint: set OPENAI_API_KEY (OpenAI), or "
    "OPENAI_BASE_URL / --base-url for a local OpenAI-compatible server (e.g. "
    "http://localhost:8000/v1 for vLLM, http://localhost:11434/v1 for Ollama); "
    "or run offline (--language offline, --sampler random)"
)


def build_chat(config: RunConfig) -> ChatModel:
    """The configured chat model (model, endpoint, timeout, retries) behind the response
    cache (unless --no-cache)."""
    from llmdp.llm.probe import choose_constraint, overrides

    options: dict[str, Any] = {"timeout_s": float(config.llm_timeout),
                               "retry": RetryPolicy(max_retries=int(config.llm_retries)),
                               **overrides(config)}
    client = from_env(config.model, config.base_url, **options)
    if client is None:
        raise ConfigError(NO_ENDPOINT)
    if config.endpoint_shape is None and config.constrain != "off":
        # No endpoint check told this run which constraint the server honours: find out once.
        client.shape = choose_constraint(client, config.constrain)[0]
    if config.no_cache:
        return client
    return with_cache(client, ResponseCache(config.cache))


def check_cache(config: RunConfig) -> None:
    """Read the run's response cache once, before any episode: a damaged file is one error
    line (ConfigError) instead of an error in every episode."""
    from llmdp.needs import LLM, run_needs

    if config.no_cache or LLM not in run_needs(config):
        return
    cache = ResponseCache(config.cache)
    try:
        cache.check()
    finally:
        cache.close()


def describe(chat: ChatModel) -> str:
    """One line for the console: model, endpoint and cache (never the key)."""
    cache = getattr(chat, "cache", None)
    where = getattr(chat, "endpoint", "")
    stored = "off" if cache is None else str(cache.path)
    shape = getattr(chat, "shape", None)
    sends = f"; sends {shape.describe()}" if shape is not None and shape != RequestShape() else ""
    return f"model {chat.model} at {where}{sends}; response cache: {stored}"
