"""One cheap request before a run: is the LLM endpoint there, does it take the key, serve the model?

Without it a dead endpoint costs every episode its full retry budget (about 30 s a game) and the
reason sits only in results.jsonl. The check lists the server's models (free); only when the
list is unavailable or lacks the model does it send a 1-token chat, since some servers
(llama.cpp, Ollama's tags) answer to names their list spells otherwise. No server, a refused
key or an unknown model is an `LLMError` naming the endpoint, the status and the fix; a server
that is up but failing (5xx, 429) is only a note: the run's retries and its fail-fast handle it.
"""

from __future__ import annotations

import json
import os
import urllib.error
import urllib.request
from typing import TYPE_CHECKING, Any
from urllib.parse import urlencode, urlsplit, urlunsplit

from llmdp.errors import ConfigError, LLMError
from llmdp.llm.client import PLACEHOLDER_KEY, ChatClient, RetryPolicy, from_env, request_url

if TYPE_CHECKING:
    from llmdp.config import RunConfig

PROBE_TIMEOUT_S = 5.0
SKIP = "--no-endpoint-check skips this check"


def needs_endpoint(config: RunConfig) -> bool:
    """Whether any part of the run talks to an LLM."""
    return config.agent != "llmdp" or "llm" in (config.language, config.sampler)


def check_endpoint(config: RunConfig, timeout_s: float = PROBE_TIMEOUT_S) -> str:
    """Raise LLMError unless the configured endpoint answers with the model; else a one-line
    note of what answered (for the console)."""
    from llmdp.llm.factory import NO_ENDPOINT

    timeout = min(float(config.llm_timeout), timeout_s)
    client = from_env(config.model, config.base_url, timeout_s=timeout,
                      retry=RetryPolicy(max_retries=0))
    if client is None:
        raise ConfigError(NO_ENDPOINT)
    try:
        served, status = list_models(client, timeout)
    except LLMError as exc:
        raise LLMError(f"{exc}{offline_hint(config)}") from None
    if served is not None and client.model in served:
        return f"endpoint {client.endpoint} serves {client.model}"
    if status is not None and (status >= 500 or status == 429):  # up, but failing for now
        return (f"endpoint {client.endpoint} answered HTTP {status} to GET /models: the run "
                "retries and stops after repeated failures")
    try:
        client.complete([{"role": "user", "content": "Say OK."}], max_tokens=1)
    except LLMError as exc:
        listing = f" (it lists: {', '.join(served[:8])})" if served else ""
        raise LLMError(f"{exc}{listing}; {SKIP}") from None
    return f"endpoint {client.endpoint} answered a 1-token chat with {client.model}"


def offline_hint(config: RunConfig) -> str:
    """How to play without an LLM when none answers (a key set, no network: the language
    defaults to llm); nothing for the ReAct agent, which is an LLM."""
    if config.agent != "llmdp":
        return ""
    flags = "--language offline" + (" --sampler prior" if config.sampler == "llm" else "")
    return f"; or play without an LLM: {flags}"


def list_models(client: ChatClient, timeout: float) -> tuple[list[str] | None, int | None]:
    """The model ids the server lists, or None (and the HTTP status, if any) when it lists
    none we can read. LLMError for no server, no answer in time, or a refused key.

    Plain urllib, not the `openai` SDK: importing the SDK alone takes ~2 s, and a dead
    endpoint should be told in well under 5."""
    key = os.environ.get("OPENAI_API_KEY") or PLACEHOLDER_KEY
    request = urllib.request.Request(models_url(client.base_url),
                                     headers={"Authorization": f"Bearer {key}",
                                              "Accept": "application/json"})
    where = f"LLM endpoint {client.endpoint}"
    try:
        with urllib.request.urlopen(request, timeout=timeout) as response:  # noqa: S310
            body = json.loads(response.read(1 << 22) or b"null")
    except urllib.error.HTTPError as exc:
        if exc.code in (401, 403):
            raise LLMError(_redact(
                f"{where} refused the key: HTTP {exc.code}{_detail(exc)}. Fix: check "
                f"OPENAI_API_KEY (the server at {client.endpoint} does not accept it); {SKIP}",
                key)) from None
        return None, int(exc.code)
    except (urllib.error.URLError, OSError) as exc:  # TimeoutError is an OSError
        reason = getattr(exc, "reason", exc)
        if isinstance(reason, TimeoutError):
            raise LLMError(f"{where} did not answer within {timeout:g} s: check that the "
                           "server is up and reachable (--base-url / OPENAI_BASE_URL), or "
                           f"raise --llm-timeout; {SKIP}") from None
        why = getattr(reason, "strerror", None) or type(reason).__name__
        raise LLMError(f"{where}: no server answers ({why}): start one there, or point "
                       f"--base-url / OPENAI_BASE_URL at a running one; {SKIP}") from None
    except ValueError:  # not JSON: not an OpenAI-compatible /models; the chat will say more
        return None, None
    data = body.get("data") if isinstance(body, dict) else None
    if not isinstance(data, list):
        return None, None
    return [str(m.get("id", "")) for m in data if isinstance(m, dict)], 200


def models_url(base_url: str) -> str:
    """GET /models on the base URL: user info dropped (urllib would take it for the host name),
    query fields such as ``?api_key=`` kept, as the chat requests keep them."""
    base, query = request_url(base_url)
    parts = urlsplit(base)
    host = parts.netloc.rpartition("@")[2]
    return urlunsplit((parts.scheme, host, f"{parts.path}/models", urlencode(query), ""))


def _detail(exc: urllib.error.HTTPError) -> str:
    """The server's own error message, if its body says one."""
    try:
        body: Any = json.loads(exc.read(1 << 16) or b"null")
    except (ValueError, OSError):
        return ""
    inner = body.get("error", body) if isinstance(body, dict) else body
    message = inner.get("message") if isinstance(inner, dict) else inner
    return f" ({' '.join(str(message).split())[:200]})" if message else ""


def _redact(text: str, key: str) -> str:
    if key and key != PLACEHOLDER_KEY and len(key) >= 4:
        text = text.replace(key, "[redacted]")
    return text
