"""The client against a hostile server on 127.0.0.1: slow drips, huge bodies, echoed keys,
garbage usage, credentials in the base URL, lone surrogates. Each ends in one clear outcome."""

from __future__ import annotations

import threading
import time

import pytest

from llmdp.errors import LLMError
from llmdp.llm.client import ChatClient, RetryPolicy
from llmdp.llm.transport import AnswerTooLarge, DeadlineExceeded, _capped, _Deadline
from llmdp.llm.usage import count_message_tokens, count_tokens
from tests.support.openai_server import Reply

KEY = "sk-redteam-SECRET-0123456789abcdef"
HI = [{"role": "user", "content": "Say hello."}]


def client(server, *, timeout_s: float = 5.0, retries: int = 0, url: str | None = None,
           **options) -> ChatClient:
    return ChatClient("scripted", url or server.url, KEY, timeout_s=timeout_s,
                      retry=RetryPolicy(max_retries=retries, backoff_base_s=0.01),
                      sleep=lambda _: None, **options)


@pytest.mark.parametrize("part", ["headers", "body"])
def test_a_dripping_server_hits_the_whole_request_deadline(openai_server, part):
    # One byte every 0.2 s never trips a per-read timeout; the whole-request deadline does.
    openai_server.handler = lambda messages: Reply.dripped("a long enough answer", part, 0.2)
    chat = client(openai_server, timeout_s=1.0)
    chat._client()  # the SDK's import is not part of a request
    start = time.monotonic()
    with pytest.raises(LLMError, match=r"no answer within 1 s.*Fix: raise the timeout"):
        chat.complete(HI)
    assert time.monotonic() - start < 2.5
    time.sleep(0.5)  # the abandoned request's thread ends at the next byte
    assert not [t for t in threading.enumerate() if t.name == "llmdp-llm-request"]


def test_a_huge_answer_is_refused_unread_and_not_retried(openai_server):
    openai_server.handler = lambda messages: Reply.garbage(b'{"pad": "' + b"x" * 50_000 + b'"}')
    with pytest.raises(LLMError, match=r"50011 bytes, over the 10000 bytes llmdp reads.*Fix"):
        client(openai_server, retries=3, max_answer_bytes=10_000).complete(HI)
    assert len(openai_server.chat_requests) == 1


def test_a_body_without_length_stops_at_the_cap_and_the_deadline():
    deadline = _Deadline()
    with pytest.raises(AnswerTooLarge):
        list(_capped(iter([b"x" * 6_000, b"x" * 6_000]), 10_000, deadline))
    deadline.at = time.monotonic() - 1
    with pytest.raises(DeadlineExceeded):
        list(_capped(iter([b"x"]), 10_000, deadline))


def test_an_echoed_key_never_leaves_the_client(openai_server):
    openai_server.push(Reply(text="(:goal (holds x)) ; your key is {key}", echo_key=True))
    answer = client(openai_server).complete(HI)
    assert KEY not in answer.text and "[redacted]" in answer.text
    # The key falls on the 200-character cut of the server's message: redacted before cutting.
    message = "x" * 185 + f" Bearer {KEY} is wrong"
    openai_server.push(Reply.error(401, message))
    with pytest.raises(LLMError) as caught:
        client(openai_server).complete(HI)
    assert KEY[:12] not in str(caught.value) and "Bearer [redact" in str(caught.value)


@pytest.mark.parametrize("usage", [
    {"prompt_tokens": -5, "completion_tokens": 3},
    {"prompt_tokens": 2e30, "completion_tokens": 3},
    {"prompt_tokens": 10**30, "completion_tokens": 3},
    {"prompt_tokens": True, "completion_tokens": True},
    {"prompt_tokens": "12", "completion_tokens": 3},
    "lots", [1, 2], None,
])
def test_hostile_usage_is_estimated_and_marked(openai_server, usage):
    openai_server.push(Reply(text="Hello there.", usage=usage))
    answer = client(openai_server).complete(HI)
    assert answer.estimated
    assert answer.prompt_tokens == count_message_tokens(HI)
    assert answer.completion_tokens == count_tokens("Hello there.")


def test_credentials_in_the_base_url_are_sent_right_and_shown_nowhere(openai_server):
    url = openai_server.url.replace("//", "//user:hunter2-PASSWORD@") + "?api_key=QUERY-KEY-123"
    openai_server.push("fine")
    chat = client(openai_server, url=url)
    assert chat.complete(HI).text == "fine"
    (request,) = openai_server.chat_requests
    assert request.path == "/v1/chat/completions?api_key=QUERY-KEY-123"
    assert chat.endpoint == openai_server.url and "hunter2" not in repr(chat)
    openai_server.push(Reply.error(404, "no QUERY-KEY-123 and no hunter2-PASSWORD here"))
    with pytest.raises(LLMError) as caught:
        chat.complete(HI)
    assert "QUERY-KEY-123" not in str(caught.value) and "hunter2-PASSWORD" not in str(caught.value)


def test_lone_surrogates_become_replacement_characters(openai_server):
    openai_server.push("bad \ud800 half")
    assert client(openai_server).complete(HI).text == "bad \ufffd half"
