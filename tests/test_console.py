"""Logs that grep: off a terminal no text line is hard-wrapped, whatever its length, while
tables still fit the console's width; a closed pipe costs the log, never the run."""

from __future__ import annotations

import io
import json
import os
import subprocess
import sys
from pathlib import Path

from rich.table import Table

from llmdp.console import LogConsole
from llmdp.run.run import say


def _piped() -> tuple[LogConsole, io.StringIO]:
    stream = io.StringIO()  # not a terminal: rich's width is 80 columns
    return LogConsole(file=stream), stream


def test_a_resume_line_with_a_long_run_folder_stays_on_one_line() -> None:
    for length in range(0, 200, 7):
        console, stream = _piped()
        folder = Path("/tmp") / ("x" * length) / "run"
        say(console, f"resuming {folder}: 3 of 8 games done")
        say(console, f"results: {folder / 'results.jsonl'} (summary: summary.json)")
        lines = stream.getvalue().splitlines()
        assert lines == [f"resuming {folder}: 3 of 8 games done",
                         f"results: {folder / 'results.jsonl'} (summary: summary.json)"]
        assert [line for line in lines if "of 8 games done" in line]  # grep finds it


def test_tables_still_fit_80_columns_off_a_terminal() -> None:
    console, stream = _piped()
    table = Table(title="a title " * 12)
    for name in ("model", "value"):
        table.add_column(name)
    table.add_row("a long label " * 10, "1.00")
    console.print(table)
    assert max(len(line) for line in stream.getvalue().splitlines()) <= 80


def test_a_terminal_wraps_as_rich_does() -> None:
    stream = io.StringIO()
    console = LogConsole(file=stream, force_terminal=True, width=40, color_system=None)
    console.print("word " * 20, markup=False)
    assert len(stream.getvalue().splitlines()) > 1


def test_a_closed_stdout_loses_the_log_not_the_run(tmp_path: Path) -> None:
    # `llmdp eval | head -3`: the reader is gone (here before the first line, so that every
    # line meets the closed pipe); the run plays on, writes summary.json and says it went well.
    read, write = os.pipe()
    os.close(read)
    out = tmp_path / "run"
    try:
        done = subprocess.run(
            [sys.executable, "-m", "llmdp.cli", "eval", "--split", "valid_train", "--limit", "2",
             "--workers", "1", "--out", str(out)],
            stdout=write, stderr=subprocess.PIPE, text=True, timeout=300)
    finally:
        os.close(write)
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr and "Exception ignored" not in done.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "finished" and summary["games"]["finished"] == 2
    assert all(not json.loads(line)["error"] for line in (out / "results.jsonl").open())


def test_a_console_whose_reader_left_prints_nothing_more() -> None:
    class Gone(io.StringIO):
        def write(self, text: str) -> int:
            raise BrokenPipeError(32, "Broken pipe")

    console = LogConsole(file=Gone())
    console.print("first")  # no exception, no exit
    console.print("second")
    assert console.quiet
