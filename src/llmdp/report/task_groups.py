"""Which task columns the tables have, and the column groups an environment declares.

An environment with many task types (ScienceWorld's 30 tasks in 10 topics) states its groups
(`Environment.task_groups`: label -> task types) and that only played task types are columns
(`Environment.every_task_column`); the report never names an environment. A group's figure is
the mean over its task types that have one (a topic's score: the mean of its tasks' means), so
a task played 40 times weighs no more than one played 10 times, as ScienceWorld's own means do.
"""

from __future__ import annotations

import statistics
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from llmdp.report.figures import Run

Groups = tuple[tuple[str, tuple[str, ...]], ...]  # (label, its task types), in table order


def _environment(run: Run):
    from llmdp.registry import DEFAULT_ENVIRONMENT, ENVIRONMENTS

    env = str(run.config.get("env") or DEFAULT_ENVIRONMENT)
    return ENVIRONMENTS.get(env) if env in ENVIRONMENTS else None


def task_types_of(runs: Sequence[Run]) -> tuple[str, ...]:
    """The task columns: each run's environment's, in its order (only the played ones for an
    environment without `every_task_column`), then any other type seen."""
    columns: dict[str, None] = {}
    played = {r.task_type for run in runs for r in run.results}
    for run in runs:
        environment = _environment(run)
        if environment is not None:
            every = environment.every_task_column
            columns.update(dict.fromkeys(t for t in environment.task_types
                                         if every or t in played))
    seen = sorted(played - set(columns))
    return (*columns, *seen)


def task_groups_of(runs: Sequence[Run], task_types: Sequence[str]) -> Groups:
    """The column groups of the runs' environments, each with its task types among
    ``task_types`` (a group with none is left out); () when no environment declares any."""
    groups: dict[str, tuple[str, ...]] = {}
    shown = set(task_types)
    for run in runs:
        environment = _environment(run)
        for label, members in (environment.task_groups if environment else {}).items():
            kept = tuple(t for t in members if t in shown)
            if kept and label not in groups and label not in shown:
                groups[label] = kept
    return tuple(groups.items())


def group_means(figures: Mapping[str, float | None], groups: Groups) -> dict[str, float | None]:
    """Each group's mean of its task types' figures (those that have one; None if none does)."""
    out: dict[str, float | None] = {}
    for label, members in groups:
        values = [figures[t] for t in members if figures.get(t) is not None]
        out[label] = statistics.fmean(values) if values else None  # type: ignore[arg-type]
    return out


def group_sums(counts: Mapping[str, int], groups: Groups) -> dict[str, int]:
    """Each group's total of its task types' counts (episodes, won)."""
    return {label: sum(counts.get(t, 0) for t in members) for label, members in groups}


def with_groups(by_type: dict, by_group: dict) -> dict:
    """The task types' figures, then the groups', then "overall" (the tables' order)."""
    from llmdp.report.figures import OVERALL

    overall = by_type[OVERALL]
    return {**{k: v for k, v in by_type.items() if k != OVERALL}, **by_group, OVERALL: overall}
