"""Episodes in W worker processes; the parent alone writes results, so each line stays whole.

Each worker builds its own agent once and plays the games it is handed. A worker that dies
mid-episode (a segfault in native code, an OOM kill) is replaced, and its game is recorded as an
error rather than lost. Results equal a sequential run's: each episode's randomness derives from
the run seed and the game (`runner.episode_rng`), not from which worker played it or when.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import queue
import signal
from collections.abc import Callable, Sequence
from dataclasses import asdict
from pathlib import Path

from llmdp.config import RunConfig
from llmdp.envs.games import Game
from llmdp.errors import LLMDPError
from llmdp.eval.records import EpisodeResult
from llmdp.planners._lapkt import silence_stdout_for_good  # loads no native code

POLL_S = 0.5
MAX_FAILED_STARTS = 3


def _worker(config_dict: dict, tasks, events, worker_id: int) -> None:
    from llmdp.agent_factory import build_agent
    from llmdp.eval.runner import run_episode_safely

    silence_stdout_for_good()
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    parent = os.getppid()
    config = RunConfig(**config_dict)
    with build_agent(config, console=None) as play:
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
            result, trace = run_episode_safely(play, Game(item[0], Path(item[1]), item[2]), config)
            events.put(("done", worker_id, asdict(result), trace))


def run_parallel(
    games: Sequence[Game],
    config: RunConfig,
    workers: int,
    on_result: Callable[[EpisodeResult, list[dict]], None],
) -> None:
    """Play `games` on `workers` processes, calling `on_result` in the parent as each ends."""
    ctx = mp.get_context("spawn")
    events = ctx.Queue()
    config_dict = asdict(config)
    pending = list(games)
    procs: dict[int, tuple[mp.Process, object]] = {}  # worker id -> (process, its task queue)
    current: dict[int, Game | None] = {}  # what each worker is playing now
    next_id = 0

    def start_worker() -> None:
        nonlocal next_id
        tasks = ctx.Queue()
        proc = ctx.Process(target=_worker, args=(config_dict, tasks, events, next_id), daemon=True)
        proc.start()
        procs[next_id], current[next_id] = (proc, tasks), None
        next_id += 1

    def hand_out(wid: int) -> None:
        if pending:
            game = pending.pop(0)
            current[wid] = game
            procs[wid][1].put((game.name, str(game.path), game.task_type))

    for _ in range(min(workers, len(games))):
        start_worker()
    remaining = len(games)
    ready: set[int] = set()
    failed_starts = 0
    try:
        while remaining:
            try:
                event = events.get(timeout=POLL_S)
            except queue.Empty:
                event = None
            if event is not None and event[1] in procs:
                wid = event[1]
                ready.add(wid)
                if event[0] == "done":
                    current[wid] = None
                    on_result(EpisodeResult.from_dict(event[2]), event[3])
                    remaining -= 1
                hand_out(wid)
            for wid, (proc, _tasks) in list(procs.items()):
                if proc.is_alive():
                    continue
                game = current.pop(wid, None)
                del procs[wid]
                if wid not in ready:
                    failed_starts += 1
                    if failed_starts >= MAX_FAILED_STARTS:
                        raise LLMDPError(
                            f"{failed_starts} worker processes died while starting (last exit "
                            f"code {proc.exitcode}): run with --workers 1 to see the error"
                        )
                if game is not None:  # it died mid-episode: record the game, replace the worker
                    reason = f"worker process died (exit code {proc.exitcode}) during this episode"
                    result = EpisodeResult(game=game.name, task_type=game.task_type,
                                           success=False, steps=0, error=reason,
                                           agent=config.agent, seed=config.seed)
                    on_result(result, [{"kind": "episode", "game": game.name},
                                       {"kind": "end", "success": False, "error": reason}])
                    remaining -= 1
                if pending and len(procs) < workers:
                    start_worker()
    finally:
        for _proc, tasks in procs.values():
            tasks.put(None)
        for proc, _tasks in procs.values():
            proc.join(timeout=5)
            if proc.is_alive():
                proc.terminate()
