"""The resumable run loop: every game of a split once, a result line as each episode ends.

Re-running the same configuration resumes it: finished games (already in results.jsonl) are
skipped, damaged and duplicate lines are repaired away, and a different configuration in the
same folder is refused; one eval holds the folder at a time (`RunFolder.lock`).
`--retry-errors` re-runs only the episodes that ended in an error. Episodes are played by the
configured executor; the tables are printed at the end, on Ctrl-C, and when a write fails.
"""

from __future__ import annotations

import signal
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from rich.console import Console

from llmdp.config import RunConfig, check_resume
from llmdp.envs.contract import Game
from llmdp.errors import WriteError
from llmdp.eval.records import EpisodeResult
from llmdp.eval.run_folder import RunFolder
from llmdp.llm.factory import check_cache
from llmdp.registry import ENVIRONMENTS, EXECUTORS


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


def run(config: RunConfig, console: Console | None = None) -> int:
    """Play the run (resuming it), print the tables; 0 when done, 130 when interrupted, 1 when
    a write failed (a full disk, a read-only file system) after the partial table."""
    console = console or Console(stderr=False)
    executor_class = EXECUTORS.get(config.executor)
    executor_class.check(config)
    games = ENVIRONMENTS.get(config.env).list_games(config.split, config.data)
    if config.limit is not None:
        games = games[: config.limit]
    folder = RunFolder(Path(config.out))
    folder.prepare()
    with folder.lock():
        check_resume(config, folder.path)
        check_cache(config)
        folder.write_config(config.to_json())
        done, todo = _resume(config, folder, games, console)
        return _play(config, folder, games, done, todo, console)


def _resume(config: RunConfig, folder: RunFolder, games: list[Game],
            console: Console) -> tuple[list[EpisodeResult], list[Game]]:
    """What is done already (after repairing the results file) and what is left to play."""
    dropped = folder.repair()
    if dropped:
        say(console, f"repaired {folder.results}: dropped {dropped} damaged or duplicate "
                     "line(s); their games are played again")
    results = folder.load()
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


def _play(config: RunConfig, folder: RunFolder, games: list[Game], done: list[EpisodeResult],
          todo: list[Game], console: Console) -> int:
    from llmdp.eval.progress import Progress
    from llmdp.eval.tables import print_table

    executor_class = EXECUTORS.get(config.executor)
    stopped: BaseException | None = None
    quiet = None if config.progress else True
    with Progress(total=len(games), done=done, quiet=quiet, console=console) as bar:

        def on_result(result: EpisodeResult, trace: list[dict]) -> None:
            with ctrl_c_deferred():
                folder.record(result, trace)
                done.append(result)
                bar.update(result)

        try:
            executor_class(config, console).run(todo, on_result)
        except (KeyboardInterrupt, WriteError) as exc:
            stopped = exc
    print_table(done, console, config=config.public(), title=f"{folder.path}")
    say(console, f"results: {folder.results}")
    if isinstance(stopped, WriteError):
        print(f"llmdp: error: {stopped} (the run stopped; re-run to resume)", file=sys.stderr)
        return 1
    if stopped is not None:
        console.print("interrupted: re-run the same command to resume", style="yellow")
        return 130
    return 0


def say(console: Console, text: str) -> None:
    """One plain line: paths and names may hold brackets that rich would read as markup."""
    console.print(text, markup=False, highlight=False)
