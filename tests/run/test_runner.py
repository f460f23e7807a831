"""`llmdp eval` end to end on real games: results, resume, seeds, containment, parallel workers."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from llmdp.cli import main as llmdp
from llmdp.envs.alfworld.games import list_games
from llmdp.run.run_folder import RunFolder
from tests.support.data import data_with_broken_games

SPLIT = ["--split", "valid_train"]


def _lines(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]


def _comparable(records: list[dict]) -> list[dict]:
    drop = {"wall_s", "planner_s"}
    return sorted(({k: v for k, v in r.items() if k not in drop} for r in records),
                  key=lambda r: r["game"])


@pytest.fixture(scope="module")
def first_run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("runs") / "a"
    assert llmdp(["eval", *SPLIT, "--limit", "2", "--out", str(out), "--workers", "1",
                  "--no-progress"]) == 0
    return out


def test_results_lines_and_config(first_run: Path) -> None:
    records = _lines(first_run)
    assert len(records) == 2
    for record in records:
        assert {"game", "task_type", "success", "steps", "llm_tokens", "planner_calls", "wall_s",
                "error"} <= set(record)
        assert record["game"].startswith("valid_train/")
        assert RunFolder(first_run).trace(record["game"]).exists()
    config = json.loads((first_run / "config.json").read_text())
    assert config["sampler"] == "prior" and config["selector"] == "expected"
    assert config["n"] == 3 and config["seed"] == 1


def test_resume_skips_finished_games(first_run: Path, tmp_path: Path) -> None:
    out = tmp_path / "resumed"
    out.mkdir()
    for name in ("results.jsonl", "config.json"):
        (out / name).write_text((first_run / name).read_text())
    before = _lines(out)
    assert llmdp(["eval", *SPLIT, "--limit", "3", "--out", str(out), "--workers", "1",
                  "--no-progress"]) == 0
    after = _lines(out)
    assert after[:2] == before  # untouched, not replayed
    assert len(after) == 3 and len({r["game"] for r in after}) == 3


def test_same_seed_same_results_and_parallel_equals_sequential(first_run: Path,
                                                               tmp_path: Path) -> None:
    out = tmp_path / "parallel"
    assert llmdp(["eval", *SPLIT, "--limit", "2", "--out", str(out), "--workers", "2",
                  "--no-progress"]) == 0
    assert _comparable(_lines(out)) == _comparable(_lines(first_run))


def test_other_configuration_is_refused(first_run: Path, capsys) -> None:
    code = llmdp(["eval", *SPLIT, "--limit", "2", "--out", str(first_run), "--n", "5",
                  "--workers", "1", "--no-progress"])
    assert code == 2
    assert "another configuration" in capsys.readouterr().err


@pytest.mark.parametrize("selection", [["--limit", "1"], ["--first", "2"]])
def test_a_smaller_selection_never_rewrites_the_folder(first_run: Path, selection: list[str],
                                                       capsys) -> None:
    kept = {name: (first_run / name).read_bytes()
            for name in ("config.json", "summary.json", "results.jsonl")}
    code = llmdp(["eval", *SPLIT, *selection, "--out", str(first_run), "--workers", "1",
                  "--no-progress"])
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "choose another --out" in err[0] and str(first_run) in err[0]
    assert "holds results of 2 games" in err[0]
    assert {name: (first_run / name).read_bytes() for name in kept} == kept


def test_a_broken_game_is_recorded_and_the_run_goes_on(tmp_path: Path) -> None:
    games = list_games("valid_train")[:2]
    data = data_with_broken_games(tmp_path, 1)
    out = tmp_path / "run"
    assert llmdp(["eval", *SPLIT, "--data", str(data), "--out", str(out), "--workers", "1",
                  "--no-progress"]) == 1  # played on, but an episode failed
    records = {r["game"]: r for r in _lines(out)}
    assert "is not valid JSON" in records[games[0].name]["error"]
    assert records[games[1].name]["error"] is None and records[games[1].name]["success"]


def test_bad_options_are_clear(capsys, tmp_path: Path) -> None:
    for args, expected in (
        (["--n", "0"], "--n must be at least 1"),
        (["--workers", "-1"], "--workers must be at least 1"),
        (["--out", "/proc/llmdp-cannot-write"], "cannot write to run folder"),
    ):
        assert llmdp(["eval", *SPLIT, "--limit", "1", *args]) == 2
        assert expected in capsys.readouterr().err
    assert not os.path.exists("/proc/llmdp-cannot-write")
