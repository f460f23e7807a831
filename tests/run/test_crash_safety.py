"""Nothing is lost: kill -9 mid-run (proven: each kill cuts a live run that has recorded games)
then resume; Ctrl-C; a line cut short by a crash."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

from tests.support.held_goals import WAIT_S, HeldGoals
from tests.support.openai_server import ScriptedOpenAIServer
from tests.support.processes import (
    ctrl_c_delivered,
    kill_all,
    new_tag,
    survivors,
    tagged_env,
    wait_until,
)

GAMES = 8


def _cmd(out: Path, workers: int = 2, limit: int = GAMES) -> list[str]:
    return [sys.executable, "-m", "llmdp.cli", "eval", "--split", "valid_train", "--limit",
            str(limit), "--out", str(out), "--workers", str(workers), "--no-progress"]


def _games(out: Path) -> list[str]:
    path = out / "results.jsonl"
    if not path.exists():
        return []
    whole = path.read_bytes().split(b"\n")[:-1]  # a tail without its newline is cut short
    return [json.loads(line)["game"] for line in whole]


def _kill_once_it_has_recorded(out: Path, env: dict[str, str]) -> tuple[int, int, int]:
    """Start the run, wait until it recorded a game more than before (polling results.jsonl
    and the process) and kill -9 it then: (games before, games when killed, its exit code)."""
    before = len(_games(out))
    with ctrl_c_delivered():
        proc = subprocess.Popen(_cmd(out), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                env=env, start_new_session=True)
    try:
        wait_until(lambda: len(_games(out)) > before or proc.poll() is not None, 240)
        killed_at = len(_games(out))
        proc.send_signal(signal.SIGKILL)  # the parent only, as `kill -9 PID` does
        proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    return before, killed_at, proc.returncode


def test_kill9_mid_run_then_resume_records_each_episode_once(tmp_path: Path) -> None:
    out = tmp_path / "run"
    tag = new_tag()
    env = tagged_env(tag)
    try:
        for attempt in range(3):
            before, killed_at, code = _kill_once_it_has_recorded(out, env)
            # The kill must cut a run short: one that had already ended exits 0, not -9.
            assert code == -signal.SIGKILL, (
                f"kill {attempt + 1}: the run had ended (exit code {code}) before the kill "
                f"landed; it had recorded {killed_at} of {GAMES} games")
            assert before < killed_at < GAMES, (attempt, before, killed_at)
            lines = (out / "results.jsonl").read_bytes().split(b"\n")
            assert len(set(_games(out))) == len(_games(out)), "a game recorded twice"
            assert all(json.loads(line) for line in lines[:-1])  # whole lines, a cut tail at most
        done = subprocess.run(_cmd(out), capture_output=True, text=True, timeout=300, env=env)
        assert done.returncode == 0, done.stderr
        assert "resuming" in done.stdout and f"of {GAMES} games done" in done.stdout
        left = survivors(tag)
        assert not left, f"processes of the killed runs outlived them: {left}"
    finally:
        kill_all(tag)  # whatever a failure left behind
    games = _games(out)
    assert len(games) == GAMES and len(set(games)) == GAMES
    raw = (out / "results.jsonl").read_bytes()
    assert raw.endswith(b"\n")
    for line in raw.splitlines():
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
    # The third goal request waits: until it is answered that episode cannot end, so the
    # run is provably mid-episode (with one game recorded) when the Ctrl-C lands.
    out = tmp_path / "run"
    held = HeldGoals(held=1, skip=2)
    env = tagged_env(new_tag(), NO_PROXY="127.0.0.1,localhost", no_proxy="127.0.0.1,localhost")
    for name in ("OPENAI_API_KEY", "OPENAI_BASE_URL"):
        env.pop(name, None)
    with ScriptedOpenAIServer(handler=held, lifetime_s=WAIT_S) as server:
        with ctrl_c_delivered():
            proc = subprocess.Popen(
                [*_cmd(out), "--language", "llm", "--base-url", server.url, "--model",
                 "scripted", "--no-cache"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                text=True, env=env, start_new_session=True)
        try:
            mid_run = wait_until(lambda: (held.all_held.is_set() and _games(out))
                                 or proc.poll() is not None, WAIT_S)
            assert mid_run and proc.poll() is None, (
                f"the run ended (exit code {proc.poll()}) before it was mid-episode: "
                f"{proc.communicate(timeout=60)[1][-2000:]}")
            os.killpg(proc.pid, signal.SIGINT)  # the terminal sends SIGINT to the whole group
            held.released.set()
            stdout, stderr = proc.communicate(timeout=WAIT_S)
        finally:
            held.released.set()
            if proc.poll() is None:
                proc.kill()
                proc.communicate(timeout=60)
    assert proc.returncode == 130, stderr[-2000:]
    assert "Average accuracy" in stdout and "re-run the same command to resume" in stdout
    assert 1 <= len(_games(out)) < GAMES
    summary = json.loads((out / "summary.json").read_text())  # written on Ctrl-C too
    assert summary["status"] == "interrupted"
    assert summary["games"]["finished"] == len(_games(out))
    assert summary["games"]["selected"] == GAMES
