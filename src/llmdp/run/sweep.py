"""Several runs in a row, then one report over them: `llmdp eval --seeds` and `llmdp paper`.

Each run is an ordinary `run.run.run` in its own folder, so an interrupted sweep resumes where
it stopped; the report groups the runs into rows as `llmdp report` does (seeds of one
configuration become one row of mean ± sd).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from rich.console import Console
from rich.text import Text

from llmdp.config import RunConfig
from llmdp.errors import ConfigError
from llmdp.run.run import run
from llmdp.run.run_folder import RunFolder

SEEDS_HELP = "comma-separated seeds and ranges, e.g. 1,2,3 or 1-3"


def parse_seeds(text: str) -> list[int]:
    """"1,2,3", "1-3" or "1-3,7" -> [1, 2, 3(, 7)], in order, each once."""
    seeds: list[int] = []
    for part in (p.strip() for p in str(text).split(",")):
        low, dash, high = part.partition("-")
        try:
            first, last = (int(low), int(high)) if dash and low else (int(part), int(part))
        except ValueError:
            first, last = 1, 0
        if first > last:
            raise ConfigError(f"--seeds takes {SEEDS_HELP} (got {text!r})")
        seeds += [s for s in range(first, last + 1) if s not in seeds]
    return seeds


def run_all(configs: Sequence[RunConfig], console: Console) -> int:
    """Play each run in turn; the worst exit code (Ctrl-C stops the sweep at once)."""
    worst = 0
    for index, config in enumerate(configs, start=1):
        # a line, not a rule: a rule cuts a long run folder's path short ("runs/val…")
        console.print(Text(f"── run {index}/{len(configs)}: {config.out}", style="dim"))
        code = run(config, console)
        if code == 130:
            return code
        worst = max(worst, code)
    return worst


def report(outs: Sequence[str | Path], console: Console, markdown: Path | None = None,
           html: Path | None = None) -> None:
    """The tables over the runs that finished at least one episode, printed (and written to
    ``markdown`` / ``html`` when given)."""
    from llmdp.files import write_text_atomically
    from llmdp.report.tables import print_summary, render, summarize

    finished = [Path(o) for o in outs if RunFolder(Path(o)).has_results()]
    if not finished:
        console.print("no run finished an episode: nothing to report", style="yellow")
        return
    summary = summarize(finished)
    console.rule(f"report over {len(finished)} run{'s' if len(finished) != 1 else ''}")
    print_summary(summary, console)
    if markdown is not None:
        write_text_atomically(markdown, render(summary, "markdown"))
        console.print(f"wrote {markdown}", markup=False, highlight=False)
    if html is not None:
        from llmdp.report.report import write_html

        write_html(summary, html)
        console.print(f"wrote {html}", markup=False, highlight=False)
