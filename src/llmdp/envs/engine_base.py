"""The bookkeeping every engine-backed `GameEnv` shares, apart from the contract it serves.

The contract (`envs.contract`) says what a game environment is; this base is one way to build
one over an engine that has no step limit of its own (TextWorld's).
"""

from __future__ import annotations

from typing import Any, Self

from llmdp.envs.contract import Game


class EngineBase:
    """What every TextWorld-backed `GameEnv` shares: its game and step limit, the episode's
    bookkeeping (steps taken, over or not, truncation at the limit), and a `close` that releases
    the engine once (also as a context manager). Subclasses start ``_env`` in `reset`."""

    def __init__(self, game: Game, step_limit: int) -> None:
        if step_limit < 1:
            raise ValueError("step_limit must be at least 1")
        self.game = game
        self.step_limit = step_limit
        self._env: Any = None
        self._steps = 0
        self._done = True

    def _started(self) -> None:
        """A new episode: no step taken, not over."""
        self._steps, self._done = 0, False

    def _check_playing(self) -> None:
        if self._env is None or self._done:
            raise RuntimeError("step() called before reset() or after the episode ended")

    def _counted(self, terminated: bool) -> bool:
        """Count one step; whether it reached the step limit (truncated) without ending."""
        self._steps += 1
        truncated = not terminated and self._steps >= self.step_limit
        self._done = terminated or truncated
        return truncated

    @property
    def steps(self) -> int:
        return self._steps

    def close(self) -> None:
        """Release the engine; safe to call twice."""
        if self._env is not None:
            self._env.close()
            self._env = None
        self._done = True

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
