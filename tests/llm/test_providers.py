"""The provider matrix: a small eval through the real `openai` client against each provider
mode of the scripted server (tests/support/providers.py), as that provider documents its
requests and answers. Goals are valid (none repaired, none wrong), tokens equal the server's
counts, reasoning is set aside and counted apart, and a refused parameter is refused once."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from llmdp.cli import main as llmdp
from llmdp.envs.alfworld.goals import translate
from tests.llm.conftest import KEY
from tests.support.openai_server import ScriptedOpenAIServer, is_probe
from tests.support.providers import PROVIDERS
from tests.support.scripted_model import KnowingModel

EVAL = ["eval", "--split", "valid_train", "--workers", "1", "--no-progress", "--no-cache"]
# What `--constrain auto` settles on for each mode (the first style the endpoint obeys).
CONSTRAINED_BY = {"openai-chat": "response_format", "openai-reasoning": "response_format",
                  "azure": "response_format", "vllm": "structured_outputs",
                  "llama.cpp": "grammar", "ollama": "response_format", "think": None,
                  "reasoning-content": "structured_outputs"}


@pytest.fixture(scope="module")
def data_dir() -> Path:
    return Path(os.environ["ALFWORLD_DATA"])


def results(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]


def episode_starts(out: Path) -> list[dict]:
    starts = []
    for path in sorted((out / "traces").glob("*.jsonl")):
        starts.append(json.loads(path.read_text().splitlines()[0]))
    return starts


@pytest.mark.parametrize("mode", sorted(PROVIDERS))
def test_six_games_with_llm_goals_and_beliefs(mode: str, endpoint_env, tmp_path: Path) -> None:
    model = KnowingModel()
    out = tmp_path / "run"
    with ScriptedOpenAIServer(handler=model, provider=mode, api_key=KEY,
                              lifetime_s=120.0) as server:
        code = llmdp([*EVAL, "--limit", "6", "--language", "llm", "--sampler", "llm",
                      "--constrain", "auto", "--base-url", server.url, "--model", "scripted",
                      "--out", str(out)])
        requests = server.chat_requests
        prompt, completion, reasoning = server.tokens_except(is_probe)
    assert code == 0
    done = results(out)
    assert len(done) == 6 and not any(r["error"] for r in done)
    assert sum(r["goal_repairs"] for r in done) == 0  # no invalid goal, so none repaired
    assert model.asked["goal"] == 6 and model.asked["belief"] > 0
    for start in episode_starts(out):  # the goal planned on is the right one
        assert start["goal"] == translate(start["task"].removeprefix("Your task is to: "))
    assert sum(r["prompt_tokens"] for r in done) == prompt
    assert sum(r["completion_tokens"] for r in done) == completion
    summary = json.loads((out / "summary.json").read_text())
    assert summary["tokens"]["reasoning"] == sum(r["reasoning_tokens"] for r in done)
    if PROVIDERS[mode].reasoning is None:
        assert summary["tokens"]["reasoning"] == 0
    else:  # set aside and counted apart, within the completion tokens
        assert 0 < summary["tokens"]["reasoning"] < summary["tokens"]["completion"]
    if PROVIDERS[mode].reasoning == "hidden":
        assert summary["tokens"]["reasoning"] == reasoning  # as the server bills them
    run_calls = [r for r in requests if not is_probe(r.messages)]
    field = CONSTRAINED_BY[mode]
    assert all((field in r.params) if field else not (set(r.params) & {
        "grammar", "structured_outputs", "response_format"}) for r in run_calls)
    if PROVIDERS[mode].reasoning_model:  # refused once each, by the endpoint check
        assert sum("max_tokens" in r.params for r in requests) == 1
        assert sum("temperature" in r.params for r in requests) <= 2
        assert all("max_completion_tokens" in r.params and "temperature" not in r.params
                   for r in run_calls)
    if PROVIDERS[mode].azure:  # the key in api-key, no bearer token beside it
        headers = [{k.lower() for k in r.headers} for r in requests]
        assert all("api-key" in h and "authorization" not in h for h in headers)


@pytest.mark.parametrize("mode", sorted(PROVIDERS))
def test_react_plays_through_each_mode(mode: str, endpoint_env, tmp_path: Path,
                                       data_dir: Path) -> None:
    from llmdp.envs.alfworld.games import list_games
    from tests.support.scripted_react import WalkthroughReactModel, load_intros

    games = list_games("valid_train", data_dir)[:1]
    model = WalkthroughReactModel(load_intros(games, tmp_path / "intros.json"))
    out = tmp_path / "react"
    with ScriptedOpenAIServer(handler=model, provider=mode, api_key=KEY,
                              lifetime_s=120.0) as server:
        code = llmdp([*EVAL, "--first", "1", "--agent", "react", "--data", str(data_dir),
                      "--base-url", server.url, "--model", "scripted", "--out", str(out)])
        prompt, completion, _ = server.tokens_except(is_probe)
    assert code == 0
    (result,) = results(out)
    assert result["success"] and not result["error"], result
    assert result["steps"] == len(load_intros(games, tmp_path / "intros.json")[
        games[0].name]["walkthrough"])
    assert (result["prompt_tokens"], result["completion_tokens"]) == (prompt, completion)
