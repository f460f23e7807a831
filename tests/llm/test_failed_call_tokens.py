"""Tokens spent on calls that led nowhere still count: refused goals, a goal before a failure."""

from __future__ import annotations

import json
from pathlib import Path

from llmdp.cli import main as llmdp
from tests.support.openai_server import Reply, is_probe
from tests.support.scripted_model import TASK, KnowingModel

ARGS = ["eval", "--split", "valid_train", "--limit", "1", "--workers", "1", "--no-progress",
        "--language", "llm", "--model", "scripted", "--no-cache", "--llm-retries", "0"]


def _record(out: Path) -> dict:
    (line,) = (out / "results.jsonl").read_text().splitlines()
    return json.loads(line)


def _spent(server) -> int:
    """The tokens the server billed the episodes (not the endpoint check's short chat)."""
    return sum(server.tokens_except(is_probe)[:2])


def test_a_goal_refused_twice_still_costs_its_tokens(openai_server, tmp_path, monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    openai_server.handler = lambda messages: "(:goal (frobnicate ?x))"
    out = tmp_path / "run"
    assert llmdp([*ARGS, "--base-url", openai_server.url, "--out", str(out)]) == 0
    record = _record(out)
    asked = [r for r in openai_server.chat_requests if not is_probe(r.messages)]
    assert record["error"].startswith("goal:") and len(asked) == 2
    assert record["llm_tokens"] == _spent(openai_server) > 0
    trace = (out / "traces").glob("*.jsonl")
    start = json.loads(next(trace).read_text().splitlines()[0])
    assert start["llm_calls"][0]["purpose"] == "goal"


def test_a_goal_before_a_sampler_failure_still_costs_its_tokens(openai_server, tmp_path,
                                                                 monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    knowing = KnowingModel()

    def goal_then_failure(messages):
        if TASK.match(str(messages[-1]["content"])):
            return knowing(messages)
        return Reply.error(500, "the ranking service is down")

    openai_server.handler = goal_then_failure
    out = tmp_path / "run"
    # exit 1: an episode failed with an LLM error (not lost)
    assert llmdp([*ARGS, "--sampler", "llm", "--base-url", openai_server.url,
                  "--out", str(out)]) == 1
    record = _record(out)
    assert record["error"].startswith("LLMError:") and "HTTP 500" in record["error"]
    assert record["llm_tokens"] == _spent(openai_server) > 0
