"""Published agents' scores beside a run's, per task: the table `llmdp eval` ends with.

An environment that has published results to compare with names a JSON file of them
(`Environment.anchors_file`); the report reads it here, checks it like any file from outside,
and lays out one row per played task type: the run's mean final score (± sd over seeds) and
mean actions per episode, then each published agent's score where it reported that task. The
last row is the mean over the played tasks, each task weighing the same (ScienceWorld's own
convention); an agent's mean there is its mean over the same tasks, or its published mean
over all of them when every task was played.
"""

from __future__ import annotations

import math
import statistics
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from llmdp.errors import DataError
from llmdp.printable import printable
from llmdp.report.figures import Row, Stat, Summary
from llmdp.report.specs import BLANK, Cell, TableSpec
from llmdp.versioned_json import read_versioned_json

FORMAT = "llmdp-anchors"
VERSION = 1
MAX_ANCHORS = 8
MAX_LABEL = 24
MAX_TEXT = 300


@dataclass(frozen=True)
class Anchor:
    """One published agent: its scores per task type (0-100) and its mean over all tasks."""

    label: str
    protocol: str
    source: str
    scores: Mapping[str, float]
    mean: float | None = None


def read_anchors(path: Path, task_types: Sequence[str]) -> tuple[Anchor, ...]:
    """The anchors of ``path``; a DataError naming the file, the problem and the fix."""
    fix = "restore the file from the llmdp release that shipped it"
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise DataError(f"cannot read the published scores {path}: {exc}") from None
    data = read_versioned_json(text, str(path), format=FORMAT, version=VERSION, fix=fix)
    rows = data.get("anchors")
    if not isinstance(rows, list) or not 0 < len(rows) <= MAX_ANCHORS:
        raise DataError(f"{path}: 'anchors' must list 1 to {MAX_ANCHORS} agents: {fix}")
    return tuple(_anchor(row, path, set(task_types), fix) for row in rows)


def _anchor(row: object, path: Path, known: set[str], fix: str) -> Anchor:
    if not isinstance(row, dict):
        raise DataError(f"{path}: each anchor must be an object: {fix}")
    texts = {key: row.get(key) for key in ("label", "protocol", "source")}
    for key, value in texts.items():
        limit = MAX_LABEL if key == "label" else MAX_TEXT
        if not isinstance(value, str) or not value.strip() or len(value) > limit:
            raise DataError(f"{path}: an anchor's {key!r} must be text of 1-{limit} "
                            f"characters: {fix}")
    scores = row.get("scores")
    if not isinstance(scores, dict):
        raise DataError(f"{path}: anchor {texts['label']!r} has no 'scores' object: {fix}")
    unknown = sorted(str(k) for k in scores if k not in known)
    if unknown:
        raise DataError(f"{path}: anchor {texts['label']!r} names unknown task types "
                        f"{', '.join(unknown[:5])}: {fix}")
    values = {str(k): _score(v, path, fix) for k, v in scores.items()}
    mean = row.get("mean")
    return Anchor(printable(texts["label"], lines=False), printable(texts["protocol"],
                  lines=False), printable(texts["source"], lines=False), values,
                  None if mean is None else _score(mean, path, fix))


def _score(value: object, path: Path, fix: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) \
            or not math.isfinite(value) or not -100 <= value <= 100:
        raise DataError(f"{path}: a published score must be a number from -100 to 100, "
                        f"got {value!r}: {fix}")
    return float(value)


def anchor_table(summary: Summary, anchors: Sequence[Anchor],
                 all_task_types: Sequence[str]) -> TableSpec | None:
    """The per-task table beside ``anchors``; None when no episode has a score."""
    if not summary.scored or not anchors:
        return None
    tasks = list(summary.task_types)
    rows = summary.rows
    names = ("score", "actions") if len(rows) == 1 else tuple(
        f"#{n} {what}" for n in range(1, len(rows) + 1) for what in ("score", "actions"))
    header = ("task", *names, *(a.label for a in anchors))
    cells: list[tuple[Cell, ...]] = []
    for task in tasks:
        ours = [cell for row in rows for cell in (_fmt(row.score[task]),
                                                   _fmt(_actions(row, task)))]
        theirs = [_published(a.scores.get(task)) for a in anchors]
        cells.append((*ours, *theirs))
    whole = set(tasks) == set(all_task_types)
    ours = [cell for row in rows for cell in (_fmt(_task_mean(row, tasks)), BLANK)]
    theirs = [_published(_anchor_mean(a, tasks, whole)) for a in anchors]
    cells.append((*ours, *theirs))
    label = f"mean of {len(tasks)}"
    by_protocol: dict[str, list[str]] = {}
    for a in anchors:
        by_protocol.setdefault(a.protocol, []).append(f"{a.label} ({a.source})")
    sources = "; ".join(f"{', '.join(who)}: {how}" for how, who in by_protocol.items())
    caption = (f"Final score per task (mean ± sd over seeds) and actions per episode, beside "
               f"published agents' scores where they report the task. {label}: each task "
               f"weighs the same. Published: {sources}.")
    return TableSpec(title="Per task, beside published agents", header=header,
                     labels=(*tasks, label), notes=("",) * (len(tasks) + 1),
                     cells=tuple(cells), caption=caption)


def _fmt(stat: Stat) -> Cell:
    if stat.mean is None:
        return BLANK
    return f"{stat.mean:.1f}", (f"{stat.sd:.1f}" if stat.sd is not None else None)


def _published(value: float | None) -> Cell:
    return BLANK if value is None else (f"{value:.1f}", None)


def _actions(row: Row, task: str) -> Stat:
    """Mean actions per episode of the task type (won or not), per run, over seeds."""
    means = []
    for figures in row.runs:
        steps = [r.steps for r in figures.run.results if r.task_type == task]
        means.append(statistics.fmean(steps) if steps else None)
    return Stat.of(means)


def _task_mean(row: Row, tasks: Sequence[str]) -> Stat:
    """Per run, the mean of its task types' mean scores; then over seeds."""
    means = []
    for figures in row.runs:
        present = [v for t in tasks if (v := figures.score.get(t)) is not None]
        means.append(statistics.fmean(present) if len(present) == len(tasks) else None)
    return Stat.of(means)


def _anchor_mean(anchor: Anchor, tasks: Sequence[str], whole: bool) -> float | None:
    if all(t in anchor.scores for t in tasks):
        return statistics.fmean(anchor.scores[t] for t in tasks)
    return anchor.mean if whole else None


def summary_anchors(summary: Summary) -> TableSpec | None:
    """The anchor table of the summary's environment, when it is one and has published
    scores (`Environment.anchors_path`); None otherwise."""
    from llmdp.registry import ENVIRONMENTS

    if len(summary.envs) != 1 or summary.envs[0] not in ENVIRONMENTS:
        return None
    environment = ENVIRONMENTS.get(summary.envs[0])
    path = environment.anchors_path()
    if path is None:
        return None
    return anchor_table(summary, read_anchors(path, environment.task_types),
                        environment.task_types)
