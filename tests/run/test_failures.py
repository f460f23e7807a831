"""Fail fast: the first error of each kind is shown as it happens, K failures in a row of one
cause stop the run (exit 1) with the partial table, and a run with failures says what to do."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from rich.console import Console

from llmdp.cli import main as llmdp
from llmdp.run.failures import (
    FailureWatch,
    RepeatedFailures,
    closing_hint,
    error_kind,
    kinds,
    not_won,
    signature,
)
from llmdp.run.records import EpisodeResult
from tests.support.openai_server import Reply, is_probe
from tests.support.scripted_model import KnowingModel

LLM_DOWN = ("goal: LLM endpoint http://127.0.0.1:5/v1 (model m) failed after 1 attempt: HTTP 500 "
            "(scripted error). Fix: the server at http://127.0.0.1:5/v1 is failing")


def result(error: str | None, game: str = "g", success: bool = False) -> EpisodeResult:
    return EpisodeResult(game=game, task_type="put", success=success, steps=3, error=error)


@pytest.mark.parametrize(("error", "kind"), [
    (None, None),
    (LLM_DOWN, "llm"),
    ("LLMError: LLM endpoint x refused the request: HTTP 401", "llm"),
    ("llm: LLM endpoint x failed", "llm"),
    ("RuntimeError: engine exploded", "exception"),
    ("DataError: game file /a/b/game.tw-pddl is not valid JSON", "exception"),
    ("worker process died (exit code -9) during this episode", "worker died"),
    ("Ray actor died during this episode (RayActorError: x)", "worker died"),
    ("step limit (50) reached", "step limit"),
    ("no plan: none of 3 sampled worlds gave a plan (3 timeout)", "no plan"),
    ("no plan in any sampled world (3 worlds, random fallback too)", "no plan"),
    ("goal: cannot read 'x': try --language llm", "goal"),
    ("4 actions in a row did nothing (last: look)", "no progress"),
    ("context overflow: the conversation would need 17000 tokens", "context overflow"),
])
def test_error_kinds(error: str | None, kind: str | None) -> None:
    assert error_kind(error) == kind


def test_one_cause_on_many_games_has_one_signature() -> None:
    a = "DataError: game file /d/json_2.1.1/x/trial_1/game.tw-pddl is not valid JSON (line 1)"
    b = "DataError: game file /d/json_2.1.1/y/trial_2/game.tw-pddl is not valid JSON (line 7)"
    assert signature(a) == signature(b) != signature("RuntimeError: engine exploded")


def test_the_watch_stops_on_k_in_a_row_of_one_cause_only() -> None:
    watch = FailureWatch(3)
    for error in (LLM_DOWN, LLM_DOWN, None, LLM_DOWN, "RuntimeError: x", LLM_DOWN, LLM_DOWN,
                  "step limit (50) reached", LLM_DOWN, LLM_DOWN):
        watch.see(result(error))  # a success, a loss or another cause breaks the streak
    with pytest.raises(RepeatedFailures, match="3 episodes in a row failed with the same error"):
        watch.see(result(LLM_DOWN))
    never = FailureWatch(0)
    for _ in range(10):
        never.see(result(LLM_DOWN))


def test_the_first_error_of_each_kind_is_printed_once(capsys) -> None:
    watch = FailureWatch(0, Console(width=200, color_system=None, soft_wrap=True))
    for game, error in (("a", "step limit (50) reached"), ("b", LLM_DOWN), ("c", LLM_DOWN),
                        ("d", "step limit (50) reached"), ("e", "RuntimeError: [bold]x[/]")):
        watch.see(result(error, game))
    out = capsys.readouterr().out
    assert out.count("first 'llm' episode: b failed: goal: LLM endpoint") == 1
    assert out.count("first 'step limit' episode: a ended") == 1
    assert "e failed: RuntimeError: [bold]x[/]" in out  # never read as markup


def test_the_closing_hint_counts_failures_not_losses() -> None:
    assert closing_hint([result(None, success=True), result("step limit (50) reached")]) is None
    hint = closing_hint([result(LLM_DOWN), result(LLM_DOWN), result("RuntimeError: x")])
    assert hint.startswith("3 episodes failed (llm 2, exception 1;") and "--retry-errors" in hint
    assert kinds([result(LLM_DOWN), result("step limit (50) reached")]) == {"llm": 1,
                                                                           "step limit": 1}


def test_a_server_failing_mid_run_stops_it_after_k_episodes(openai_server, monkeypatch,
                                                            tmp_path: Path, capsys) -> None:
    for name in ("OPENAI_API_KEY", "OPENAI_BASE_URL"):
        monkeypatch.delenv(name, raising=False)
    knowing = KnowingModel(seed=1)
    served = {"n": 0}

    def first_then_down(messages):
        if is_probe(messages):  # the endpoint check's chat, before the run
            return "OK"
        served["n"] += 1
        return knowing(messages) if served["n"] == 1 else Reply.error(500, "overloaded")

    openai_server.handler = first_then_down
    out = tmp_path / "run"
    code = llmdp(["eval", "--split", "valid_train", "--limit", "8", "--workers", "1",
                  "--no-progress", "--language", "llm", "--base-url", openai_server.url,
                  "--model", "scripted", "--no-cache", "--llm-retries", "0", "--out", str(out)])
    assert code == 1
    records = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert [r["error"] is None for r in records] == [True, False, False, False]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "stopped"
    assert summary["errors"] == {"total": 3, "failures": 3, "by_kind": {"llm": 3}}
    printed = " ".join(capsys.readouterr().out.split())
    assert printed.count("first 'llm' episode:") == 1
    assert "Average accuracy" in printed  # the partial table
    assert "stopped after 3 episodes in a row failed with the same error: goal: LLM endpoint" \
        in printed and "HTTP 500 (overloaded)" in printed and "--retry-errors" in printed


def test_a_broken_data_folder_stops_parallel_workers_too(tmp_path: Path, capsys) -> None:
    from llmdp.envs.alfworld.games import list_games

    data = tmp_path / "data"
    for game in list_games("valid_train")[:6]:
        folder = data / "json_2.1.1" / game.name
        folder.mkdir(parents=True)
        (folder / "game.tw-pddl").write_text("{not json")
    out = tmp_path / "run"
    code = llmdp(["eval", "--split", "valid_train", "--data", str(data), "--workers", "2",
                  "--no-progress", "--out", str(out)])
    assert code == 1
    assert len((out / "results.jsonl").read_text().splitlines()) == 3
    printed = " ".join(capsys.readouterr().out.split())
    assert "stopped after 3 episodes in a row failed with the same error: DataError: game file" \
        in printed


def test_episodes_not_won_are_counted_by_how_they_ended() -> None:
    results = [result(None, success=True), result("step limit (100) reached"),
               result("lost: You burned the red potato!"), result("step limit (100) reached"),
               result(LLM_DOWN), result(None)]
    assert not_won(results) == ("not won: 5 of 6 (step limit 2, lost 1, llm 1, "
                                "no reason recorded 1)")
    assert not_won([result(None, success=True)]) is None


def test_the_tables_say_how_the_lost_episodes_ended(tmp_path: Path) -> None:
    from llmdp.report.tables import print_summary, summarize

    run = tmp_path / "run"
    run.mkdir()
    (run / "config.json").write_text(json.dumps({"split": "test", "seed": 1}))
    lines = [result(None, "a", success=True), result("lost: You burned the red potato!", "b")]
    (run / "results.jsonl").write_text("".join(r.to_json() + "\n" for r in lines))
    console = Console(width=200, color_system=None, record=True, soft_wrap=True)
    print_summary(summarize([run]), console, compact=True)
    assert "#1 not won: 1 of 2 (lost 1)" in console.export_text()
