"""The memoised TextWorld (envs.textgen_cache, translate_cache) says exactly what TextWorld says."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path


def _trace(data_dir: Path, *extra: str) -> list[dict]:
    cmd = [sys.executable, "-m", "tests.support.engine_trace", "--split", "valid_unseen",
           "--data", str(data_dir), "--per-type", "1", *extra]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True,
                         cwd=Path(__file__).resolve().parents[2]).stdout
    return [json.loads(line) for line in out.splitlines()]


def test_every_observation_and_admissible_command_is_unchanged(data_dir: Path) -> None:
    shipped = _trace(data_dir, "--as-shipped")
    fast = _trace(data_dir)
    assert len(shipped) == 6  # one game of each task type
    assert any(row[-1] for game in fast for row in game["rows"])  # the walkthroughs are won
    for slow_game, fast_game in zip(shipped, fast, strict=True):
        assert fast_game == slow_game, slow_game["game"]


def test_install_is_idempotent_and_memoises() -> None:
    from llmdp.envs import textgen_cache

    assert textgen_cache.install() and textgen_cache.install()
    import textworld.envs.pddl.textgen as textgen

    first = textgen._parse_and_convert("You open the {r.name}.", rule_name="symbols")
    hits = textgen_cache.stats["hits"]
    second = textgen._parse_and_convert("You open the {r.name}.", rule_name="symbols")
    assert textgen_cache.stats["hits"] == hits + 1
    assert [repr(s) for s in first] == [repr(s) for s in second]
    assert first[0] is not second[0]  # each caller gets its own symbols to bind a context to
