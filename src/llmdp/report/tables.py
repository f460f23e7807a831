"""The paper's Table 1, laid out: rich tables for the terminal, Markdown, CSV and LaTeX.

The figures come from `figures` (rows of mean ± sd over seeds), the cells from `specs`. The
console shows one column per group of task types where the environment declares groups
(ScienceWorld's topics), then the per-task tables if the console is wide enough for them.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Literal

from rich.console import Console
from rich.table import Table as RichTable
from rich.text import Text

from llmdp.report.costs import token_line
from llmdp.report.figures import (
    OVERALL,
    ReportError,
    Row,
    Run,
    RunFigures,
    Stat,
    Summary,
    summarize,
    summarize_runs,
)
from llmdp.report.specs import (
    BLANK,
    Cell,
    TableSpec,
    all_specs,
    fmt_clock,
    fmt_tokens,
    group_note,
    grouped_specs,
    paper_tables,
    score_table,
    task_specs,
)
from llmdp.run.failures import not_won
from llmdp.run.records import EpisodeResult

FORMATS = ("rich", "markdown", "csv", "latex", "json")
Format = Literal["rich", "markdown", "csv", "latex", "json"]

__all__ = ["BLANK", "FORMATS", "Cell", "ReportError", "Row", "Run", "RunFigures", "Stat",
           "Summary", "TableSpec", "fmt_clock", "fmt_tokens", "paper_tables", "summarize"]

# ---------------------------------------------------------------- renderers


def render(summary: Summary, fmt: Format = "rich") -> str:
    """The two tables as text in one of FORMATS (rich = box-drawn plain text; json = the
    rows with every run's summary, `run.summary.report_json`)."""
    if fmt == "rich":
        buffer = io.StringIO()
        console = Console(file=buffer, width=200, color_system=None, highlight=False)
        print_summary(summary, console, compact=False)
        return buffer.getvalue()
    if fmt == "markdown":
        return _markdown(summary)
    if fmt == "csv":
        return _csv(summary)
    if fmt == "latex":
        return _latex(summary)
    if fmt == "json":
        import json

        from llmdp.run.summary import report_json

        return json.dumps(report_json(summary), indent=1) + "\n"
    raise ReportError(f"unknown table format {fmt!r}: choose one of {', '.join(FORMATS)}")


def rich_tables(summary: Summary, specs: Sequence[TableSpec] | None = None) -> list[RichTable]:
    """The tables (default: `grouped_specs`) as rich Tables (sd under the mean to keep
    columns narrow)."""
    tables = []
    for spec in grouped_specs(summary) if specs is None else specs:
        table = RichTable(title=spec.title, caption=spec.caption, title_style="bold",
                          caption_justify="left")
        table.add_column(spec.header[0], style="bold", overflow="fold")
        for name in spec.header[1:]:
            table.add_column(name, justify="right")
        for label, note, cells in zip(spec.labels, spec.notes, spec.cells, strict=True):
            # Text, not markup: labels come from config files and may hold brackets.
            table.add_row(
                Text.assemble(label, ("\n" + note, "dim")) if note else Text(label),
                *(Text(value) if sd is None else Text.assemble(value, (f"\n± {sd}", "dim"))
                  for value, sd in cells),
            )
        tables.append(table)
    return tables


def print_summary(summary: Summary, console: Console, compact: bool | None = None) -> None:
    """Print both tables to a rich console (colours where it supports them), then any
    warning about how runs were grouped. ``compact`` (default: when the console is not a
    terminal or the full tables do not fit) numbers the rows and names them above the tables
    (`report.compact`)."""
    from llmdp.report.compact import fits

    full = rich_tables(summary)
    if compact is None:
        compact = not console.is_terminal or not fits(full, console)
    for renderable in compact_layout(summary, console) if compact else full:
        console.print(renderable)
    if summary.groups and not compact:
        console.print(group_note(summary), style="dim", markup=False,
                      highlight=False)
    print_task_tables(summary, console, compact)
    print_anchor_table(summary, console)
    for number, row in enumerate(summary.rows, 1):
        line = not_won(r for f in row.runs for r in f.run.results)
        if line:
            name = f"#{number}" if compact else row.label
            console.print(f"{name} {line}", markup=False, highlight=False)
    for warning in summary.warnings:
        console.print(f"warning: {warning}", style="yellow", markup=False, highlight=False)


def compact_layout(summary: Summary, console: Console) -> list:
    """The compact layout's parts: every figure if they fit the console, else success per task
    type (or group) and overall, LLM tokens and errors; episode length and score per task
    type (or group) and overall."""
    from llmdp.report.compact import compact_renderables, fits

    accuracy, *others = grouped_specs(summary)
    n = len(summary.group_columns)
    rest = [list(range(n))] * len(others)
    groups = [group_note(summary)] if summary.groups else []
    every = compact_renderables([accuracy, *others], [list(range(n + 4)), *rest], groups)
    if fits([r for r in every if isinstance(r, RichTable)], console):
        return every
    caption = accuracy.caption.replace(FULL_CAPTION, NARROW_CAPTION)
    narrow = replace(accuracy, caption=caption)  # no tokens/episode, no episodes
    return compact_renderables([narrow, *others], [[*range(n), n, n + 3], *rest], groups,
                               console=console)


FULL_CAPTION = ("LLM tokens (prompt + completion) per run and per episode, and episodes per run: "
                "mean ± sd over seeds.")
NARROW_CAPTION = "and LLM tokens (prompt + completion) per run: mean ± sd over seeds."


def print_task_tables(summary: Summary, console: Console, compact: bool) -> None:
    """With column groups: the per-task tables when they fit the console (in the layout of the
    tables above), else one line saying where to see them."""
    from llmdp.report.compact import compact_renderables, fits

    specs = task_specs(summary)
    if not specs:
        return
    if not compact:
        full = rich_tables(summary, specs)
        if fits(full, console):
            for table in full:
                console.print(table)
            return
    parts = compact_renderables(specs, [list(range(len(summary.columns)))] * len(specs),
                                legend=False)
    tables = [r for r in parts if isinstance(r, RichTable)]
    if fits(tables, console):
        for renderable in parts:
            console.print(renderable)
        return
    width = max(console.measure(t, options=console.options.update(width=10_000)).maximum
                for t in tables)
    console.print(f"per-task tables ({len(summary.task_types)} task types): {width} columns "
                  f"wide, the console has {console.width}; see them in `llmdp report RUN "
                  f"--html` or `--format markdown`, or in a wider terminal (COLUMNS={width})",
                  style="dim", markup=False, highlight=False)


def print_anchor_table(summary: Summary, console: Console) -> None:
    """The per-task table beside published agents (`report.anchors`), when the run's
    environment has one; where it does not fit, one line saying where to see it."""
    from llmdp.report.anchors import summary_anchors
    from llmdp.report.compact import fits

    spec = summary_anchors(summary)
    if spec is None:
        return
    table = rich_tables(summary, [spec])
    if fits(table, console):
        console.print(*table)
        return
    console.print("the per-task table beside published agents does not fit the console: see "
                  "it in `llmdp report RUN --format markdown` or `--html`", style="dim",
                  markup=False, highlight=False)


def print_table(
    results: Sequence[EpisodeResult],
    console: Console,
    *,
    config: dict | None = None,
    title: str | None = None,
    split_games: int | None = None,
) -> None:
    """The paper's tables for one run in memory: the end of `llmdp eval`, or after Ctrl-C."""
    if title:
        console.print(title, style="bold", highlight=False, markup=False)
    if not results:
        console.print("no finished episode yet: nothing to tabulate", highlight=False)
        return
    known = {"games": {"split": split_games}} if split_games else {}
    summary = summarize_runs([Run(None, dict(config or {}), tuple(results), known)])
    print_summary(summary, console)
    line = token_line(results, config or {})
    if line:
        console.print(line, markup=False, highlight=False)


def _joined(cell: Cell, pm: str = " ± ") -> str:
    value, sd = cell
    return value if sd is None else f"{value}{pm}{sd}"


def _md_escape(text: str) -> str:
    return text.replace("\\", "\\\\").replace("|", "\\|").replace("\n", " ")


def _markdown(summary: Summary) -> str:
    out: list[str] = []
    for spec in all_specs(summary):
        out.append(f"### {spec.title}\n")
        out.append("| " + " | ".join(spec.header) + " |")
        out.append("|" + "---|" + "---:|" * (len(spec.header) - 1))
        for label, note, cells in zip(spec.labels, spec.notes, spec.cells, strict=True):
            name = _md_escape(f"{label} [{note}]" if note else label)
            out.append("| " + " | ".join([name, *(_joined(c) for c in cells)]) + " |")
        out.append(f"\n{spec.caption}\n")
    out += [f"**Warning:** {_md_escape(warning)}\n" for warning in summary.warnings]
    return "\n".join(out)


def _csv(summary: Summary) -> str:
    """One line per row with every figure as a number (mean and sd columns), for scripts."""
    header = ["label", "seeds", "runs", "errors_total"]  # ..., then "games" last
    metrics: list[tuple[str, Callable[[Row], Stat]]] = []
    metrics.append(("episodes", lambda row: row.episodes))
    columns = (*summary.task_types, *(label for label, _ in summary.groups), OVERALL)
    metrics += [(f"success_{c}", lambda row, c=c: row.success[c]) for c in columns]
    metrics += [(f"steps_{c}", lambda row, c=c: row.steps[c]) for c in columns]
    if summary.scored:
        metrics += [(f"score_{c}", lambda row, c=c: row.score[c]) for c in columns]
    metrics += [
        ("llm_tokens", lambda row: row.tokens),
        ("tokens_per_episode", lambda row: row.tokens_per_episode),
        ("errors", lambda row: row.errors),
    ]
    for name, _ in metrics:
        header += [name, f"{name}_sd"]
    header.append("games")  # "12/134 games" for part of a split, else empty
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(header)
    for row in summary.rows:
        line = [
            row.label,
            " ".join(str(s) for s in row.seeds),
            " ".join(str(f.run.path) if f.run.path else "" for f in row.runs),
            str(row.errors_total),
        ]
        for _, get in metrics:
            stat = get(row)
            line += [_number(stat.mean), _number(stat.sd)]
        writer.writerow([*line, row.coverage or ""])
    return buffer.getvalue()


def _number(value: float | None) -> str:
    if value is None:
        return ""
    return str(int(value)) if float(value).is_integer() else f"{value:.6g}"


_LATEX_SPECIALS = {
    "\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
    "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}",
    "±": r"$\pm$", "—": "---",
}


def latex_escape(text: str) -> str:
    """Text safe inside a LaTeX tabular cell."""
    return "".join(_LATEX_SPECIALS.get(ch, ch) for ch in text)


def _latex(summary: Summary) -> str:
    accuracy, length = paper_tables(summary)
    arrows = {"overall ↑": r"overall ($\uparrow$)", "overall ↓": r"overall ($\downarrow$)",
              "LLM tokens ↓": r"LLM Tokens ($\downarrow$)"}
    out = [r"\begin{table*}", r"\centering"]
    types = "r" * len(summary.task_types)
    score = score_table(summary)  # for games that keep a score
    specs = [(accuracy, f"l{types}|r|rr|rr"), (length, f"l{types}|r")]
    for spec, columns in [*specs, *([(score, f"l{types}|r")] if score else [])]:
        out += [r"\begin{subtable}{\textwidth}", r"\centering", rf"\begin{{tabular}}{{{columns}}}",
                r"\toprule",
                rf"\multicolumn{{{len(spec.header)}}}{{c}}{{{latex_escape(spec.title)}}} \\",
                " & ".join(arrows.get(h, latex_escape(h)) for h in spec.header) + r" \\",
                r"\midrule"]
        for label, note, cells in zip(spec.labels, spec.notes, spec.cells, strict=True):
            values = [
                value.replace("—", "---") if sd is None else rf"{value} $\pm$ {sd}"
                for value, sd in cells
            ]
            out.append(" & ".join([latex_escape(f"{label} [{note}]"), *values]) + r" \\")
        out += [r"\bottomrule", r"\end{tabular}", rf"\caption{{{latex_escape(spec.caption)}}}",
                r"\end{subtable}", ""]
    out += [r"\caption{Summary of model performance" +
            (f" on {latex_escape(', '.join(summary.splits))}" if summary.splits else "") + ".}",
            r"\end{table*}", ""]
    out += [f"% warning: {' '.join(w.split())}" for w in summary.warnings]
    return "\n".join(out) + ("\n" if summary.warnings else "")
