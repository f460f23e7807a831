"""`llmdp report RUN [RUN ...]`: the paper's tables for runs, and a self-contained HTML report."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from llmdp.console import LogConsole
from llmdp.files import write_text_atomically
from llmdp.report.tables import FORMATS, print_summary, render, summarize
from llmdp.run.run_folder import RunFolder

SUFFIX_FORMATS = {".md": "markdown", ".markdown": "markdown", ".csv": "csv", ".tex": "latex",
                  ".txt": "rich", ".json": "json"}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("runs", nargs="+", type=Path, metavar="RUN",
                        help="run folders written by `llmdp eval --out`; runs that differ only "
                        "by seed are averaged into one row")
    parser.add_argument("--format", choices=FORMATS, default=None,
                        help="table format (default: from --out's suffix, else rich)")
    parser.add_argument("--out", type=Path, default=None, metavar="FILE",
                        help="write the tables to FILE instead of printing them (default: print)")
    parser.add_argument("--html", type=Path, default=None, metavar="FILE",
                        help="also write a self-contained HTML report (tables, plots, "
                        "episode viewer) to FILE, e.g. runs/NAME/report.html (default: none)")


def main(args: argparse.Namespace) -> int:
    """Print or write the tables, and the HTML report when asked."""
    summary = summarize(args.runs)
    for row in summary.rows:
        for figures in row.runs:
            if figures.run.skipped:
                print(f"llmdp: note: left out {figures.run.skipped} damaged or duplicate line(s) "
                      f"of {RunFolder(figures.run.path).results}", file=sys.stderr)
    console = LogConsole()
    fmt = args.format or _format_of(args.out)
    if args.out is not None:
        write_text_atomically(args.out, render(summary, fmt))
        console.print(f"wrote {args.out} ({fmt})", highlight=False, markup=False)
    elif fmt == "rich":
        print_summary(summary, console)
    else:
        sys.stdout.write(render(summary, fmt))
    if args.out is not None or fmt != "rich":  # the tables went elsewhere: warnings to stderr
        for warning in summary.warnings:
            print(f"llmdp: warning: {warning}", file=sys.stderr)
    if args.html is not None:
        from llmdp.report.report import write_html

        write_html(summary, args.html)
        console.print(f"wrote {args.html}", highlight=False, markup=False)
    return 0


def _format_of(out: Path | None) -> str:
    """The format a file name asks for (report.md -> markdown), rich otherwise."""
    return SUFFIX_FORMATS.get(out.suffix.lower(), "rich") if out is not None else "rich"
