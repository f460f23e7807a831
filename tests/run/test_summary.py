"""summary.json in every run folder, config.json's resolved data folder, `report --format json`."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from llmdp.cli import main as llmdp
from llmdp.envs.alfworld.games import TASK_TYPES
from tests.report.conftest import LLMDP_RUNS, REACT_RUN


@pytest.fixture(scope="module")
def limited_run(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("runs") / "two"  # test_runner's games: translations cached
    code = llmdp(["eval", "--split", "valid_train", "--limit", "2", "--out", str(out),
                  "--workers", "1", "--no-progress"])
    assert code == 0
    return out


def test_summary_json_sums_up_the_run(limited_run: Path) -> None:
    summary = json.loads((limited_run / "summary.json").read_text())
    assert summary["format"] == "llmdp-summary/1" and summary["status"] == "finished"
    games = summary["games"]
    assert (games["split"], games["selected"], games["finished"]) == (200, 2, 2)
    assert games["selection"] == "spread" and games["hash"] == games["finished_hash"]
    assert games["hash"].startswith("sha256:")
    assert set(summary["success"]) == {*TASK_TYPES, "overall"}
    assert summary["episodes"] == {**{t: 0 for t in TASK_TYPES}, "clean": 1, "cool": 1,
                                   "overall": 2}  # spread: one game of each of two types
    assert summary["success"]["overall"] == summary["won"]["overall"] / 2
    assert summary["tokens"] == {"total": 0, "prompt": 0, "completion": 0, "reasoning": 0,
                                 "per_episode": 0.0}
    assert summary["goal_repairs"] == 0 and summary["cost"] is None  # no prices given
    assert summary["errors"] == {"total": 0, "failures": 0, "by_kind": {}}
    assert summary["wall_s"]["run"] >= summary["wall_s"]["episodes"] > 0
    assert summary["label"] == "LLM-DP (offline, prior, expected, n=3)"
    assert summary["score"] is None  # ALFWorld keeps no score


def test_summary_json_says_where_the_numbers_came_from(limited_run: Path) -> None:
    provenance = json.loads((limited_run / "summary.json").read_text())["provenance"]
    data = str(Path(os.environ["ALFWORLD_DATA"]).resolve())
    assert provenance["data"] == data and provenance["split"] == "valid_train"
    assert set(provenance["versions"]) >= {"python", "llmdp", "alfworld", "textworld", "lapkt",
                                           "openai"}
    assert all(provenance["versions"][name] for name in ("python", "alfworld", "lapkt"))
    assert len(provenance["git"]["commit"]) == 40  # the tests run from a checkout
    assert provenance["host"]["cpus"] == os.cpu_count()
    assert provenance["started_at"] <= provenance["ended_at"]
    assert provenance["ended_at"].endswith("+00:00")
    assert json.loads((limited_run / "config.json").read_text())["data"] == data


def test_the_closing_table_fits_80_columns_and_says_it_covers_part_of_the_split(
        limited_run: Path, capsys) -> None:
    assert llmdp(["eval", "--split", "valid_train", "--limit", "2", "--out", str(limited_run),
                  "--workers", "1", "--no-progress"]) == 0  # resumed: nothing left to play
    out = capsys.readouterr().out
    assert "#1 LLM-DP (offline, prior, expected, n=3) · seed 1 · 2/200 games" in out
    lines = out.splitlines()
    tables = [line for line in lines if line.startswith(" ") or "─" in line]  # rich's cells
    assert tables and max(len(line) for line in tables) <= 80 and "…" not in out
    # Log lines are never wrapped (they may pass 80 columns): each greps whole.
    assert f"results: {limited_run / 'results.jsonl'} (summary: summary.json)" in lines


def test_report_format_json_gives_rows_and_each_runs_summary(limited_run: Path, tmp_path: Path,
                                                             capsys) -> None:
    assert llmdp(["report", *map(str, LLMDP_RUNS), str(REACT_RUN), str(limited_run),
                  "--format", "json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["format"] == "llmdp-report/1" and report["task_types"] == list(TASK_TYPES)
    llmdp_row, react_row, two = report["rows"]
    assert llmdp_row["seeds"] == [1, 2, 3] and llmdp_row["coverage"] == "12 games"
    assert llmdp_row["success"]["overall"]["values"] == [11 / 12, 11 / 12, 1.0]
    assert [run["seed"] for run in llmdp_row["runs"]] == [1, 2, 3]
    assert llmdp_row["runs"][1]["errors"]["by_kind"] == {"no plan": 1}
    assert react_row["runs"][0]["errors"] == {"total": 1, "failures": 1, "by_kind": {"llm": 1}}
    assert llmdp_row["runs"][0]["provenance"] is None  # the fixtures predate summary.json
    assert two["runs"][0]["provenance"]["split"] == "valid_train"  # from its summary.json
    assert llmdp(["report", str(limited_run), "--out", str(tmp_path / "r.json")]) == 0
    assert json.loads((tmp_path / "r.json").read_text())["rows"][0]["coverage"] == "2/200 games"


def test_the_mean_score_is_over_the_episodes_that_report_one() -> None:
    from llmdp.run.records import EpisodeResult
    from llmdp.run.summary import mean_scores

    def result(task_type: str, score: float | None) -> EpisodeResult:
        return EpisodeResult(game=f"{task_type}-{score}", task_type=task_type, success=False,
                             steps=1, score=score)

    results = [result("1-1", 100), result("1-1", 50), result("4-1", -100), result("4-1", None)]
    assert mean_scores(results, ["1-1", "4-1", "5-1"]) == {
        "1-1": 75.0, "4-1": -100.0, "5-1": None, "overall": 16.67}
    assert mean_scores([result("put", None)], ["put"]) is None


def test_the_best_score_reached_is_averaged_beside_the_final_one() -> None:
    from llmdp.run.records import EpisodeResult
    from llmdp.run.summary import mean_scores

    failed = EpisodeResult(game="a", task_type="1-1", success=False, steps=9, score=-100,
                           best_score=50)
    won = EpisodeResult(game="b", task_type="1-1", success=True, steps=9, score=100,
                        best_score=100)
    assert mean_scores([failed, won], ["1-1"]) == {"1-1": 0.0, "overall": 0.0}
    assert mean_scores([failed, won], ["1-1"], "best_score") == {"1-1": 75.0, "overall": 75.0}
