"""Faults inside a run stay inside one episode, are recorded with a reason, and can be retried."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from llmdp.cli import main as llmdp
from llmdp.envs.alfworld.engine import AlfworldEnv
from llmdp.run.run_folder import RunFolder

ARGS = ["eval", "--split", "valid_train", "--limit", "3", "--workers", "1", "--no-progress"]


def _records(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]


def test_environment_exception_is_contained_then_retried(tmp_path: Path, monkeypatch,
                                                         capsys) -> None:
    out = tmp_path / "run"
    real_step = AlfworldEnv.step
    calls = {"n": 0}

    def flaky_step(self, command):
        calls["n"] += 1
        if calls["n"] == 3:  # the engine blows up once, in the first episode
            raise RuntimeError("engine exploded")
        return real_step(self, command)

    monkeypatch.setattr(AlfworldEnv, "step", flaky_step)
    assert llmdp([*ARGS, "--out", str(out)]) == 1  # an episode failed: exit 1, and a hint
    printed = " ".join(capsys.readouterr().out.split())
    assert "failed: RuntimeError: engine exploded" in printed  # as it happened
    assert "1 episode failed (exception 1;" in printed and "--retry-errors" in printed
    records = _records(out)
    assert len(records) == 3
    failed = [r for r in records if r["error"]]
    assert len(failed) == 1 and failed[0]["error"] == "RuntimeError: engine exploded"
    trace = RunFolder(out).trace(failed[0]["game"])
    assert "engine exploded" in trace.read_text()

    monkeypatch.setattr(AlfworldEnv, "step", real_step)
    # A plain resume keeps the error: nothing is played again, no line is added or changed
    # (the game would now succeed, so a replay would show).
    before = (out / "results.jsonl").read_bytes()
    capsys.readouterr()
    assert llmdp([*ARGS, "--out", str(out)]) == 1
    assert (out / "results.jsonl").read_bytes() == before
    assert "3 of 3 games done" in " ".join(capsys.readouterr().out.split())
    assert llmdp([*ARGS, "--out", str(out), "--retry-errors"]) == 0
    retried = _records(out)
    assert len(retried) == 3 and not any(r["error"] for r in retried)
    assert [r for r in retried if r["game"] != failed[0]["game"]] == [
        r for r in records if r["game"] != failed[0]["game"]
    ]  # the good episodes were kept, not replayed


def test_goal_failure_is_an_episode_error_with_reason(tmp_path: Path, monkeypatch) -> None:
    from llmdp.errors import TaskParseError
    from llmdp.language.offline import OfflineLanguage

    def unreadable(self, task):
        raise TaskParseError(f"cannot read {task!r}: try --language llm")

    monkeypatch.setattr(OfflineLanguage, "goal", unreadable)
    out = tmp_path / "run"
    assert llmdp([*ARGS, "--limit", "1", "--out", str(out)]) == 0
    (record,) = _records(out)
    assert record["error"].startswith("goal: cannot read") and not record["success"]


@pytest.mark.parametrize("planner_status", ["timeout", "error"])
def test_planner_failures_end_the_episode_with_a_reason(tmp_path: Path, monkeypatch,
                                                        planner_status: str) -> None:
    from llmdp.planners.base import PlanResult, PlanStatus
    from llmdp.planners.pool import PlannerPool

    def failing(self, problems, timeout=10.0):
        status = PlanStatus(planner_status)
        return [PlanResult(status, (), 0.0, message=f"injected {planner_status}")
                for _ in problems]

    monkeypatch.setattr(PlannerPool, "solve_all", failing)
    out = tmp_path / "run"
    assert llmdp([*ARGS, "--limit", "1", "--out", str(out)]) == 0
    (record,) = _records(out)
    assert record["error"].startswith("no plan") and record["planner_calls"] > 0
    assert f"injected {planner_status}" in record["error"] and planner_status in record["error"]
    # No plan is no reason to move: a timeout is not "the goal already holds".
    assert record["steps"] == 0
