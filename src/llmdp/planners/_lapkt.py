"""What both LAPKT paths share: a BFS(f) planner object, its plan file, its stdout, its plan."""

from __future__ import annotations

import atexit
import contextlib
import ctypes
import functools
import os
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path

from llmdp.errors import PlannerError
from llmdp.pddl.domain import PlanningDomain
from llmdp.pddl.model import Action, Problem
from llmdp.pddl.simulate import satisfied
from llmdp.planners.base import PlanResult, PlanStatus
from llmdp.planners.compile import GOAL_ACTION

# Set by worker processes, whose stdout is /dev/null for good.
_STDOUT_SILENCED = False
_CLEANUP_REGISTERED = False


def _register_cleanup() -> None:
    global _CLEANUP_REGISTERED
    atexit.register(remove_plan_file, os.getpid())
    _CLEANUP_REGISTERED = True


def import_lapkt():
    """LAPKT's compiled modules (planner, pddl), or a `PlannerError` naming the missing package."""
    try:
        from lapkt.core.lib import pddl, planner
    except ImportError as e:  # pragma: no cover - depends on the installation
        raise PlannerError(f"LAPKT is not importable ({e}); install it with `pip install "
                           f"lapkt==0.2.1`") from None
    return planner, pddl


def silence_stdout_for_good() -> None:
    """Point fd 1 at /dev/null for the rest of this process (worker processes only)."""
    global _STDOUT_SILENCED
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    os.close(devnull)
    _STDOUT_SILENCED = True


@functools.cache
def _libc() -> ctypes.CDLL:
    return ctypes.CDLL(None)


@contextlib.contextmanager
def silenced_stdout() -> Iterator[None]:
    """Keep the C++ code's prints (std::cout, through C stdio) out of our stdout."""
    if _STDOUT_SILENCED:
        yield
        return
    with contextlib.suppress(Exception):
        sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        _libc().fflush(None)  # C stdio buffers what std::cout wrote; drop it before fd 1 returns
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


def plan_path(pid: int | None = None) -> Path:
    """Where BFS(f) in process ``pid`` (default: this one) writes its plan: in RAM if possible,
    since ext4 flushes a rewritten file on close, which costs milliseconds."""
    base = Path("/dev/shm") if Path("/dev/shm").is_dir() else Path(tempfile.gettempdir())
    return base / f"llmdp-plan-{os.getuid()}-{pid or os.getpid()}.ipc"


def remove_plan_file(pid: int | None = None) -> None:
    """Delete a process's plan file (workers at exit; the pool for workers it killed)."""
    with contextlib.suppress(OSError):
        plan_path(pid).unlink(missing_ok=True)


def new_bfsf(domain: str, problem: str = "problem"):
    """A fresh BFS_f_Planner that writes its plan to this process's scratch file."""
    planner_mod, _ = import_lapkt()
    bfsf = planner_mod.BFS_f_Planner()
    if not _CLEANUP_REGISTERED:
        _register_cleanup()
    bfsf.plan_filename = str(plan_path())
    bfsf.log_filename = os.devnull
    bfsf.set_domain_name(domain)
    bfsf.set_problem_name(problem)
    return bfsf


def run_bfsf(bfsf) -> tuple[list[str], float]:
    """Search with a loaded planner; the plan file's lines (empty: no plan) and search seconds."""
    plan_file = Path(bfsf.plan_filename)
    plan_file.unlink(missing_ok=True)
    start = time.perf_counter()
    with silenced_stdout():
        bfsf.setup(True)
        bfsf.solve()
    elapsed = time.perf_counter() - start
    if not plan_file.exists():
        raise PlannerError("BFS(f) wrote no plan file; the LAPKT build may be broken")
    lines = [line.strip() for line in plan_file.read_text().splitlines()]
    return [line for line in lines if line.startswith("(")], elapsed


def goal_holds(problem: Problem, domain: PlanningDomain) -> bool:
    """Whether the goal is already true in the initial state (then the plan is empty)."""
    return satisfied(problem.goal, problem.init, problem.objects, domain)


def search(bfsf, start: float, domain: PlanningDomain) -> PlanResult:
    """Run BFS(f) on a loaded task: SOLVED with the plan, or UNSOLVABLE when none exists."""
    ground_s = time.perf_counter() - start
    lines, search_s = run_bfsf(bfsf)
    plan = parse_plan(lines, domain)
    wall = time.perf_counter() - start
    if not lines:
        return PlanResult(PlanStatus.UNSOLVABLE, (), wall, ground_s, search_s,
                          "BFS(f) exhausted the reachable states without reaching the goal")
    return PlanResult(PlanStatus.SOLVED, plan, wall, ground_s, search_s)


def error_result(error: Exception, start: float) -> PlanResult:
    """An ERROR `PlanResult` naming what went wrong (and the memory cap when that was it)."""
    message = f"{type(error).__name__}: {error}"
    if isinstance(error, MemoryError):
        message += ("; the search hit the worker's memory cap (PlannerPool(memory_mb=...) or "
                    "$LLMDP_PLANNER_MEMORY_MB)")
    return PlanResult(PlanStatus.ERROR, (), time.perf_counter() - start, message=message)


def solve_in_process(problem: Problem, domain: PlanningDomain,
                     load: Callable[[Problem], tuple[object, object] | str]) -> PlanResult:
    """The frame both in-process paths share around their own loading step.

    ``load`` gives a loaded BFS(f) planner and whatever must outlive the search (``keep``), or
    a message when it already finds the goal unreachable. An empty plan when the goal holds,
    and every failure an ERROR status, never a crash.
    """
    start = time.perf_counter()
    try:
        if goal_holds(problem, domain):
            return PlanResult(PlanStatus.SOLVED, (), time.perf_counter() - start,
                              message="the goal already holds")
        loaded = load(problem)
        if isinstance(loaded, str):
            elapsed = time.perf_counter() - start
            return PlanResult(PlanStatus.UNSOLVABLE, (), elapsed, elapsed, message=loaded)
        bfsf, _keep = loaded  # _keep: objects the C++ side points into, alive until the end
        return search(bfsf, start, domain)
    except Exception as e:  # noqa: BLE001 - every failure becomes a status, never a crash
        return error_result(e, start)


def parse_plan(lines: list[str], domain: PlanningDomain) -> tuple[Action, ...]:
    """LAPKT's ``(Name a b)`` lines as domain actions, without the hidden reach-goal steps."""
    plan = []
    for line in lines:
        words = line.strip("()").split()
        if not words or words[0].lower().startswith(GOAL_ACTION):
            continue
        name = domain.canonical_action(words[0])
        if name is None:
            raise PlannerError(f"the planner returned an unknown action `{line}`")
        plan.append(Action(name, tuple(w.lower() for w in words[1:])))
    return tuple(plan)
