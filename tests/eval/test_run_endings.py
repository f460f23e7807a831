"""How a run ends, as summary.json, the exit code and the console say it: finished, interrupted
by Ctrl-C (exit 130, and a re-run resumes), incomplete (the executor came back with games not
played); and what a terminal shows while it runs: a bar, or with --no-progress the plain lines.

Real games, the real agent in this process (one worker); where an ending needs an event, it is
put in front of the real executor, as a Ctrl-C or a lost task would come.
"""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest
from rich.console import Console

import llmdp.eval.run as run_module
from llmdp.config import RunConfig
from llmdp.eval.executors.local import LocalExecutor
from llmdp.eval.run import run


def _config(out: Path, limit: int, **options) -> RunConfig:
    return RunConfig(out=str(out), split="valid_train", limit=limit, workers=1, **options)


def _summary(out: Path) -> dict:
    return json.loads((out / "summary.json").read_text())


def _results(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]


class _Registry:
    """The executors' registry, answering every name with one executor class."""

    def __init__(self, executor) -> None:
        self.executor = executor

    def get(self, name: str):
        return self.executor


class CtrlCAfterFirst(LocalExecutor):
    """The local executor, with a Ctrl-C as the first result is recorded."""

    def run(self, games, on_result) -> None:
        def then_ctrl_c(result, trace) -> None:
            on_result(result, trace)
            raise KeyboardInterrupt

        super().run(games, then_ctrl_c)


class LosesTheLast(LocalExecutor):
    """The local executor, coming back without playing the last game (a lost task)."""

    def run(self, games, on_result) -> None:
        super().run(games[:-1], on_result)


def _console() -> tuple[Console, io.StringIO]:
    text = io.StringIO()
    return Console(file=text, force_terminal=True, width=160, color_system=None), text


def test_a_finished_run_says_finished_under_its_table(tmp_path: Path) -> None:
    out = tmp_path / "run"
    console, text = _console()
    assert run(_config(out, 1, progress=False), console) == 0
    assert _summary(out)["status"] == "finished" and len(_results(out)) == 1
    lines = text.getvalue().splitlines()
    # the table: titled with the run folder, its row named after the configuration, and the
    # split's size beside the games played
    assert str(out) in lines
    assert "│ LLM-DP (offline, prior, expected, n=3) │" in text.getvalue()
    assert "│ seed 1 · 1/200 games " in text.getvalue()
    assert lines[-1] == f"results: {out / 'results.jsonl'} (summary: summary.json)"


def test_ctrl_c_stops_the_run_resumably_and_summary_says_interrupted(tmp_path: Path,
                                                                      monkeypatch) -> None:
    out = tmp_path / "run"
    console, text = _console()
    monkeypatch.setattr(run_module, "EXECUTORS", _Registry(CtrlCAfterFirst))
    assert run(_config(out, 2, progress=False), console) == 130
    assert "interrupted: re-run the same command to resume" in text.getvalue()
    assert _summary(out)["status"] == "interrupted" and len(_results(out)) == 1
    monkeypatch.undo()
    assert run(_config(out, 2, progress=False), _console()[0]) == 0  # the resume plays the rest
    assert _summary(out)["status"] == "finished"
    assert len({r["game"] for r in _results(out)}) == len(_results(out)) == 2


def test_games_the_executor_did_not_play_leave_the_run_incomplete(tmp_path: Path,
                                                                  monkeypatch) -> None:
    out = tmp_path / "run"
    monkeypatch.setattr(run_module, "EXECUTORS", _Registry(LosesTheLast))
    run(_config(out, 2, progress=False), _console()[0])
    assert _summary(out)["status"] == "incomplete" and len(_results(out)) == 1


@pytest.mark.parametrize("progress", [True, False])
def test_a_terminal_shows_a_bar_or_with_no_progress_plain_lines(tmp_path: Path,
                                                                progress: bool) -> None:
    console, text = _console()
    assert run(_config(tmp_path / "run", 1, progress=progress), console) == 0
    shown = text.getvalue()
    line = "eval 1/1 (100%) · "  # the plain line, once the one game is done
    bar = "• 0:00:"  # the bar's elapsed-time column (the tables have no "•")
    if progress:
        assert bar in shown and "1/1" in shown and line not in shown
    else:
        assert line in shown and bar not in shown and "•" not in shown
