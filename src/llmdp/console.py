"""The console every `llmdp` command prints through: logs that grep, tables that fit, and a
closed pipe that loses nothing but the output.

rich wraps every line at the console's width, 80 columns when output is not a terminal, so a
kept log had "3 of⏎8 games done" and "(summary:⏎summary.json)". `LogConsole` prints text (a
str or a `rich.text.Text`) as one line whatever its length when output is not a terminal;
tables and other renderables keep fitting the width. On a terminal rich wraps as usual.

When the reader goes away (`llmdp eval | head -3`), rich exits with code 1, which is the
"episodes failed" code, mid-run and before summary.json. A run is worth more than its log: the
console goes quiet instead, the work goes on to its end and its exit code says how it went.
"""

from __future__ import annotations

import contextlib
import io
import os
from typing import Any

from rich.console import Console
from rich.text import Text


class LogConsole(Console):
    """A rich Console whose text lines are never hard-wrapped off a terminal, and which drops
    its output, and nothing else, once its reader closed the pipe."""

    def print(self, *objects: Any, soft_wrap: bool | None = None, **kwargs: Any) -> None:
        if soft_wrap is None and not self.is_terminal and all(
                isinstance(o, str | Text) for o in objects):
            soft_wrap = True
        super().print(*objects, soft_wrap=soft_wrap, **kwargs)

    def on_broken_pipe(self) -> None:
        """Nobody reads the output any more: print nothing from now on, and point the file's
        descriptor at /dev/null so that Python's own flush at exit does not fail either."""
        self.quiet = True
        with contextlib.suppress(AttributeError, ValueError, OSError, io.UnsupportedOperation):
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, self.file.fileno())
            os.close(devnull)
