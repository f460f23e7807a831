"""One cheap request before a run: is the LLM endpoint there, does it take the key, serve the model?

Without it a dead endpoint costs every episode its full retry budget (about 30 s a game) and the
reason sits only in results.jsonl. The check lists the server's models (free), then sends one
short chat shaped as the run's calls are (temperature, token limit, reasoning effort): a
parameter the model refuses is refused here, once, and the shape that avoids it goes into the
run's configuration, so no worker process sends it again. With ``--constrain`` it also tries
the ways servers constrain decoding (`shaping.GRAMMAR_STYLES`, `shaping.JSON_STYLES`) on a
one-word grammar, keeping the first the answer obeys. No server, a refused key or an unknown
model is an `LLMError` naming the endpoint, the status and the fix; a server that is up but
failing (5xx, 429) is only a note: the run's retries and its fail-fast handle it.
"""

from __future__ import annotations

import json
import os
import urllib.error
import urllib.request
from dataclasses import replace
from typing import TYPE_CHECKING, Any
from urllib.parse import urlencode, urlsplit, urlunsplit

from llmdp.errors import ConfigError, LLMError
from llmdp.llm.client import (
    PLACEHOLDER_KEY,
    ChatClient,
    RetryPolicy,
    auth_headers,
    from_env,
    request_url,
)
from llmdp.llm.shaping import GRAMMAR_STYLES, JSON_STYLES, Constraint, RequestShape

if TYPE_CHECKING:
    from llmdp.config import RunConfig

PROBE_TIMEOUT_S = 5.0
PROBE_TOKENS = 16  # enough for a thinking model to show that it thinks
SKIP = "--no-endpoint-check skips this check"
PROBE = [{"role": "user", "content": "Say OK."}]
#: The probe's constraint: a one-word language no unconstrained model answers "Say OK." with.
YES = Constraint('root ::= "yes"', {"type": "object", "properties": {
    "answer": {"type": "string", "enum": ["yes"]}}, "required": ["answer"],
    "additionalProperties": False}, name="probe")


def check_endpoint(config: RunConfig, timeout_s: float = PROBE_TIMEOUT_S) -> str:
    """Raise LLMError unless the configured endpoint answers with the model; else a one-line
    note of what answered (for the console)."""
    return learn_endpoint(config, timeout_s)[0]


def learn_endpoint(config: RunConfig,
                   timeout_s: float = PROBE_TIMEOUT_S) -> tuple[str, RequestShape | None]:
    """`check_endpoint`'s note (more lines when it learned something) and the request shape
    the model takes (None when the endpoint was failing: each process learns it then)."""
    from llmdp.llm.factory import NO_ENDPOINT

    timeout = min(float(config.llm_timeout), timeout_s)
    client = from_env(config.model, config.base_url, timeout_s=float(config.llm_timeout),
                      retry=RetryPolicy(max_retries=0), **overrides(config))
    if client is None:
        raise ConfigError(NO_ENDPOINT)
    try:
        served, status = list_models(client, timeout)
    except LLMError as exc:
        raise LLMError(f"{exc}{offline_hint(config)}") from None
    listed = served is not None and client.model in served
    if not listed and status is not None and (status >= 500 or status == 429):
        return (f"endpoint {client.endpoint} answered HTTP {status} to GET /models: the run "
                "retries and stops after repeated failures"), None
    try:
        answer = client.complete(PROBE, max_tokens=PROBE_TOKENS)
    except LLMError as exc:
        if listed:  # served, but failing now: the run's own retries deal with it
            return (f"endpoint {client.endpoint} serves {client.model}; its test chat failed "
                    f"({' '.join(str(exc).split())[:160]}): the run learns the model's "
                    "request shape as it goes"), None
        listing = f" (it lists: {', '.join(served[:8])})" if served else ""
        raise LLMError(f"{exc}{listing}; {SKIP}") from None
    if answer.reasoning or answer.reasoning_tokens:
        client.shape = replace(client.shape, reasoning=True)
    lines = [f"endpoint {client.endpoint} serves {client.model}" if listed else
             f"endpoint {client.endpoint} answered a short chat with {client.model}",
             *client.learned]
    shape, note = choose_constraint(client, config.constrain)
    if note:
        lines.append(note)
    if shape.reasoning and config.max_tokens is None:
        lines.append(f"{client.model} reasons before it answers: answers may take up to "
                     f"{shape.budget(1, None)} tokens (--max-tokens sets the limit)")
    return "\n".join(lines), shape


def overrides(config: RunConfig) -> dict[str, object]:
    """The client options the command line sets: temperature, token limit, effort, shape."""
    shape = RequestShape.from_json(config.endpoint_shape)
    if config.reasoning_effort is not None:
        shape = replace(shape, reasoning_effort=config.reasoning_effort)
    options: dict[str, object] = {"shape": shape, "max_tokens": config.max_tokens}
    if config.temperature is not None:
        options["temperature"] = float(config.temperature)
    return options


def choose_constraint(client: ChatClient, mode: str) -> tuple[RequestShape, str]:
    """The client's shape with the constraint style the endpoint honours for ``mode`` (auto,
    grammar, json, off), and a line saying which; LLMError when a style asked for by name is
    not honoured. Each style is tried on the one-word grammar `YES`, once."""
    base = replace(client.shape, constrain="off")
    if mode == "off":
        return base, ""
    known = len(client.learned)  # a style refused here is no news for the console
    styles = {"grammar": GRAMMAR_STYLES, "json": JSON_STYLES,
              "auto": (*GRAMMAR_STYLES, *JSON_STYLES)}[mode]
    for style in styles:
        client.shape = replace(base, constrain=style)
        try:
            answer = client.complete(PROBE, max_tokens=PROBE_TOKENS, constraint=YES)
        except LLMError:
            answer = None
        if client.shape.constrain == style and answer is not None and _obeys(answer.text):
            del client.learned[known:]
            return client.shape, f"--constrain {mode}: answers decoded under {_NAMES[style]}"
        base = replace(client.shape, constrain="off")
    client.shape = base
    del client.learned[known:]
    tried = ", ".join(_NAMES[s] for s in styles)
    if mode != "auto":
        raise LLMError(f"LLM endpoint {client.endpoint} (model {client.model}) does not "
                       f"constrain its answers to a {mode} (tried {tried}). Fix: pass "
                       "--constrain auto or off (goals are validated and repaired either way)")
    return base, (f"--constrain auto: the endpoint honours none of {tried}; answers are "
                  "unconstrained (validated and repaired)")


_NAMES = {"llama.cpp": "a GBNF grammar (llama.cpp's `grammar`)",
          "vllm": "a grammar (vLLM's `structured_outputs`)",
          "vllm-guided": "a grammar (vLLM's `guided_grammar`)",
          "json_schema": "a JSON schema (`response_format`)"}


def _obeys(text: str) -> bool:
    text = text.strip()
    if text == "yes":
        return True
    try:
        return json.loads(text) == {"answer": "yes"}
    except ValueError:
        return False


def offline_hint(config: RunConfig) -> str:
    """How to play without an LLM when none answers (a key set, no network: the language
    defaults to llm); nothing for an agent that is an LLM (ReAct)."""
    from llmdp.needs import LLM, part_needs

    if LLM in part_needs(config)["agent"]:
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
                                     headers={**auth_headers(client.base_url, key),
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
