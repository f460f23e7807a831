"""A chat client for any OpenAI-compatible endpoint, with our own counted retries and clear errors.

The official ``openai`` package does the HTTP; its own retries are off (``max_retries=0``) so
that every attempt is counted here and the final error names the endpoint, the status and the
fix. Each attempt has a deadline on the whole request and a cap on the answer's size
(`transport`). The API key is held in memory only: it is never part of a message, a repr or a
pickle, and every text that leaves the client (answers, errors) is cleaned (`redact`).
"""

from __future__ import annotations

import json
import os
import random
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Protocol

from llmdp.errors import LLMError
from llmdp.llm.completion import Completion, MalformedAnswer, read_completion
from llmdp.llm.shaping import EXTRA_BODY, RequestShape
from llmdp.llm.transport import (
    MAX_ANSWER_BYTES,
    AnswerTooLarge,
    BoundedHTTP,
    DeadlineExceeded,
    call_with_deadline,
)
from llmdp.llm.urls import auth_headers, is_azure, redact_url, request_url
from llmdp.llm.waiting import parse_retry_after, retry_delay
from llmdp.redact import add_secret, clean_text, url_credentials

__all__ = ["ChatClient", "ChatModel", "Completion", "RetryPolicy", "auth_headers", "from_env",
           "is_azure", "redact_url", "request_url"]

DEFAULT_MODEL = "gpt-4o-mini"
DEFAULT_TIMEOUT_S = 60.0  # seconds for one whole request (`--llm-timeout`)
MAX_TIMEOUT_S = 3600.0
OPENAI_BASE_URL = "https://api.openai.com/v1"
# Local servers (vLLM, Ollama, llama.cpp) accept any bearer token; the SDK insists on one.
PLACEHOLDER_KEY = "no-key"
RETRYABLE_STATUS = frozenset({408, 409, 429})
MAX_RESHAPES = 6  # refused parameters one call may learn about before its 400 is final

Message = Mapping[str, Any]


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
    reshaped: int = 0  # requests refused for a parameter, then sent again without it


class _Refused(Exception):
    """A 400 naming a parameter the request can do without; carries the better shape."""

    def __init__(self, shape: RequestShape, refused: str) -> None:
        super().__init__(refused)
        self.shape = shape
        self.refused = refused


class _Retryable(Exception):
    """One failed attempt worth retrying; carries the reason, the fix and any Retry-After."""

    def __init__(self, reason: str, fix: str, retry_after: float | None = None) -> None:
        super().__init__(reason)
        self.reason = reason
        self.fix = fix
        self.retry_after = retry_after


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
        shape: RequestShape | None = None,
        max_tokens: int | None = None,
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
        self.shape = shape or RequestShape()
        self.max_tokens = max_tokens  # --max-tokens: every call's limit, whatever it asks
        self.learned: list[str] = []  # one line per refused parameter, for the console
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
        """The parameters actually sent (defaults filled in, shaped for the model); the cache
        keys on these."""
        full: dict[str, Any] = {"temperature": self.temperature}
        full.update(params)
        if "max_tokens" in full or self.max_tokens is not None:
            full["max_tokens"] = self.shape.budget(full.get("max_tokens"), self.max_tokens)
        return self.shape.wire(full)

    def deterministic(self, params: Mapping[str, Any]) -> bool:
        """Whether the call asks for temperature 0 (its answer may be replayed), whether or not
        the model takes a temperature at all."""
        return params.get("temperature", self.temperature) == 0

    def complete(self, messages: Sequence[Message], **params: Any) -> Completion:
        """Ask the model once, retrying transient failures; raise LLMError after the last one."""
        sent = [dict(m) for m in messages]
        self.stats.calls += 1
        last: _Retryable | None = None
        attempts = self.retry.max_retries + 1
        attempt = reshapes = 0
        while attempt < attempts:
            if attempt and last is not None:
                self.stats.retries += 1
                self._sleep(self._retry_delay(last, attempt))
            self.stats.attempts += 1
            full = self.request_params(params)
            try:
                return self._attempt(sent, full, attempt + 1)
            except _Retryable as failure:
                last = failure
                attempt += 1
            except _Refused as refusal:  # sent again at once, shaped; not a retry
                reshapes += 1
                self.stats.reshaped += 1
                self.learn(refusal.shape, refusal.refused)
                last = None
                if reshapes > MAX_RESHAPES:
                    raise LLMError(f"LLM endpoint {self.endpoint} (model {self.model}) refused "
                                   f"{reshapes} parameters in a row; last: {refusal.refused}. "
                                   "Fix: check --model and --base-url") from None
        self.stats.failures += 1
        assert last is not None
        raise LLMError(
            self._redact(
                f"LLM endpoint {self.endpoint} (model {self.model}) failed after {attempts} "
                f"attempt{'s' if attempts != 1 else ''}: {last.reason}. Fix: {last.fix}"
            )
        )

    def _retry_delay(self, last: _Retryable, retry: int) -> float:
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
        typed = {k: v for k, v in params.items() if k not in EXTRA_BODY}
        extra = {k: v for k, v in params.items() if k in EXTRA_BODY}
        if extra:
            typed["extra_body"] = extra
        if is_azure(self.base_url):  # the key goes in api-key, with no bearer token beside it
            import openai

            typed["extra_headers"] = {"api-key": self._api_key, "Authorization": openai.Omit()}
        return call_with_deadline(
            lambda: client.chat.completions.create(model=self.model, messages=messages, **typed),
            self.timeout_s, self._abandon)

    def learn(self, shape: RequestShape, refused: str) -> None:
        """Shape every later request so: the model refused ``refused``."""
        if shape == self.shape:
            return
        self.shape = shape
        self.learned.append(f"the model refused {refused!r}: now sending {shape.describe()}")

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
            refusal = self._refusal(exc, params)
            if refusal is not None:
                raise refusal from None
            # from None: the SDK's exception chain holds request objects we never want printed.
            raise self._status_failure(exc) from None
        except (ValueError, openai.APIResponseValidationError) as exc:
            # json.JSONDecodeError is a ValueError: the body was not JSON at all.
            raise self._malformed(f"unreadable body ({type(exc).__name__})") from exc
        return self._completion(response, messages, n, params)

    def _refusal(self, exc: Any, params: dict[str, Any]) -> _Refused | None:
        """A 400/422 naming a sent parameter the shape can do without, or None."""
        found = self.shape.reshaped(int(exc.status_code), getattr(exc, "body", None), params)
        return None if found is None else _Refused(*found)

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

    def _completion(self, response: Any, messages: list[dict[str, Any]], n: int,
                    params: Mapping[str, Any]) -> Completion:
        try:
            return read_completion(response, messages, n, params)
        except MalformedAnswer as exc:
            raise self._malformed(str(exc)) from exc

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
