"""`deadline`, the suite's guard against a test that would hang: it fails the stuck wait, lets
the block's cleanup run, and nests (the suite-wide one around a test's own)."""

from __future__ import annotations

import queue

import pytest

from tests.support.processes import DeadlinePassed, deadline


def test_a_wait_that_never_ends_fails_and_its_cleanup_runs() -> None:
    cleaned = []
    with pytest.raises(DeadlinePassed, match="the run never ended"):
        with deadline(0.3, "the run never ended"):
            try:
                while True:  # as run_parallel waits for a game nobody will hand back
                    try:
                        queue.Queue().get(timeout=0.1)
                    except queue.Empty:
                        pass
            finally:
                cleaned.append(True)
    assert cleaned


def test_deadlines_nest_the_shorter_one_wins_and_the_outer_goes_on() -> None:
    with pytest.raises(DeadlinePassed, match="outer"):
        with deadline(0.3, "outer"):
            with deadline(30, "inner"):  # longer than what encloses it: the outer still fires
                queue.Queue().get(timeout=5)
    with pytest.raises(DeadlinePassed, match="outer"):
        with deadline(0.6, "outer"):
            with pytest.raises(DeadlinePassed, match="inner"):
                with deadline(0.2, "inner"):
                    queue.Queue().get(timeout=5)
            queue.Queue().get(timeout=5)  # the outer was restored and still counts
