"""ScienceWorld's tables: topic columns (the environment's `task_groups`), only played tasks,
a per-task table where the console is wide enough, and the game's score as a table.

The runs are built by hand from results lines (no game played). Seed 1, worked out by hand:
  1-1: won 20 steps (100), lost 100 steps (50)     -> success 0.5, steps 20, score 75
  1-3: won 30 (100), won 40 (100)                  -> 1.0, 35, 100
  4-1: won 10 (100), won 12 (100)                  -> 1.0, 11, 100
  4-2: a wrong focus, 5 steps (-100)               -> 0.0, -, -100
  topics (the mean over their played tasks): 1-x 0.75, 27.5, 87.5; 4-x 0.5, 11, 0
  overall (every episode): 5/7, 22.4, 450/7
Seed 2 wins both of seed 1's losses (1-1 in 60 steps, 4-2 in 8), each scoring 100.
"""

from __future__ import annotations

import io
import json
import math
from pathlib import Path

import pytest
from rich.console import Console

from llmdp.report.report import build_html
from llmdp.report.tables import print_summary, render, summarize
from llmdp.run.summary import report_json, run_summary
from llmdp.run.summary_types import Summary as TypedSummary
from tests.report.conftest import LLMDP_RUNS, REACT_RUN

SEED_1 = (("1-1", 0, True, 20, 100), ("1-1", 1, False, 100, 50), ("1-3", 0, True, 30, 100),
          ("1-3", 1, True, 40, 100), ("4-1", 0, True, 10, 100), ("4-1", 1, True, 12, 100),
          ("4-2", 0, False, 5, -100))
SEED_2 = tuple((t, v, True, {("1-1", 1): 60, ("4-2", 0): 8}.get((t, v), steps), 100)
               for t, v, _, steps, _ in SEED_1)
# ScienceWorld's topics 1-5: 17 tasks, more than 80 columns hold one column each.
SEVENTEEN = ("1-1", "1-2", "1-3", "1-4", "2-1", "2-2", "2-3", "3-1", "3-2", "3-3", "3-4",
             "4-1", "4-2", "4-3", "4-4", "5-1", "5-2")


def approx(value: float):
    return pytest.approx(value, rel=1e-9, abs=1e-12)


def sw_run(folder: Path, seed: int, episodes) -> Path:
    """A ScienceWorld run folder as `llmdp eval` writes it, from (task, variation, won,
    steps, score) tuples."""
    folder.mkdir(parents=True)
    config = {"agent": "llmdp", "env": "scienceworld", "split": "train", "language": "offline",
              "sampler": "random", "selector": "expected", "n": 3, "seed": seed,
              "out": str(folder)}
    (folder / "config.json").write_text(json.dumps(config))
    (folder / "results.jsonl").write_text("".join(
        json.dumps({"game": f"{task}-x/var-{var}", "task_type": task, "success": won,
                    "steps": steps, "score": score, "seed": seed, "agent": "llmdp",
                    "llm_tokens": 0, "wall_s": 1.0}) + "\n"
        for task, var, won, steps, score in episodes))
    return folder


@pytest.fixture
def sw_runs(tmp_path: Path) -> list[Path]:
    return [sw_run(tmp_path / "sw-s1", 1, SEED_1), sw_run(tmp_path / "sw-s2", 2, SEED_2)]


def printed(summary, width: int, terminal: bool) -> str:
    buffer = io.StringIO()
    console = Console(file=buffer, width=width, force_terminal=terminal, color_system=None)
    print_summary(summary, console)
    return buffer.getvalue()


def test_only_played_tasks_are_columns_and_topics_group_them(sw_runs) -> None:
    summary = summarize(sw_runs)
    assert summary.task_types == ("1-1", "1-3", "4-1", "4-2")  # not ScienceWorld's 30
    assert summary.groups == (("1-x", ("1-1", "1-3")), ("4-x", ("4-1", "4-2")))
    assert summary.group_columns == ("1-x", "4-x", "overall")
    (row,) = summary.rows
    first = row.runs[0]
    assert (first.success["1-x"], first.success["4-x"]) == (0.75, 0.5)
    assert first.success["overall"] == approx(5 / 7)
    assert (first.steps["1-x"], first.steps["4-x"], first.steps["overall"]) == (27.5, 11, 22.4)
    assert (first.score["1-1"], first.score["4-2"]) == (75, -100)
    assert (first.score["1-x"], first.score["4-x"]) == (87.5, 0)
    assert first.score["overall"] == approx(450 / 7)
    assert first.episodes["1-x"] == 4 and first.won["4-x"] == 2
    assert row.score["1-x"].mean == approx(93.75)
    assert row.score["1-x"].sd == approx(math.sqrt(2 * 6.25 ** 2))


@pytest.mark.parametrize(("width", "terminal"), [(80, True), (80, False), (120, True)])
def test_the_console_shows_topics_and_the_per_task_tables_that_fit(sw_runs, width: int,
                                                                   terminal: bool) -> None:
    text = printed(summarize(sw_runs), width, terminal)
    assert max(len(line) for line in text.splitlines()) <= width
    assert "…" not in text
    assert "Average accuracy" in text and "Average score" in text
    headers = [line.split() for line in text.splitlines() if line.lstrip().startswith("# ")]
    assert ["#", "1-x", "4-x", "all", "↑", "tok", "↓"] in [h[:7] for h in headers]  # topics
    assert ["#", "1-1", "1-3", "4-1", "4-2", "all", "↑"] in headers  # four tasks fit: per task
    assert "Average score per task" in text and "93.8" in text and "± 141.4" in text
    assert "4-x = 4-1, 4-2" in " ".join(text.split())


def test_the_per_task_tables_need_a_wide_enough_console(tmp_path: Path) -> None:
    episodes = [(task, 0, True, 10 + i, 100) for i, task in enumerate(SEVENTEEN)]
    summary = summarize([sw_run(tmp_path / "topics-1-5", 1, episodes)])
    assert summary.task_types == SEVENTEEN and len(summary.groups) == 5
    narrow = printed(summary, 80, True)
    assert max(len(line) for line in narrow.splitlines()) <= 80
    assert "Average accuracy per task" not in narrow and "Average score per task" not in narrow
    said = " ".join(narrow.split())
    assert "per-task tables (17 task types)" in said and "--html" in said and "COLUMNS=" in said
    headers = [line.split() for line in narrow.splitlines() if line.lstrip().startswith("# ")]
    assert ["#", "1-x", "2-x", "3-x", "4-x", "5-x", "all", "↑"] in [h[:8] for h in headers]
    wide = printed(summary, 200, True)
    assert "Average accuracy per task" in wide and "Average score per task" in wide
    assert "5-2" in wide and "per-task tables (" not in wide


def test_the_score_table_is_there_only_for_games_that_keep_a_score(sw_runs) -> None:
    alfworld = summarize([*LLMDP_RUNS, REACT_RUN])
    assert not alfworld.scored and alfworld.groups == ()
    for text in (printed(alfworld, 80, True), printed(alfworld, 200, True),
                 render(alfworld, "markdown"), render(alfworld, "csv")):
        assert "score" not in text.lower() and "Average accuracy per task" not in text
    science = summarize(sw_runs)
    markdown = render(science, "markdown")
    assert "### Average score\n" in markdown and "### Average score per task" in markdown
    assert "| 93.8 ± 8.8 |" in markdown  # 1-x: 87.5 and 100 over the two seeds
    assert "score_1-x" in render(science, "csv").splitlines()[0]
    latex = render(science, "latex")
    assert latex.count(r"\begin{tabular}") == 3 and r"93.8 $\pm$ 8.8" not in latex  # per task
    assert r"87.5 $\pm$ 17.7" in latex and "Average score" in latex


def test_summary_json_keeps_per_task_figures_and_adds_the_topics(sw_runs) -> None:
    summary = summarize(sw_runs)
    figures = summary.rows[0].runs[0]
    data = run_summary(figures.run, summary.task_types, groups=summary.groups)
    for key in ("episodes", "won", "success", "steps", "score"):
        assert list(data[key]) == ["1-1", "1-3", "4-1", "4-2", "overall"]
    assert data["score"]["1-1"] == 75 and data["steps"]["1-3"] == 35
    assert data["groups"]["1-x"] == {"tasks": ["1-1", "1-3"], "episodes": 4, "won": 3,
                                     "success": 0.75, "steps": 27.5, "score": 87.5}
    assert TypedSummary.from_dict(data).to_dict() == data
    alfworld = summarize([LLMDP_RUNS[0]])
    plain = run_summary(alfworld.rows[0].runs[0].run, alfworld.task_types)
    assert "groups" not in plain and TypedSummary.from_dict(plain).groups is None
    report = report_json(summary)
    assert report["groups"] == {"1-x": ["1-1", "1-3"], "4-x": ["4-1", "4-2"]}
    assert report["rows"][0]["groups"]["4-x"]["score"]["values"] == [0, 100]


def test_the_html_report_has_every_table_per_topic_and_per_task(sw_runs) -> None:
    html = build_html(summarize(sw_runs))
    for title in ("Average accuracy", "Average score", "Average accuracy per task",
                  "Average episode length per task", "Average score per task"):
        assert f"<h3>{title}</h3>" in html
    assert "<th>4-x</th>" in html and "<th>4-2</th>" in html and "<th>2-1</th>" not in html


def test_scienceworld_declares_its_topics_and_alfworld_none() -> None:
    from llmdp.registry import ENVIRONMENTS

    science = ENVIRONMENTS.get("scienceworld")
    members = [t for tasks in science.task_groups.values() for t in tasks]
    assert members == list(science.task_types)  # each task in one topic, in table order
    assert list(science.task_groups)[:2] == ["1-x", "2-x"] and not science.every_task_column
    for name in ("alfworld", "tw-cooking"):
        plain = ENVIRONMENTS.get(name)
        assert plain.task_groups == {} and plain.every_task_column
