"""The real `openai` client in ChatClient against the scripted server: answers, usage, retries."""

from __future__ import annotations

import pickle
import socket

import pytest

from llmdp.errors import LLMError
from llmdp.llm.client import (
    OPENAI_BASE_URL,
    PLACEHOLDER_KEY,
    ChatClient,
    RetryPolicy,
    from_env,
    parse_retry_after,
    redact_url,
)
from llmdp.llm.usage import count_message_tokens
from tests.support.openai_server import Reply, count_tokens, prompt_tokens

KEY = "sk-test-SECRET123"
HI = [{"role": "system", "content": "You are terse."}, {"role": "user", "content": "Say hello."}]


def make_client(server, *, retries: int = 3, timeout_s: float = 5.0, sleeps=None) -> ChatClient:
    """A client with instant, recorded backoffs (no real waiting in tests)."""
    record = sleeps if sleeps is not None else []
    return ChatClient(
        "scripted",
        server.url,
        KEY,
        timeout_s=timeout_s,
        retry=RetryPolicy(max_retries=retries, backoff_base_s=0.01),
        sleep=record.append,
        seed=0,
    )


def test_answer_and_usage_come_from_the_server(openai_server):
    openai_server.push("Hello there, general.")
    answer = make_client(openai_server).complete(HI)
    assert answer.text == "Hello there, general."
    assert not answer.cached and not answer.estimated and answer.attempts == 1
    assert answer.prompt_tokens == prompt_tokens(HI) == openai_server.reported_prompt_tokens
    assert answer.completion_tokens == count_tokens("Hello there, general.")
    assert answer.tokens == answer.prompt_tokens + answer.completion_tokens


def test_request_carries_model_messages_temperature_zero_and_params(openai_server):
    openai_server.push("ok")
    make_client(openai_server).complete(HI, max_tokens=7, stop=["\n\n"])
    (request,) = openai_server.chat_requests
    assert request.body["model"] == "scripted"
    assert request.messages == HI
    assert request.params == {"temperature": 0.0, "max_tokens": 7, "stop": ["\n\n"]}
    assert request.headers["authorization"] == f"Bearer {KEY}"


def test_usage_is_estimated_offline_when_the_server_omits_it(openai_server):
    openai_server.push(Reply(text="Hello.", usage=False))
    answer = make_client(openai_server).complete(HI)
    assert answer.estimated
    assert answer.prompt_tokens == count_message_tokens(HI) == prompt_tokens(HI)
    assert answer.completion_tokens == count_tokens("Hello.")


def test_429_then_success_honours_retry_after(openai_server):
    sleeps: list[float] = []
    openai_server.push(Reply.error(429, "slow down", retry_after=0.25), "fine")
    client = make_client(openai_server, sleeps=sleeps)
    answer = client.complete(HI)
    assert answer.text == "fine" and answer.attempts == 2
    assert sleeps == [0.25]
    assert len(openai_server.chat_requests) == 2
    assert (client.stats.calls, client.stats.attempts, client.stats.retries) == (1, 2, 1)


def test_a_retry_after_far_over_the_cap_fails_at_once(openai_server, capsys):
    sleeps: list[float] = []
    openai_server.handler = lambda messages: Reply.error(429, "slow down", retry_after=1e8)
    client = make_client(openai_server, sleeps=sleeps)
    with pytest.raises(LLMError) as caught:
        client.complete(HI)
    message = str(caught.value)
    assert "asks to wait 100000000 s before a retry (Retry-After)" in message
    assert "far over the 120 s llmdp waits" in message and openai_server.url in message
    assert sleeps == [] and len(openai_server.chat_requests) == 1
    assert client.stats.failures == 1


def test_a_long_wait_says_what_it_waits_for(openai_server, capsys):
    sleeps: list[float] = []
    openai_server.push(Reply.error(429, "slow down", retry_after=500),
                       Reply.error(503, "busy", retry_after=30), "fine")
    assert make_client(openai_server, sleeps=sleeps).complete(HI).text == "fine"
    assert sleeps == [120, 30]
    lines = capsys.readouterr().err.splitlines()
    assert lines == [
        f"llmdp: note: {openai_server.url} answered HTTP 429 rate limited (slow down): waiting "
        "120 s (Retry-After asked 500 s), retry 1 of 3",
        f"llmdp: note: {openai_server.url} answered HTTP 503 (busy): waiting 30 s, retry 2 of 3",
    ]


def test_500s_until_failure_give_a_clear_error(openai_server):
    sleeps: list[float] = []
    openai_server.handler = lambda messages: Reply.error(500, f"boom for {KEY}")
    client = make_client(openai_server, retries=3, sleeps=sleeps)
    with pytest.raises(LLMError) as caught:
        client.complete(HI)
    message = str(caught.value)
    assert openai_server.url in message and "HTTP 500" in message
    assert "after 4 attempts" in message and "Fix:" in message
    assert KEY not in message and "[redacted]" in message
    assert len(openai_server.chat_requests) == 4
    # exponential backoff with jitter: each wait in [0.75, 1] x 0.01 x 2^i
    assert len(sleeps) == 3
    for i, delay in enumerate(sleeps):
        assert 0.75 * 0.01 * 2**i <= delay <= 0.01 * 2**i
    assert client.stats.failures == 1


def test_dropped_connection_is_retried(openai_server):
    openai_server.push(Reply.dropped(), "after the drop")
    assert make_client(openai_server).complete(HI).text == "after the drop"
    assert len(openai_server.chat_requests) == 2


def test_garbage_body_is_retried_then_reported(openai_server):
    openai_server.push(Reply.garbage(), "real answer")
    assert make_client(openai_server).complete(HI).text == "real answer"
    openai_server.handler = lambda messages: Reply.garbage(b'{"not": "a completion"}')
    with pytest.raises(LLMError, match="not an OpenAI chat completion"):
        make_client(openai_server, retries=1).complete(HI)
    openai_server.handler = lambda messages: Reply.garbage(b"plain words", "text/plain")
    with pytest.raises(LLMError, match="OpenAI-compatible /v1 endpoint"):
        make_client(openai_server, retries=0).complete(HI)


def test_slow_answer_past_the_timeout_is_retried_then_reported(openai_server):
    openai_server.push(Reply.slow("too late", 3.0), "in time")
    assert make_client(openai_server, timeout_s=0.3).complete(HI).text == "in time"
    openai_server.handler = lambda messages: Reply.slow("too late", 3.0)
    with pytest.raises(LLMError, match=r"no answer within 0.3 s.*Fix: raise the timeout"):
        make_client(openai_server, retries=1, timeout_s=0.3).complete(HI)


def test_client_errors_are_not_retried_and_never_show_the_key(openai_server):
    openai_server.push(Reply.error(401, f"Incorrect API key provided: {KEY}"))
    with pytest.raises(LLMError) as caught:
        make_client(openai_server).complete(HI)
    assert "HTTP 401" in str(caught.value) and "OPENAI_API_KEY" in str(caught.value)
    assert KEY not in str(caught.value)
    assert len(openai_server.chat_requests) == 1
    openai_server.push(Reply.error(404, "model not found"))
    with pytest.raises(LLMError, match="--model scripted"):
        make_client(openai_server).complete(HI)


def test_nothing_listening_is_a_connection_error():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]  # closed again below: nothing listens there
    client = ChatClient(
        "m", f"http://127.0.0.1:{port}/v1", KEY, retry=RetryPolicy(1, 0.01), sleep=lambda _: None
    )
    with pytest.raises(LLMError, match=r"connection failed.*check that a server is running"):
        client.complete(HI)


def test_retry_after_forms():
    assert parse_retry_after({"retry-after": "2"}) == 2.0
    assert parse_retry_after({"retry-after-ms": "1500", "retry-after": "9"}) == 1.5
    assert parse_retry_after({"retry-after": "Wed, 21 Oct 2015 07:28:00 GMT"}) == 0.0
    assert parse_retry_after({"retry-after": "soon"}) is None
    assert parse_retry_after({}) is None


def test_redact_url_drops_credentials():
    assert (
        redact_url("https://user:pw@example.com:8443/v1/?key=abc#x")
        == "https://example.com:8443/v1"
    )


def test_from_env(monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    monkeypatch.delenv("OPENAI_BASE_URL", raising=False)
    assert from_env("m", None) is None
    local = from_env("llama3", "http://localhost:11434/v1")
    assert local.endpoint == "http://localhost:11434/v1" and local._api_key == PLACEHOLDER_KEY
    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    hosted = from_env("gpt-4o-mini", None)
    assert hosted.base_url == OPENAI_BASE_URL and hosted.model == "gpt-4o-mini"
    assert KEY not in repr(hosted)
    monkeypatch.setenv("OPENAI_BASE_URL", "http://127.0.0.1:9/v1/")
    assert from_env(None, None).base_url == "http://127.0.0.1:9/v1"


def test_pickled_client_carries_no_key(monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    data = pickle.dumps(ChatClient("m", "http://127.0.0.1:9/v1", KEY))
    assert KEY.encode() not in data
    assert pickle.loads(data)._api_key == PLACEHOLDER_KEY
    monkeypatch.setenv("OPENAI_API_KEY", "sk-from-env")
    assert pickle.loads(data)._api_key == "sk-from-env"


def test_backoff_is_capped():
    policy = RetryPolicy(backoff_base_s=1.0, backoff_max_s=5.0, jitter=0.0)
    import random

    assert [policy.backoff(i, random.Random(0)) for i in range(5)] == [1, 2, 4, 5, 5]
