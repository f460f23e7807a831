"""A chat client for any OpenAI-compatible endpoint, with our own counted retries and clear errors.

The official ``openai`` package does the HTTP; its own retries are off (``max_retries=0``) so
that every attempt is counted here and the final error names the endpoint, the status and the
fix. Each attempt has a deadline on the whole request and a cap on the answer's size
(`transport`). The API key is held in memory only: it is never part of a message, a repr or a
pickle, and every text that leaves the client (answers, errors) is cleaned (`redact`).
"""

from __future__ import annotations

import email.utils
import json
import os
import random
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol
from urllib.parse import parse_qsl, urlsplit, urlunsplit

from llmdp.errors import LLMError
from llmdp.llm.transport import (
    MAX_ANSWER_BYTES,
    AnswerTooLarge,
    BoundedHTTP,
    DeadlineExceeded,
    call_with_deadline,
)
from llmdp.llm.usage import checked_usage, count_message_tokens, count_tokens
from llmdp.redact import add_secret, clean_text, public_url, url_credentials

DEFAULT_MODEL = "gpt-4o-mini"
DEFAULT_TIMEOUT_S = 60.0  # seconds for one whole request (`--llm-timeout`)
MAX_TIMEOUT_S = 3600.0
OPENAI_BASE_URL = "https://api.openai.com/v1"
# Local servers (vLLM, Ollama, llama.cpp) accept any bearer token; the SDK insists on one.
PLACEHOLDER_KEY = "no-key"
RETRYABLE_STATUS = frozenset({408, 409, 429})

Message = Mapping[str, Any]


@dataclass(frozen=True)
class Completion:
    """One answer: its text and token usage (0 tokens when it came from the cache)."""

    text: str
    prompt_tokens: int
    completion_tokens: int
    cached: bool = False
    estimated: bool = False  # usage counted offline because the server reported none
    attempts: int = 1

    @property
    def tokens(self) -> int:
        """Prompt plus completion tokens."""
        return self.prompt_tokens + self.completion_tokens


class ChatModel(Protocol):
    """What the language module and the LLM sampler need: a model name and `complete`."""

    model: str

    def complete(self, messages: Sequence[Message], **params: Any) -> Completion: ...


@dataclass(frozen=True)
class RetryPolicy:
    """How often and how patiently to retry: exponential backoff with jitter, or Retry-After."""

    max_retries: int = 4
    backoff_base_s: float = 1.0
    backoff_max_s: float = 30.0
    retry_after_max_s: float = 120.0
    jitter: float = 0.25  # each backoff is shortened by up to this fraction, to spread workers

    def backoff(self, retry: int, rng: random.Random) -> float:
        """Seconds to wait before retry number ``retry`` (0-based) when the server gave no hint."""
        delay = min(self.backoff_max_s, self.backoff_base_s * 2.0**retry)
        return delay * (1.0 - self.jitter * rng.random())


@dataclass
class ClientStats:
    """Counters for the run's report: requests sent, retries made, calls that failed."""

    calls: int = 0
    attempts: int = 0
    retries: int = 0
    failures: int = 0


class _Retryable(Exception):
    """One failed attempt worth retrying; carries the reason, the fix and any Retry-After."""

    def __init__(self, reason: str, fix: str, retry_after: float | None = None) -> None:
        super().__init__(reason)
        self.reason = reason
        self.fix = fix
        self.retry_after = retry_after


def redact_url(url: str) -> str:
    """The URL without user info, query or fragment, so that errors never leak credentials."""
    return public_url(url) or ""


def request_url(url: str) -> tuple[str, dict[str, str]]:
    """The base URL requests are built on (no query: the SDK appends paths to it) and the
    query fields to send with every request (``?api_key=...`` stays a query field)."""
    parts = urlsplit(url)
    base = urlunsplit((parts.scheme, parts.netloc, parts.path.rstrip("/"), "", ""))
    return base, dict(parse_qsl(parts.query, keep_blank_values=True))


def parse_retry_after(headers: Mapping[str, str] | None) -> float | None:
    """Seconds a server asks us to wait (``retry-after-ms``, ``Retry-After`` seconds or date)."""
    if not headers:
        return None
    for name, divisor in (("retry-after-ms", 1000.0), ("retry-after", 1.0)):
        value = headers.get(name)
        if value is None:
            continue
        try:
            seconds = float(value) / divisor
        except ValueError:
            parsed = email.utils.parsedate_tz(value) if divisor == 1.0 else None
            if parsed is None:
                continue
            seconds = email.utils.mktime_tz(parsed) - time.time()
        if seconds == seconds:  # not NaN
            return max(0.0, seconds)
    return None


class ChatClient:
    """Sends chat completions to one endpoint and model; temperature 0 unless told otherwise."""

    def __init__(
        self,
        model: str,
        base_url: str | None = None,
        api_key: str | None = None,
        *,
        timeout_s: float = DEFAULT_TIMEOUT_S,
        temperature: float = 0.0,
        retry: RetryPolicy | None = None,
        sleep: Callable[[float], None] = time.sleep,
        seed: int | None = None,
        max_answer_bytes: int = MAX_ANSWER_BYTES,
    ) -> None:
        if not model:
            raise LLMError("no model name given: pass --model (e.g. --model gpt-4o-mini)")
        if not 0 < timeout_s <= MAX_TIMEOUT_S:
            raise LLMError(f"the LLM timeout must be above 0 and at most {MAX_TIMEOUT_S:g} s "
                           f"(got {timeout_s:g}): pass --llm-timeout S within that range")
        self.model = model
        self.base_url = (base_url or OPENAI_BASE_URL).rstrip("/")
        self.endpoint = redact_url(self.base_url)
        for secret in (api_key, *url_credentials(self.base_url)):
            add_secret(secret)
        self.timeout_s = timeout_s
        self.temperature = temperature
        self.retry = retry or RetryPolicy()
        self.stats = ClientStats()
        self._api_key = api_key or PLACEHOLDER_KEY
        self._sleep = sleep
        self._rng = random.Random(seed)
        self._http = BoundedHTTP(max_answer_bytes)
        self._openai: Any = None

    def __repr__(self) -> str:
        return f"ChatClient(model={self.model!r}, endpoint={self.endpoint!r})"

    def __getstate__(self) -> dict[str, Any]:
        # Worker processes get everything but the key and the live HTTP client; they read
        # OPENAI_API_KEY from their own environment, so the key never goes through a pickle.
        state = self.__dict__.copy()
        state["_api_key"] = None
        state["_openai"] = None
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)
        self._api_key = os.environ.get("OPENAI_API_KEY") or PLACEHOLDER_KEY
        add_secret(self._api_key)

    def request_params(self, params: Mapping[str, Any]) -> dict[str, Any]:
        """The parameters actually sent (defaults filled in); the cache keys on these."""
        full = {"temperature": self.temperature}
        full.update(params)
        return full

    def complete(self, messages: Sequence[Message], **params: Any) -> Completion:
        """Ask the model once, retrying transient failures; raise LLMError after the last one."""
        sent = [dict(m) for m in messages]
        full = self.request_params(params)
        self.stats.calls += 1
        last: _Retryable | None = None
        attempts = self.retry.max_retries + 1
        for attempt in range(attempts):
            if attempt:
                assert last is not None
                self.stats.retries += 1
                self._sleep(self._retry_delay(last, attempt))
            self.stats.attempts += 1
            try:
                return self._attempt(sent, full, attempt + 1)
            except _Retryable as failure:
                last = failure
        self.stats.failures += 1
        assert last is not None
        raise LLMError(
            self._redact(
                f"LLM endpoint {self.endpoint} (model {self.model}) failed after {attempts} "
                f"attempt{'s' if attempts != 1 else ''}: {last.reason}. Fix: {last.fix}"
            )
        )

    def _retry_delay(self, last: _Retryable, retry: int) -> float:
        from llmdp.llm.waiting import retry_delay

        try:
            return retry_delay(last.retry_after, self.retry.backoff(retry - 1, self._rng),
                               self.retry.retry_after_max_s, endpoint=self.endpoint,
                               reason=last.reason, retry=retry, retries=self.retry.max_retries)
        except LLMError:
            self.stats.failures += 1
            raise

    def _client(self) -> Any:
        if self._openai is None:
            import openai

            base, query = request_url(self.base_url)
            self._openai = openai.OpenAI(
                base_url=base,
                api_key=self._api_key,
                timeout=self.timeout_s,
                max_retries=0,
                default_query=query or None,
                http_client=self._http.client(),
            )
        return self._openai

    def _abandon(self) -> None:
        """Close the HTTP client under a request past its deadline; the next one opens anew."""
        stale, self._openai = self._openai, None
        if stale is not None:  # closing waits for the stuck read's lock: not on this thread
            threading.Thread(target=stale.close, name="llmdp-llm-close", daemon=True).start()

    def _send(self, messages: list[dict[str, Any]], params: dict[str, Any]) -> Any:
        """One request, whole or DeadlineExceeded: connect, headers and body within the timeout."""
        client = self._client()
        self._http.start(self.timeout_s)
        return call_with_deadline(
            lambda: client.chat.completions.create(model=self.model, messages=messages, **params),
            self.timeout_s, self._abandon)

    def _attempt(
        self, messages: list[dict[str, Any]], params: dict[str, Any], n: int
    ) -> Completion:
        import openai

        try:
            response = self._send(messages, params)
        except (openai.APITimeoutError, DeadlineExceeded) as exc:
            raise _Retryable(
                f"no answer within {self.timeout_s:g} s",
                "raise the timeout (--llm-timeout), use a faster model, or check the server load",
            ) from exc
        except AnswerTooLarge as exc:
            self.stats.failures += 1
            raise LLMError(
                f"LLM endpoint {self.endpoint} (model {self.model}) sent {exc}: not a chat "
                "answer. Fix: check --base-url; the server must answer with one chat completion"
            ) from None
        except openai.APIConnectionError as exc:
            cause = exc.__cause__ or exc
            raise _Retryable(
                f"connection failed ({type(cause).__name__})",
                f"check that a server is running at {self.endpoint} "
                "(--base-url / OPENAI_BASE_URL) and reachable",
            ) from exc
        except openai.APIStatusError as exc:
            # from None: the SDK's exception chain holds request objects we never want printed.
            raise self._status_failure(exc) from None
        except (ValueError, openai.APIResponseValidationError) as exc:
            # json.JSONDecodeError is a ValueError: the body was not JSON at all.
            raise self._malformed(f"unreadable body ({type(exc).__name__})") from exc
        return self._completion(response, messages, n)

    def _status_failure(self, exc: Any) -> Exception:
        status = int(exc.status_code)
        detail = self._server_message(exc)
        if status == 429:
            return _Retryable(
                f"HTTP 429 rate limited{detail}",
                "wait and rerun (finished episodes are kept), use fewer parallel workers, "
                "or raise the retry count (--llm-retries)",
                parse_retry_after(exc.response.headers),
            )
        if status >= 500 or status in RETRYABLE_STATUS:
            return _Retryable(
                f"HTTP {status}{detail}",
                f"the server at {self.endpoint} is failing; check its logs or try again later",
                parse_retry_after(exc.response.headers),
            )
        if status in (401, 403):
            fix = f"check OPENAI_API_KEY: the server at {self.endpoint} refused it"
        elif status == 404:
            fix = (
                f"check that --model {self.model} is served there and that --base-url "
                "ends in /v1 (e.g. http://localhost:11434/v1 for Ollama)"
            )
        else:
            fix = "the server rejected the request; check --model and the server's limits"
        self.stats.failures += 1
        return LLMError(
            self._redact(
                f"LLM endpoint {self.endpoint} (model {self.model}) refused the request: "
                f"HTTP {status}{detail}. Fix: {fix}"
            )
        )

    def _malformed(self, why: str) -> _Retryable:
        return _Retryable(
            f"not an OpenAI chat completion: {why}",
            f"check that --base-url {self.endpoint} is an OpenAI-compatible /v1 endpoint",
        )

    def _completion(self, response: Any, messages: list[dict[str, Any]], n: int) -> Completion:
        if isinstance(response, str):
            raise self._malformed(f"plain text body {response[:60]!r}")
        try:
            text = response.choices[0].message.content
        except (AttributeError, IndexError, KeyError, TypeError) as exc:
            raise self._malformed("no choices[0].message") from exc
        if text is None:
            text = ""
        if not isinstance(text, str):
            raise self._malformed("message content is not text")
        text = clean_text(text)
        usage = checked_usage(getattr(response, "usage", None))
        if usage is not None:
            return Completion(text, *usage, attempts=n)
        return Completion(
            text,
            count_message_tokens(messages),
            count_tokens(text),
            estimated=True,
            attempts=n,
        )

    def _server_message(self, exc: Any) -> str:
        body = getattr(exc, "body", None)
        message = None
        if isinstance(body, Mapping):
            inner = body.get("error", body)
            message = inner.get("message") if isinstance(inner, Mapping) else inner
        elif isinstance(body, str):
            message = body
        if not message:
            return ""
        text = message if isinstance(message, str) else json.dumps(message)
        text = self._redact(" ".join(text.split()))  # before cutting: half a key is a key too
        return f" ({text[:200]})"

    def _redact(self, text: str) -> str:
        key = self._api_key
        if key and key != PLACEHOLDER_KEY and len(key) >= 4:
            text = text.replace(key, "[redacted]")
        return clean_text(text)


def from_env(
    model: str | None = None,
    base_url: str | None = None,
    **options: Any,
) -> ChatClient | None:
    """A client from --model/--base-url and OPENAI_API_KEY/OPENAI_BASE_URL, or None if none is set.

    None means no endpoint is configured at all, so the caller can fall back to the offline
    language module and say so. A base URL without a key is a local server (vLLM, Ollama).
    """
    from llmdp.llm.endpoint import checked_api_key, checked_base_url

    url = base_url or os.environ.get("OPENAI_BASE_URL") or None
    key = os.environ.get("OPENAI_API_KEY") or None
    if url is None and key is None:
        return None
    if url is not None:
        checked_base_url(url, "--base-url" if base_url else "OPENAI_BASE_URL")
    if key is not None:
        checked_api_key(key)
    return ChatClient(model or DEFAULT_MODEL, url, key, **options)
