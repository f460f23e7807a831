"""The paper's tables for a narrow console or a log file: rows numbered, names on their own line.

At 80 columns the full accuracy table (a name column and eleven figures) squeezes every cell:
the overall column became `1.…`, headers `ov…`, and a model name wrapped one fragment per line.
The compact layout prints each row's name once, as a numbered line above the tables, keeps the
figures (all of them if they fit, else success per task type and overall, LLM tokens and errors;
episode length per task type), shortens headers longer than a cell and says what they stand
for. It is used when the console is not a terminal (a log, `| tee`, CI) or the full table does
not fit.
"""

from __future__ import annotations

from collections.abc import Sequence

from rich import box
from rich.console import Console, RenderableType
from rich.table import Table
from rich.text import Text

HEADER_WIDTH = 6  # a cell: "0.83" over "± 0.29"
SHORT = {"LLM tokens ↓": "tok ↓", "tokens/episode": "tok/ep", "episodes": "eps",
         "overall ↑": "all ↑", "overall ↓": "all ↓"}


def short(header: str) -> str:
    """A header that fits a cell: "examine" -> "exam.", "overall ↑" -> "all ↑"."""
    if header in SHORT:
        return SHORT[header]
    return header if len(header) <= HEADER_WIDTH else header[:4] + "."


def fits(tables: Sequence[Table], console: Console) -> bool:
    """Whether every table fits the console's width without squeezing a column."""
    options = console.options.update(width=10_000)
    return all(console.measure(t, options=options).maximum <= console.width for t in tables)


def row_legend(labels: Sequence[str], notes: Sequence[str]) -> list[Text]:
    """"#1 LLM-DP (offline, prior, expected, n=3) · seeds 1, 2, 3 · 12/134 games" (as Text:
    labels come from config files and are never read as markup)."""
    return [Text.assemble((f"#{i} ", "bold"), label, (f" · {note}", "dim"))
            for i, (label, note) in enumerate(zip(labels, notes, strict=True), start=1)]


def column_legend(headers: Sequence[str], extra: Sequence[str] = ()) -> Text | None:
    """What the shortened headers stand for."""
    pairs = [f"{short(h)} = {h}" for h in dict.fromkeys(headers) if short(h) != h]
    pairs += list(extra)
    return Text("; ".join(pairs), style="dim") if pairs else None


def compact_table(title: str, caption: str, headers: Sequence[str],
                  rows: Sequence[Sequence[tuple[str, str | None]]]) -> Table:
    """Numbered rows of cells (value, sd or None), no name column, no vertical rules."""
    table = Table(title=title, caption=caption, title_style="bold", caption_justify="left",
                  box=box.SIMPLE_HEAD, pad_edge=False, padding=(0, 1), collapse_padding=True)
    table.add_column("#", justify="right", style="bold", no_wrap=True)
    for header in headers:
        table.add_column(short(header), justify="right", no_wrap=True)
    for index, cells in enumerate(rows, start=1):
        table.add_row(str(index), *(
            Text(value) if sd is None else Text.assemble(value, (f"\n± {sd}", "dim"))
            for value, sd in cells))
    return table


def _spec_table(spec, columns: Sequence[int], title: str, caption: str | None) -> Table:
    return compact_table(title, caption or "", [spec.header[1 + i] for i in columns],
                         [[cells[i] for i in columns] for cells in spec.cells])


def fitting_parts(spec, columns: Sequence[int], console: Console | None) -> list[list[int]]:
    """The ``columns`` in consecutive parts that each fit the console as one table (all in
    one part without a console): a report mixing environments has more task columns than
    80 columns hold, and a squeezed table cut its cells ("22.…") and dropped its `#` column."""
    parts: list[list[int]] = [[]]
    for column in columns:
        wider = [*parts[-1], column]
        if console is not None and parts[-1] and not fits(
                [_spec_table(spec, wider, spec.title, None)], console):
            parts.append([column])
        else:
            parts[-1] = wider
    return parts


def compact_renderables(specs: Sequence, kept: Sequence[Sequence[int]],
                        extra_legend: Sequence[str] = (),
                        console: Console | None = None,
                        legend: bool = True) -> list[RenderableType]:
    """The row legend (unless not ``legend``: tables below others), then each table spec
    (`specs.TableSpec`) with only the ``kept`` figure columns (in as many tables as fit
    ``console``, each with the `#` column), then the header legend."""
    first = specs[0]
    out: list[RenderableType] = list(row_legend(first.labels, first.notes)) if legend else []
    headers: list[str] = []
    for spec, columns in zip(specs, kept, strict=True):
        headers += [spec.header[1 + i] for i in columns]
        parts = fitting_parts(spec, columns, console)
        if len(parts) == 1:
            out.append(_spec_table(spec, parts[0], spec.title, spec.caption))
            continue
        for number, part in enumerate(parts, start=1):  # the caption once, below the last
            table = _spec_table(spec, part, f"{spec.title} ({number}/{len(parts)})", None)
            table.min_width = len(table.title) + 2
            out.append(table)
        out.append(Text(spec.caption, style="dim"))
    legend = column_legend(headers, extra_legend)
    if legend is not None:
        out.append(legend)
    return out
