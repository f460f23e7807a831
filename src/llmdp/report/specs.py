"""The paper's tables as cells: success, episode length and (for games that keep one) score.

The figures come from `figures` (rows of mean ± sd over seeds); here they become formatted
cells in `TableSpec`s for every renderer (`tables`, `compact`, `report`) to lay out. With column
groups (`Summary.groups`, e.g. ScienceWorld's topics) there are two views: one column per group
(`grouped_specs`) and one per task type (`task_specs`); without, both are the same tables.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

from llmdp.report.figures import OVERALL, Stat, Summary

Cell = tuple[str, str | None]  # (value, sd or None)
BLANK: Cell = ("—", None)


def fmt_clock(seconds: float, hours: bool = False) -> str:
    """A duration as 4:07, 1:02:03 past an hour (``hours``: always 0:04:07, as table columns)."""
    seconds = int(round(seconds))
    whole_hours, rest = divmod(seconds, 3600)
    minutes, secs = divmod(rest, 60)
    if whole_hours or hours:
        return f"{whole_hours}:{minutes:02d}:{secs:02d}"
    return f"{minutes}:{secs:02d}"


def fmt_tokens(value: float) -> str:
    """Token counts as the paper prints them: 633k, 67k, 9.16M, 4.7k."""
    if value < 1_000:
        return f"{value:.0f}"
    if value < 10_000:
        return f"{value / 1e3:.1f}k"
    if value < 1_000_000:
        return f"{value / 1e3:.0f}k"
    return f"{value / 1e6:.2f}M"


def _cell(stat: Stat, fmt) -> Cell:
    if stat.mean is None:
        return BLANK
    return fmt(stat.mean), (fmt(stat.sd) if stat.sd is not None else None)


def _fraction(value: float) -> str:
    return f"{value:.2f}"


def _count(value: float) -> str:
    return f"{value:.0f}" if float(value).is_integer() else f"{value:.1f}"


@dataclass(frozen=True)
class TableSpec:
    """One of the paper's tables, already formatted, for every renderer to lay out."""

    title: str
    header: tuple[str, ...]
    labels: tuple[str, ...]
    notes: tuple[str, ...]  # per row: which seeds
    cells: tuple[tuple[Cell, ...], ...]
    caption: str


def _names(columns: Sequence[str], arrow: str) -> tuple[str, ...]:
    return tuple(f"overall {arrow}" if c == OVERALL else c for c in columns)


def paper_tables(summary: Summary,
                 columns: Sequence[str] | None = None) -> tuple[TableSpec, TableSpec]:
    """The accuracy table (with tokens and error counts) and the episode-length table, over
    ``columns`` (default: the task types and overall)."""
    columns = summary.columns if columns is None else tuple(columns)
    labels = tuple(row.label for row in summary.rows)
    notes = tuple(row.seed_note for row in summary.rows)
    accuracy = TableSpec(
        title="Average accuracy",
        header=("Model", *_names(columns, "↑"), "LLM tokens ↓", "tokens/episode",
                "episodes", "errors"),
        labels=labels,
        notes=notes,
        cells=tuple(
            (
                *(_cell(row.success[c], _fraction) for c in columns),
                _cell(row.tokens, fmt_tokens),
                _cell(row.tokens_per_episode, fmt_tokens),
                _cell(row.episodes, _count),
                (str(row.errors_total), None),
            )
            for row in summary.rows
        ),
        caption="Success rate per task type and overall, LLM tokens (prompt + completion) per "
        "run and per episode, and episodes per run: mean ± sd over seeds. Errors: episodes that "
        "ended in an error, summed over seeds.",
    )
    length = TableSpec(
        title="Average episode length",
        header=("Model", *_names(columns, "↓")),
        labels=labels,
        notes=notes,
        cells=tuple(
            tuple(_cell(row.steps[c], lambda v: f"{v:.2f}") for c in columns)
            for row in summary.rows
        ),
        caption="Actions sent to the environment per won episode (ReAct's thoughts not "
        "counted); mean ± sd over seeds.",
    )
    return accuracy, length


SCORE_CAPTION = ("The game's final score (0-100, a wrong answer can cost 100) per task type and "
                 "overall, over every episode, won or not: mean ± sd over seeds.")


def score_table(summary: Summary, columns: Sequence[str] | None = None) -> TableSpec | None:
    """The mean final game score over ``columns``; None when no episode reports a score."""
    if not summary.scored:
        return None
    columns = summary.columns if columns is None else tuple(columns)
    return TableSpec(
        title="Average score",
        header=("Model", *_names(columns, "↑")),
        labels=tuple(row.label for row in summary.rows),
        notes=tuple(row.seed_note for row in summary.rows),
        cells=tuple(tuple(_cell(row.score[c], lambda v: f"{v:.1f}") for c in columns)
                    for row in summary.rows),
        caption=SCORE_CAPTION)


def group_note(summary: Summary) -> str:
    """What the group columns stand for: "groups (...): 1-x = 1-1, 1-2; 4-x = 4-1"."""
    return ("groups (the mean over their task types played; overall: over every episode): "
            + "; ".join(f"{label} = {', '.join(members)}" for label, members in summary.groups))


def grouped_specs(summary: Summary) -> list[TableSpec]:
    """The tables with one column per group (per task type without groups): accuracy (with
    tokens and errors), episode length, and score where there is one."""
    columns = summary.group_columns
    specs = [*paper_tables(summary, columns), score_table(summary, columns)]
    out = [spec for spec in specs if spec is not None]
    if not summary.groups:
        return out
    return [replace(spec, caption=spec.caption.replace("per task type", "per group"))
            for spec in out]


def task_specs(summary: Summary) -> list[TableSpec]:
    """With groups: the per-task tables (success, episode length and score per task type and
    overall, without the token columns the grouped tables have); without: []."""
    if not summary.groups:
        return []
    n = len(summary.columns)
    accuracy, length = paper_tables(summary)
    accuracy = replace(accuracy, header=accuracy.header[:1 + n],
                       cells=tuple(cells[:n] for cells in accuracy.cells),
                       caption="Success rate per task type and overall: mean ± sd over seeds.")
    specs = [accuracy, length, score_table(summary)]
    return [replace(spec, title=f"{spec.title} per task") for spec in specs if spec is not None]


def all_specs(summary: Summary) -> list[TableSpec]:
    """Every table, for a layout without a width (Markdown, HTML): grouped (the first caption
    saying which task types each group has), then per task."""
    grouped = grouped_specs(summary)
    if summary.groups:
        first = grouped[0]
        note = group_note(summary)
        grouped[0] = replace(first, caption=f"{first.caption} {note[0].upper()}{note[1:]}.")
    from llmdp.report.anchors import summary_anchors

    anchors = summary_anchors(summary)
    return [*grouped, *task_specs(summary), *([anchors] if anchors else [])]
