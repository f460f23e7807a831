"""The loop a pool worker runs: problems in over a pipe, `PlanResult`s out, stdout silenced.

Importing this module loads LAPKT, so the forkserver preloads it and forked workers start warm.
"""

from __future__ import annotations

import time
from multiprocessing.connection import Connection

import llmdp.planners.lapkt_direct  # noqa: F401 - preloaded into the forkserver
from llmdp.planners import get_planner
from llmdp.planners._lapkt import import_lapkt, remove_plan_file, silence_stdout_for_good
from llmdp.planners.base import PlanResult, PlanStatus
from llmdp.registry import DOMAINS

import_lapkt()


def main(conn: Connection, planner_name: str, domain_name: str) -> None:
    """Serve ``(job, problem, timeout)`` requests until ``None`` or the pipe closes."""
    silence_stdout_for_good()
    planner = get_planner(planner_name, DOMAINS.get(domain_name))
    try:
        _serve(conn, planner)
    finally:
        remove_plan_file()


def _serve(conn: Connection, planner) -> None:
    while True:
        try:
            request = conn.recv()
        except (EOFError, OSError):
            return
        if request is None:
            return
        job, problem, timeout = request
        start = time.perf_counter()
        try:
            result = planner.solve(problem, timeout)
        except Exception as e:  # noqa: BLE001 - report, keep serving
            result = PlanResult(PlanStatus.ERROR, (), time.perf_counter() - start,
                                message=f"{type(e).__name__}: {e}")
        try:
            conn.send((job, result))
        except (BrokenPipeError, OSError):
            return
