"""The memoised TextWorld (envs.textgen_cache, translate_cache) says exactly what TextWorld says."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path


def _trace(data_dir: Path, *extra: str, translations: Path | None = None) -> list[dict]:
    cmd = [sys.executable, "-m", "tests.support.engine_trace", "--split", "valid_unseen",
           "--data", str(data_dir), "--per-type", "1", *extra]
    env = {**os.environ, **({"LLMDP_TRANSLATIONS": str(translations)} if translations else {})}
    out = subprocess.run(cmd, check=True, capture_output=True, text=True, env=env, timeout=600,
                         cwd=Path(__file__).resolve().parents[3]).stdout
    return [json.loads(line) for line in out.splitlines()]


def test_every_observation_and_admissible_command_is_unchanged(data_dir: Path,
                                                               tmp_path: Path) -> None:
    shipped = _trace(data_dir, "--as-shipped", translations=tmp_path / "unused")
    assert not (tmp_path / "unused").exists()  # as shipped: nothing memoised, nothing written
    cold = _trace(data_dir, translations=tmp_path / "t")
    assert len(list((tmp_path / "t").glob("*/*.pickle.z"))) == 6  # one translation per game
    warm = _trace(data_dir, translations=tmp_path / "t")  # translations read back from disk
    assert len(shipped) == 6  # one game of each task type
    assert any(row[-1] for game in cold for row in game["rows"])  # the walkthroughs are won
    for slow_game, cold_game, warm_game in zip(shipped, cold, warm, strict=True):
        assert cold_game == slow_game, slow_game["game"]
        assert warm_game == slow_game, slow_game["game"]


def test_install_is_idempotent_and_memoises() -> None:
    from llmdp.envs.alfworld import textgen_cache

    assert textgen_cache.install() and textgen_cache.install()
    import textworld.envs.pddl.textgen as textgen

    first = textgen._parse_and_convert("You open the {r.name}.", rule_name="symbols")
    hits = textgen_cache.stats["hits"]
    second = textgen._parse_and_convert("You open the {r.name}.", rule_name="symbols")
    assert textgen_cache.stats["hits"] == hits + 1
    assert [repr(s) for s in first] == [repr(s) for s in second]
    assert first[0] is not second[0]  # each caller gets its own symbols to bind a context to
