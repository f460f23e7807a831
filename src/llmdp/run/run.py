"""The resumable run loop: every game of a split once, a result line as each episode ends.

Re-running the same configuration resumes it: finished games (already in results.jsonl) are
skipped, damaged and duplicate lines are repaired away, and a different configuration in the
same folder is refused; one eval holds the folder at a time (`RunFolder.lock`).
`--retry-errors` re-runs only the episodes that ended in an error. Episodes are played by the
configured executor; the tables are printed, and summary.json written, at the end, on Ctrl-C,
when repeated failures stop the run and when a write fails.
"""

from __future__ import annotations

import signal
import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from rich.console import Console

from llmdp.config import RunConfig, check_resume
from llmdp.console import LogConsole
from llmdp.envs.contract import Game
from llmdp.errors import RepeatedFailures, WriteError
from llmdp.llm.factory import check_cache
from llmdp.planners.pool import memory_from_env
from llmdp.registry import ENVIRONMENTS, EXECUTORS
from llmdp.report.figures import Run
from llmdp.run.game_selection import check_selection_holds, select_games
from llmdp.run.records import EpisodeResult
from llmdp.run.run_folder import RunFolder
from llmdp.run.summary import run_context, run_summary


def pending_games(games: list[Game], results: list[EpisodeResult]) -> list[Game]:
    """Games without a result yet (`--retry-errors` drops error results before asking)."""
    done = {r.game for r in results}
    return [g for g in games if g.name not in done]


@contextmanager
def ctrl_c_deferred() -> Iterator[None]:
    """Hold a Ctrl-C until the block ends, so that a result is recorded whole or not at all
    (on disk and in the table alike); outside the main thread, nothing to hold."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    pending: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: pending.append(signum))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
        if pending:
            raise KeyboardInterrupt


def check_endpoint_first(config: RunConfig, todo: list[Game], console: Console) -> RunConfig:
    """One cheap request before any episode when a part of the run needs the LLM: a dead
    endpoint stops here in seconds (LLMError, exit 2) instead of failing every game slowly.
    The configuration comes back with what the check learned of the model (`endpoint_shape`),
    so that every process of the run shapes its requests so from the first."""
    from llmdp.llm.probe import learn_endpoint
    from llmdp.needs import LLM, run_needs

    if todo and config.endpoint_check and LLM in run_needs(config):
        note, shape = learn_endpoint(config)
        for line in note.splitlines():
            say(console, f"LLM: {line}", style="dim")
        if shape is not None:
            return replace(config, endpoint_shape=shape.to_json())
    return config


@dataclass(frozen=True)
class RunOutcome:
    """How one run loop ended: its status, what ended it early (None: it played what it was
    given), the summary it wrote (None when writing it failed) and the closing advice (some
    episodes failed). `exit_code` is the command's answer."""

    status: str
    ending: BaseException | None
    summary: dict[str, Any] | None
    hint: str | None = None

    @property
    def exit_code(self) -> int:
        """0 when every episode was played, 1 when some failed, repeated failures stopped the
        run or a write failed, 130 when interrupted."""
        if isinstance(self.ending, KeyboardInterrupt):
            return 130
        if isinstance(self.ending, (WriteError, RepeatedFailures)) or self.hint:
            return 1
        return 0


def run(config: RunConfig, console: Console | None = None) -> int:
    """`llmdp eval`'s run (resuming it), the tables printed; the exit code (`RunOutcome`)."""
    outcome = run_loop(config, console)
    if isinstance(outcome.ending, WriteError):
        print(f"llmdp: error: {outcome.ending} (the run stopped; re-run to resume)",
              file=sys.stderr)
    return outcome.exit_code


def run_loop(config: RunConfig, console: Console | None = None) -> RunOutcome:
    """Play the run (resuming it), write summary.json and print the tables; how it ended.
    Bad configurations, data and endpoints raise llmdp's errors before anything is played."""
    from llmdp.run.provenance import now

    started_at, clock = now(), time.monotonic()
    console = console or LogConsole()
    executor_class = EXECUTORS.get(config.executor)
    executor_class.check(config)
    environment = ENVIRONMENTS.get(config.env)
    # config.json says which data folder was used ("data" is no part of a run's identity).
    config = replace(config, data=str(environment.data_folder(config.data)))
    split = environment.list_split(config.split, config.data, config.settings)  # makes none
    games = environment.make_games(select_games(split, environment.task_types, config.limit,
                                                config.first),
                                   config.data, config.settings, config.workers)
    folder = RunFolder(Path(config.out))
    # Nothing is written before the configuration fits the folder and the endpoint answered.
    check_resume(config, folder.path)
    check_cache(config)
    memory_from_env()  # a bad $LLMDP_PLANNER_MEMORY_MB would kill every worker as it starts
    config = check_endpoint_first(config, pending_games(games, _recorded(config, folder, games)),
                                  console)
    folder.prepare()
    with folder.lock():
        check_resume(config, folder.path)  # again: another eval may have written meanwhile
        _recorded(config, folder, games)
        folder.write_config(config.to_json())
        done, todo = _resume(config, folder, games, console)
        ending = play(config, folder, todo, done, len(games), console)
        summary: dict[str, Any] | None = None
        with ctrl_c_deferred():
            status = _status(ending, done, games)
            context = run_context(config, environment, len(split), games, status, started_at,
                                  time.monotonic() - clock)
            try:
                summary = run_summary(Run(folder.path, config.public(), tuple(done)),
                                      environment.task_types, context,
                                      tuple(environment.task_groups.items()))
                folder.write_summary(summary)
            except WriteError as exc:
                ending, summary = ending or exc, None
        hint = close(config, folder, done, ending, console, len(split))
        return RunOutcome(status, ending, summary, hint)


def _recorded(config: RunConfig, folder: RunFolder, games: list[Game]) -> list[EpisodeResult]:
    """The results already there (none for a new folder), once they fit the selection: the
    folder's record must never be rewritten to describe fewer games than it holds."""
    recorded = folder.read_results() if folder.results.is_file() else []
    check_selection_holds((r.game for r in recorded), games, folder.path, config.limit,
                          config.first)
    return recorded


def _resume(config: RunConfig, folder: RunFolder, games: list[Game],
            console: Console) -> tuple[list[EpisodeResult], list[Game]]:
    """What is done already (after repairing the results file) and what is left to play."""
    dropped = folder.repair()
    if dropped:
        say(console, f"repaired {folder.results}: dropped {dropped} damaged or duplicate "
                     "line(s); their games are played again")
    results = folder.read_results()
    if config.retry_errors:
        kept = [r for r in results if not r.error]
        if len(kept) != len(results):
            folder.rewrite(kept)
            say(console, f"retrying {len(results) - len(kept)} episode(s) that ended in an error")
        results = kept
    todo = pending_games(games, results)
    names = {g.name for g in games}
    if len(todo) < len(games):
        say(console, f"resuming {folder.path}: {len(games) - len(todo)} of {len(games)} games "
                     "done")
    return [r for r in results if r.game in names], todo


def _status(ending: BaseException | None, done: list[EpisodeResult], games: list[Game]) -> str:
    if isinstance(ending, KeyboardInterrupt):
        return "interrupted"
    if isinstance(ending, (RepeatedFailures, WriteError)):
        return "stopped"
    return "finished" if len({r.game for r in done}) >= len(games) else "incomplete"


def play(config: RunConfig, folder: RunFolder, todo: list[Game], done: list[EpisodeResult],
         total: int, console: Console) -> BaseException | None:
    """Play ``todo``, recording each episode as it ends (into ``done`` too); what ended the run
    early (Ctrl-C, repeated failures, a failed write), or None."""
    from llmdp.run.failures import FailureWatch
    from llmdp.run.progress import Progress

    watch = FailureWatch(config.max_consecutive_errors, console)
    quiet = None if config.progress else True
    with Progress(total=total, done=done, quiet=quiet, console=console) as bar:

        def on_result(result: EpisodeResult, trace: list[dict]) -> None:
            with ctrl_c_deferred():
                folder.record(result, trace)
                done.append(result)
                bar.update(result)
            watch.see(result)

        try:
            EXECUTORS.get(config.executor)(config, console).run(todo, on_result)
        except (KeyboardInterrupt, RepeatedFailures, WriteError) as exc:
            return exc
    return None


def close(config: RunConfig, folder: RunFolder, done: list[EpisodeResult],
          ending: BaseException | None, console: Console, split_games: int) -> str | None:
    """The tables, then why the run ended and what to do next; the closing advice when some
    episodes failed (None otherwise)."""
    from llmdp.report.tables import print_table
    from llmdp.run.failures import closing_hint

    print_table(done, console, config=config.public(), title=f"{folder.path}",
                split_games=split_games)
    say(console, f"results: {folder.results} (summary: {folder.summary.name})")
    if isinstance(ending, WriteError):
        return None
    if isinstance(ending, KeyboardInterrupt):
        console.print("interrupted: re-run the same command to resume", style="yellow")
        return None
    if isinstance(ending, RepeatedFailures):
        say(console, f"llmdp: {ending}", style="bold red")
        console.print("fix the cause, then re-run the same command with --retry-errors (or "
                      "--max-consecutive-errors 0 to never stop)", style="yellow")
        return None
    hint = closing_hint(done)
    if hint:
        say(console, hint, style="yellow")
    return hint or None


def say(console: Console, text: str, style: str | None = None) -> None:
    """One plain line: paths and names may hold brackets that rich would read as markup."""
    console.print(text, style=style, markup=False, highlight=False)
