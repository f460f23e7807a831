"""The per-task table beside published agents: figures from hand-made ScienceWorld runs
(`test_task_groups`' two seeds), the shipped anchors file, and files damaged on purpose.

Worked by hand from those runs: seed 1 scores 1-1 75, 1-3 100, 4-1 100, 4-2 -100 (mean of
the 4 tasks 43.75); seed 2 scores 100 on each (mean 100). Actions per episode: 1-1 60 and 40
(mean 50), 4-2 5 and 8 (6.5).
"""

from __future__ import annotations

import io
import json
import statistics
from pathlib import Path

import pytest
from rich.console import Console

from llmdp.errors import DataError
from llmdp.registry import ENVIRONMENTS
from llmdp.report.anchors import Anchor, anchor_table, read_anchors, summary_anchors
from llmdp.report.tables import print_summary, render, summarize
from tests.report.conftest import LLMDP_RUNS
from tests.report.test_task_groups import SEED_1, SEED_2, sw_run

TASKS = ENVIRONMENTS.get("scienceworld").task_types


@pytest.fixture
def summary(tmp_path: Path):
    return summarize([sw_run(tmp_path / "s1", 1, SEED_1), sw_run(tmp_path / "s2", 2, SEED_2)])


def cells(spec) -> dict[str, tuple]:
    return dict(zip(spec.labels, spec.cells, strict=True))


def test_the_table_has_each_played_task_with_score_actions_and_the_anchors(summary) -> None:
    spec = summary_anchors(summary)
    assert spec is not None
    assert spec.header == ("task", "score", "actions", "o3 (med)", "o3 (high)", "gpt-4o",
                           "SwiftSage")
    rows = cells(spec)
    assert list(rows) == ["1-1", "1-3", "4-1", "4-2", "mean of 4"]
    assert rows["1-1"][:2] == (("87.5", "17.7"), ("50.0", "14.1"))
    assert rows["1-1"][2:] == (("48.4", None), ("68.0", None), ("—", None), ("97.0", None))
    assert rows["4-2"][0] == ("0.0", "141.4")
    assert rows["4-2"][1] == ("6.5", "2.1")
    sd = statistics.stdev([43.75, 100.0])
    assert rows["mean of 4"][0] == (f"{71.875:.1f}", f"{sd:.1f}")
    # No anchor reports 4-1 or 4-2, and not every task was played: no mean to compare.
    assert all(cell == ("—", None) for cell in rows["mean of 4"][1:])


def test_an_anchor_with_every_played_task_gets_its_mean_over_them(summary) -> None:
    anchor = Anchor("a", "p", "s", {"1-1": 10.0, "1-3": 20.0, "4-1": 30.0, "4-2": 40.0}, 90.0)
    rows = cells(anchor_table(summary, [anchor], TASKS))
    assert rows["mean of 4"][2] == ("25.0", None)


def test_an_anchor_missing_tasks_shows_its_published_mean_only_when_all_were_played(
        summary) -> None:
    anchor = Anchor("a", "p", "s", {"1-1": 10.0}, 90.0)
    played = summary.task_types
    assert cells(anchor_table(summary, [anchor], played))["mean of 4"][2] == ("90.0", None)
    assert cells(anchor_table(summary, [anchor], TASKS))["mean of 4"][2] == ("—", None)


def test_the_console_shows_it_within_80_columns_and_markdown_has_it(summary) -> None:
    buffer = io.StringIO()
    print_summary(summary, Console(file=buffer, width=80, color_system=None))
    text = buffer.getvalue()
    assert "Per task, beside published agents" in text
    assert max(len(line) for line in text.splitlines()) <= 80
    assert "| 1-1 | 87.5 ± 17.7 | 50.0 ± 14.1 | 48.4 | 68.0 | — | 97.0 |" in render(
        summary, "markdown")


def test_an_environment_without_published_scores_has_no_such_table() -> None:
    summary = summarize(LLMDP_RUNS)
    assert summary_anchors(summary) is None
    assert "beside published agents" not in render(summary, "markdown")


def test_the_shipped_file_names_only_scienceworld_tasks_and_sources() -> None:
    anchors = read_anchors(ENVIRONMENTS.get("scienceworld").anchors_path(), TASKS)
    assert [a.label for a in anchors] == ["o3 (med)", "o3 (high)", "gpt-4o", "SwiftSage"]
    assert all(a.source and a.protocol and a.mean is not None for a in anchors)
    assert anchors[0].scores["10-2"] == 100.0


def write(tmp_path: Path, anchors: object, **top: object) -> Path:
    path = tmp_path / "anchors.json"
    path.write_text(json.dumps({"format": "llmdp-anchors", "version": 1, "anchors": anchors,
                                **top}))
    return path


GOOD = {"label": "x", "protocol": "p", "source": "s", "scores": {"1-1": 50}}


@pytest.mark.parametrize(("anchors", "words"), [
    ([], "must list 1 to 8"),
    ([{**GOOD, "scores": {"11-1": 5}}], "unknown task types 11-1"),
    ([{**GOOD, "scores": {"1-1": 101}}], "from -100 to 100"),
    ([{**GOOD, "scores": {"1-1": True}}], "from -100 to 100"),
    ([{**GOOD, "label": "y" * 25}], "'label' must be text of 1-24"),
    ([{**GOOD, "scores": [1]}], "no 'scores' object"),
    (["o3"], "must be an object"),
])
def test_a_damaged_file_is_refused_naming_the_problem_and_the_fix(tmp_path, anchors,
                                                                   words) -> None:
    path = write(tmp_path, anchors)
    with pytest.raises(DataError, match="restore the file") as caught:
        read_anchors(path, TASKS)
    assert words in str(caught.value)
    assert str(path) in str(caught.value)


def test_a_file_of_another_format_or_not_json_is_refused(tmp_path) -> None:
    path = tmp_path / "anchors.json"
    path.write_text("{not json")
    with pytest.raises(DataError, match="not valid JSON"):
        read_anchors(path, TASKS)
    path.write_text(json.dumps({"format": "other", "version": 1}))
    with pytest.raises(DataError, match="not an llmdp-anchors file"):
        read_anchors(path, TASKS)


def test_labels_lose_terminal_escapes(tmp_path) -> None:
    (anchor,) = read_anchors(write(tmp_path, [{**GOOD, "label": "o3\x1b[2J"}]), TASKS)
    assert anchor.label == "o3"


def test_the_html_report_has_it_too(summary) -> None:
    from llmdp.report.report import build_html

    page = build_html(summary)
    assert "Per task, beside published agents" in page and "SwiftSage" in page
