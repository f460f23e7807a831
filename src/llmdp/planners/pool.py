"""Solve the N problems of one replan in parallel on warm worker processes.

Workers are forked by a zygote process (`_zygote`) that has LAPKT loaded, so a new worker is
ready in milliseconds and a pool per episode is affordable. The C++ planner's stdout goes to
/dev/null inside the workers and its crashes kill only a worker: a worker that dies is
replaced and its problem reported as ERROR; one that runs past the per-problem timeout is
killed, replaced, and its problem reported as TIMEOUT. No problem is ever lost.
"""

from __future__ import annotations

import atexit
import contextlib
import itertools
import os
import select
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field
from multiprocessing.connection import Connection, wait
from pathlib import Path

from llmdp.errors import ConfigError, PlannerError
from llmdp.numbers import is_whole_number
from llmdp.pddl.model import Problem
from llmdp.planners import DEFAULT_PLANNER
from llmdp.planners._lapkt import remove_plan_file
from llmdp.planners._zygote import socket_address
from llmdp.planners.base import DEFAULT_TIMEOUT_S, PlanResult, PlanStatus
from llmdp.registry import DOMAINS, PLANNERS

_START_TIMEOUT = 60.0  # the first worker waits for the zygote to import LAPKT
DEFAULT_MEMORY_MB = 2048


class _Zygote:
    """The per-process zygote, started on first use and restarted if it died."""

    _lock = threading.Lock()
    _proc: subprocess.Popen | None = None
    _owner = 0

    @classmethod
    def request(cls, planner: str, domain: str, path: str, memory_mb: int) -> None:
        line = f"spawn {planner} {domain} {path} {memory_mb}\n".encode()
        with cls._lock:
            proc = cls._proc
            if proc is None or cls._owner != os.getpid() or proc.poll() is not None:
                proc = cls._start()
            assert proc.stdin is not None
            try:
                proc.stdin.write(line)
                proc.stdin.flush()
            except (BrokenPipeError, OSError):
                proc = cls._start()
                assert proc.stdin is not None
                proc.stdin.write(line)
                proc.stdin.flush()

    @classmethod
    def alive(cls) -> bool:
        with cls._lock:
            proc = cls._proc
            return proc is not None and cls._owner == os.getpid() and proc.poll() is None

    @classmethod
    def _start(cls) -> subprocess.Popen:
        package_root = str(Path(__file__).resolve().parents[2])
        env = dict(os.environ)
        env["PYTHONPATH"] = os.pathsep.join(p for p in (package_root,
                                                         env.get("PYTHONPATH", "")) if p)
        cls._proc = subprocess.Popen(
            [sys.executable, "-m", "llmdp.planners._zygote"], stdin=subprocess.PIPE,
            stdout=subprocess.DEVNULL, env=env, start_new_session=True)
        cls._owner = os.getpid()
        return cls._proc

    @classmethod
    def stop(cls) -> None:
        proc = cls._proc
        if proc is not None and cls._owner == os.getpid():
            with contextlib.suppress(Exception):
                assert proc.stdin is not None
                proc.stdin.close()
            with contextlib.suppress(Exception):
                proc.wait(timeout=2)
            if proc.poll() is None:
                proc.kill()
        cls._proc = None


atexit.register(_Zygote.stop)


@dataclass
class _Worker:
    pid: int
    conn: Connection
    job: int | None = None
    index: int = -1
    deadline: float = 0.0
    started: float = field(default=0.0)


def memory_from_env() -> int:
    """$LLMDP_PLANNER_MEMORY_MB as a whole number of MB, else the default; ConfigError (named,
    with the fix) for anything else, before any worker starts."""
    text = os.environ.get("LLMDP_PLANNER_MEMORY_MB", "").strip()
    if not text:
        return DEFAULT_MEMORY_MB
    if not is_whole_number(text, max_digits=9):
        raise ConfigError(f"LLMDP_PLANNER_MEMORY_MB={text[:40]!r} is not a whole number of MB: "
                          f"set it to e.g. {DEFAULT_MEMORY_MB} (0 for no cap) or unset it")
    return int(text)


def _socket_name() -> tuple[str | None, str]:
    """(temp folder or None, the workers' socket): on Linux an abstract socket, which leaves
    no file behind a process killed before `close` (elsewhere a socket file in a temp folder)."""
    if sys.platform.startswith("linux"):
        return None, f"@llmdp-pool-{os.getpid()}-{os.urandom(8).hex()}"
    folder = tempfile.mkdtemp(prefix="llmdp-pool-")
    return folder, os.path.join(folder, "workers.sock")


def _kill(pid: int) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.kill(pid, signal.SIGKILL)
    remove_plan_file(pid)  # a killed worker cannot tidy up after itself


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except (ProcessLookupError, PermissionError):
        return False
    return True


class PlannerPool:
    """A fixed number of warm planner processes; use as a context manager or call `close`.

    ``solve_all`` returns one `PlanResult` per problem, in order. ``memory_mb`` caps each
    worker's address space (default: $LLMDP_PLANNER_MEMORY_MB, else 2048; 0 for no cap): a
    search that hits it ends as ERROR. Not thread-safe.
    """

    def __init__(self, workers: int = 2, planner: str = DEFAULT_PLANNER, *,
                 domain: str, memory_mb: int | None = None) -> None:
        self._closed = True
        if memory_mb is None:
            memory_mb = memory_from_env()
        if memory_mb < 0:
            raise ConfigError(f"memory_mb must be 0 (no cap) or positive, got {memory_mb}")
        self.memory_mb = memory_mb
        PLANNERS.check(planner)
        self.domain = DOMAINS.check(domain)
        if workers < 1:
            raise ConfigError(f"a planner pool needs at least one worker, got {workers}")
        self.planner = planner
        self._jobs = itertools.count()
        self._dir, self._path = _socket_name()
        self._listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self._listener.bind(socket_address(self._path))
        self._listener.listen(64)
        self._closed = False
        self._workers: list[_Worker] = []
        try:
            self._workers = self._spawn(workers)
        except BaseException:
            self.close()
            raise

    def _spawn(self, count: int) -> list[_Worker]:
        for _ in range(count):
            _Zygote.request(self.planner, self.domain, self._path, self.memory_mb)
        out = []
        deadline = time.monotonic() + _START_TIMEOUT
        while len(out) < count:
            if time.monotonic() > deadline:
                raise PlannerError(f"planner workers did not start within {_START_TIMEOUT:g} s; "
                                   f"run `python -m llmdp.planners._zygote` to see why")
            ready, _, _ = select.select([self._listener], [], [], 0.25)
            if not ready:
                if not _Zygote.alive():  # it died before forking them: ask a new one
                    for _ in range(count - len(out)):
                        _Zygote.request(self.planner, self.domain, self._path, self.memory_mb)
                continue
            sock, _ = self._listener.accept()
            conn = Connection(sock.detach())
            if not conn.poll(_START_TIMEOUT):
                conn.close()
                continue
            _, pid = conn.recv()
            out.append(_Worker(pid, conn))
        return out

    def _replace(self, worker: _Worker) -> _Worker:
        _kill(worker.pid)
        worker.conn.close()
        (fresh,) = self._spawn(1)
        self._workers[self._workers.index(worker)] = fresh
        return fresh

    def worker_pids(self) -> list[int]:
        """The workers' process ids (they change when a worker is replaced)."""
        return [w.pid for w in self._workers]

    def solve(self, problem: Problem, timeout: float = DEFAULT_TIMEOUT_S) -> PlanResult:
        """One problem (so a pool is a `Planner` too)."""
        return self.solve_all([problem], timeout)[0]

    def solve_all(self, problems: Sequence[Problem],
                  timeout: float = DEFAULT_TIMEOUT_S) -> list[PlanResult]:
        """Results in the order of ``problems``; ``timeout`` is per problem, from its dispatch."""
        if self._closed:
            raise ConfigError("this PlannerPool is closed; create a new one")
        results: list[PlanResult | None] = [None] * len(problems)
        pending = deque(range(len(problems)))
        retried: set[int] = set()
        while pending or any(w.job is not None for w in self._workers):
            for worker in list(self._workers):
                if worker.job is None and pending:
                    self._dispatch(worker, pending.popleft(), problems, timeout, results)
            busy = [w for w in self._workers if w.job is not None]
            if not busy:
                continue
            wait_for = max(0.0, min(w.deadline for w in busy) - time.monotonic())
            ready = set(wait([w.conn for w in busy], timeout=wait_for))
            for worker in busy:
                if worker.conn in ready:
                    index = worker.index
                    if self._collect(worker, results) and index not in retried:
                        retried.add(index)  # the worker's own memory, not the problem's
                        results[index] = None
                        pending.appendleft(index)
                elif time.monotonic() >= worker.deadline:
                    results[worker.index] = PlanResult(
                        PlanStatus.TIMEOUT, (), time.monotonic() - worker.started,
                        message=f"no plan within {timeout:g} s; the planner worker was stopped "
                                f"and replaced")
                    self._replace(worker)
        return [r if r is not None else PlanResult(PlanStatus.ERROR, message="lost by the pool")
                for r in results]

    def _dispatch(self, worker: _Worker, index: int, problems: Sequence[Problem],
                  timeout: float, results: list[PlanResult | None]) -> None:
        job = next(self._jobs)
        try:
            worker.conn.send((job, problems[index], timeout))
        except (BrokenPipeError, ConnectionError, OSError):
            worker = self._replace(worker)  # it died while idle: try once on a fresh one
            try:
                worker.conn.send((job, problems[index], timeout))
            except (BrokenPipeError, ConnectionError, OSError):
                results[index] = PlanResult(PlanStatus.ERROR,
                                            message="could not reach a planner worker")
                return
        worker.job, worker.index = job, index
        worker.started = time.monotonic()
        worker.deadline = worker.started + timeout

    def _collect(self, worker: _Worker, results: list[PlanResult | None]) -> bool:
        """Take the worker's answer; True when it ran out of memory (then it is replaced: a
        worker's address space grows over the problems it solved, so the problem deserves one
        more try on a fresh worker)."""
        try:
            job, result = worker.conn.recv()
        except (EOFError, ConnectionError, OSError):
            results[worker.index] = PlanResult(
                PlanStatus.ERROR, (), time.monotonic() - worker.started,
                message=f"the planner worker died on this problem (a crash in the C++ planner, "
                        f"its memory cap of {self.memory_mb} MB, or a kill); it was replaced")
            self._replace(worker)
            return False
        if job != worker.job:
            return False
        results[worker.index] = result
        worker.job = None
        if result.status is PlanStatus.ERROR and result.message.startswith("MemoryError"):
            self._replace(worker)
            return True
        return False

    def close(self) -> None:
        """Stop the workers (politely, then by force); safe to call twice."""
        if getattr(self, "_closed", True):
            return
        self._closed = True
        for worker in self._workers:
            with contextlib.suppress(Exception):
                worker.conn.send(None)
            with contextlib.suppress(Exception):
                worker.conn.close()
        deadline = time.monotonic() + 1.0
        for worker in self._workers:
            while _alive(worker.pid) and time.monotonic() < deadline:
                time.sleep(0.005)
            if _alive(worker.pid):
                _kill(worker.pid)
        with contextlib.suppress(Exception):
            self._listener.close()
        if self._dir:
            shutil.rmtree(self._dir, ignore_errors=True)

    def __enter__(self) -> PlannerPool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:
        with contextlib.suppress(Exception):
            self.close()
