"""`llmdp bench planner` end to end on a few saved problems (speed itself is not asserted)."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from llmdp.bench.planner import main
from llmdp.errors import ConfigError
from tests.planners.planner_cases import SAVED_DIR

LINE = re.compile(r"^planner median_ms=[\d.]+ p95_ms=[\d.]+ cli_median_ms=[\d.]+ speedup=\d+$")


def test_bench_prints_every_path_and_ends_with_the_summary_line(tmp_path: Path, capsys) -> None:
    for stem in ("heat-01-early", "put-00-start", "unsolvable-one-of-two"):
        shutil.copy(SAVED_DIR / f"{stem}.pddl", tmp_path)
    code = main(["--problems", str(tmp_path), "--repeats", "1", "--cli-limit", "1"])
    printed = capsys.readouterr()
    out = printed.out.strip().splitlines()
    assert code == 0
    # Minutes of work show they are alive, on stderr: the table and its last line stay clean.
    progress = printed.err.splitlines()
    for phase in ("bfsf and bfsf-pddl problems 3/3", "PlannerPool(2) batches 1/1",
                  "cold CLI processes 1/1"):
        assert any(line.startswith(f"bench planner: {phase} (") for line in progress), progress
    assert LINE.match(out[-1]), out[-1]
    table = "\n".join(out)
    for label in ("bfsf (default", "PlannerPool(2)", "bfsf-pddl", "lapkt_cmd.py"):
        assert label in table


def test_bench_says_where_the_problems_are(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="no .pddl problems"):
        main(["--problems", str(tmp_path)])
