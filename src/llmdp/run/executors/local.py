"""``--executor local``: episodes in this process, or in W worker processes.

With more than one worker, each builds its own agent once and plays the games it is handed;
the parent alone writes results, so each line stays whole. A worker that dies mid-episode (a
segfault in native code, an OOM kill) is replaced, and its game is recorded as an error rather
than lost. Results equal a sequential run's: each episode's randomness derives from the run seed
and the game (`episodes.episode_rng`), not from which worker played it or when.

No worker outlives the run: the parent stops every worker it started before it returns (asking,
then SIGTERM, then SIGKILL), a worker whose parent dies (even while it is still starting) is
sent SIGTERM by the kernel, and SIGTERM closes a worker's agent (its planner pool and zygote)
on the way out; a worker never waits at exit for its events to be read.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import queue
import signal
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path

from llmdp.config import RunConfig
from llmdp.envs.contract import Game
from llmdp.errors import LLMDPError
from llmdp.planners._lapkt import silence_stdout_for_good  # loads no native code
from llmdp.registry import ENVIRONMENTS
from llmdp.run.executors.base import Executor, OnResult, plain
from llmdp.run.play_episode import failed_result
from llmdp.run.records import EpisodeResult

POLL_S = 0.5
MAX_FAILED_STARTS = 3
STOP_WAIT_S = 5.0  # how long a worker has for each way of being stopped


class LocalExecutor(Executor):
    """``--workers`` processes on this machine (this process itself for one worker)."""

    name = "local"

    def run(self, games: Sequence[Game], on_result: OnResult) -> None:
        config = self.config
        if config.workers > 1 and len(games) > 1:
            self.announce()
            run_parallel(games, config, config.workers, on_result)
            return
        from llmdp.build import build_agent
        from llmdp.run.play_episode import play_episode

        environment = ENVIRONMENTS.get(config.env)
        with build_agent(config, self.console) as agent:
            for game in games:
                on_result(*plain(*play_episode(agent, environment, game, config)))


def _exit_on_sigterm(signum, frame) -> None:
    raise SystemExit(128 + signum)  # unwinds: the agent's planner pool and zygote are closed


def _die_with(parent: int) -> None:
    """SIGTERM this worker when ``parent`` (the run) dies, and exit now if it already has."""
    try:
        import ctypes

        ctypes.CDLL(None).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG (Linux)
    except Exception:  # noqa: BLE001 - elsewhere the polling below still notices
        pass
    if os.getppid() != parent:
        raise SystemExit(0)


def _worker(config_dict: dict, tasks, events, worker_id: int, parent: int) -> None:
    from llmdp.build import build_agent
    from llmdp.run.play_episode import play_episode

    signal.signal(signal.SIGTERM, _exit_on_sigterm)
    _die_with(parent)
    # Exit never waits for the parent to read our events: it may be gone, and a full pipe
    # would hold this process (and its planner zygote) forever.
    events.cancel_join_thread()
    silence_stdout_for_good()
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    config = RunConfig(**config_dict)
    environment = ENVIRONMENTS.get(config.env)
    with build_agent(config, console=None) as agent:
        events.put(("ready", worker_id))
        while True:
            try:
                item = tasks.get(timeout=POLL_S)
            except queue.Empty:
                if os.getppid() != parent:  # the parent was killed: nobody will record results
                    return
                continue
            if item is None:
                return
            game = Game(item[0], Path(item[1]), item[2])
            result, trace = play_episode(agent, environment, game, config)
            events.put(("done", worker_id, asdict(result), [r.to_dict() for r in trace]))


def run_parallel(
    games: Sequence[Game],
    config: RunConfig,
    workers: int,
    on_result: OnResult,
) -> None:
    """Play `games` on `workers` processes, calling `on_result` in the parent as each ends."""
    _WorkerPool(games, config, workers, on_result).run()


class _WorkerPool:
    """The parent's side of `run_parallel`: workers, what each plays, what is left."""

    def __init__(self, games: Sequence[Game], config: RunConfig, workers: int,
                 on_result: OnResult) -> None:
        self.ctx = mp.get_context("spawn")
        self.events = self.ctx.Queue()
        self.config, self.workers, self.on_result = config, workers, on_result
        self.config_dict = asdict(config)
        self.pending = list(games)
        self.remaining = len(games)
        self.procs: dict[int, tuple[mp.Process, object]] = {}  # id -> (process, its task queue)
        self.current: dict[int, Game | None] = {}  # what each worker is playing now
        self.ready: set[int] = set()
        self.next_id = 0
        self.failed_starts = 0

    def run(self) -> None:
        for _ in range(min(self.workers, len(self.pending))):
            self.start_worker()
        try:
            while self.remaining:
                try:
                    event = self.events.get(timeout=POLL_S)
                except queue.Empty:
                    event = None
                if event is not None and event[1] in self.procs:
                    self.handle(event)
                self.replace_the_dead()
        finally:
            self.stop()

    def start_worker(self) -> None:
        tasks = self.ctx.Queue()
        proc = self.ctx.Process(target=_worker, daemon=True,
                                args=(self.config_dict, tasks, self.events, self.next_id,
                                      os.getpid()))
        proc.start()
        self.procs[self.next_id], self.current[self.next_id] = (proc, tasks), None
        self.next_id += 1

    def hand_out(self, wid: int) -> None:
        if self.pending:
            game = self.pending.pop(0)
            self.current[wid] = game
            self.procs[wid][1].put((game.name, str(game.path), game.task_type))

    def handle(self, event: tuple) -> None:
        """A worker is ready, or finished an episode: record it and hand out the next game."""
        wid = event[1]
        self.ready.add(wid)
        if event[0] == "done":
            self.current[wid] = None
            self.on_result(EpisodeResult.from_dict(event[2]), event[3])
            self.remaining -= 1
        self.hand_out(wid)

    def replace_the_dead(self) -> None:
        """Workers that died: their game recorded as an error, a new worker in their place."""
        for wid, (proc, _tasks) in list(self.procs.items()):
            if proc.is_alive():
                continue
            game = self.current.pop(wid, None)
            del self.procs[wid]
            if wid not in self.ready:
                self.failed_starts += 1
                if self.failed_starts >= MAX_FAILED_STARTS:
                    raise LLMDPError(
                        f"{self.failed_starts} worker processes died while starting (last exit "
                        f"code {proc.exitcode}): run with --workers 1 to see the error"
                    )
            if game is not None:  # it died mid-episode: record the game, replace the worker
                reason = f"worker process died (exit code {proc.exitcode}) during this episode"
                self.on_result(*plain(*failed_result(game, self.config, reason)))
                self.remaining -= 1
            if self.pending and len(self.procs) < self.workers:
                self.start_worker()

    def stop(self) -> None:
        """End every worker before the run goes on: asked (a ready one finishes), then
        SIGTERM (one still starting, or stuck), then SIGKILL; each one reaped."""
        procs = [proc for proc, _tasks in self.procs.values()]
        for _proc, tasks in self.procs.values():
            tasks.put(None)
        for ending in (None, "terminate", "kill"):
            for proc in procs:
                if ending is not None and proc.is_alive():
                    getattr(proc, ending)()
            for proc in procs:
                proc.join(timeout=STOP_WAIT_S)
            procs = [proc for proc in procs if proc.is_alive()]
            if not procs:
                return
