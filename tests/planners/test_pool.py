"""The pool: order kept, hard timeouts, crashed and hung workers replaced, nothing lost."""

from __future__ import annotations

import os
import signal
import threading

import pytest

from llmdp.errors import ConfigError
from llmdp.pddl.model import Problem
from llmdp.planners import Planner
from llmdp.planners.base import PlanStatus
from llmdp.planners.pool import PlannerPool
from tests.planners.planner_cases import TASKS, room_problem
from tests.support.alfred import parse_goal, validate_plan


def endless(saved_problems) -> Problem:
    """Relaxed-reachable but unsolvable in a big kitchen: BFS(f) would search for ages."""
    stem, kitchen = max(saved_problems, key=lambda sp: len(sp[1].objects))
    cls = next(t for o, t in kitchen.objects if "unseen" not in o and t in {
        "apple", "cup", "mug", "potato", "tomato", "egg", "bread", "plate", "bowl"})
    goal = parse_goal(f"(exists (?t - {cls}) (and (isHot ?t) (isCool ?t)))").formula
    return Problem(f"endless-{stem}", kitchen.objects, kitchen.init, goal)


def test_results_come_back_in_order(pool) -> None:
    problems = [room_problem(TASKS[t], name=t) for t in sorted(TASKS)] * 2
    results = pool.solve_all(problems, timeout=30.0)
    assert len(results) == len(problems)
    for problem, result in zip(problems, results, strict=True):
        assert result.status is PlanStatus.SOLVED and validate_plan(problem, result.plan)
    assert pool.solve_all([], timeout=1.0) == []


def test_a_pool_is_a_planner(pool) -> None:
    assert isinstance(pool, Planner)
    assert pool.solve(room_problem(TASKS["put"]), 30.0).solved


def test_a_hung_search_times_out_and_its_worker_is_replaced(pool, saved_problems) -> None:
    before = pool.worker_pids()
    results = pool.solve_all([endless(saved_problems), room_problem(TASKS["heat"])], timeout=1.0)
    assert results[0].status is PlanStatus.TIMEOUT and "1 s" in results[0].message
    assert results[1].status is PlanStatus.SOLVED
    after = pool.worker_pids()
    assert len(after) == 2 and set(after) != set(before)
    assert pool.solve(room_problem(TASKS["cool"]), 30.0).solved  # the fresh worker works


def test_a_worker_killed_mid_solve_is_replaced_and_reported(pool, saved_problems) -> None:
    pids = pool.worker_pids()
    killer = threading.Timer(0.3, lambda: [os.kill(p, signal.SIGKILL) for p in pids])
    killer.start()
    results = pool.solve_all([endless(saved_problems)] * 2, timeout=30.0)
    killer.join(timeout=30)
    assert [r.status for r in results] == [PlanStatus.ERROR] * 2
    assert "died" in results[0].message
    assert not set(pool.worker_pids()) & set(pids)
    assert pool.solve(room_problem(TASKS["examine"]), 30.0).solved


def test_closed_pools_and_bad_arguments() -> None:
    with pytest.raises(ConfigError, match="unknown planner"):
        PlannerPool(1, planner="nope", domain="alfred")
    with pytest.raises(ConfigError, match="at least one worker"):
        PlannerPool(0, domain="alfred")
    pool = PlannerPool(1, domain="alfred")
    (pid,) = pool.worker_pids()
    pool.close()
    pool.close()
    with pytest.raises(ConfigError, match="closed"):
        pool.solve(room_problem(TASKS["put"]))
    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)  # the worker is gone


def test_a_search_past_the_memory_cap_ends_as_an_error(saved_problems) -> None:
    with PlannerPool(1, memory_mb=120, domain="alfred") as small:
        before = small.worker_pids()
        result = small.solve(endless(saved_problems), timeout=60.0)
        # bad_alloc either reaches Python (the worker reports it) or aborts the worker; either
        # way the worker is replaced (its address space may be what was full) and the problem
        # was tried once more on the fresh one
        assert result.status is PlanStatus.ERROR and "memory cap" in result.message
        assert small.worker_pids() != before
        assert small.solve(room_problem(TASKS["put"]), 30.0).solved
    with pytest.raises(ConfigError, match="memory_mb"):
        PlannerPool(1, memory_mb=-1, domain="alfred")


def test_a_pool_leaves_no_file_behind_even_if_its_process_is_killed(tmp_path, monkeypatch) -> None:
    """The workers' socket is abstract on Linux: a pool in a process killed before `close`
    (an episode worker killed mid-run) leaves nothing in the temp folder."""
    import sys
    import tempfile

    if not sys.platform.startswith("linux"):
        pytest.skip("abstract sockets are Linux's")
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    with PlannerPool(1, domain="alfred") as live:
        assert live.solve(room_problem(TASKS["put"]), 30.0).solved
        assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("value", ["abc", "-5", "1e3", "9999999999"])
def test_a_bad_memory_cap_in_the_environment_stops_the_run_in_one_line(value, monkeypatch, capsys,
                                                                       tmp_path) -> None:
    from llmdp.cli import main as llmdp

    monkeypatch.setenv("LLMDP_PLANNER_MEMORY_MB", value)
    code = llmdp(["eval", "--split", "valid_train", "--limit", "1", "--workers", "1",
                  "--no-progress", "--out", str(tmp_path / "run")])
    err = capsys.readouterr().err
    assert code == 2 and "LLMDP_PLANNER_MEMORY_MB" in err and "Traceback" not in err
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize("value", ["\u00b2", "\u0663", "1" * 5000])
def test_a_memory_cap_in_other_digits_is_refused_too(value, monkeypatch) -> None:
    from llmdp.errors import ConfigError
    from llmdp.planners.pool import memory_from_env

    monkeypatch.setenv("LLMDP_PLANNER_MEMORY_MB", value)
    with pytest.raises(ConfigError, match="LLMDP_PLANNER_MEMORY_MB=.* is not a whole number"):
        memory_from_env()
