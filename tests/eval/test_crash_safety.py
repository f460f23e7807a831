"""Nothing is lost: kill -9 at random moments then resume; Ctrl-C; a line cut short by a crash."""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

GAMES = 6


def _cmd(out: Path, workers: int = 2, limit: int = GAMES) -> list[str]:
    return [sys.executable, "-m", "llmdp.cli", "eval", "--split", "valid_train", "--limit",
            str(limit), "--out", str(out), "--workers", str(workers), "--no-progress"]


def _games(out: Path) -> list[str]:
    path = out / "results.jsonl"
    if not path.exists():
        return []
    lines = path.read_text().splitlines()
    return [json.loads(line)["game"] for line in lines if line.endswith("}")]


def test_kill9_at_random_moments_then_resume_records_each_episode_once(tmp_path: Path) -> None:
    out = tmp_path / "run"
    rng = random.Random(7)
    try:
        for _ in range(3):
            proc = subprocess.Popen(_cmd(out), stdout=subprocess.DEVNULL,
                                    stderr=subprocess.DEVNULL, start_new_session=True)
            time.sleep(rng.uniform(3.0, 9.0))
            proc.send_signal(signal.SIGKILL)  # the parent only, as `kill -9 PID` does
            proc.wait()
        done = subprocess.run(_cmd(out), capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
    finally:
        with _ignore():
            os.killpg(proc.pid, signal.SIGKILL)  # any orphan left behind by the test's kills
    games = _games(out)
    assert len(games) == GAMES and len(set(games)) == GAMES
    for line in (out / "results.jsonl").read_text().splitlines():
        json.loads(line)  # every line whole


def test_truncated_last_line_is_repaired_on_resume(tmp_path: Path) -> None:
    out = tmp_path / "run"
    subprocess.run(_cmd(out, workers=1, limit=2), check=True, capture_output=True, timeout=300)
    path = out / "results.jsonl"
    first = path.read_text().splitlines()
    path.write_text(first[0] + "\n" + first[1][: len(first[1]) // 2])  # a crash mid-write
    done = subprocess.run(_cmd(out, workers=1, limit=2), capture_output=True, text=True,
                          timeout=300)
    assert done.returncode == 0, done.stderr
    assert "repaired" in done.stdout
    lines = path.read_text().splitlines()
    assert lines[0] == first[0] and len(lines) == 2
    assert json.loads(lines[1])["game"] == json.loads(first[1])["game"]


def test_ctrl_c_stops_with_the_partial_table(tmp_path: Path) -> None:
    out = tmp_path / "run"
    proc = subprocess.Popen(_cmd(out), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, start_new_session=True)
    deadline = time.monotonic() + 120
    while not _games(out) and time.monotonic() < deadline:
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGINT)  # the terminal sends SIGINT to the whole group
    stdout, _ = proc.communicate(timeout=60)
    assert proc.returncode == 130
    assert "Average accuracy" in stdout and "re-run the same command to resume" in stdout
    assert 1 <= len(_games(out)) <= GAMES
    summary = json.loads((out / "summary.json").read_text())  # written on Ctrl-C too
    assert summary["status"] == "interrupted"
    assert summary["games"]["finished"] == len(_games(out)) and summary["games"]["selected"] == 6


class _ignore:
    def __enter__(self) -> None:
        return None

    def __exit__(self, *exc) -> bool:
        return True
