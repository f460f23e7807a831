"""The HTTP side of one LLM call, bounded: a deadline on the whole request, a cap on its size.

httpx's timeout limits each read, not the request: a server that sends its headers or body a
byte a second never trips it. `call_with_deadline` runs the call in a helper thread and gives
up at the deadline (closing the connection under the abandoned call, so its thread ends at the
next byte); `http_client` builds the openai SDK's HTTP client with a response hook that stops
reading a body past ``max_bytes`` or past the deadline.
"""

from __future__ import annotations

import contextlib
import functools
import threading
import time
from collections.abc import Callable, Iterator
from typing import Any, TypeVar

from llmdp.numbers import is_whole_number

T = TypeVar("T")

MAX_ANSWER_BYTES = 2 * 1024 * 1024  # a chat answer of a few hundred tokens is a few kB


class AnswerTooLarge(Exception):
    """The server's body is larger than the client reads."""


class DeadlineExceeded(Exception):
    """The whole request took longer than its deadline."""


class _Deadline:
    """When the current request must be over (shared by the watchdog and the body reader)."""

    def __init__(self) -> None:
        self.at = float("inf")


def call_with_deadline(call: Callable[[], T], seconds: float,
                       on_expire: Callable[[], None]) -> T:
    """``call()``, or DeadlineExceeded after ``seconds`` (then ``on_expire`` aborts the call)."""
    box: dict[str, Any] = {}
    done = threading.Event()

    def target() -> None:
        try:
            box["value"] = call()
        except BaseException as exc:  # noqa: BLE001 - handed to the caller's thread
            box["error"] = exc
        finally:
            done.set()

    threading.Thread(target=target, name="llmdp-llm-request", daemon=True).start()
    if not done.wait(seconds):
        with contextlib.suppress(Exception):  # aborting is best effort; the caller moves on
            on_expire()
        raise DeadlineExceeded(f"no complete answer within {seconds:g} s")
    if "error" in box:
        raise box["error"]
    return box["value"]


def _capped(inner: Any, max_bytes: int, deadline: _Deadline) -> Any:
    """A response body that stops at ``max_bytes`` or at the deadline, whichever comes first."""
    return _capped_stream_class()(inner, max_bytes, deadline)


@functools.cache
def _capped_stream_class() -> type:
    # httpx (the SDK's, imported only when a request is made) checks the stream's base class.
    try:
        import httpx2 as httpx
    except ImportError:  # openai releases before httpx2
        import httpx  # type: ignore[no-redef]

    class CappedStream(httpx.SyncByteStream):
        def __init__(self, inner: Any, max_bytes: int, deadline: _Deadline) -> None:
            self.inner, self.max_bytes, self.deadline = inner, max_bytes, deadline

        def __iter__(self) -> Iterator[bytes]:
            size = 0
            for chunk in self.inner:
                size += len(chunk)
                if size > self.max_bytes:
                    raise AnswerTooLarge(f"an answer over the {self.max_bytes} bytes llmdp reads")
                if time.monotonic() > self.deadline.at:
                    raise DeadlineExceeded("the answer did not arrive in time")
                yield chunk

        def close(self) -> None:
            self.inner.close()

    return CappedStream


class BoundedHTTP:
    """The openai SDK's HTTP client for one ChatClient, with its deadline and size cap."""

    def __init__(self, max_bytes: int = MAX_ANSWER_BYTES) -> None:
        self.max_bytes = max_bytes
        self.deadline = _Deadline()

    def client(self) -> Any:
        """A fresh SDK HTTP client (proxies from the environment as usual) with the hook."""
        import openai

        return openai.DefaultHttpxClient(event_hooks={"response": [self._on_response]})

    def start(self, seconds: float) -> None:
        """A request starts now and must be over in ``seconds``."""
        self.deadline.at = time.monotonic() + seconds

    def _on_response(self, response: Any) -> None:
        length = response.headers.get("content-length", "")
        if is_whole_number(length) and int(length) > self.max_bytes:
            raise AnswerTooLarge(f"an answer of {int(length)} bytes, over the {self.max_bytes} "
                                 "bytes llmdp reads")
        response.stream = _capped(response.stream, self.max_bytes, self.deadline)
