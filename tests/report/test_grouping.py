"""Honest grouping: runs are averaged as seeds only when they played the same games, and a run
over part of its split says so in every table."""

from __future__ import annotations

import json
from pathlib import Path

from llmdp.report.figures import summarize
from llmdp.report.tables import render
from tests.report.conftest import LLMDP_RUNS

LLMDP = "LLM-DP (gpt-3.5-turbo-0613, random, n=3)"


def keep_lines(run: Path, count: int, *, skip: int = 0) -> Path:
    """Keep ``count`` of the run's result lines (after ``skip``): a run over fewer games."""
    path = run / "results.jsonl"
    lines = path.read_text().splitlines()[skip:skip + count]
    path.write_text("".join(line + "\n" for line in lines))
    return run


def test_runs_over_different_games_are_separate_rows_with_a_warning(run_copy) -> None:
    twelve = run_copy(LLMDP_RUNS[0], "twelve")
    six = keep_lines(run_copy(LLMDP_RUNS[0], "six"), 6)  # the same configuration and seed
    summary = summarize([twelve, six])
    assert [row.label for row in summary.rows] == [f"{LLMDP} [games=12]",
                                                   f"{LLMDP} [games=6]"]
    assert [row.seeds for row in summary.rows] == [(1,), (1,)]  # not "seeds 1, 1"
    (warning,) = summary.warnings
    assert warning.startswith(f"{LLMDP}: runs of one configuration played different games")
    assert "twelve (12 games)" in warning and "six (6 games)" in warning
    assert "**Warning:**" in render(summary, "markdown") and "warning: " in render(summary)


def test_as_many_games_but_other_ones_are_not_seeds_either(run_copy) -> None:
    first = keep_lines(run_copy(LLMDP_RUNS[0], "first-half"), 6)
    second = keep_lines(run_copy(LLMDP_RUNS[1], "second-half"), 6, skip=6)
    summary = summarize([first, second])
    assert [row.label for row in summary.rows] == [f"{LLMDP} [first-half]",
                                                   f"{LLMDP} [second-half]"]
    assert len(summary.warnings) == 1


def test_seeds_over_the_same_games_still_share_a_row() -> None:
    summary = summarize(LLMDP_RUNS)
    assert len(summary.rows) == 1 and summary.rows[0].seeds == (1, 2, 3)
    assert summary.warnings == ()


def test_part_of_a_split_is_said_in_every_table_format() -> None:
    summary = summarize(LLMDP_RUNS)
    assert summary.rows[0].coverage == "12 games"
    for fmt in ("rich", "markdown", "latex"):
        assert "12 games" in render(summary, fmt), fmt
    assert render(summary, "csv").splitlines()[1].endswith(",12 games")


def test_a_whole_split_says_nothing_and_summary_json_gives_the_split_size(run_copy) -> None:
    run = run_copy(LLMDP_RUNS[0], "whole")
    (run / "summary.json").write_text(json.dumps({"games": {"split": 12}}))
    assert summarize([run]).rows[0].coverage is None
    (run / "summary.json").write_text(json.dumps({"games": {"split": 134}}))
    assert summarize([run]).rows[0].coverage == "12/134 games"
    (run / "summary.json").write_text("{not json")  # derived data: ignored when unreadable
    assert summarize([run]).rows[0].coverage == "12 games"


def test_the_html_report_carries_the_warning_and_the_coverage(run_copy) -> None:
    from llmdp.report.report import build_html

    twelve = run_copy(LLMDP_RUNS[0], "twelve")
    six = keep_lines(run_copy(LLMDP_RUNS[0], "six"), 6)
    html = build_html(summarize([twelve, six]))
    assert "warning: LLM-DP" in html and "6 games" in html


def test_a_copied_run_folder_is_counted_once_with_a_warning_naming_both(run_copy,
                                                                         capsys) -> None:
    """The same configuration and seed over the same games is one experiment twice, not two
    seeds: "seeds 1, 1" with sd 0.00 would claim a spread nobody measured."""
    from llmdp.cli import main as llmdp

    copy = run_copy(LLMDP_RUNS[0], "copy")
    summary = summarize([LLMDP_RUNS[0], copy, LLMDP_RUNS[1]])
    assert summarize([LLMDP_RUNS[0], run_copy(LLMDP_RUNS[0], "co\x1b]0;x\x07py")]).warnings[0] \
        .endswith("counted once (the first); for another seed run `llmdp eval --seed N`")
    assert "\x1b" not in summarize([LLMDP_RUNS[0], copy.with_name("co\x1b]0;x\x07py")]) \
        .warnings[0]
    (row,) = summary.rows
    assert row.seeds == (1, 2)
    assert summary.rows == summarize([LLMDP_RUNS[0], LLMDP_RUNS[1]]).rows
    (warning,) = summary.warnings
    assert f"{LLMDP_RUNS[0]} and {copy} are one configuration with one seed (1)" in warning
    assert "counted once" in warning
    assert llmdp(["report", str(LLMDP_RUNS[0]), str(copy), "--format", "csv"]) == 0
    said = capsys.readouterr()
    assert said.err.count("\n") == 1 and "counted once" in said.err and str(copy) in said.err


def test_labels_name_the_games_once_and_never_null(run_copy) -> None:
    # Two ALFWorld rows of one configuration over other games, and a CookingWorld row of the
    # same configuration: the labels tell all three apart without "games=null", and the
    # markdown name says the game count once.
    twelve = run_copy(LLMDP_RUNS[0], "twelve")
    six = keep_lines(run_copy(LLMDP_RUNS[0], "six"), 6)
    cooking = run_copy(LLMDP_RUNS[0], "cooking")
    config = json.loads((cooking / "config.json").read_text())
    (cooking / "config.json").write_text(json.dumps({**config, "env": "tw-cooking"}))
    summary = summarize([twelve, six, cooking])
    labels = [row.label for row in summary.rows]
    assert len(set(labels)) == 3 and not any("null" in label for label in labels)
    names = [line.split(" | ")[0] for line in render(summary, "markdown").splitlines()
             if line.startswith(f"| {LLMDP}")]
    assert names and all(name.count("games") == 1 for name in names), names
