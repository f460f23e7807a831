"""One JSON line per finished episode in ``runs/NAME/results.jsonl``, appended as each ends.

The file is the run's source of truth: resuming skips games already recorded, and a line cut
short by a crash (the only line that can be, since each is written with one flush) is dropped
on read and repaired by `repair`.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Iterator
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path


@dataclass
class EpisodeResult:
    """What one episode ended with: the fields of the paper's tables and what explains them."""

    game: str  # the game's name in its environment (ALFWorld: its folder under json_2.1.1)
    task_type: str
    success: bool
    steps: int  # actions sent to the environment (ReAct's thoughts not counted)
    llm_tokens: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    planner_calls: int = 0
    planner_s: float = 0.0
    wall_s: float = 0.0
    error: str | None = None  # null, or a one-line reason
    agent: str = "llmdp"
    seed: int = 1
    extra: dict = field(default_factory=dict)

    def to_json(self) -> str:
        return json.dumps(asdict(self), sort_keys=True)

    @classmethod
    def from_dict(cls, data: dict) -> EpisodeResult:
        known = {f.name for f in fields(cls)}
        return cls(**{k: v for k, v in data.items() if k in known})


def read_results(path: Path) -> list[EpisodeResult]:
    """All complete records of a results file (a truncated last line is skipped)."""
    return list(_iter_results(path))


def _iter_results(path: Path) -> Iterator[EpisodeResult]:
    if not path.exists():
        return
    with path.open(encoding="utf-8") as handle:
        for line in handle:
            if not line.endswith("\n"):
                break  # cut short by a crash: `repair` drops it
            line = line.strip()
            if not line:
                continue
            try:
                yield EpisodeResult.from_dict(json.loads(line))
            except (json.JSONDecodeError, TypeError):
                continue


def repair(path: Path) -> int:
    """Drop truncated or unreadable lines so appends start clean; returns how many were dropped."""
    if not path.exists():
        return 0
    raw = path.read_bytes()
    lines = raw.split(b"\n")
    tail_incomplete = not raw.endswith(b"\n") and raw != b""
    good: list[bytes] = []
    dropped = 0
    for index, line in enumerate(lines):
        if not line.strip():
            continue
        if index == len(lines) - 1 and tail_incomplete:
            dropped += 1
            continue
        try:
            json.loads(line)
            good.append(line)
        except json.JSONDecodeError:
            dropped += 1
    if dropped:
        tmp = path.with_suffix(".jsonl.tmp")
        tmp.write_bytes(b"".join(line + b"\n" for line in good))
        os.replace(tmp, path)
    return dropped


def append_result(path: Path, result: EpisodeResult) -> None:
    """Append one record with a single write and fsync, so a crash leaves at most one bad line."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("a", encoding="utf-8") as handle:
        handle.write(result.to_json() + "\n")
        handle.flush()
        os.fsync(handle.fileno())


def write_results(path: Path, results: Iterable[EpisodeResult]) -> None:
    """Rewrite a results file atomically (used by --retry-errors)."""
    tmp = path.with_suffix(".jsonl.tmp")
    with tmp.open("w", encoding="utf-8") as handle:
        for result in results:
            handle.write(result.to_json() + "\n")
    os.replace(tmp, path)
