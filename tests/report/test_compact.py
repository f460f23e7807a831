"""Tables that fit: at 80 and 120 columns, and when not a terminal, every figure is whole, every
name on one line; a wide terminal and `render` keep the full layout."""

from __future__ import annotations

import io

import pytest
from rich.console import Console

from llmdp.report.compact import short
from llmdp.report.tables import print_summary, render, summarize
from tests.report.conftest import LLMDP_RUNS, REACT_RUN

LLMDP = "LLM-DP (gpt-3.5-turbo-0613, random, n=3)"
REACT = "ReAct (gpt-3.5-turbo-0613)"
FIGURES = ("0.83", "± 0.29", "0.94", "± 0.05", "5.5k", "± 120", "899k", "11.68", "17.12")


@pytest.fixture(scope="module")
def summary():
    return summarize([*LLMDP_RUNS, REACT_RUN])


def printed(summary, width: int, terminal: bool) -> str:
    buffer = io.StringIO()
    console = Console(file=buffer, width=width, force_terminal=terminal, color_system=None)
    print_summary(summary, console)
    return buffer.getvalue()


@pytest.mark.parametrize(("width", "terminal"), [(80, True), (80, False), (120, True),
                                                 (120, False)])
def test_narrow_or_piped_tables_fit_and_keep_every_figure_whole(summary, width: int,
                                                                terminal: bool) -> None:
    text = printed(summary, width, terminal)
    lines = text.splitlines()
    assert max(len(line) for line in lines) <= width
    assert "…" not in text  # nothing cut: "1.…", "ov…", "tok…" were the old 80-column table
    assert f"#1 {LLMDP} · seeds 1, 2, 3 · 12 games" in lines  # the name on its own line
    assert f"#2 {REACT} · seed 1 · 12 games" in lines
    for figure in FIGURES:
        assert figure in text
    assert "exam. = examine" in text and "all ↑" in text


def test_at_120_columns_no_figure_is_left_out(summary) -> None:
    text = printed(summary, 120, True)
    assert "tok/ep" in text and "eps" in text and "± 10" in text  # tokens per episode
    narrow = printed(summary, 80, True)
    assert "tok/ep" not in narrow  # at 80 only the figures the paper compares


def test_a_wide_terminal_and_rendered_text_keep_the_full_layout(summary) -> None:
    wide = printed(summary, 200, True)
    assert "Model" in wide and "tokens/episode" in wide and "#1 " not in wide
    assert "Model" in render(summary, "rich") and "#1 " not in render(summary, "rich")


def test_headers_are_shortened_only_when_longer_than_a_cell() -> None:
    assert [short(h) for h in ("clean", "puttwo", "examine", "overall ↑", "LLM tokens ↓")] == [
        "clean", "puttwo", "exam.", "all ↑", "tok ↓"]


def test_labels_in_the_compact_layout_are_never_markup(run_copy) -> None:
    import json

    run = run_copy(LLMDP_RUNS[0], "marked")
    config = json.loads((run / "config.json").read_text())
    config["label"] = "[bold red]x[/] [link=http://evil]y[/link]"
    (run / "config.json").write_text(json.dumps(config))
    assert "#1 [bold red]x[/] [link=http://evil]y[/link] · seed 1" in printed(
        summarize([run]), 80, False)


def _cooking_run(run_copy):
    """A CookingWorld run beside the ALFWorld fixtures: four more task columns."""
    import json

    run = run_copy(LLMDP_RUNS[0], "cooking")
    config = json.loads((run / "config.json").read_text())
    (run / "config.json").write_text(json.dumps({**config, "env": "tw-cooking", "split": "test"}))
    types = ("kitchen", "1 room", "2 rooms", "3 rooms")
    lines = [json.loads(line) for line in (run / "results.jsonl").read_text().splitlines()]
    (run / "results.jsonl").write_text("".join(
        json.dumps({**line, "game": f"test/game-{i}", "task_type": types[i % 4],
                    "llm_tokens": 22_222 * (i + 1)}) + "\n"
        for i, line in enumerate(lines)))
    (run / "summary.json").write_text(json.dumps({"games": {"split": 100}}))
    return run


@pytest.mark.parametrize("terminal", [True, False])
def test_a_report_mixing_environments_fits_80_columns_whole_and_numbered(run_copy,
                                                                         terminal: bool) -> None:
    summary = summarize([*LLMDP_RUNS, _cooking_run(run_copy)])
    assert len(summary.task_types) == 10
    text = printed(summary, 80, terminal)
    tables = [line for line in text.splitlines() if "─" in line or line.lstrip()[:1].isdigit()]
    assert max(len(line) for line in tables) <= 80
    assert "…" not in text  # no cell cut ("22.…", "± 0…")
    headers = [line.split() for line in text.splitlines() if line.lstrip().startswith("# ")]
    assert headers and all(h[0] == "#" for h in headers)  # every part keeps the row numbers
    assert "Average accuracy (1/2)" in text and "Average accuracy (2/2)" in text
    assert "kitc. = kitchen" in text and "± 0.29" in text


def test_the_caption_describes_only_the_columns_shown(summary) -> None:
    # The narrow layout (an `eval --seeds` report in a log) drops tokens/episode and episodes.
    narrow = " ".join(printed(summary, 80, False).split())
    assert "tok ↓" in narrow and "tok/ep" not in narrow and "eps" not in narrow.split()
    assert "per episode" not in narrow and "episodes per run" not in narrow
    wide = " ".join(printed(summary, 160, True).split())
    assert "per run and per episode, and episodes per run" in wide
