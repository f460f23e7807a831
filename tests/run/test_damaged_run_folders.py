"""Damaged run folders, a second eval on one --out, a full disk: a repair or one clear line,
never a traceback, a doubled result or a stray temporary file."""

from __future__ import annotations

import errno
import json
import os
import shutil
from pathlib import Path

import pytest

from llmdp.cli import main as llmdp
from llmdp.episode import MAX_NAME_BYTES, trace_file_name
from llmdp.run.records import EpisodeResult
from llmdp.run.run_folder import RunFolder

EVAL = ["eval", "--split", "valid_train", "--limit", "2", "--workers", "1", "--no-progress"]


@pytest.fixture(scope="module")
def finished(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("runs") / "done"
    assert llmdp([*EVAL, "--out", str(out)]) == 0
    return out


@pytest.fixture
def run(finished: Path, tmp_path: Path) -> Path:
    copy = tmp_path / "run"
    shutil.copytree(finished, copy)
    return copy


def _lines(run: Path) -> list[dict]:
    return [json.loads(line) for line in (run / "results.jsonl").read_text().splitlines()]


def _one_error_line(capsys, *words: str) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert all(word in err for word in words), err
    return err


def test_a_second_eval_on_the_same_out_stops_at_once(run: Path, capsys) -> None:
    before = (run / "results.jsonl").read_bytes()
    with RunFolder(run).lock():  # the first eval, still running
        assert llmdp([*EVAL, "--out", str(run)]) == 2
    _one_error_line(capsys, "in use by another llmdp eval", "choose another --out")
    assert (run / "results.jsonl").read_bytes() == before
    assert llmdp([*EVAL, "--out", str(run)]) == 0  # the lock went with its holder


def test_resume_drops_duplicates_and_replays_nothing(run: Path, capsys) -> None:
    lines = (run / "results.jsonl").read_text().splitlines()
    (run / "results.jsonl").write_text("\n".join([*lines, *lines]) + "\n")  # two evals at once
    assert llmdp([*EVAL, "--out", str(run)]) == 0
    said = "".join(capsys.readouterr().out.split())  # as wrapped at any width
    assert "".join((f"repaired {run / 'results.jsonl'}: dropped 2 damaged or duplicate line(s); "
                    "their games are played again").split()) in said
    assert (run / "results.jsonl").read_text().splitlines() == lines


DAMAGED_LINES = [
    b"[1, 2]", b'"a string"', b"null", b"{not json", b"\xff\xfe not utf-8",
    b'{"game": 5, "task_type": "put", "success": true, "steps": 3}',
    b'{"game": "g", "task_type": "put", "success": "yes", "steps": 3}',
    b'{"game": "g", "task_type": "put", "success": true, "steps": -1}',
    b'{"game": "g", "task_type": "put", "success": true, "steps": 1, "wall_s": NaN}',
    b'{"game": "g", "task_type": "put", "success": true, "steps": 1, "extra": []}',
    b"[" * 100_000,
]


def test_damaged_result_lines_are_repaired_by_eval_and_skipped_by_report(run: Path,
                                                                         capsys) -> None:
    good = (run / "results.jsonl").read_bytes()
    (run / "results.jsonl").write_bytes(good + b"\n".join(DAMAGED_LINES) + b"\n")
    assert llmdp(["report", str(run), "--format", "csv"]) == 0
    assert f"left out {len(DAMAGED_LINES)} damaged" in capsys.readouterr().err
    assert llmdp([*EVAL, "--out", str(run)]) == 0
    assert f"dropped {len(DAMAGED_LINES)} damaged" in capsys.readouterr().out
    assert (run / "results.jsonl").read_bytes() == good


@pytest.mark.parametrize(("content", "words"), [
    (b"null", "holds null, not a JSON object"),
    (b"[1, 2]", "holds list, not a JSON object"),
    (b"\xff\xfe{}", "not UTF-8"),
    (b'{"seed": "one"}', "seed is \"one\""),
    (b'{"n": 1e999}', "n is"),
    (b"{" * 100_000, "not valid JSON"),
    (None, "is a folder"),
])
def test_a_damaged_config_is_one_line_in_eval_and_report(run: Path, capsys, content,
                                                          words) -> None:
    config = run / "config.json"
    config.unlink()
    if content is None:
        config.mkdir()
    else:
        config.write_bytes(content)
    assert llmdp([*EVAL, "--out", str(run)]) == 2
    _one_error_line(capsys, words)
    assert llmdp(["report", str(run)]) == 2
    _one_error_line(capsys, words)


@pytest.mark.parametrize("code", [errno.ENOSPC, errno.EROFS])
def test_a_full_or_read_only_disk_ends_the_run_with_the_table(tmp_path: Path, monkeypatch,
                                                              capsys, code) -> None:
    from llmdp import files

    real = files._write_all
    writes = {"n": 0}

    def failing(fd: int, data: bytes) -> None:
        writes["n"] += 1
        if writes["n"] > 3:  # config.json, then the first game's trace and line; then full
            raise OSError(code, os.strerror(code))
        real(fd, data)

    monkeypatch.setattr(files, "_write_all", failing)
    out = tmp_path / "run"
    assert llmdp([*EVAL, "--out", str(out)]) == 1
    printed = capsys.readouterr()
    assert "Average accuracy" in printed.out  # the partial table
    assert printed.err.count("\n") == 1 and os.strerror(code) in printed.err
    assert len(_lines(out)) == 1
    assert not list(out.rglob("*.tmp")), "a temporary file outlived the failure"


def test_trace_names_are_unique_bounded_and_the_report_reads_old_ones(tmp_path: Path) -> None:
    assert trace_file_name("a/b") != trace_file_name("a__b")
    long = "valid_train/" + "x" * 300 + "/trial_é" * 20
    assert len(trace_file_name(long).encode()) <= MAX_NAME_BYTES
    folder = RunFolder(tmp_path / "run")
    result = EpisodeResult(game=long, task_type="put", success=True, steps=1)
    folder.record(result, [{"kind": "episode", "game": long}])  # a 255-byte name: no OSError
    assert folder.existing_trace(long) == folder.trace(long)
    old = folder.path / "traces" / "valid_train__old__trial_1.jsonl"
    old.write_text('{"kind": "episode"}\n')
    assert folder.existing_trace("valid_train/old/trial_1") == old
