"""How game generation shows its progress: a rich bar on a terminal, plain lines in logs."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

from rich.progress import (
    BarColumn,
    MofNCompleteColumn,
    Progress,
    TextColumn,
    TimeElapsedColumn,
    TimeRemainingColumn,
)

from llmdp.console import LogConsole
from llmdp.envs.tw_cooking.settings import CookingSettings, settings_name


@contextmanager
def generation_progress(settings: CookingSettings, folder: Path, total: int, workers: int,
                        show: bool = True) -> Iterator[Callable[[int, float], None]]:
    """Yield ``report(seed, seconds)``, called once per finished game (on stderr: stdout stays
    the command's own)."""
    console = LogConsole(stderr=True, highlight=False)
    name = settings_name(settings)
    if not show:
        yield lambda seed, seconds: None
        return
    console.print(f"tw-cooking {name}: generating {total} game{'s' * (total != 1)} "
                  f"({settings.flags()}) with {workers} worker{'s' * (workers != 1)} "
                  f"into {folder}", soft_wrap=True)
    if not console.is_terminal:
        done = 0

        def line(seed: int, seconds: float) -> None:
            nonlocal done
            done += 1
            console.print(f"tw-cooking {name}: seed {seed} made in {seconds:.1f} s "
                          f"({done}/{total})", soft_wrap=True)

        yield line
        return
    columns = (TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
               TimeElapsedColumn(), TextColumn("eta"), TimeRemainingColumn())
    with Progress(*columns, console=console, transient=False) as bar:
        task = bar.add_task(f"tw-cooking {name}", total=total)
        yield lambda seed, seconds: bar.advance(task)
