"""Live progress of `llmdp eval`: a bar with the running success rate, steps, tokens and ETA.

On a terminal it is a rich progress bar; otherwise (CI logs, `> file`) it prints one plain line
per tenth of the run, so logs stay short and readable.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Iterable
from types import TracebackType

from rich.console import Console
from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    SpinnerColumn,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)
from rich.progress import Progress as RichProgress

from llmdp.console import LogConsole
from llmdp.report.tables import fmt_clock, fmt_tokens
from llmdp.run.records import EpisodeResult


class Progress:
    """Context manager the runner feeds with each finished episode through `update`."""

    def __init__(
        self,
        total: int,
        *,
        done: Iterable[EpisodeResult] = (),
        console: Console | None = None,
        description: str = "eval",
        quiet: bool | None = None,
        enabled: bool = True,
    ) -> None:
        """`total` counts every game of the run; `done` holds those finished before a resume.

        `quiet` (default: output is not a terminal) prints a line per tenth instead of a bar;
        `enabled=False` (`--no-progress`) shows nothing but still keeps the running figures.
        """
        self.total = total
        self.console = console if console is not None else LogConsole()
        self.quiet = (not self.console.is_terminal) if quiet is None else quiet
        self.enabled = enabled
        self.description = description
        self._lock = threading.Lock()
        self._results: list[EpisodeResult] = []
        self._won = self._won_steps = self._tokens = self._errors = 0
        for result in done:
            self._add(result)
        self._resumed = len(self._results)
        self._bar: RichProgress | None = None
        self._task = None
        self._started = time.monotonic()
        self._printed_at = -1  # results count at the last quiet line
        self._next_tenth = 1

    # ------------------------------------------------------------ figures

    @property
    def results(self) -> list[EpisodeResult]:
        """Everything finished so far (for the closing or the Ctrl-C table)."""
        return list(self._results)

    @property
    def finished(self) -> int:
        return len(self._results)

    def stats(self) -> str:
        """One short line of running figures: "✓ 93.3% · 13.20 steps · 5.5k tokens · 1 error"."""
        n = len(self._results)
        if not n:
            return "no episode finished yet"
        parts = [f"✓ {100 * self._won / n:.1f}%"]
        parts.append(f"{self._won_steps / self._won:.2f} steps" if self._won else "– steps")
        parts.append(f"{fmt_tokens(self._tokens)} tokens")
        if self._errors:
            parts.append(f"{self._errors} error{'s' if self._errors != 1 else ''}")
        return " · ".join(parts)

    def eta_seconds(self) -> float | None:
        """Remaining time from this session's pace (episodes done before a resume not counted)."""
        new = len(self._results) - self._resumed
        if new <= 0:
            return None
        pace = (time.monotonic() - self._started) / new
        return pace * max(self.total - len(self._results), 0)

    def _add(self, result: EpisodeResult) -> None:
        self._results.append(result)
        if result.success:
            self._won += 1
            self._won_steps += result.steps
        self._tokens += result.llm_tokens
        self._errors += result.error is not None

    # ------------------------------------------------------------ display

    def __enter__(self) -> Progress:
        self._started = time.monotonic()
        if not self.enabled:
            return self
        if not self.quiet:
            self._bar = RichProgress(
                SpinnerColumn(),
                TextColumn("[bold]{task.description}"),
                BarColumn(),
                MofNCompleteColumn(),
                TextColumn("{task.fields[stats]}"),
                TextColumn("•"),
                TimeElapsedColumn(),
                TextColumn("eta"),
                TimeRemainingColumn(),
                console=self.console,
                speed_estimate_period=600,  # episodes take seconds: average over many
            )
            self._bar.start()
            self._task = self._bar.add_task(
                self.description, total=self.total, completed=self._resumed, stats=self.stats()
            )
        else:
            self._next_tenth = self._tenth(len(self._results)) + 1
        return self

    def update(self, result: EpisodeResult) -> None:
        """Count one finished episode and refresh the bar (or print a line at each tenth)."""
        with self._lock:
            self._add(result)
            if self._bar is not None:
                self._bar.update(self._task, advance=1, stats=self.stats())
            elif (self.enabled and self.quiet
                  and self._tenth(len(self._results)) >= self._next_tenth):
                self._next_tenth = self._tenth(len(self._results)) + 1
                self._line()

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if self._bar is not None:
            self._bar.stop()
            self._bar = None
        elif (self.enabled and self.quiet and self._results
              and len(self._results) != self._printed_at):
            self._line()

    def _tenth(self, count: int) -> int:
        return math.floor(10 * count / self.total) if self.total else 10

    def _line(self) -> None:
        n = len(self._results)
        percent = 100 * n / self.total if self.total else 100.0
        eta = self.eta_seconds()
        tail = f" · eta {fmt_clock(eta)}" if eta is not None and n < self.total else ""
        self.console.print(
            f"{self.description} {n}/{self.total} ({percent:.0f}%) · {self.stats()} · "
            f"{fmt_clock(time.monotonic() - self._started)} elapsed{tail}",
            markup=False, highlight=False, soft_wrap=True,
        )
        self._printed_at = n

