"""The `llmdp` command: bad input gives one clear line and a non-zero exit, never a traceback."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest


def run_cli(*args: str, env_data: str | None = None) -> subprocess.CompletedProcess:
    import os

    env = dict(os.environ)
    if env_data is not None:
        env["ALFWORLD_DATA"] = env_data
    return subprocess.run(
        [sys.executable, "-m", "llmdp.cli", *args], capture_output=True, text=True, env=env,
        timeout=120,
    )


@pytest.mark.parametrize(
    ("args", "expected"),
    [
        (("replay", "--split", "nope"), "unknown split 'nope'"),
        (("replay", "--data", "/nonexistent/alfworld"), "does not exist"),
    ],
)
def test_bad_input_is_one_line(args: tuple[str, ...], expected: str) -> None:
    result = run_cli(*args)
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and expected in lines[0] and lines[0].startswith("llmdp: error:")


def test_missing_data_env(tmp_path: Path) -> None:
    result = run_cli("replay", env_data=str(tmp_path / "none"))
    assert result.returncode == 2 and "alfworld-download" in result.stderr


def test_replay_wins_a_few_games() -> None:
    result = run_cli("replay", "--split", "valid_unseen", "--limit", "2")
    assert result.returncode == 0, result.stderr
    assert "won 2/2" in result.stdout
