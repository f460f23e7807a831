"""A warm process that forks planner workers on request (``python -m llmdp.planners._zygote``).

It imports LAPKT once, so each fork starts warm in milliseconds. It is started with
``subprocess`` (fork+exec), so it inherits none of the caller's threads, and unlike
multiprocessing's forkserver it never re-imports the caller's ``__main__``. Requests arrive on
stdin as ``spawn <planner> <unix socket path> <memory cap in MB>`` lines; each forked worker
connects to that socket and serves the pool through a `multiprocessing.connection.Connection`.
The zygote exits when its stdin closes (the pool's process ended).
"""

from __future__ import annotations

import os
import signal
import socket
import sys
from multiprocessing.connection import Connection


def _die_with_parent() -> None:
    """Linux: SIGKILL this worker when the zygote goes (the pool's process ended)."""
    try:
        import ctypes

        ctypes.CDLL(None).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except Exception:  # noqa: BLE001 - best effort off Linux
        pass


def _limit_memory(megabytes: int) -> None:
    """Cap a worker's address space: a hopeless search grows ~60 MB/s until its timeout, and
    past the cap it fails (reported as ERROR) instead of starving the machine."""
    if megabytes > 0:
        limit = megabytes * 1024 * 1024
        try:
            import resource

            resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
        except (ImportError, ValueError, OSError):  # pragma: no cover - not on Linux
            pass


def _run_worker(planner: str, path: str, megabytes: int) -> None:
    from llmdp.planners import _worker

    _die_with_parent()
    _limit_memory(megabytes)
    signal.signal(signal.SIGCHLD, signal.SIG_DFL)  # clingo's subprocess needs waitpid
    os.close(0)
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    sock.connect(path)
    conn = Connection(sock.detach())
    conn.send(("hello", os.getpid()))
    _worker.main(conn, planner)


def _warm_up() -> None:
    """Solve a tiny problem once, so that forks inherit every cache and first-call setup."""
    from llmdp.pddl.domain import type_facts
    from llmdp.pddl.model import Atom, Exists, Problem
    from llmdp.planners.lapkt_direct import BfsfPlanner

    objects = (("apple_1", "apple"), ("countertop_1", "countertop"), ("fridge_1", "fridge"))
    init = type_facts(objects) | {Atom("inReceptacle", ("apple_1", "countertop_1"))}
    goal = Exists((("?t", "apple"), ("?r", "fridge")), Atom("inReceptacle", ("?t", "?r")))
    BfsfPlanner().solve(Problem("warm-up", objects, init, goal), 5.0)


def main() -> None:
    """Fork one worker per request line until stdin closes."""
    from llmdp.planners import _lapkt, _worker  # noqa: F401 - the preload every fork inherits

    _lapkt.silence_stdout_for_good()
    try:
        _warm_up()
    except Exception:  # noqa: BLE001, S110 - only a speed-up; workers report real failures
        pass
    _lapkt.remove_plan_file()
    signal.signal(signal.SIGCHLD, signal.SIG_IGN)  # the kernel reaps finished workers
    for raw in sys.stdin.buffer:
        words = raw.decode().split()
        if len(words) != 4 or words[0] != "spawn" or not words[3].isdigit():
            continue
        if os.fork() == 0:
            code = 0
            try:
                _run_worker(words[1], words[2], int(words[3]))
            except BaseException:  # noqa: BLE001 - a worker never returns into this loop
                code = 1
            finally:
                os._exit(code)


if __name__ == "__main__":
    main()
