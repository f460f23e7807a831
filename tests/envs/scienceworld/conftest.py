"""One ScienceWorld JVM shared by the ScienceWorld tests, and a deadline on every test that uses it.

A py4j call blocks until the JVM answers; the watchdog kills the JVM past the deadline, so the
call raises (the test fails) instead of hanging.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterator
from typing import TYPE_CHECKING, NamedTuple

import pytest

from llmdp.envs.scienceworld import jvm
from llmdp.envs.scienceworld.domain import DOMAIN
from llmdp.pddl.model import Action, Problem
from llmdp.pddl.simulate import validate_plan
from llmdp.planners.pool import PlannerPool

if TYPE_CHECKING:
    from llmdp.episode import Episode

Plan = tuple[Action, ...]

START_DEADLINE_S = 120.0
TEST_DEADLINE_S = 120.0


def _watchdog(seconds: float, target: list[jvm.Simulator]) -> threading.Timer:
    def kill() -> None:
        for sim in target:
            sim._proc.kill()

    timer = threading.Timer(seconds, kill)
    timer.daemon = True
    timer.start()
    return timer


@pytest.fixture(scope="session")
def simulator() -> Iterator[jvm.Simulator]:
    """This process's simulator, started once for these tests and stopped after them."""
    box: list[jvm.Simulator] = []
    started = threading.Event()

    def start() -> None:
        box.append(jvm.shared())
        started.set()

    thread = threading.Thread(target=start, daemon=True)
    thread.start()
    if not started.wait(START_DEADLINE_S):
        pytest.fail(f"the ScienceWorld JVM did not start within {START_DEADLINE_S:.0f} s")
    try:
        yield box[0]
    finally:
        jvm.close_shared()


@pytest.fixture
def deadline(simulator: jvm.Simulator) -> Iterator[jvm.Simulator]:
    """The simulator, killed if the test runs past its deadline."""
    timer = _watchdog(TEST_DEADLINE_S, [simulator])
    try:
        yield simulator
    finally:
        timer.cancel()


class BothPaths(NamedTuple):
    """Both planner paths on the ScienceWorld domain: our grounding for LAPKT's search, and
    LAPKT's own PDDL reading."""

    fast: PlannerPool
    reference: PlannerPool

    def both(self, problem: Problem, reference_s: float = 60.0) -> tuple[Plan, Plan]:
        """Each path's plan for ``problem``, both asserted found and valid."""
        ours, theirs = self.fast.solve(problem, 30.0), self.reference.solve(problem, reference_s)
        assert ours.solved and theirs.solved, (ours.message, theirs.message)
        for plan in (ours.plan, theirs.plan):
            assert validate_plan(problem, plan, DOMAIN)
        return ours.plan, theirs.plan


@pytest.fixture(scope="module")
def planners() -> Iterator[BothPaths]:
    """The two paths, for the tests that check they plan alike."""
    with PlannerPool(1, "bfsf", domain=DOMAIN.name) as fast, \
            PlannerPool(1, "bfsf-pddl", domain=DOMAIN.name) as reference:
        yield BothPaths(fast, reference)


@pytest.fixture
def play(deadline: jvm.Simulator) -> Callable[[str], Episode]:
    """Play one named variation with the offline agent (one world, seed 1) on the simulator:
    the end-to-end check each family's tests make on one train variation."""
    import random

    from llmdp.agent import LLMDPAgent
    from llmdp.language.offline import OfflineLanguage
    from llmdp.registry import ENVIRONMENTS
    from llmdp.sampling.uniform import RandomSampler
    from llmdp.selection.expected import ExpectedStepsSelector

    def run(game: str) -> Episode:
        env = ENVIRONMENTS.get("scienceworld")
        with PlannerPool(1, "bfsf", domain=DOMAIN.name) as pool:
            agent = LLMDPAgent(env, OfflineLanguage(env), RandomSampler(),
                               ExpectedStepsSelector(), solve_all=pool.solve_all, n=1)
            return agent.run(env.make(env.find_game(game)), random.Random(1))

    return run
