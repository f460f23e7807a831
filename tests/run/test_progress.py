"""Live progress: a bar with running figures on a terminal, a line per tenth elsewhere."""

from __future__ import annotations

import io
import re

from rich.console import Console

from llmdp.run.progress import Progress
from llmdp.run.records import EpisodeResult


def result(index: int, success: bool, steps: int, tokens: int = 0, error: str | None = None):
    return EpisodeResult(game=f"valid_train/game-{index}", task_type="put", success=success,
                         steps=steps, llm_tokens=tokens, error=error)


def test_running_figures() -> None:
    progress = Progress(4, console=Console(file=io.StringIO()), quiet=True)
    assert progress.stats() == "no episode finished yet" and progress.eta_seconds() is None
    with progress:
        progress.update(result(0, True, 10, 1_000))
        progress.update(result(1, False, 50, 500, error="planner timed out"))
        progress.update(result(2, True, 14, 4_000))
    assert progress.stats() == "✓ 66.7% · 12.00 steps · 5.5k tokens · 1 error"
    assert progress.finished == 3 and [r.game for r in progress.results][-1] == "valid_train/game-2"
    assert progress.eta_seconds() is not None


def test_not_a_terminal_prints_one_line_per_tenth() -> None:
    buffer = io.StringIO()
    console = Console(file=buffer, width=300, soft_wrap=True)
    assert not console.is_terminal
    with Progress(20, console=console, description="eval valid_train") as progress:
        assert progress.quiet
        for index in range(20):
            progress.update(result(index, index % 4 != 0, 10 + index % 3))
    lines = buffer.getvalue().splitlines()
    assert len(lines) == 10, lines
    assert lines[0].startswith("eval valid_train 2/20 (10%) · ✓ 50.0%")
    assert lines[-1].startswith("eval valid_train 20/20 (100%) · ✓ 75.0% · ")
    assert "\x1b[" not in buffer.getvalue()
    assert all("eta" in line for line in lines[:-1]) and "eta" not in lines[-1]


def test_resumed_run_counts_earlier_episodes_and_prints_the_end() -> None:
    buffer = io.StringIO()
    done = [result(i, True, 12) for i in range(5)]
    console = Console(file=buffer, width=300, soft_wrap=True)
    with Progress(12, done=done, console=console) as progress:
        progress.update(result(5, False, 50))
    lines = buffer.getvalue().splitlines()
    # 6/12 is the fifth tenth; the exit line is not repeated
    assert lines == [lines[0]] and lines[0].startswith("eval 6/12 (50%) · ✓ 83.3% · 12.00 steps")


def test_interrupted_run_still_prints_where_it_stopped() -> None:
    buffer = io.StringIO()
    try:
        with Progress(100, console=Console(file=buffer, width=300, soft_wrap=True)) as progress:
            progress.update(result(0, True, 9))
            raise KeyboardInterrupt
    except KeyboardInterrupt:
        pass
    assert buffer.getvalue().startswith("eval 1/100 (1%) · ✓ 100.0% · 9.00 steps")


def test_terminal_shows_a_bar_with_the_figures() -> None:
    buffer = io.StringIO()
    console = Console(file=buffer, force_terminal=True, width=160, color_system=None,
                      soft_wrap=True)
    with Progress(3, console=console, description="eval") as progress:
        assert not progress.quiet
        progress.update(result(0, True, 8, 300))
        progress.update(result(1, True, 12, 300))
        progress.update(result(2, False, 50, 300))
    text = re.sub(r"\x1b\[[0-9;?]*[A-Za-z]", "", buffer.getvalue())
    assert "3/3" in text and "✓ 66.7% · 10.00 steps · 900 tokens" in text
    assert "eta" in text


def test_disabled_shows_nothing_but_counts() -> None:
    buffer = io.StringIO()
    for terminal in (True, False):
        console = Console(file=buffer, force_terminal=terminal)
        with Progress(2, console=console, enabled=False) as progress:
            progress.update(result(0, True, 7))
            progress.update(result(1, True, 9))
        assert progress.stats() == "✓ 100.0% · 8.00 steps · 0 tokens"
    assert buffer.getvalue() == ""
