"""A scripted OpenAI-compatible HTTP server on 127.0.0.1, so tests run the real `openai` client.

Usage (or through the ``openai_server`` fixture in tests/conftest.py)::

    with ScriptedOpenAIServer() as server:
        server.push("(:goal ...)", Reply.error(429, retry_after=0), Reply.dropped())
        server.handler = lambda messages: "..."   # answers once the queue is empty
        client = ChatClient("scripted", server.url, "sk-test")
        ...
        server.chat_requests[-1].messages          # what the client sent

``server.models_reply = Reply.error(401)`` makes GET /models answer that instead of the list.
Queued replies are served first, in order; then ``handler(messages)`` (a ``str`` or a
``Reply``) if set; otherwise the server answers HTTP 400 "no scripted reply left", which the
client does not retry, so a test that under-scripts fails fast. Usage is computed by the
server itself with cl100k_base from ``bpe_openai``: prompt = tokens of all message contents,
completion = tokens of the answer.

Hostile replies, for the client's defences: ``Reply.drip(text, part)`` sends the headers or
the body one byte at a time (``drip_s`` apart); ``echo_key=True`` puts the request's bearer
token wherever the text says ``{key}``; ``usage=`` any JSON value sends that as ``usage``.

Provider modes (``provider="vllm"`` etc., `tests.support.providers`) make it answer as that
kind of endpoint does: its refusals, its constraint fields, its reasoning, Azure's URLs and
key header; answers past the request's token limit are then cut (``finish_reason: length``).
A handler with a ``constrained(messages, kind)`` method is told when the request's grammar
(``kind="grammar"``) or JSON schema (``"json"``) is honoured, to answer as constrained
decoding would; a language of one answer (``root ::= "yes"``) is answered by the server.

It is bounded: it listens on 127.0.0.1 only, makes no outgoing traffic, stops itself after
``lifetime_s`` and refuses requests beyond ``max_requests``.
"""

from __future__ import annotations

import json
import socket
import threading
import time
import warnings
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field, replace
from functools import cache
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

from tests.support.providers import (
    AZURE_DENIED,
    AZURE_NOT_FOUND,
    PROVIDERS,
    Provider,
    azure_route,
    literal_answer,
)

AZURE_API_VERSION = "2024-10-21"
DEFAULT_THOUGHT = "The task names an object and a place; the goal needs both, typed."

Handler = Callable[[list[dict[str, Any]]], "str | Reply"]


@cache
def _encoding() -> Any:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # bpe_openai's resource loading
        import bpe_openai

        return bpe_openai.get_encoding("cl100k_base")


def count_tokens(text: str) -> int:
    """cl100k_base tokens of ``text``, as the scripted server counts them."""
    return len(_encoding().encode_ordinary(text)) if text else 0


def prompt_tokens(messages: Iterable[dict[str, Any]]) -> int:
    """Tokens of all message contents (text parts of list contents included)."""
    total = 0
    for message in messages:
        content = message.get("content")
        if isinstance(content, list):
            content = "".join(p.get("text", "") for p in content if isinstance(p, dict))
        total += count_tokens(content if isinstance(content, str) else "")
    return total


@dataclass
class Reply:
    """One scripted answer: a completion, an HTTP error, a garbage body, a drop, or a slow one."""

    text: str = ""
    status: int = 200
    headers: dict[str, str] = field(default_factory=dict)
    delay_s: float = 0.0
    body: bytes | None = None  # sent as is instead of a chat completion
    content_type: str = "application/json"
    drop: bool = False  # read the request, then close the socket without answering
    usage: Any = True  # True: the server's own counts; False: none; anything else: sent as is
    drip: str = ""  # "headers" or "body": send that part one byte at a time
    drip_s: float = 0.0  # seconds between dripped bytes
    echo_key: bool = False  # replace "{key}" in the text by the request's bearer token
    reasoning: str | None = None  # a provider mode's thinking before this answer
    finish_reason: str = "stop"

    @classmethod
    def error(
        cls, status: int, message: str = "scripted error", retry_after: float | None = None
    ) -> Reply:
        """An OpenAI-style error body with ``status`` (and a Retry-After header if given)."""
        headers = {} if retry_after is None else {"Retry-After": f"{retry_after:g}"}
        body = json.dumps({"error": {"message": message, "type": "scripted", "code": None}})
        return cls(status=status, headers=headers, body=body.encode())

    @classmethod
    def garbage(
        cls, body: bytes = b"<html>502 bad gateway", content_type: str = "application/json"
    ) -> Reply:
        """A 200 whose body is not a chat completion (by default not even JSON)."""
        return cls(body=body, content_type=content_type)

    @classmethod
    def dropped(cls) -> Reply:
        """Close the connection without a response."""
        return cls(drop=True)

    @classmethod
    def dripped(cls, text: str, part: str, drip_s: float = 0.2) -> Reply:
        """A correct answer whose headers or body come one byte every ``drip_s`` seconds."""
        return cls(text=text, drip=part, drip_s=drip_s)

    @classmethod
    def slow(cls, text: str, delay_s: float) -> Reply:
        """A correct answer that only starts after ``delay_s`` seconds."""
        return cls(text=text, delay_s=delay_s)


@dataclass(frozen=True)
class Request:
    """One request as received: method, path, headers and the parsed JSON body."""

    method: str
    path: str
    headers: dict[str, str]
    body: Any
    raw: bytes

    @property
    def route(self) -> str:
        """The path without its query string or a trailing slash."""
        return self.path.partition("?")[0].rstrip("/")

    @property
    def messages(self) -> list[dict[str, Any]]:
        """The chat messages of a completion request (empty otherwise)."""
        return list(self.body.get("messages", [])) if isinstance(self.body, dict) else []

    @property
    def params(self) -> dict[str, Any]:
        """Everything in the body except model and messages (temperature, max_tokens...)."""
        if not isinstance(self.body, dict):
            return {}
        return {k: v for k, v in self.body.items() if k not in ("model", "messages")}


class ScriptedOpenAIServer:
    """Serves /v1/chat/completions and /v1/models from a queue of replies or a handler."""

    def __init__(
        self,
        replies: Iterable[str | Reply] = (),
        handler: Handler | None = None,
        *,
        models: Iterable[str] = ("scripted",),
        lifetime_s: float = 120.0,
        max_requests: int = 10_000,
        provider: Provider | str | None = None,
        api_key: str | None = None,
    ) -> None:
        self.handler = handler
        self.provider = PROVIDERS[provider] if isinstance(provider, str) else provider
        self.api_key = api_key  # Azure mode: the api-key header it takes
        self.reported_reasoning_tokens = 0
        self.usage_log: list[tuple[list[dict[str, Any]], int, int, int]] = []
        self.models = tuple(models)
        self.models_reply: Reply | None = None  # set: GET /models answers this instead
        self.lifetime_s = lifetime_s
        self.max_requests = max_requests
        self.reported_prompt_tokens = 0
        self.reported_completion_tokens = 0
        self._queue: deque[str | Reply] = deque(replies)
        self._requests: list[Request] = []
        self._lock = threading.Lock()
        self._stopping = threading.Event()
        self._httpd: ThreadingHTTPServer | None = None
        self._thread: threading.Thread | None = None
        self._timer: threading.Timer | None = None

    # -- lifecycle ---------------------------------------------------------------------------
    def start(self) -> ScriptedOpenAIServer:
        """Bind a free port on 127.0.0.1 and serve in a daemon thread."""
        _encoding()  # load the tokenizer now, not inside a request that a short timeout watches
        httpd = ThreadingHTTPServer(("127.0.0.1", 0), _make_handler(self))
        httpd.daemon_threads = True
        self._httpd = httpd
        self._thread = threading.Thread(
            target=httpd.serve_forever,
            kwargs={"poll_interval": 0.05},
            name="scripted-openai",
            daemon=True,
        )
        self._thread.start()
        self._timer = threading.Timer(self.lifetime_s, self.stop)
        self._timer.daemon = True
        self._timer.start()
        return self

    def stop(self) -> None:
        """Stop serving (idempotent); slow replies still sleeping give up at once."""
        self._stopping.set()
        httpd, self._httpd = self._httpd, None
        if httpd is not None:
            httpd.shutdown()
            httpd.server_close()
        if self._timer is not None and self._timer is not threading.current_thread():
            self._timer.cancel()

    def __enter__(self) -> ScriptedOpenAIServer:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()

    @property
    def stopped(self) -> bool:
        """Whether the server was stopped (by a test or by its own lifetime)."""
        return self._stopping.is_set()

    @property
    def host(self) -> str:
        """The bound address (always loopback)."""
        assert self._httpd is not None, "server not started"
        return str(self._httpd.server_address[0])

    @property
    def port(self) -> int:
        """The bound port."""
        assert self._httpd is not None, "server not started"
        return int(self._httpd.server_address[1])

    @property
    def url(self) -> str:
        """Base URL for the client: ``http://127.0.0.1:PORT/v1`` (Azure mode: the deployment's
        URL with its ``api-version``)."""
        if self.provider is not None and self.provider.azure:
            return (f"http://127.0.0.1:{self.port}/openai/deployments/{self.models[0]}"
                    f"?api-version={AZURE_API_VERSION}")
        return f"http://127.0.0.1:{self.port}/v1"

    def tokens_except(self, skip: Callable[[list[dict[str, Any]]], bool]) -> tuple[int, int, int]:
        """(prompt, completion, reasoning) tokens reported for the requests ``skip`` does not
        match."""
        with self._lock:
            kept = [usage for messages, *usage in self.usage_log if not skip(messages)]
        return (sum(u[0] for u in kept), sum(u[1] for u in kept), sum(u[2] for u in kept))

    # -- scripting and inspection -----------------------------------------------------------
    def push(self, *replies: str | Reply) -> None:
        """Queue replies, served in order before the handler."""
        with self._lock:
            self._queue.extend(replies)

    @property
    def pending(self) -> int:
        """Queued replies not served yet."""
        with self._lock:
            return len(self._queue)

    @property
    def requests(self) -> list[Request]:
        """Every request received so far, in order."""
        with self._lock:
            return list(self._requests)

    @property
    def chat_requests(self) -> list[Request]:
        """Only the chat completion requests."""
        return [r for r in self.requests if r.route.endswith("/chat/completions")]

    # -- serving (called from the handler thread) -------------------------------------------
    def _record(self, request: Request) -> int:
        with self._lock:
            self._requests.append(request)
            return len(self._requests)

    def _next_reply(self, messages: list[dict[str, Any]],
                    constraint: tuple[str, Any] | None = None) -> str | Reply:
        if constraint is not None:
            forced = literal_answer(*constraint)
            if forced is not None:
                return forced
        with self._lock:
            if self._queue:
                return self._queue.popleft()
        if self.handler is not None:
            constrained = getattr(self.handler, "constrained", None)
            if constrained is not None:
                return constrained(messages, constraint[0] if constraint else None)
            return self.handler(messages)
        return Reply.error(400, "scripted server: no scripted reply left")

    def _count_usage(self, prompt: int, completion: int, reasoning: int = 0,
                     messages: list[dict[str, Any]] | None = None) -> None:
        with self._lock:
            self.reported_prompt_tokens += prompt
            self.reported_completion_tokens += completion
            self.reported_reasoning_tokens += reasoning
            self.usage_log.append((list(messages or []), prompt, completion, reasoning))


def _make_handler(server: ScriptedOpenAIServer) -> type[BaseHTTPRequestHandler]:
    class _Handler(BaseHTTPRequestHandler):
        def log_message(self, format: str, *args: Any) -> None:  # noqa: A002 - stdlib name
            pass  # keep pytest output clean

        def _read(self) -> Request:
            length = int(self.headers.get("Content-Length") or 0)
            raw = self.rfile.read(length) if length else b""
            try:
                body = json.loads(raw) if raw else None
            except ValueError:
                body = None
            request = Request(self.command, self.path, dict(self.headers.items()), body, raw)
            self._n = server._record(request)
            return request

        def _send(
            self, status: int, body: bytes, content_type: str, headers: dict[str, str]
        ) -> None:
            try:
                self.send_response(status)
                self.send_header("Content-Type", content_type)
                self.send_header("Content-Length", str(len(body)))
                for name, value in headers.items():
                    self.send_header(name, value)
                self.end_headers()
                self.wfile.write(body)
            except (BrokenPipeError, ConnectionResetError):
                pass  # the client gave up (a timeout test): nothing to do

        def _drip(self, reply: Reply, body: bytes) -> None:
            """The whole response by hand, the chosen part one byte at a time."""
            head = (f"HTTP/1.1 {reply.status} OK\r\nContent-Type: application/json\r\n"
                    f"Content-Length: {len(body)}\r\nConnection: close\r\n\r\n").encode()
            fast, slow = (b"", head + body) if reply.drip == "headers" else (head, body)
            self.close_connection = True
            try:
                self.wfile.write(fast)
                self.wfile.flush()
                for i in range(len(slow)):
                    if server._stopping.wait(reply.drip_s):
                        return
                    self.wfile.write(slow[i : i + 1])
                    self.wfile.flush()
            except (BrokenPipeError, ConnectionResetError, OSError):
                pass  # the client gave up: what a deadline is for

        def _json(self, status: int, payload: Any) -> None:
            self._send(status, json.dumps(payload).encode(), "application/json", {})

        def do_GET(self) -> None:
            self._read()
            route = self.path.partition("?")[0].rstrip("/")
            provider = server.provider
            if provider is not None and provider.azure:  # a deployment lists no models
                self._json(404, AZURE_NOT_FOUND)
            elif route.endswith("/models") and provider is not None and provider.listed:
                data = [{"id": m, "object": "model", "created": 0, "owned_by": "tests"}
                        for m in provider.listed]
                self._json(200, {"object": "list", "data": data})
            elif route.endswith("/models") and server.models_reply is not None:
                reply = server.models_reply
                self._send(reply.status, reply.body or b"{}", reply.content_type, reply.headers)
            elif route.endswith("/models"):
                data = [
                    {"id": m, "object": "model", "created": 0, "owned_by": "tests"}
                    for m in server.models
                ]
                self._json(200, {"object": "list", "data": data})
            else:
                self._json(404, {"error": {"message": f"no route {self.path}", "type": "scripted"}})

        def _provider_refusal(self, request: Request) -> bool:
            """Answer as the provider refuses this request (True), or take it (False)."""
            provider = server.provider
            if provider is None:
                return False
            if provider.azure:
                headers = {k.lower(): v for k, v in request.headers.items()}
                if azure_route(request.path) is None or "api-version=" not in request.path:
                    self._json(404, AZURE_NOT_FOUND)
                    return True
                key = headers.get("api-key")
                if not key or (server.api_key is not None and key != server.api_key):
                    self._json(401, AZURE_DENIED)
                    return True
            refusal = provider.refusal(request.body if isinstance(request.body, dict) else {})
            if refusal is not None:
                self._json(400, refusal)
                return True
            return False

        def do_POST(self) -> None:
            request = self._read()
            azure = server.provider is not None and server.provider.azure
            if not request.route.endswith("/chat/completions") and not azure:
                self._json(404, {"error": {"message": f"no route {self.path}", "type": "scripted"}})
                return
            if self._n > server.max_requests or server._stopping.is_set():
                self._json(400, {"error": {"message": "scripted server: request budget spent"}})
                return
            if self._provider_refusal(request):
                return
            body = request.body if isinstance(request.body, dict) else {}
            constraint = server.provider.constraint(body) if server.provider else None
            reply = server._next_reply(request.messages, constraint)
            if isinstance(reply, str):
                reply = Reply(text=reply)
            if reply.delay_s and server._stopping.wait(reply.delay_s):
                return
            if reply.drop:
                self.close_connection = True
                try:
                    self.connection.shutdown(socket.SHUT_RDWR)
                except OSError:
                    pass
                return
            if reply.echo_key:
                auth = {k.lower(): v for k, v in request.headers.items()}.get("authorization", "")
                token = auth.partition(" ")[2]
                reply = replace(reply, text=reply.text.replace("{key}", token))
            if reply.drip:
                self._drip(reply, reply.body or self._completion(request, reply))
                return
            if reply.body is not None:
                self._send(reply.status, reply.body, reply.content_type, reply.headers)
                return
            self._send(
                reply.status, self._completion(request, reply), "application/json", reply.headers
            )

        def _completion(self, request: Request, reply: Reply) -> bytes:
            message: dict[str, Any] = {"role": "assistant", "content": reply.text}
            finish, hidden = reply.finish_reason, 0
            completion = count_tokens(reply.text) if reply.usage is True else 0
            if server.provider is not None:
                message, finish, completion, hidden = _as_provider(
                    server.provider, request.body or {}, reply)
            payload: dict[str, Any] = {
                "id": f"chatcmpl-scripted-{self._n}",
                "object": "chat.completion",
                "created": int(time.time()),
                "model": (request.body or {}).get("model", "scripted"),
                "choices": [{"index": 0, "message": message, "finish_reason": finish}],
            }
            if reply.usage is not True and reply.usage is not False:
                payload["usage"] = reply.usage
            elif reply.usage:
                prompt = prompt_tokens(request.messages)
                server._count_usage(prompt, completion, hidden, request.messages)
                payload["usage"] = {
                    "prompt_tokens": prompt,
                    "completion_tokens": completion,
                    "total_tokens": prompt + completion,
                }
                if server.provider is not None and server.provider.reasoning == "hidden":
                    payload["usage"]["completion_tokens_details"] = {"reasoning_tokens": hidden}
            return json.dumps(payload).encode()

    return _Handler


def _cut(text: str, tokens: int) -> str:
    """The first ``tokens`` cl100k_base tokens of ``text``."""
    if tokens <= 0:
        return ""
    encoding = _encoding()
    return str(encoding.decode(encoding.encode_ordinary(text)[:tokens]))


def _as_provider(provider: Provider, body: dict[str, Any],
                 reply: Reply) -> tuple[dict[str, Any], str, int, int]:
    """(message, finish_reason, completion tokens, reasoning tokens) as ``provider`` answers:
    its thinking where it puts it, and cut at the request's token limit."""
    limit = provider.limit(body)
    thought = reply.reasoning if reply.reasoning is not None else DEFAULT_THOUGHT
    finish = reply.finish_reason
    message: dict[str, Any] = {"role": "assistant"}
    if provider.reasoning == "hidden":  # OpenAI: thinking only billed, never shown
        hidden = provider.reasoning_tokens
        answer_budget = None if limit is None else limit - hidden
        text = reply.text
        if answer_budget is not None and count_tokens(text) > answer_budget:
            text, finish = _cut(text, answer_budget), "length"
        message["content"] = text
        return message, finish, hidden + count_tokens(text), hidden
    if provider.reasoning == "think":
        text = f"<think>\n{thought}\n</think>\n\n{reply.text}"
        if limit is not None and count_tokens(text) > limit:
            text, finish = _cut(text, limit), "length"
        message["content"] = text
        return message, finish, count_tokens(text), 0
    if provider.reasoning == "reasoning_content":
        spent = count_tokens(thought)
        text = reply.text
        if limit is not None and spent >= limit:
            thought, text, finish = _cut(thought, limit), "", "length"
        elif limit is not None and spent + count_tokens(text) > limit:
            text, finish = _cut(text, limit - spent), "length"
        message["content"], message["reasoning_content"] = text, thought
        return message, finish, count_tokens(thought) + count_tokens(text), 0
    text = reply.text
    if limit is not None and count_tokens(text) > limit:
        text, finish = _cut(text, limit), "length"
    message["content"] = text
    return message, finish, count_tokens(text), 0


def is_probe(messages: list[dict[str, Any]]) -> bool:
    """Whether a request is the endpoint check's short chat (its tokens are the run's, not an
    episode's)."""
    from llmdp.llm.probe import PROBE

    return [m.get("content") for m in messages] == [m["content"] for m in PROBE]
