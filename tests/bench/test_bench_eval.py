"""`llmdp bench eval` end to end on two games: every row, and the machine-readable last line."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path


def test_bench_eval_prints_its_table_and_the_summary_line(tmp_path: Path) -> None:
    out = subprocess.run(
        [sys.executable, "-m", "llmdp.cli", "bench", "eval", "--limit", "2", "--workers", "2"],
        check=True, capture_output=True, text=True, cwd=tmp_path, timeout=600,
    ).stdout
    for row in ("replay (TextWorld as shipped)", "replay (memoised engine)", "eval, 1 worker",
                "eval, 2 workers", "a repeat run", "translations read from disk"):
        assert row in out, row
    last = out.strip().splitlines()[-1]
    assert re.fullmatch(r"eval overhead=\d+\.\d{3} speedup=\d+\.\d{3} peak_rss_mb=\d+", last)
    assert not list(tmp_path.iterdir())  # its runs live in a temporary folder, not here


def test_a_replay_that_does_not_win_every_game_is_timed_not_a_failure(tmp_path) -> None:
    import subprocess
    import sys

    import pytest

    from llmdp.bench.eval import _run

    not_won = [sys.executable, "-c", "import sys; sys.exit(1)", "replay"]
    wall, _ = _run(not_won, tmp_path)  # a gold path past the step limit: exit 1, a result
    assert wall >= 0
    with pytest.raises(subprocess.CalledProcessError):
        _run([sys.executable, "-c", "import sys; sys.exit(2)", "replay"], tmp_path)
    with pytest.raises(subprocess.CalledProcessError):
        _run([sys.executable, "-c", "import sys; sys.exit(1)", "eval"], tmp_path)
