"""Typed episode records: what an agent reports of one episode, and the trace format on disk.

An agent returns an `Episode` (the figures of the result line) whose ``trace`` is a list of
records: one `EpisodeStart`, a `StepRecord` (LLM-DP) or `ReactStep` (ReAct) per step, maybe a
`Pending` (LLM calls after the last action), and the runner's `EpisodeEnd`. Each record is one
JSON line of ``runs/NAME/traces/<game>.jsonl``; docs/traces.md documents every field.
``TRACE_VERSION`` is written in the episode record; `read_trace` reads this version and the
unversioned traces written before it (the same fields), and skips what it cannot read.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar

from llmdp.envs.contract import score_percent
from llmdp.errors import LLMDPError
from llmdp.files import read_plain_file
from llmdp.redact import scrub

if TYPE_CHECKING:
    from llmdp.envs.contract import Reset, Step

TRACE_VERSION = 2


@dataclass
class Record:
    """One trace line: ``kind`` plus the fields set; None fields are left out unless listed
    in ``always`` (they are written as null, as readers expect them)."""

    kind: ClassVar[str] = ""
    always: ClassVar[frozenset[str]] = frozenset()

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"kind": self.kind}
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name == "extra":
                out.update(value)
            elif value is not None or f.name in self.always:
                out[f.name] = _plain(value)
        return out


def _plain(value: Any) -> Any:
    if isinstance(value, Record | LLMCall):
        return value.to_dict()
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


@dataclass
class LLMCall:
    """One LLM call (never a key, a header or a URL): why, its tokens, whether it was cached;
    ``detail`` holds what the caller adds (a belief query's object, options and answer)."""

    purpose: str
    prompt_tokens: int = 0
    completion_tokens: int = 0
    cached: bool | None = None
    detail: dict[str, Any] = field(default_factory=dict)
    reasoning_tokens: int = 0  # of the completion tokens, those the model spent thinking

    @property
    def tokens(self) -> int:
        return self.prompt_tokens + self.completion_tokens

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"purpose": self.purpose, **self.detail,
                               "prompt_tokens": self.prompt_tokens,
                               "completion_tokens": self.completion_tokens}
        if self.cached is not None:
            out["cached"] = self.cached
        if self.reasoning_tokens:
            out["reasoning_tokens"] = self.reasoning_tokens
        return out


@dataclass
class EpisodeStart(Record):
    """The first line: the game, the task as the game states it, and the goal."""

    kind: ClassVar[str] = "episode"

    game: str | None = None
    task_type: str | None = None
    task: str | None = None
    scene: str | None = None
    goal: str | None = None
    agent: str | None = None
    seed: int | None = None
    llm_calls: list[LLMCall] | None = None
    trace_version: int | None = TRACE_VERSION
    extra: dict[str, Any] = field(default_factory=dict)  # agent-specific (ReAct's counts)


@dataclass
class PlanRecord:
    """One sampled world's plan: the planner's status, the plan, its time."""

    status: str
    length: int
    plan: list[str]
    ms: float
    message: str | None = None

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"status": self.status, "length": self.length, "plan": self.plan,
                               "ms": self.ms}
        if self.message:
            out["message"] = self.message
        return out


@dataclass
class StepRecord(Record):
    """One LLM-DP step: the replan that led to it (if any) and what it did."""

    kind: ClassVar[str] = "step"
    always: ClassVar[frozenset[str]] = frozenset({"replanned"})

    step: int = 0
    replanned: bool = False
    beliefs: dict[str, int] | None = None  # placeholder -> how many places it may be in
    worlds: list[dict[str, str]] | None = None  # the sampled worlds
    plans: list[PlanRecord] | None = None  # one per world, in order
    chosen: dict[str, Any] | None = None  # {"world": index, "reason": why}
    fallback: bool | None = None  # the random fallback resampled
    llm_calls: list[LLMCall] | None = None
    goal: str | None = None  # a new goal, when the step revealed the real task (a recipe)
    action: str | None = None  # the command sent
    pddl_action: str | None = None
    observation: str | None = None

    def to_dict(self) -> dict[str, Any]:
        out = super().to_dict()
        if self.plans is not None:
            out["plans"] = [p.to_dict() for p in self.plans]
        return out


@dataclass
class ReactStep(Record):
    """One ReAct action, with the thoughts and off-format answers before it."""

    kind: ClassVar[str] = "step"
    always: ClassVar[frozenset[str]] = frozenset({"thought", "llm_calls"})

    step: int = 0
    action: str | None = None
    observation: str | None = None
    thought: str | None = None
    llm_calls: list[LLMCall] = field(default_factory=list)
    invalid: list[str] | None = None
    answer: str | None = None  # the raw answer when it was not exactly "> action"


@dataclass
class Pending(Record):
    """LLM calls after the episode's last action (ReAct thinking until a stop)."""

    kind: ClassVar[str] = "pending"
    always: ClassVar[frozenset[str]] = frozenset({"thought"})

    llm_calls: list[LLMCall] = field(default_factory=list)
    thought: str | None = None
    invalid: list[str] | None = None


@dataclass
class EpisodeEnd(Record):
    """The last line, written by the runner: how the episode ended."""

    kind: ClassVar[str] = "end"
    always: ClassVar[frozenset[str]] = frozenset({"error"})

    success: bool = False
    steps: int | None = None
    error: str | None = None
    llm_tokens: int | None = None
    wall_s: float | None = None
    traceback: str | None = None


@dataclass
class Episode:
    """What an agent reports of one episode: the result line's figures and the trace."""

    success: bool = False
    steps: int = 0
    error: str | None = None
    goal: str | None = None
    prompt_tokens: int = 0
    completion_tokens: int = 0
    planner_calls: int = 0
    planner_s: float = 0.0
    score: float | None = None  # the game's score at the end (0-100), if it keeps one
    best_score: float | None = None  # the highest it reached in the episode (TALES's measure)
    trace: list[Record] = field(default_factory=list)
    reasoning_tokens: int = 0  # part of completion_tokens
    goal_repairs: int = 0  # invalid goals sent back to the LLM with the validator's message

    @property
    def llm_tokens(self) -> int:
        return self.prompt_tokens + self.completion_tokens

    def record_start(self, start: Reset) -> None:
        """The game's score before any command (0 for a game that keeps one), so an episode
        that ends before its first step is scored, not left out of the means."""
        self.score = self.best_score = score_percent(start.info)

    def record_step(self, step: Step) -> None:
        """The step's count and score, and the best score reached so far."""
        self.steps, self.score = step.steps, step.score
        best = [v for v in (self.best_score, step.best_score, step.score) if v is not None]
        self.best_score = max(best) if best else None

    def trace_dicts(self) -> list[dict[str, Any]]:
        """The trace as the JSON objects of its file."""
        return [r.to_dict() for r in self.trace]

    def add_calls(self, record: EpisodeStart | StepRecord | Pending,
                  calls: list[LLMCall]) -> None:
        """Put calls on the trace record they belong to and add their tokens to the episode's:
        the one place the planning agent's totals are counted."""
        if calls:
            record.llm_calls = [*(record.llm_calls or []), *calls]
            self.count(calls)

    def count(self, calls: list[LLMCall]) -> None:
        """Add calls' tokens to the episode's."""
        for call in calls:
            self.prompt_tokens += call.prompt_tokens
            self.completion_tokens += call.completion_tokens
            self.reasoning_tokens += call.reasoning_tokens
            if call.purpose == "goal":
                self.goal_repairs += int(call.detail.get("repairs", 0))


def failed_trace(game: str, reason: str, traceback: str | None = None) -> list[Record]:
    """The trace of an episode that died outside the agent (a crash, a lost worker)."""
    return [EpisodeStart(game=game), EpisodeEnd(success=False, error=reason, traceback=traceback)]


def trace_lines(trace: list[Record] | list[dict]) -> list[str]:
    """The trace as JSON lines (records, or dicts that crossed a process boundary), cleaned of
    secrets and lone surrogates (`redact.scrub`)."""
    return [json.dumps(scrub(r.to_dict() if isinstance(r, Record) else r), sort_keys=True,
                       default=str)
            for r in trace]


MAX_TRACE_BYTES = 64 << 20  # a long episode's trace is a few hundred KB
MAX_NAME_BYTES = 255  # what ext4, XFS, APFS and NTFS allow for one file name


def trace_file_name(game: str) -> str:
    """``<game with / as __>-<12 hex of its sha256>.jsonl``, the game part cut to fit 255 bytes:
    unique per game (``a/b`` and ``a__b`` differ) and valid on every file system."""
    encoded = game.encode("utf-8", "surrogatepass")
    suffix = f"-{hashlib.sha256(encoded).hexdigest()[:12]}.jsonl"
    stem = game.replace("/", "__").encode("utf-8", "replace")
    stem = stem[: MAX_NAME_BYTES - len(suffix)].decode("utf-8", "ignore")
    return stem.replace("\0", "") + suffix


def legacy_trace_file_name(game: str) -> str | None:
    """The name traces had before the hash (``<game with / as __>.jsonl``), if it was valid."""
    name = game.replace("/", "__") + ".jsonl"
    return name if len(name.encode("utf-8", "replace")) <= MAX_NAME_BYTES else None


def read_trace(path: Path) -> dict | None:
    """A trace file as {"episode": {...}, "steps": [...], "end": {...}} of plain dicts, for the
    report; lines cut short or of unknown kinds are skipped. Unversioned (v1) traces have the
    same fields, so they read the same way."""
    try:  # never through a link, only a regular file, of a bounded size
        data = read_plain_file(path, MAX_TRACE_BYTES)
    except LLMDPError:
        return None
    if data is None:
        return None
    raw = data.decode("utf-8", errors="replace")
    trace: dict = {"episode": None, "steps": [], "end": None}
    for line in raw.splitlines():
        try:
            record = json.loads(line)
        except (ValueError, RecursionError):
            continue  # a line cut short by a crash, or damaged
        if not isinstance(record, dict):
            continue
        kind = record.get("kind")
        if kind == "step":
            trace["steps"].append(record)
        elif kind in ("episode", "end"):
            trace[kind] = record
    return scrub(trace)
