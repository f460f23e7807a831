"""One root exception for everything llmdp raises on purpose, each message naming the fix."""

from __future__ import annotations


class LLMDPError(Exception):
    """Root of llmdp's own errors: the CLI prints these as one line, never a traceback."""


class DataError(LLMDPError):
    """The ALFWorld data folder, a split or a game file is missing or malformed."""


class GoalError(LLMDPError):
    """A PDDL goal (from the LLM or the offline translator) is malformed or ill-typed.

    An LLM's failed goals still cost tokens: they travel with the error, so the episode counts
    them."""

    def __init__(self, message: str = "", *, prompt_tokens: int = 0,
                 completion_tokens: int = 0, reasoning_tokens: int = 0) -> None:
        super().__init__(message)
        self.prompt_tokens = prompt_tokens
        self.completion_tokens = completion_tokens
        self.reasoning_tokens = reasoning_tokens


class TaskParseError(LLMDPError):
    """The offline language module cannot read a task sentence."""


class PlannerError(LLMDPError):
    """The planner backend is missing or failed in a way that is not a plan status."""


class LLMError(LLMDPError):
    """The LLM endpoint is unreachable or keeps failing after retries."""


class ConfigError(LLMDPError):
    """A command-line option or environment variable has a bad value."""


class WriteError(LLMDPError):
    """A file could not be written: a full disk, a read-only file system, a folder in the way."""


class GoalTooHard(PlannerError):
    """Checking a goal would try more bindings than the simulator's budget (MAX_BINDINGS)."""


class BeliefError(LLMDPError):
    """W or B was asked something that cannot fit them (a bad sample, an unknown action)."""


class ObservationError(LLMDPError):
    """A text the agent relies on (the first observation) lacks the sentence it should hold."""


class RepeatedFailures(LLMDPError):
    """K episodes in a row failed with the same error: the run stops (exit 1)."""

    def __init__(self, count: int, error: str) -> None:
        super().__init__(f"stopped after {count} episodes in a row failed with the same error: "
                         f"{error}")
        self.count, self.error = count, error


class ReportError(LLMDPError):
    """A run folder to report on is missing, empty or unreadable."""


class UnsafeFileError(LLMDPError):
    """A run folder's file is a symbolic link, a device, a pipe or far too large: llmdp
    neither reads nor writes it."""
