"""summary.json as typed values: what `llmdp.evaluate` returns and what a notebook reads.

`Summary.from_dict(data).to_dict() == data` for every summary.json `run/summary.py` writes,
so the typed view and the file never disagree; the per-task figures (episodes, won, success,
mean steps over won episodes) are one `TaskFigures` per task type, ``"overall"`` last.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from llmdp.errors import DataError

OVERALL = "overall"
_GAMES_STORED = ("split", "selected", "selection", "hash")


@dataclass(frozen=True)
class TaskFigures:
    """One task type's figures (or the overall ones)."""

    episodes: int
    won: int
    success: float | None  # None without episodes
    steps: float | None  # mean actions over won episodes; None without a win
    score: float | None = None  # the mean final game score, where the game keeps one


@dataclass(frozen=True)
class GroupFigures:
    """One column group's task types and figures (`Environment.task_groups`: a ScienceWorld
    topic): success, steps and score are the means over its task types that have one."""

    tasks: tuple[str, ...]
    episodes: int
    won: int
    success: float | None
    steps: float | None
    score: float | None = None

    def to_dict(self) -> dict[str, Any]:
        return {"tasks": list(self.tasks), "episodes": self.episodes, "won": self.won,
                "success": self.success, "steps": self.steps, "score": self.score}


@dataclass(frozen=True)
class Games:
    """Which games the run chose from its split, and which it finished."""

    finished: int
    finished_hash: str
    split: int | None = None  # the split's size
    selected: int | None = None
    selection: str | None = None  # "all", "spread" (--limit) or "first" (--first)
    hash: str | None = None  # of the selected games' names


@dataclass(frozen=True)
class Tokens:
    """LLM tokens spent (prompt + completion; reasoning is part of completion)."""

    total: int
    prompt: int
    completion: int
    per_episode: float | None
    reasoning: int = 0


@dataclass(frozen=True)
class Errors:
    """Episodes that ended in an error, and which errors."""

    total: int
    failures: int
    by_kind: dict[str, int] = field(default_factory=dict)


@dataclass(frozen=True)
class WallTimes:
    """Seconds: the whole run (None when unknown), the episodes summed, the planner summed."""

    run: float | None
    episodes: float
    planner: float


@dataclass(frozen=True)
class Summary:
    """One run summed up: summary.json's fields, typed."""

    format: str
    run: str | None  # the run folder
    label: str
    status: str | None  # finished, incomplete, interrupted or stopped
    seed: int | None
    games: Games
    tasks: dict[str, TaskFigures]  # task type -> figures, "overall" last
    tokens: Tokens
    errors: Errors
    wall_s: WallTimes
    provenance: dict[str, Any] | None
    config: dict[str, Any]
    scored: bool = False  # whether the games keep a score (then `TaskFigures.score`)
    goal_repairs: int = 0  # invalid goals sent back to the LLM once
    cost: dict[str, Any] | None = None  # at the prices given (--price-in/--price-out)
    groups: dict[str, GroupFigures] | None = None  # for an environment with column groups
    #: the mean best score reached per task type and overall (TALES's measure), if scored
    best_score: dict[str, float | None] | None = None

    @property
    def overall(self) -> TaskFigures:
        return self.tasks[OVERALL]

    @property
    def success(self) -> float | None:
        """The overall success rate (the table's "all" column)."""
        return self.overall.success

    @property
    def task_types(self) -> tuple[str, ...]:
        return tuple(t for t in self.tasks if t != OVERALL)

    def to_dict(self) -> dict[str, Any]:
        """summary.json as `run.summary.run_summary` writes it."""
        stored = {k: getattr(self.games, k) for k in _GAMES_STORED
                  if getattr(self.games, k) is not None}
        tasks = self.tasks.items()
        return {
            "format": self.format, "run": self.run, "label": self.label,
            "status": self.status, "seed": self.seed,
            "games": {**stored, "finished": self.games.finished,
                      "finished_hash": self.games.finished_hash},
            "episodes": {t: f.episodes for t, f in tasks},
            "won": {t: f.won for t, f in tasks},
            "success": {t: f.success for t, f in tasks},
            "steps": {t: f.steps for t, f in tasks},
            "score": {t: f.score for t, f in tasks} if self.scored else None,
            "best_score": self.best_score,
            **({"groups": {label: g.to_dict() for label, g in self.groups.items()}}
               if self.groups is not None else {}),
            "tokens": {"total": self.tokens.total, "prompt": self.tokens.prompt,
                       "completion": self.tokens.completion,
                       "reasoning": self.tokens.reasoning,
                       "per_episode": self.tokens.per_episode},
            "goal_repairs": self.goal_repairs,
            "cost": self.cost,
            "errors": {"total": self.errors.total, "failures": self.errors.failures,
                       "by_kind": dict(self.errors.by_kind)},
            "wall_s": {"run": self.wall_s.run, "episodes": self.wall_s.episodes,
                       "planner": self.wall_s.planner},
            "provenance": self.provenance,
            "config": dict(self.config),
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Summary:
        """The typed summary of a summary.json's content; DataError naming what is missing."""
        try:
            games, tokens, errors, wall = (data["games"], data["tokens"], data["errors"],
                                           data["wall_s"])
            scores = data.get("score")
            tasks = {t: TaskFigures(data["episodes"][t], data["won"][t], data["success"][t],
                                    data["steps"][t], scores[t] if scores else None)
                     for t in data["episodes"]}
            return cls(
                format=data["format"], run=data["run"], label=data["label"],
                status=data["status"], seed=data["seed"],
                games=Games(games["finished"], games["finished_hash"],
                            **{k: games[k] for k in _GAMES_STORED if k in games}),
                tasks=tasks,
                tokens=Tokens(tokens["total"], tokens["prompt"], tokens["completion"],
                              tokens["per_episode"], tokens.get("reasoning", 0)),
                errors=Errors(errors["total"], errors["failures"], dict(errors["by_kind"])),
                wall_s=WallTimes(wall["run"], wall["episodes"], wall["planner"]),
                provenance=data["provenance"], config=dict(data["config"]),
                scored=scores is not None, goal_repairs=data.get("goal_repairs", 0),
                cost=data.get("cost"), groups=_groups(data.get("groups")),
                best_score=data.get("best_score"))
        except (KeyError, TypeError) as exc:
            raise DataError(f"a summary lacks {exc} or has the wrong shape: re-run `llmdp eval` "
                            "on its run folder to write it again") from None

    @classmethod
    def read(cls, folder: str | Path) -> Summary:
        """The typed summary.json of a run folder; DataError if it has none or it is damaged,
        UnsafeFileError if it is a link, a pipe, a device or far too large."""
        from llmdp.files import read_plain_file
        from llmdp.run.run_folder import MAX_SUMMARY_BYTES, RunFolder

        path = RunFolder(Path(folder)).summary
        try:  # never through a link, a pipe or a device, and of a bounded size
            raw = read_plain_file(path, MAX_SUMMARY_BYTES)
            if raw is None:
                raise FileNotFoundError("no such file")
            data = json.loads(raw.decode("utf-8"))
        except (OSError, ValueError, RecursionError) as exc:
            raise DataError(f"cannot read {path} ({exc}): re-run `llmdp eval` on its run folder "
                            "to write it") from None
        if not isinstance(data, dict):
            raise DataError(f"{path} holds no JSON object: re-run `llmdp eval` on its run "
                            "folder to write it again")
        return cls.from_dict(data)


def _groups(data: dict[str, Any] | None) -> dict[str, GroupFigures] | None:
    """summary.json's "groups" (absent for an environment without column groups)."""
    if data is None:
        return None
    return {label: GroupFigures(tuple(g["tasks"]), g["episodes"], g["won"], g["success"],
                                g["steps"], g["score"]) for label, g in data.items()}
