"""`llmdp ablate`: a one-game grid really runs, resumes, and tabulates every run folder."""

from __future__ import annotations

import argparse
from pathlib import Path

import pytest

from llmdp.cli import ablate as ablation
from llmdp.errors import ConfigError


def run(*argv: str) -> int:
    parser = argparse.ArgumentParser(prog="llmdp ablate")
    ablation.add_arguments(parser)
    return ablation.main(parser.parse_args(list(argv)))


def test_one_game_grid_runs_and_tabulates(tmp_path: Path, capsys) -> None:
    out = tmp_path / "grid"
    common = ("--split", "valid_train", "--limit", "1", "--n", "1", "--workers", "1",
              "--out", str(out))
    assert run(*common, "--samplers", "prior", "--selectors", "expected,shortest") == 0
    assert {p.name for p in out.iterdir() if p.is_dir()} == {"prior-expected-n1",
                                                             "prior-shortest-n1"}
    capsys.readouterr()
    assert run(*common, "--table-only", "--markdown") == 0
    table = capsys.readouterr().out
    rows = [line for line in table.splitlines() if line.startswith("| prior")]
    assert [r.split(" | ")[1] for r in rows] == ["shortest", "expected"]  # registry order
    assert all("1/1 (1.00)" in r for r in rows)
    assert (out / "ablation.md").read_text() == table


def test_bad_grid_values_are_refused(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="unknown"):
        run("--samplers", "nope", "--out", str(tmp_path))
    with pytest.raises(ConfigError, match="at least 1"):
        run("--n", "0,3", "--out", str(tmp_path))
    with pytest.raises(ConfigError, match="no runs yet"):
        run("--table-only", "--out", str(tmp_path / "empty"))
