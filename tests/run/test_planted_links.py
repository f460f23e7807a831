"""A run folder's files as planted links, pipes, devices or huge files: eval and report refuse
in one line naming the file and the fix, never write through a link, never hang."""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
from collections.abc import Iterator
from pathlib import Path

import pytest

from llmdp.cli import main as llmdp

EVAL = ["eval", "--split", "valid_train", "--limit", "1", "--workers", "1", "--no-progress"]
DEADLINE_S = 60


class DeadlinePassed(BaseException):
    """A test outlived its deadline (a BaseException: nothing under test may catch it)."""


@contextlib.contextmanager
def deadline(seconds: float = DEADLINE_S) -> Iterator[None]:
    """Fail (not hang) when the block outlives ``seconds``: a read of a pipe would block."""

    def expire(signum, frame):  # not an OSError, which the CLI would report as exit 2
        raise DeadlinePassed(f"still running after {seconds} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


@pytest.fixture(scope="module")
def finished(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("runs") / "done"
    with deadline():
        assert llmdp([*EVAL, "--out", str(out)]) == 0
    return out


@pytest.fixture
def run(finished: Path, tmp_path: Path) -> Path:
    copy = tmp_path / "run"
    shutil.copytree(finished, copy)
    return copy


def _snapshot(path: Path) -> dict[str, tuple[bytes, int]]:
    files = [path] if path.is_file() else sorted(p for p in path.rglob("*") if p.is_file())
    return {str(p): (p.read_bytes(), p.stat().st_mtime_ns) for p in files}


def _refused(capsys, name: str) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert name in err and "choose another --out" in err, err
    return err


@pytest.mark.parametrize("name", [".lock", "results.jsonl", "summary.json", "config.json"])
def test_eval_refuses_a_planted_file_link_and_writes_nothing_through_it(
        run: Path, tmp_path: Path, name: str, capsys) -> None:
    victim = tmp_path / "victim.txt"
    victim.write_bytes((run / "results.jsonl").read_bytes() + b"not a result\n")
    before = _snapshot(victim)
    (run / name).unlink(missing_ok=True)
    (run / name).symlink_to(victim)
    with deadline():
        assert llmdp([*EVAL, "--limit", "2", "--out", str(run)]) == 2
    err = _refused(capsys, name)
    assert "symbolic link" in err
    assert _snapshot(victim) == before and (run / name).is_symlink()


def test_eval_refuses_a_planted_traces_link(run: Path, tmp_path: Path, capsys) -> None:
    elsewhere = tmp_path / "elsewhere"
    shutil.move(run / "traces", elsewhere)
    (run / "traces").symlink_to(elsewhere)
    before = _snapshot(elsewhere)
    with deadline():
        assert llmdp([*EVAL, "--limit", "2", "--out", str(run)]) == 2
    _refused(capsys, "traces")
    assert _snapshot(elsewhere) == before


def test_eval_refuses_a_planted_trace_file_link(run: Path, tmp_path: Path, capsys) -> None:
    victim = tmp_path / "victim.txt"
    victim.write_text("mine\n")
    (run / "traces" / "some-game.jsonl").symlink_to(victim)
    with deadline():
        assert llmdp([*EVAL, "--limit", "2", "--out", str(run)]) == 2
    _refused(capsys, "some-game.jsonl")
    assert victim.read_text() == "mine\n"


@pytest.mark.parametrize("name", ["config.json", "summary.json"])
@pytest.mark.parametrize("kind", ["fifo", "dev-zero", "huge"])
def test_special_files_are_refused_by_eval_and_report_without_hanging(
        run: Path, name: str, kind: str, capsys) -> None:
    path = run / name
    path.unlink(missing_ok=True)
    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "dev-zero":
        path.symlink_to("/dev/zero")
    else:
        with open(path, "wb") as handle:  # sparse: takes no disk
            handle.truncate(1 << 30)
    with deadline():
        assert llmdp(["report", str(run)]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and name in err and "Traceback" not in err, err
        if kind == "huge" and name == "summary.json":  # a regular file eval only replaces
            assert llmdp([*EVAL, "--limit", "2", "--out", str(run)]) == 0
            assert path.stat().st_size < 1 << 20
            return
        assert llmdp([*EVAL, "--limit", "2", "--out", str(run)]) == 2
        _refused(capsys, name)
