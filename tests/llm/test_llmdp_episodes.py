"""LLM-DP end to end on real games, with goals and beliefs from a scripted model over HTTP.

The scripted model (tests/support/scripted_model.py) knows the answers: it returns the correct
goal and a random valid ranking of the options it is shown. The real client, cache, agent and
`llmdp eval` run unchanged against it.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from llmdp.build import build_agent
from llmdp.cli import main as llmdp
from llmdp.config import RunConfig
from llmdp.envs.alfworld import ENVIRONMENT
from llmdp.envs.alfworld.games import Game, list_games
from llmdp.episode import trace_lines
from llmdp.run.play_episode import play_episode
from tests.support.openai_server import is_probe
from tests.support.scripted_model import KnowingModel


@pytest.fixture
def no_endpoint_env(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    """No key or URL from the developer's shell, and no cache in their home folder."""
    for name in ("OPENAI_API_KEY", "OPENAI_BASE_URL"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))


@pytest.fixture(scope="module")
def one_game_per_type() -> list[Game]:
    """The first valid_train game of each task type (never a test-split game)."""
    first: dict[str, Game] = {}
    for game in list_games("valid_train"):
        first.setdefault(game.task_type, game)
    return list(first.values())


def _calls(trace) -> list[dict]:
    records = [json.loads(line) for line in trace_lines(trace)]
    return [call for record in records for call in record.get("llm_calls", ())]


def test_an_episode_of_each_task_type(openai_server, one_game_per_type, no_endpoint_env,
                                      tmp_path):
    openai_server.handler = model = KnowingModel(seed=1)
    config = RunConfig(out=str(tmp_path / "run"), language="llm", sampler="llm",
                       model="scripted", base_url=openai_server.url,
                       cache=str(tmp_path / "cache.sqlite"), llm_retries=0)
    tokens = 0
    with build_agent(config) as agent:
        for game in one_game_per_type:
            result, trace = play_episode(agent, ENVIRONMENT, game, config)
            assert result.success, (game.name, result.error)
            calls = _calls(trace)
            assert [c["purpose"] for c in calls].count("goal") == 1
            beliefs = [c for c in calls if c["purpose"] == "belief"]
            assert beliefs and len({c["object"] for c in beliefs}) == len(beliefs)  # once each
            assert all(c["hallucinated"] == 0 for c in beliefs)
            assert result.llm_tokens == sum(c["prompt_tokens"] + c["completion_tokens"]
                                            for c in calls) > 0
            tokens += result.llm_tokens
    assert {g.task_type for g in one_game_per_type} == {
        "put", "examine", "clean", "heat", "cool", "puttwo"}
    assert model.asked["other"] == 0
    assert tokens == openai_server.reported_prompt_tokens + openai_server.reported_completion_tokens


def _results(out: Path) -> dict[str, dict]:
    lines = (out / "results.jsonl").read_text().splitlines()
    return {r["game"]: r for r in map(json.loads, lines)}


def test_llmdp_eval_through_the_server_then_all_from_the_cache(openai_server, no_endpoint_env,
                                                               tmp_path):
    openai_server.handler = KnowingModel(seed=1)
    common = ["eval", "--split", "valid_unseen", "--limit", "3", "--workers", "1",
              "--no-progress"]
    llm = ["--language", "llm", "--sampler", "llm", "--base-url", openai_server.url,
           "--model", "scripted", "--cache", str(tmp_path / "cache.sqlite")]
    assert llmdp([*common, *llm, "--out", str(tmp_path / "first")]) == 0
    first = _results(tmp_path / "first")
    assert len(first) == 3 and all(r["success"] for r in first.values())  # as offline random
    # Trials of one task in one room ask the same questions: later ones may be all cached.
    assert next(iter(first.values()))["llm_tokens"] > 0
    asked = len(openai_server.chat_requests)
    # Every token the server billed is an episode's, but the endpoint check's short chat.
    assert sum(r["llm_tokens"] for r in first.values()) == sum(
        openai_server.tokens_except(is_probe)[:2])

    assert llmdp([*common, *llm, "--out", str(tmp_path / "second")]) == 0
    second = _results(tmp_path / "second")
    # No episode's call reached the server: the only chat is the endpoint check's.
    assert [is_probe(r.messages) for r in openai_server.chat_requests[asked:]] == [True]
    assert all(r["llm_tokens"] == 0 for r in second.values())
    for game, result in first.items():
        assert (second[game]["success"], second[game]["steps"]) == (
            result["success"], result["steps"])
