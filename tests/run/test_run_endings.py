"""How a run ends, as summary.json, the exit code and the console say it: finished, interrupted
by Ctrl-C (exit 130, and a re-run resumes), incomplete (the executor came back with games not
played); and what a terminal shows while it runs: a bar, or with --no-progress the plain lines.

Real games, the real agent in this process (one worker); where an ending needs an event, it is
put in front of the real executor, as a Ctrl-C or a lost task would come.
"""

from __future__ import annotations

import io
import json
import os
import re
import time
from pathlib import Path

import pytest
from rich.console import Console

import llmdp.run.run as run_module
from llmdp.config import RunConfig
from llmdp.run.executors.local import LocalExecutor
from llmdp.run.run import run
from tests.support.data import data_with_broken_games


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


def _console(colour: bool = False) -> tuple[Console, io.StringIO]:
    """A terminal's console whose lines are never wrapped, so that no assertion depends on
    how long the temporary folder's path is."""
    text = io.StringIO()
    return Console(file=text, force_terminal=True, width=160, soft_wrap=True,
                   color_system="standard" if colour else None), text


YELLOW, BOLD_RED, RESET = "\x1b[33m", "\x1b[1;31m", "\x1b[0m"


def test_a_finished_run_says_finished_under_its_table(tmp_path: Path) -> None:
    """(n=2: the table's row is named after the run's own configuration, not the defaults.)"""
    out = tmp_path / "run"
    console, text = _console()
    began = time.monotonic()
    assert run(_config(out, 1, progress=False, n=2), console) == 0
    wall = time.monotonic() - began
    summary = _summary(out)
    assert summary["status"] == "finished" and len(_results(out)) == 1
    # what only the run loop knows: the run, the split's size and the choice, its duration,
    # the data folder used and when it started (before the first episode ended)
    assert summary["run"] == str(out) and summary["label"] == "LLM-DP (offline, prior, " \
        "expected, n=2)"
    games = summary["games"]
    assert (games["split"], games["selected"], games["selection"]) == (200, 1, "spread")
    assert summary["wall_s"]["episodes"] <= summary["wall_s"]["run"] <= wall
    provenance = summary["provenance"]
    data = str(Path(os.environ["ALFWORLD_DATA"]).resolve())
    assert provenance["data"] == data == json.loads((out / "config.json").read_text())["data"]
    assert provenance["started_at"] <= provenance["ended_at"]
    lines = text.getvalue().splitlines()
    # the executor speaks through the run's console too (the language module's line)
    assert lines[0] == "language: offline rule-based goal translator (a stand-in for the LLM; " \
        "0 LLM tokens)"
    # the table: titled with the run folder, its row named after the configuration, and the
    # split's size beside the games played
    assert str(out) in lines
    assert "│ LLM-DP (offline, prior, expected, n=2) │" in text.getvalue()
    assert "│ seed 1 · 1/200 games " in text.getvalue()
    assert lines[-1] == f"results: {out / 'results.jsonl'} (summary: summary.json)"


def test_ctrl_c_stops_the_run_resumably_and_summary_says_interrupted(tmp_path: Path,
                                                                      monkeypatch) -> None:
    out = tmp_path / "run"
    console, text = _console()
    monkeypatch.setattr(run_module, "EXECUTORS", _Registry(CtrlCAfterFirst))
    console, text = _console(colour=True)
    assert run(_config(out, 2, progress=False), console) == 130
    assert f"{YELLOW}interrupted: re-run the same command to resume{RESET}" in text.getvalue()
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


def test_repeated_failures_stop_the_run_saying_why_and_what_next(tmp_path: Path) -> None:
    out = tmp_path / "run"
    console, text = _console(colour=True)
    config = _config(out, None, progress=False, data=str(data_with_broken_games(tmp_path, 2)),
                     max_consecutive_errors=2)
    assert run(config, console) == 1
    shown = text.getvalue()
    assert _summary(out)["status"] == "stopped" and len(_results(out)) == 2
    assert f"{BOLD_RED}llmdp: stopped after 2 episodes in a row failed with the same " in shown
    assert f"{YELLOW}fix the cause, then re-run the same command with --retry-errors " in shown
    plain = re.sub(r"\x1b\[[0-9;]*m", "", shown)
    assert ("fix the cause, then re-run the same command with --retry-errors (or "
            "--max-consecutive-errors 0 to never stop)") in plain


def test_a_failed_episode_ends_the_run_with_exit_1_and_the_hint(tmp_path: Path) -> None:
    out = tmp_path / "run"
    console, text = _console(colour=True)
    config = _config(out, None, progress=False, data=str(data_with_broken_games(tmp_path, 1)))
    assert run(config, console) == 1
    assert _summary(out)["status"] == "finished"
    assert (f"{YELLOW}1 episode failed (exception 1; reasons in results.jsonl): fix the cause, "
            "then re-run the same command with --retry-errors to play only those again"
            ) in text.getvalue()


def test_a_folder_name_with_brackets_is_printed_as_it_is(tmp_path: Path) -> None:
    out = tmp_path / "run [red]x[/red]"
    console, text = _console()
    assert run(_config(out, 1, progress=False), console) == 0
    assert f"results: {out / 'results.jsonl'} (summary: summary.json)" in text.getvalue()


def test_first_k_plays_the_splits_first_games_not_a_spread(tmp_path: Path) -> None:
    from llmdp.envs.alfworld.games import list_games

    out = tmp_path / "run"
    assert run(_config(out, None, progress=False, first=2), _console()[0]) == 0
    first_two = [g.name for g in list_games("valid_train")[:2]]
    assert sorted(r["game"] for r in _results(out)) == sorted(first_two)
    assert _summary(out)["games"]["selection"] == "first"


def test_a_cooking_run_plays_the_games_of_its_settings(tmp_path: Path) -> None:
    """The run loop hands the environment its settings (CookingWorld's preset) with the split
    and the data folder: the "small" games, not the default preset's."""
    from tests.envs.tw_cooking.small_games import data_root

    out = tmp_path / "run"
    config = RunConfig(out=str(out), env="tw-cooking", settings="small", split="seeds:1",
                       data=str(data_root()), workers=1, progress=False)
    assert run(config, _console()[0]) == 0
    (result,) = _results(out)
    assert result["game"] == "small/seed-1" and result["success"]
    assert _summary(out)["provenance"]["data"] == str(data_root())


def test_the_endpoint_is_checked_before_a_run_and_not_once_the_run_is_done(
        tmp_path: Path, monkeypatch) -> None:
    """A run that needs the LLM says what the endpoint check found (dimmed) before playing;
    re-run once every game is done, it plays nothing, so it asks nothing (the server is gone)."""
    from tests.support.openai_server import ScriptedOpenAIServer
    from tests.support.scripted_model import KnowingModel

    for name in ("OPENAI_API_KEY", "OPENAI_BASE_URL"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("NO_PROXY", "127.0.0.1,localhost")
    out = tmp_path / "run"
    with ScriptedOpenAIServer(handler=KnowingModel(seed=1)) as server:
        config = _config(out, 1, progress=False, language="llm", model="scripted",
                         base_url=server.url, no_cache=True)
        console, text = _console(colour=True)
        assert run(config, console) == 0
    assert "\x1b[2mLLM: " in text.getvalue() and "serves scripted" in text.getvalue()
    console, text = _console()
    assert run(config, console) == 0  # the server is down: a check would have failed
    assert "LLM: " not in text.getvalue() and len(_results(out)) == 1


def test_a_summary_that_cannot_be_written_fails_the_run_after_its_table(tmp_path: Path,
                                                                        capsys) -> None:
    out = tmp_path / "run"
    (out / "summary.json").mkdir(parents=True)  # a folder where the summary goes
    console, text = _console()
    assert run(_config(out, 1, progress=False), console) == 1
    assert len(_results(out)) == 1 and "Average accuracy" in text.getvalue()
    err = capsys.readouterr().err
    assert err == (f"llmdp: error: cannot write {out / 'summary.json'}: it is a folder; name a "
                   "file instead (the run stopped; re-run to resume)\n")
