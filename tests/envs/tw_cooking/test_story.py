"""A game file the Z-machine interpreter cannot run ends its episode, not the run (it would
exit the process: with --workers 1, the run's own)."""

from __future__ import annotations

import json
import random
import subprocess
import sys
from pathlib import Path

import pytest

from llmdp.envs.tw_cooking.settings import PRESETS
from llmdp.envs.tw_cooking.story import check_story
from llmdp.errors import DataError
from tests.envs.tw_cooking.small_games import copy_data, small_games

SLUG = PRESETS["small"].slug
DEADLINE_S = 300


def test_with_one_worker_a_random_bytes_game_is_an_episode_failure(tmp_path: Path) -> None:
    data = copy_data(tmp_path / "data")
    bad = data / SLUG / "seed-1" / "game.z8"  # played first: the run must go on to seed-2
    bad.write_bytes(random.Random(0).randbytes(bad.stat().st_size))
    out = tmp_path / "run"
    done = subprocess.run(
        [sys.executable, "-m", "llmdp.cli", "eval", "--env", "tw-cooking", "--settings", "small",
         "--split", "seeds:1-2", "--workers", "1", "--data", str(data), "--out", str(out),
         "--no-progress"], capture_output=True, text=True, timeout=DEADLINE_S)
    assert done.returncode == 1, done.stderr  # an episode failed; the run went on
    assert "Fatal error" not in done.stdout + done.stderr
    results = {r["game"]: r for r in map(json.loads, (out / "results.jsonl").open())}
    assert results["small/seed-2"]["success"] is True
    assert "not a whole Z-machine version 8 story" in results["small/seed-1"]["error"]
    assert json.loads((out / "summary.json").read_text())["episodes"]["overall"] == 2


def test_check_story(tmp_path: Path) -> None:
    check_story(small_games()[0].path)
    for content in (b"", b"\x08" * 10, random.Random(1).randbytes(5000),
                    b"\x05" + bytes(200)):
        path = tmp_path / "game.z8"
        path.write_bytes(content)
        with pytest.raises(DataError, match="generated again on next use"):
            check_story(path)
    with pytest.raises(DataError, match="not a Z-machine story file"):
        check_story(tmp_path)


def test_a_story_damaged_past_its_header_is_refused(tmp_path: Path) -> None:
    """A whole, well-headed story with one byte of its body changed: the header's checksum
    tells it before the interpreter runs into the damage mid-game."""
    story = bytearray(small_games()[0].path.read_bytes())
    story[len(story) // 2] ^= 0xFF
    path = tmp_path / "game.z8"
    path.write_bytes(bytes(story))
    with pytest.raises(DataError, match="damaged: its bytes do not add up to the checksum"):
        check_story(path)
