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
                 completion_tokens: int = 0) -> None:
        super().__init__(message)
        self.prompt_tokens = prompt_tokens
        self.completion_tokens = completion_tokens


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


class UnsafeFileError(LLMDPError):
    """A run folder's file is a symbolic link, a device, a pipe or far too large: llmdp
    neither reads nor writes it."""
