"""summary.json: a run summed up for machines, and `llmdp report --format json` for many.

Written into every run folder at the end of `llmdp eval` and on Ctrl-C: the table's figures per
task type and overall, counts, errors by kind, tokens, wall time, and where the numbers came
from (the resolved data folder and split, a hash of the game list, the versions of Python and
the packages that compute them, the git commit when run from a checkout, the host's CPU count,
start and end time). Everything but the provenance can be recomputed from results.jsonl, which
is what `llmdp report --format json` does, taking the provenance from the stored summary.
"""

from __future__ import annotations

import statistics
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from llmdp.report.costs import run_cost, token_counts
from llmdp.report.figures import OVERALL, Row, Run, RunFigures, Stat, Summary, with_defaults
from llmdp.report.labels import config_label
from llmdp.report.task_groups import Groups
from llmdp.run.failures import failures, kinds
from llmdp.run.provenance import games_hash, git_state, host, now, versions

if TYPE_CHECKING:
    from llmdp.config import RunConfig
    from llmdp.envs.contract import Environment, Game
    from llmdp.run.records import EpisodeResult

FORMAT = "llmdp-summary/1"
REPORT_FORMAT = "llmdp-report/1"


def run_context(config: RunConfig, environment: Environment, split_games: int,
                selected: Sequence[Game], status: str, started_at: str,
                wall_s: float) -> dict[str, Any]:
    """What only the run loop knows: the split's size, which games it chose, how it ended,
    and the provenance."""
    chosen = len(selected)
    selection = "all" if chosen >= split_games else ("first" if config.first else "spread")
    return {
        "status": status,
        "games": {"split": split_games, "selected": chosen, "selection": selection,
                  "hash": games_hash(g.name for g in selected)},
        "run_wall_s": round(wall_s, 3),
        "provenance": {
            "env": config.env, "split": config.split, "data": config.data,
            "versions": versions(environment.packages), "git": git_state(), "host": host(),
            "started_at": started_at, "ended_at": now(),
        },
    }


def run_summary(run: Run, task_types: Sequence[str],
                context: dict[str, Any] | None = None, groups: Groups = ()) -> dict[str, Any]:
    """One run's summary: its figures per task type from its results (and per group of
    ``groups``, the environment's `task_groups`, if any), the rest from ``context`` (the run
    loop's, else the run's stored summary.json)."""
    context = run.summary if context is None else context
    figures = RunFigures.of(run, task_types)
    results = run.results
    stored_games = context.get("games") if isinstance(context.get("games"), dict) else {}
    by_group = {"groups": group_json(RunFigures.of(run, task_types, groups), groups)}
    return {
        "format": FORMAT,
        "run": str(run.path) if run.path is not None else None,
        "label": config_label(with_defaults(run.config), fallback=run.name),
        "status": context.get("status"),
        "seed": run.seed,
        "games": {**stored_games, "finished": len(run.games),
                  "finished_hash": games_hash(run.games)},
        "episodes": figures.episodes,
        "won": figures.won,
        "success": figures.success,
        "steps": figures.steps,
        "score": mean_scores(results, task_types),
        "best_score": mean_scores(results, task_types, "best_score"),
        **(by_group if groups else {}),
        "tokens": {"total": figures.tokens, **token_counts(results),
                   "per_episode": figures.tokens_per_episode},
        "goal_repairs": sum(r.goal_repairs for r in results),
        "cost": run_cost(results, run.config),
        "errors": {"total": figures.errors, "failures": len(failures(results)),
                   "by_kind": kinds(results)},
        "wall_s": {"run": context.get("run_wall_s"),
                   "episodes": round(sum(r.wall_s for r in results), 3),
                   "planner": round(sum(r.planner_s for r in results), 3)},
        "provenance": context.get("provenance"),
        "config": run.config,
    }


def mean_scores(results: Sequence[EpisodeResult], task_types: Sequence[str],
                key: str = "score") -> dict[str, float | None] | None:
    """The mean final game score (``key="best_score"``: the best reached) per task type and
    overall, over the episodes that report one; None when no episode does (an environment
    without a score)."""
    scored = [(r.task_type, getattr(r, key)) for r in results if getattr(r, key) is not None]
    if not scored:
        return None
    columns = {c: [v for t, v in scored if t == c] for c in task_types}
    columns[OVERALL] = [v for _, v in scored]
    return {c: (round(statistics.fmean(v), 2) if v else None)  # type: ignore[arg-type]
            for c, v in columns.items()}


def group_json(figures: RunFigures, groups: Groups) -> dict[str, dict[str, Any]]:
    """Each group's task types and figures (success, steps and score: the mean over its task
    types that have one; episodes and won: their sums)."""
    scored = figures.score.get(OVERALL) is not None
    return {label: {"tasks": list(members), "episodes": figures.episodes[label],
                    "won": figures.won[label], "success": figures.success[label],
                    "steps": figures.steps[label],
                    "score": _rounded(figures.score[label]) if scored else None}
            for label, members in groups}


def _rounded(value: float | None) -> float | None:
    return None if value is None else round(value, 2)


def _stat(stat: Stat) -> dict[str, Any]:
    return {"mean": stat.mean, "sd": stat.sd, "values": list(stat.values)}


def row_json(row: Row, summary: Summary) -> dict[str, Any]:
    """One table row: mean and sd over its seeds, and each run's summary."""
    return {
        "label": row.label,
        "seeds": list(row.seeds),
        "coverage": row.coverage,
        "success": {c: _stat(row.success[c]) for c in summary.columns},
        "steps": {c: _stat(row.steps[c]) for c in summary.columns},
        **({"score": {c: _stat(row.score[c]) for c in summary.columns}}
           if summary.scored else {}),
        **({"groups": {label: {"tasks": list(members), "success": _stat(row.success[label]),
                               "steps": _stat(row.steps[label]),
                               "score": _stat(row.score[label])}
                       for label, members in summary.groups}} if summary.groups else {}),
        "tokens": _stat(row.tokens),
        "tokens_per_episode": _stat(row.tokens_per_episode),
        "episodes": _stat(row.episodes),
        "errors_total": row.errors_total,
        "config": row.config,
        "runs": [run_summary(f.run, summary.task_types, groups=summary.groups)
                 for f in row.runs],
    }


def report_json(summary: Summary) -> dict[str, Any]:
    """`llmdp report --format json`: the rows of the tables, each with its runs' summaries."""
    return {"format": REPORT_FORMAT, "task_types": list(summary.task_types),
            **({"groups": {label: list(members) for label, members in summary.groups}}
               if summary.groups else {}),
            "warnings": list(summary.warnings),
            "rows": [row_json(row, summary) for row in summary.rows]}

