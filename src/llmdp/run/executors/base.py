"""The executor contract: play these games, call back with each finished episode.

Only the caller (the run loop, in the parent process) writes results, so each line stays
whole; traces arrive as the JSON objects of their file (they cross process boundaries). An
executor that loses a game (a worker that died, a lost Ray actor) records it with
`run.play_episode.failed_result` rather than dropping it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

from llmdp.envs.contract import Game
from llmdp.episode import Record
from llmdp.needs import LLM, run_needs
from llmdp.run.records import EpisodeResult

if TYPE_CHECKING:
    from rich.console import Console

    from llmdp.config import RunConfig

OnResult = Callable[[EpisodeResult, list[dict]], None]  # the trace as its file's JSON objects


def plain(result: EpisodeResult, trace: list[Record]) -> tuple[EpisodeResult, list[dict]]:
    """An episode as executors hand it over: the result and the trace as JSON objects."""
    return result, [record.to_dict() for record in trace]


class Executor:
    """Plays the games of a run; subclasses implement `run`."""

    name = ""

    def __init__(self, config: RunConfig, console: Console | None = None) -> None:
        self.config = config
        self.console = console

    @classmethod
    def check(cls, config: RunConfig) -> None:
        """Say now, before any episode, what this executor lacks (ConfigError)."""

    def run(self, games: Sequence[Game], on_result: OnResult) -> None:
        raise NotImplementedError

    def announce(self) -> None:
        """The parts' one-line notes, when agents are built out of sight (other processes)."""
        if self.console is None:
            return
        config = self.config
        if config.language == "offline" and config.agent == "llmdp":
            from llmdp.language.offline import STAND_IN_NOTE

            self.console.print(f"language: {STAND_IN_NOTE}", style="dim", markup=False)
        if LLM in run_needs(config):
            from llmdp.llm.factory import build_chat, describe

            self.console.print(f"LLM: {describe(build_chat(config))}", style="dim",
                               markup=False, highlight=False)
