"""One JSON line per finished episode in ``runs/NAME/results.jsonl``, appended as each ends.

The file is the run's source of truth: resuming skips games already recorded. This module is
its one reader, and it trusts nothing: a line cut short by a crash, a line that is not JSON,
not an object, or has a field of the wrong type or a number out of range, and a second line
for a game already recorded (two runs on one folder before the lock) are all skipped on read
(`scan` counts them) and dropped by `repair`. The texts a report shows (game, task type,
agent, error) are read without control characters (`printable`). A results path that is a
link, a folder or a device is one clear error, and the file is never read or written through
a link.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

from llmdp.files import append_line, read_plain_file, write_text_atomically
from llmdp.printable import printable
from llmdp.redact import scrub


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
    reasoning_tokens: int = 0  # of the completion tokens, those spent thinking
    goal_repairs: int = 0  # invalid LLM goals sent back for a correction
    planner_calls: int = 0
    planner_s: float = 0.0
    wall_s: float = 0.0
    error: str | None = None  # null, or a one-line reason
    agent: str = "llmdp"
    seed: int = 1
    extra: dict = field(default_factory=dict)
    #: The game's score at the end, out of 100 (null for games that keep no score).
    score: float | None = None
    #: The highest score it reached in the episode (TALES's measure), out of 100.
    best_score: float | None = None

    def __post_init__(self) -> None:
        # The reason quotes LLM answers and game text, and is shown in the run's tables.
        if isinstance(self.error, str):
            self.error = printable(self.error, lines=False)

    def to_json(self) -> str:
        return json.dumps(scrub(asdict(self)), sort_keys=True)

    @classmethod
    def from_dict(cls, data: dict) -> EpisodeResult:
        known = {f.name for f in fields(cls)}
        return cls(**{k: v for k, v in data.items() if k in known})


MAX_RESULTS_BYTES = 256 << 20  # ~1 KB a game: far more than any split's results
_REQUIRED = ("game", "task_type", "success", "steps")
_COUNTS = ("steps", "llm_tokens", "prompt_tokens", "completion_tokens", "reasoning_tokens",
           "goal_repairs", "planner_calls")
_SECONDS = ("planner_s", "wall_s")
_SHOWN = ("game", "task_type", "agent")  # in tables and plots: no control characters
# Beyond any real episode, and small enough that sums and means of a million stay finite floats.
MAX_COUNT = 10**12
MAX_SECONDS = 1e9


def checked_result(data: Any) -> EpisodeResult | None:
    """The record a decoded line holds, or None when it is not one (wrong shape or types)."""
    if not isinstance(data, dict) or not all(k in data for k in _REQUIRED):
        return None
    get = data.get
    if not all(isinstance(get(k, ""), str) for k in ("game", "task_type", "agent")):
        return None
    if not isinstance(data["success"], bool) or not isinstance(get("extra", {}), dict):
        return None
    if not (get("error") is None or isinstance(get("error"), str)):
        return None
    if not all(type(get(k, 0)) is int and 0 <= get(k, 0) <= MAX_COUNT for k in _COUNTS):
        return None
    if type(get("seed", 1)) is not int or abs(get("seed", 1)) > MAX_COUNT:
        return None
    if not all(_is_score(get(k)) for k in ("score", "best_score")):
        return None
    for k in _SECONDS:
        value = get(k, 0.0)
        if isinstance(value, bool) or not isinstance(value, int | float):
            return None
        if not (math.isfinite(value) and 0 <= value <= MAX_SECONDS):
            return None
    shown = {k: printable(data[k], lines=False) for k in _SHOWN if isinstance(data.get(k), str)}
    return EpisodeResult.from_dict(scrub({**data, **shown}))


def _is_score(value: Any) -> bool:
    """None (a game without a score) or a finite number in -100..100."""
    return value is None or (not isinstance(value, bool) and isinstance(value, int | float)
                             and math.isfinite(value) and abs(value) <= 100)


@dataclass(frozen=True)
class Scan:
    """What a results file holds: its good records, and how many lines were not."""

    results: list[EpisodeResult]
    good_lines: list[bytes]  # the raw lines of ``results``, as written
    damaged: int  # cut short, not JSON, not a record
    duplicates: int  # a second line for a game already recorded

    @property
    def dropped(self) -> int:
        return self.damaged + self.duplicates


def _raw(path: Path) -> bytes:
    """The file's bytes (b"" when absent); never through a link, only a regular file of at most
    MAX_RESULTS_BYTES (UnsafeFileError)."""
    return read_plain_file(path, MAX_RESULTS_BYTES) or b""


def scan(path: Path) -> Scan:
    """Read every line of a results file, keeping the first good record of each game."""
    raw = _raw(Path(path))
    lines = raw.split(b"\n")
    if raw and not raw.endswith(b"\n"):
        lines[-1] = lines[-1] + b"\0"  # cut short by a crash: never a record, even if it parses
    results, good, seen = [], [], set()
    damaged = duplicates = 0
    for line in lines:
        if not line.strip():
            continue
        try:
            result = checked_result(json.loads(line.decode("utf-8")))
        except (ValueError, UnicodeDecodeError, RecursionError):
            result = None
        if result is None:
            damaged += 1
        elif result.game in seen:
            duplicates += 1
        else:
            seen.add(result.game)
            results.append(result)
            good.append(line)
    return Scan(results, good, damaged, duplicates)


def read_results(path: Path) -> list[EpisodeResult]:
    """All good records of a results file (each game once; damaged lines skipped)."""
    return scan(path).results


def repair(path: Path) -> int:
    """Drop damaged and duplicate lines so appends start clean; how many were dropped."""
    found = scan(path)
    if found.dropped:
        write_text_atomically(path, "".join(line.decode("utf-8") + "\n"
                                            for line in found.good_lines), links=False)
    return found.dropped


def append_result(path: Path, result: EpisodeResult) -> None:
    """Append one record with a single write and fsync, so a crash leaves at most one bad line."""
    append_line(path, result.to_json(), links=False)


def write_results(path: Path, results: Iterable[EpisodeResult]) -> None:
    """Rewrite a results file atomically (used by --retry-errors)."""
    write_text_atomically(path, "".join(result.to_json() + "\n" for result in results),
                          links=False)
