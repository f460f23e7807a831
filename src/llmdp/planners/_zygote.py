"""A warm process that forks planner workers on request (``python -m llmdp.planners._zygote``).

It imports LAPKT once, so each fork starts warm in milliseconds. It is started with
``subprocess`` (fork+exec), so it inherits none of the caller's threads, and unlike
multiprocessing's forkserver it never re-imports the caller's ``__main__``. Requests arrive on
stdin as ``spawn <planner> <PDDL domain> <unix socket path> <memory cap in MB>`` lines; each
forked worker connects to that socket and serves the pool through a
`multiprocessing.connection.Connection`. The first request for a domain imports it and solves
one tiny problem before forking, so every later fork starts warm. The zygote exits when its
stdin closes (the pool's process ended).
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


def socket_address(path: str) -> str:
    """``@name`` is Linux's abstract socket namespace (no file to leave behind), else a path."""
    return "\0" + path[1:] if path.startswith("@") else path


def _run_worker(planner: str, domain: str, path: str, megabytes: int) -> None:
    from llmdp.planners import _worker

    _die_with_parent()
    _limit_memory(megabytes)
    signal.signal(signal.SIGCHLD, signal.SIG_DFL)  # clingo's subprocess needs waitpid
    os.close(0)
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    sock.connect(socket_address(path))
    conn = Connection(sock.detach())
    conn.send(("hello", os.getpid()))
    _worker.main(conn, planner, domain)


def _warm_up(domain_name: str, warmed: set[str]) -> None:
    """Import a domain and solve its tiny warm-up problem once, before the first fork for it,
    so that forks inherit every cache and first-call setup."""
    if domain_name in warmed:
        return
    warmed.add(domain_name)
    from llmdp.planners import _lapkt
    from llmdp.registry import DOMAINS

    try:
        domain = DOMAINS.get(domain_name)
        problem = domain.warm_up_problem()
        if problem is not None:
            from llmdp.planners.lapkt_direct import BfsfPlanner

            BfsfPlanner(domain).solve(problem, 5.0)
    except Exception:  # noqa: BLE001, S110 - only a speed-up; workers report real failures
        pass
    _lapkt.remove_plan_file()


def main() -> None:
    """Fork one worker per request line until stdin closes."""
    from llmdp.planners import _lapkt, _worker  # noqa: F401 - the preload every fork inherits

    _lapkt.silence_stdout_for_good()
    signal.signal(signal.SIGCHLD, signal.SIG_IGN)  # the kernel reaps finished workers
    warmed: set[str] = set()
    for raw in sys.stdin.buffer:
        words = raw.decode().split()
        if len(words) != 5 or words[0] != "spawn" or not words[4].isdigit():
            continue
        _warm_up(words[2], warmed)
        if os.fork() == 0:
            code = 0
            try:
                _run_worker(words[1], words[2], words[3], int(words[4]))
            except BaseException:  # noqa: BLE001 - a worker never returns into this loop
                code = 1
            finally:
                os._exit(code)


if __name__ == "__main__":
    main()
