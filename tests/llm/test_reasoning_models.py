"""The models people run today, end to end through the real client: a goal drafted inside
``<think>`` is not the goal, an answer cut at the token limit says so, a grammar makes a sloppy
model's goals well-formed (no repairs), and a parameter the model refuses is refused once per
run, worker processes included."""

from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path

import pytest

from llmdp.cli import main as llmdp
from llmdp.config import RunConfig
from llmdp.envs.alfworld.goals import translate
from tests.llm.test_providers import EVAL, episode_starts, results
from tests.support.openai_server import ScriptedOpenAIServer
from tests.support.scripted_model import DraftingModel, KnowingModel, SloppyModel


def play(server: ScriptedOpenAIServer, out: Path, *args: str) -> int:
    return llmdp([*EVAL, "--base-url", server.url, "--model", "scripted", "--out", str(out),
                  *args])


def test_a_goal_drafted_inside_think_is_not_the_goal(endpoint_env, tmp_path: Path) -> None:
    model = DraftingModel()
    with ScriptedOpenAIServer(handler=model, lifetime_s=60.0) as server:
        assert play(server, tmp_path / "run", "--limit", "2", "--language", "llm") == 0
    assert all(r["success"] and not r["goal_repairs"] for r in results(tmp_path / "run"))
    for start in episode_starts(tmp_path / "run"):
        assert start["goal"] == translate(start["task"].removeprefix("Your task is to: "))
        (call,) = start["llm_calls"]
        assert DraftingModel.WRONG in call["reasoning"]  # set aside, kept in the trace
        assert 0 < call["reasoning_tokens"] < call["completion_tokens"]


def test_an_answer_cut_at_the_token_limit_says_so(endpoint_env, tmp_path: Path) -> None:
    with ScriptedOpenAIServer(handler=KnowingModel(), provider="think",
                              lifetime_s=60.0) as server:
        play(server, tmp_path / "run", "--first", "1", "--language", "llm",
             "--max-tokens", "12", "--max-consecutive-errors", "0")
        goal_asks = [r for r in server.chat_requests if "Your task is to" in str(r.messages)]
    (result,) = results(tmp_path / "run")
    assert "the answer was cut at the token limit (12 tokens): raise --max-tokens" in (
        result["error"])
    assert "malformed" not in result["error"] and "correction" not in result["error"]
    assert len(goal_asks) == 1  # a cut answer is not sent back for a repair


def test_a_grammar_makes_a_sloppy_model_s_goals_need_no_repair(endpoint_env,
                                                               tmp_path: Path) -> None:
    repairs = {}
    for constrain in ("grammar", "off"):
        model = SloppyModel()
        out = tmp_path / constrain
        with ScriptedOpenAIServer(handler=model, provider="llama.cpp",
                                  lifetime_s=60.0) as server:
            assert play(server, out, "--limit", "3", "--language", "llm",
                        "--constrain", constrain) == 0
            asked = [r for r in server.chat_requests if "That goal is invalid" in str(r.messages)]
        done = results(out)
        assert all(r["success"] for r in done)
        summary = json.loads((out / "summary.json").read_text())
        assert summary["goal_repairs"] == sum(r["goal_repairs"] for r in done) == len(asked)
        repairs[constrain] = len(asked)
    assert repairs == {"grammar": 0, "off": 3}


def test_a_refused_parameter_is_refused_once_per_run_workers_included(
        endpoint_env, tmp_path: Path) -> None:
    model = KnowingModel()
    with ScriptedOpenAIServer(handler=model, provider="openai-reasoning",
                              lifetime_s=120.0) as server:
        code = play(server, tmp_path / "run", "--limit", "2", "--workers", "2",
                    "--language", "llm", "--sampler", "llm", "--price-in", "0.5",
                    "--price-out", "2")
        requests = server.chat_requests
    done = results(tmp_path / "run")
    assert code == 0 and len(done) == 2
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    prompt, completion = (sum(r[k] for r in done) for k in ("prompt_tokens", "completion_tokens"))
    assert summary["cost"]["total"] == round((prompt * 0.5 + completion * 2) / 1e6, 6) > 0
    assert summary["tokens"]["reasoning"] == sum(r["reasoning_tokens"] for r in done) > 0
    assert model.asked["goal"] == 2
    assert sum("max_tokens" in r.params for r in requests) == 1  # the endpoint check's
    assert sum("temperature" in r.params for r in requests) == 2  # its first two tries
    assert all("temperature" not in r.params for r in requests[2:])


def test_what_the_check_learned_reaches_a_worker_s_client(endpoint_env) -> None:
    from llmdp.llm.factory import build_chat
    from llmdp.llm.shaping import RequestShape

    learned = RequestShape(token_param="max_completion_tokens", send_temperature=False,
                           reasoning=True, constrain="json_schema")
    config = RunConfig(out="runs/x", language="llm", model="m", base_url="http://127.0.0.1:9/v1",
                       no_cache=True, endpoint_shape=learned.to_json(), max_tokens=300,
                       reasoning_effort="low")
    worker = RunConfig(**asdict(config))  # as a worker process rebuilds it
    client = build_chat(worker)
    assert client.shape == RequestShape(token_param="max_completion_tokens",
                                        send_temperature=False, reasoning=True,
                                        reasoning_effort="low", constrain="json_schema")
    assert client.request_params({"max_tokens": 200}) == {"max_completion_tokens": 300,
                                                          "reasoning_effort": "low"}
    assert config.identity() == RunConfig(**{**asdict(config), "endpoint_shape": None}).identity()


def test_a_constraint_asked_for_by_name_stops_the_run_when_not_honoured(endpoint_env,
                                                                         tmp_path) -> None:
    from llmdp.errors import LLMError
    from llmdp.llm.probe import learn_endpoint

    with ScriptedOpenAIServer(handler=KnowingModel(), provider="think",
                              lifetime_s=60.0) as server:
        config = RunConfig(out=str(tmp_path), language="llm", model="scripted",
                           base_url=server.url, constrain="grammar")
        with pytest.raises(LLMError, match="does not constrain its answers to a grammar"):
            learn_endpoint(config)
        note, shape = learn_endpoint(RunConfig(**{**asdict(config), "constrain": "auto"}))
    assert shape is not None and shape.constrain == "off" and shape.reasoning
    assert "honours none of" in note and "reasons before it answers" in note
