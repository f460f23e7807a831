"""The paper's tables from the hand-made run folders, checked against figures worked out by hand.

The fixture outcomes (tests/report/fixtures/make_fixtures.py) per LLM-DP seed, two games per type:
  seed 1: all won but heat #2 (50 steps); won steps clean 10 12, cool 11 13, examine 8 9,
          heat 12, put 7 9, puttwo 15 17; 450 tokens per episode
  seed 2: clean #1 lost with an error (20 steps); clean 14, cool 11 11, examine 8 10,
          heat 12 14, put 7 11, puttwo 15 21; 460 tokens per episode
  seed 3: all won; clean 10 10, cool 13 13, examine 6 8, heat 12 12, put 9 9, puttwo 19 19;
          470 tokens per episode
ReAct, one seed: won clean #1 (25), cool 10 12, examine #1 (20), heat #1 (15), put 14 16,
  puttwo #1 (25); the rest lost, heat #2 with an error.
"""

from __future__ import annotations

import csv
import io
import json
import math
import re
from pathlib import Path

import pytest
from rich.console import Console

from llmdp.errors import LLMDPError
from llmdp.report.figures import config_label
from llmdp.report.tables import (
    ReportError,
    fmt_tokens,
    latex_escape,
    print_table,
    render,
    summarize,
)
from llmdp.run.records import EpisodeResult, read_results
from tests.report.conftest import LLMDP_RUNS, REACT_RUN

LLMDP = "LLM-DP (gpt-3.5-turbo-0613, random, n=3)"
REACT = "ReAct (gpt-3.5-turbo-0613)"
SQRT_1_12 = math.sqrt(1 / 12)  # sd of (1, 0.5, 1) and of (0.5, 1, 1)


def approx(value: float):
    return pytest.approx(value, rel=1e-9, abs=1e-12)


@pytest.fixture(scope="module")
def summary():
    return summarize([*LLMDP_RUNS, REACT_RUN])


def test_runs_that_differ_only_by_seed_share_a_row(summary) -> None:
    assert [row.label for row in summary.rows] == [LLMDP, REACT]
    llmdp, react = summary.rows
    assert llmdp.seeds == (1, 2, 3) and llmdp.seed_note == "seeds 1, 2, 3 · 12 games"
    assert react.seeds == (1,) and react.seed_note == "seed 1 · 12 games"
    assert summary.splits == ("valid_train",)


def test_success_is_mean_and_sd_over_seeds(summary) -> None:
    llmdp = summary.rows[0]
    for task_type in ("clean", "heat"):  # (1, 0.5, 1) and (0.5, 1, 1)
        assert llmdp.success[task_type].mean == approx(5 / 6)
        assert llmdp.success[task_type].sd == approx(SQRT_1_12)
    for task_type in ("cool", "examine", "put", "puttwo"):
        assert (llmdp.success[task_type].mean, llmdp.success[task_type].sd) == (1.0, 0.0)
    # overall: 11/12, 11/12, 12/12
    assert llmdp.success["overall"].mean == approx(34 / 36)
    assert llmdp.success["overall"].sd == approx(math.sqrt(3) / 36)
    assert llmdp.success["overall"].values == (11 / 12, 11 / 12, 1.0)


def test_steps_average_won_episodes_only(summary) -> None:
    llmdp = summary.rows[0]
    expected = {  # per-seed means over won episodes, then mean and sd across the three seeds
        "clean": (11, 14, 10),
        "cool": (12, 11, 13),
        "examine": (8.5, 9, 7),
        "heat": (12, 13, 12),  # seed 1's lost heat episode (50 steps) is not counted
        "put": (8, 9, 9),
        "puttwo": (16, 18, 19),
        "overall": (123 / 11, 134 / 11, 140 / 12),
    }
    sds = {"clean": math.sqrt(39 / 9), "cool": 1.0, "examine": math.sqrt(39 / 36),
           "heat": math.sqrt(1 / 3), "put": math.sqrt(1 / 3), "puttwo": math.sqrt(7 / 3)}
    for column, values in expected.items():
        stat = llmdp.steps[column]
        assert stat.values == tuple(approx(v) for v in values)
        assert stat.mean == approx(sum(values) / 3)
        if column in sds:
            assert stat.sd == approx(sds[column])
    assert llmdp.steps["overall"].mean == approx(1156 / 99)


def test_tokens_and_errors(summary) -> None:
    llmdp, react = summary.rows
    assert (llmdp.tokens.mean, llmdp.tokens.sd) == (approx(5520), approx(120))
    assert (llmdp.tokens_per_episode.mean, llmdp.tokens_per_episode.sd) == (approx(460), approx(10))
    assert llmdp.errors_total == 1 and llmdp.errors.mean == approx(1 / 3)
    react_tokens = sum(json.loads(line)["llm_tokens"]
                       for line in (REACT_RUN / "results.jsonl").read_text().splitlines())
    assert react.tokens.mean == react_tokens and react.tokens_per_episode.mean == react_tokens / 12
    assert react.errors_total == 1


def test_a_single_seed_has_no_sd(summary) -> None:
    react = summary.rows[1]
    assert react.success["overall"].mean == approx(8 / 12) and react.success["overall"].sd is None
    assert react.steps["overall"].mean == approx(137 / 8) and react.steps["overall"].sd is None
    assert [react.success[c].mean for c in ("clean", "cool", "examine", "heat", "put", "puttwo")] \
        == [0.5, 1.0, 0.5, 0.5, 1.0, 0.5]


def test_seeds_are_ordered_and_repeated_folders_count_once() -> None:
    third, first = LLMDP_RUNS[2], LLMDP_RUNS[0]
    summary = summarize([third, first, third, first / "results.jsonl"])
    assert len(summary.rows) == 1 and summary.rows[0].seeds == (1, 3)


def test_other_settings_make_other_rows(run_copy) -> None:
    no_fallback = run_copy(LLMDP_RUNS[0], "no-fallback")
    _edit_config(no_fallback, fallback=False)
    other_planner = run_copy(LLMDP_RUNS[1], "planner")
    _edit_config(other_planner, planner="<fd>")
    moved = run_copy(LLMDP_RUNS[2], "moved")
    _edit_config(moved, out="elsewhere", workers=4, data="/some/where")  # no effect on results
    summary = summarize([*LLMDP_RUNS, no_fallback, other_planner, moved])
    labels = [row.label for row in summary.rows]
    assert labels == [f"{LLMDP} [planner=bfsf]", "LLM-DP (gpt-3.5-turbo-0613, random, n=3, no "
                      "fallback)", f"{LLMDP} [planner=<fd>]"]
    assert summary.rows[0].seeds == (1, 2, 3)  # "moved" is seed 3 again: counted once
    (warning,) = summary.warnings
    assert f"{LLMDP_RUNS[2]} and {moved} are one configuration with one seed (3)" in warning


def test_labels_from_config() -> None:
    assert config_label({"agent": "llmdp", "language": "offline", "sampler": "random", "n": 3,
                         "selector": "shortest", "seed": 1}) == "LLM-DP (offline, random, n=3)"
    assert config_label({"agent": "react", "model": "gpt-4o"}) == "ReAct (gpt-4o)"
    assert config_label({"agent": "llmdp", "language": "llm", "model": "m", "sampler": "llm",
                         "selector": "likeliest", "n": 5}) == "LLM-DP (m, llm, likeliest, n=5)"
    assert config_label({}, fallback="folder") == "folder"


def test_missing_empty_or_broken_run_folders_say_what_to_do(tmp_path: Path, run_copy) -> None:
    with pytest.raises(ReportError, match="does not exist"):
        summarize([tmp_path / "nope"])
    (tmp_path / "empty").mkdir()
    with pytest.raises(ReportError, match="has no results.jsonl"):
        summarize([tmp_path / "empty"])
    (tmp_path / "empty" / "results.jsonl").write_text("")
    with pytest.raises(ReportError, match="holds no finished episode"):
        summarize([tmp_path / "empty"])
    broken = run_copy(LLMDP_RUNS[0], "broken")
    (broken / "config.json").write_text("{not json")
    with pytest.raises(ReportError, match="config.json is not valid JSON"):
        summarize([broken])
    with pytest.raises(ReportError, match="no run folder given"):
        summarize([])
    assert issubclass(ReportError, LLMDPError)


def test_a_line_cut_short_by_a_crash_is_left_out(run_copy) -> None:
    crashed = run_copy(LLMDP_RUNS[0], "crashed")
    with (crashed / "results.jsonl").open("a") as handle:
        handle.write('{"game": "valid_train/x", "task_type": "put", "succ')
    row = summarize([crashed]).rows[0]
    assert row.episodes.mean == 12 and row.success["overall"].mean == approx(11 / 12)


def test_markdown(summary) -> None:
    text = render(summary, "markdown")
    lines = [line for line in text.splitlines() if line.startswith("|")]
    assert lines[0].split(" | ")[1:8] == ["clean", "cool", "examine", "heat", "put", "puttwo",
                                          "overall ↑"]
    first = [cell.strip() for cell in lines[2].strip("|").split("|")]
    assert first[0] == f"{LLMDP} [seeds 1, 2, 3 · 12 games]"
    assert first[1:8] == ["0.83 ± 0.29", "1.00 ± 0.00", "1.00 ± 0.00", "0.83 ± 0.29",
                          "1.00 ± 0.00", "1.00 ± 0.00", "0.94 ± 0.05"]
    assert first[8:] == ["5.5k ± 120", "460 ± 10", "12 ± 0", "1"]
    react = [cell.strip() for cell in lines[3].strip("|").split("|")]
    assert react[1:8] == ["0.50", "1.00", "0.50", "0.50", "1.00", "0.50", "0.67"]
    length = [cell.strip() for cell in lines[6].strip("|").split("|")]
    assert length == [f"{LLMDP} [seeds 1, 2, 3 · 12 games]", "11.67 ± 2.08", "12.00 ± 1.00",
                      "8.17 ± 1.04", "12.33 ± 0.58", "8.67 ± 0.58", "17.67 ± 1.53", "11.68 ± 0.50"]
    assert "### Average accuracy" in text and "### Average episode length" in text


def test_csv_has_every_figure_as_a_number(summary) -> None:
    rows = list(csv.DictReader(io.StringIO(render(summary, "csv"))))
    assert [row["label"] for row in rows] == [LLMDP, REACT]
    llmdp, react = rows
    assert float(llmdp["success_overall"]) == pytest.approx(34 / 36, abs=1e-6)
    assert float(llmdp["success_overall_sd"]) == pytest.approx(math.sqrt(3) / 36, abs=1e-6)
    assert float(llmdp["steps_clean_sd"]) == pytest.approx(math.sqrt(39 / 9), abs=1e-5)
    assert (llmdp["llm_tokens"], llmdp["llm_tokens_sd"], llmdp["errors_total"]) == \
        ("5520", "120", "1")
    assert llmdp["seeds"] == "1 2 3"
    assert react["success_overall_sd"] == "" and float(react["steps_overall"]) == 17.125


def test_latex(summary) -> None:
    text = render(summary, "latex")
    assert text.count(r"\begin{tabular}") == 2 and text.count(r"\end{tabular}") == 2
    assert r"\begin{tabular}{lrrrrrr|r|rr|rr}" in text and r"\begin{tabular}{lrrrrrr|r}" in text
    rows = [line for line in text.splitlines() if line.startswith(("LLM-DP", "ReAct"))]
    assert len(rows) == 4
    for line, columns in zip(rows, (12, 12, 8, 8), strict=True):
        assert line.endswith(r"\\") and line.count(" & ") == columns - 1
    assert r"0.83 $\pm$ 0.29" in rows[0] and r"11.68 $\pm$ 0.50" in rows[2]
    assert text.count("{") == text.count("}")
    assert "valid\\_train" in text
    assert latex_escape("a_b & 50% #1 {x}") == r"a\_b \& 50\% \#1 \{x\}"


def test_rich(summary) -> None:
    text = render(summary, "rich")
    assert "Average accuracy" in text and "Average episode length" in text
    assert LLMDP in text and "seeds 1, 2, 3" in text and "± 0.29" in text and "17.12" in text
    assert "\x1b[" not in text  # plain text, for files


def test_unknown_format_is_an_error(summary) -> None:
    with pytest.raises(ReportError, match="unknown table format"):
        render(summary, "html")


def test_print_table_for_one_run_in_memory() -> None:
    results = read_results(LLMDP_RUNS[0] / "results.jsonl")
    buffer = io.StringIO()
    console = Console(file=buffer, width=220, color_system=None, force_terminal=True,
                      soft_wrap=True)  # wide
    print_table(results[:6], console, config={"agent": "llmdp", "language": "offline",
                                               "sampler": "random", "selector": "shortest", "n": 3},
                title="partial results (interrupted)")
    text = buffer.getvalue()
    assert "partial results (interrupted)" in text and "LLM-DP (offline, random, n=3)" in text
    # the first six games: clean 10 12, cool 11 13, examine 8 9 -> all won
    assert re.search(r"1\.00 +│ +1\.00 +│ +1\.00 +│ +— +│ +— +│ +— +│ +1\.00", text), text
    buffer.truncate(0)
    print_table([], console)
    assert "no finished episode yet" in buffer.getvalue()


def test_print_table_brackets_in_labels_are_text() -> None:
    buffer = io.StringIO()
    result = EpisodeResult(game="g", task_type="put", success=True, steps=4)
    print_table([result], Console(file=buffer, width=200, color_system=None, soft_wrap=True),
                config={"agent": "react", "model": "[bold]m[/bold]"})
    assert "ReAct ([bold]m[/bold])" in buffer.getvalue()


def test_token_counts_print_like_the_paper() -> None:
    assert [fmt_tokens(v) for v in (0, 340, 4_700, 67_000, 633_000, 9_160_000)] == \
        ["0", "340", "4.7k", "67k", "633k", "9.16M"]


def _edit_config(run: Path, **changes) -> None:
    path = run / "config.json"
    config = json.loads(path.read_text())
    config.update(changes)
    path.write_text(json.dumps(config))


def test_a_labelled_run_is_its_own_row_under_its_name(run_copy) -> None:
    named = run_copy(LLMDP_RUNS[0], "named")
    config = json.loads((named / "config.json").read_text())
    (named / "config.json").write_text(json.dumps({**config, "label": "LLM-DP on vLLM"}))
    summary = summarize([*LLMDP_RUNS, named])
    assert [row.label for row in summary.rows] == [LLMDP, "LLM-DP on vLLM"]
    assert summary.rows[0].seeds == (1, 2, 3) and summary.rows[1].seeds == (1,)
    assert config_label({"agent": "react", "model": "m", "label": "ReAct, local"}) == "ReAct, local"
