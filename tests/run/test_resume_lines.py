"""What a resumed run says on the console: how many games were already done, and how many
errored episodes `--retry-errors` plays again (a fresh run says neither)."""

from __future__ import annotations

import json
from pathlib import Path

from llmdp.cli import main as llmdp


def test_the_console_says_what_a_resume_keeps_and_retries(tmp_path: Path, capsys) -> None:
    out = tmp_path / "run"
    args = ["eval", "--split", "valid_train", "--workers", "1", "--no-progress", "--out", str(out)]
    assert llmdp([*args, "--limit", "2"]) == 0
    fresh = capsys.readouterr().out
    assert "resuming" not in fresh and "retrying" not in fresh
    folder = out
    assert llmdp([*args, "--limit", "3"]) == 0
    resumed = capsys.readouterr().out
    assert f"resuming {folder}: 2 of 3 games" in resumed
    assert "eval 3/3 (100%)" in resumed  # the progress counts the games done before the resume
    lines = (folder / "results.jsonl").read_text().splitlines()
    first = json.loads(lines[0])
    first.update(success=False, error="worker process died (exit code -9) during this episode")
    (folder / "results.jsonl").write_text("\n".join([json.dumps(first), *lines[1:]]) + "\n")
    assert llmdp([*args, "--limit", "3", "--retry-errors"]) == 0
    retried = capsys.readouterr().out
    assert "retrying 1 episode(s) that ended in an error" in retried
