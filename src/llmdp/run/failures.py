"""What an episode's `error` means: a failure to play it, or how a played game was lost.

A *failure* is an episode the run could not play to an outcome: the LLM endpoint failed, the
agent or the game engine raised, a worker process died. A re-run may fix it (`--retry-errors`),
it makes `llmdp eval` exit 1, and K of the same kind in a row stop the run (`FailureWatch`):
a dead server or a broken data folder would fail every game alike. Every other reason (the step
limit, no plan, a goal the model got wrong) is a result of the agent's, not an error of the run.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Iterable

from rich.console import Console

from llmdp.errors import RepeatedFailures
from llmdp.run.records import EpisodeResult

FAILURE_KINDS = ("llm", "exception", "worker died")
_EXCEPTION = re.compile(r"^([A-Z][A-Za-z0-9_.]*): ")
_OUTCOMES = (("goal:", "goal"), ("no plan", "no plan"), ("step limit", "step limit"),
             ("lost:", "lost"), ("context overflow", "context overflow"),
             ("the model", "model behaviour"))
_VARIABLE = re.compile(r"(?:[A-Za-z]+://|/)\S+|\d+")  # URLs, paths and numbers


def error_kind(error: str | None) -> str | None:
    """A short name for what an error says: "llm", "exception", "worker died" (the failures) or
    the outcome ("step limit", "no plan", "goal", ...); None for no error."""
    if not error:
        return None
    if "LLM endpoint" in error or error.startswith("llm:"):
        return "llm"
    if error.startswith(("worker process died", "Ray actor died", "Ray call failed")):
        return "worker died"
    if _EXCEPTION.match(error):
        return "exception"
    for prefix, kind in _OUTCOMES:
        if error.startswith(prefix):
            return kind
    if "in a row did nothing" in error:
        return "no progress"
    return "other"


def is_failure(result: EpisodeResult) -> bool:
    """The episode could not be played to an outcome (see the module's docstring)."""
    return error_kind(result.error) in FAILURE_KINDS


def failures(results: Iterable[EpisodeResult]) -> list[EpisodeResult]:
    return [r for r in results if is_failure(r)]


def kinds(results: Iterable[EpisodeResult]) -> dict[str, int]:
    """Episodes per error kind, most frequent first (for summary.json and the closing line)."""
    counts = Counter(error_kind(r.error) for r in results if r.error)
    return dict(counts.most_common())


def signature(error: str) -> str:
    """The error with what differs from game to game (paths, URLs, numbers) masked, so that
    one cause failing every game gives one signature."""
    return _VARIABLE.sub("#", error)


class FailureWatch:
    """Fed each finished episode: prints the first error of each kind as it happens, and
    raises `RepeatedFailures` when ``limit`` failures in a row share a signature (0: never)."""

    def __init__(self, limit: int, console: Console | None = None) -> None:
        self.limit, self.console = limit, console
        self.seen: set[str] = set()
        self.streak: tuple[str, int] = ("", 0)

    def see(self, result: EpisodeResult) -> None:
        kind = error_kind(result.error)
        if kind is not None and kind not in self.seen:
            self.seen.add(kind)
            self._say(result, kind)
        if kind not in FAILURE_KINDS or result.error is None:
            self.streak = ("", 0)
            return
        key = f"{kind}:{signature(result.error)}"
        count = self.streak[1] + 1 if self.streak[0] == key else 1
        self.streak = (key, count)
        if self.limit and count >= self.limit:
            raise RepeatedFailures(count, result.error)

    def _say(self, result: EpisodeResult, kind: str) -> None:
        if self.console is None:
            return
        failure = kind in FAILURE_KINDS
        what = "failed" if failure else "ended"
        self.console.print(f"first '{kind}' episode: {result.game} {what}: {result.error}",
                           style="red" if failure else "dim", markup=False, highlight=False)


def not_won(results: Iterable[EpisodeResult]) -> str | None:
    """"not won: 3 of 300 (step limit 2, lost 1)": how the episodes that were not won ended
    (lost by the game, the step limit, no plan, a failure...); None when every one was won."""
    results = list(results)
    missed = [r for r in results if not r.success]
    if not missed:
        return None
    counts = Counter(error_kind(r.error) or "no reason recorded" for r in missed)
    how = ", ".join(f"{kind} {n}" for kind, n in counts.most_common())
    return f"not won: {len(missed)} of {len(results)} ({how})"


def closing_hint(results: Iterable[EpisodeResult]) -> str | None:
    """What to do about the run's failures, if it has any: fix the cause, then --retry-errors."""
    failed = failures(results)
    if not failed:
        return None
    counts = ", ".join(f"{kind} {n}" for kind, n in kinds(failed).items())
    return (f"{len(failed)} episode{'s' if len(failed) != 1 else ''} failed ({counts}; reasons "
            "in results.jsonl): fix the cause, then re-run the same command with --retry-errors "
            "to play only those again")
