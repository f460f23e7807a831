"""The scripted server itself: routes, loopback only, and its bounds (lifetime, request budget)."""

from __future__ import annotations

import time

import openai
import pytest

from tests.support.openai_server import Reply, ScriptedOpenAIServer


def test_models_route_and_loopback_binding(openai_server):
    client = openai.OpenAI(base_url=openai_server.url, api_key="sk-test", max_retries=0)
    assert [m.id for m in client.models.list()] == ["scripted"]
    assert openai_server.host == "127.0.0.1"
    assert openai_server.requests[0].method == "GET"


def test_unscripted_requests_fail_fast(openai_server):
    client = openai.OpenAI(base_url=openai_server.url, api_key="sk-test", max_retries=0)
    with pytest.raises(openai.BadRequestError, match="no scripted reply left"):
        client.chat.completions.create(model="m", messages=[{"role": "user", "content": "hi"}])


def test_handler_sees_the_messages(openai_server):
    openai_server.handler = lambda messages: Reply(text=messages[-1]["content"].upper())
    client = openai.OpenAI(base_url=openai_server.url, api_key="sk-test", max_retries=0)
    answer = client.chat.completions.create(model="m", messages=[{"role": "user", "content": "hi"}])
    assert answer.choices[0].message.content == "HI"
    assert answer.usage.prompt_tokens == 1 and answer.usage.completion_tokens == 1


def test_request_budget_is_enforced():
    with ScriptedOpenAIServer(["one", "two"], max_requests=1) as server:
        client = openai.OpenAI(base_url=server.url, api_key="sk-test", max_retries=0)
        ask = {"model": "m", "messages": [{"role": "user", "content": "hi"}]}
        assert client.chat.completions.create(**ask).choices[0].message.content == "one"
        with pytest.raises(openai.BadRequestError, match="budget"):
            client.chat.completions.create(**ask)


def test_the_server_stops_itself_after_its_lifetime():
    server = ScriptedOpenAIServer(lifetime_s=0.1).start()
    url = server.url
    for _ in range(200):  # up to 10 s, in case the machine is busy
        if server.stopped:
            break
        time.sleep(0.05)
    assert server.stopped
    client = openai.OpenAI(base_url=url, api_key="sk-test", max_retries=0, timeout=2)
    with pytest.raises(openai.APIConnectionError):
        client.models.list()
    server.stop()  # idempotent
