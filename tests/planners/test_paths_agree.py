"""The default path and the plain PDDL path agree on the saved realistic problems."""

from __future__ import annotations

from llmdp.planners.base import PlanStatus
from llmdp.planners.pool import PlannerPool
from tests.support.alfred import validate_plan


def test_both_paths_agree_on_solvability_and_give_valid_plans(saved_problems, pool) -> None:
    problems = [p for _, p in saved_problems]
    default = pool.solve_all(problems, timeout=60.0)
    with PlannerPool(workers=2, planner="bfsf-pddl", domain="alfred") as reference_pool:
        reference = reference_pool.solve_all(problems, timeout=120.0)
    statuses = {}
    for (stem, problem), mine, theirs in zip(saved_problems, default, reference, strict=True):
        assert mine.status is theirs.status, (stem, mine.message, theirs.message)
        assert mine.status in (PlanStatus.SOLVED, PlanStatus.UNSOLVABLE), (stem, mine.message)
        for result in (mine, theirs):
            if result.solved:
                assert validate_plan(problem, result.plan), (stem, result.plan)
        statuses[stem] = mine.status
    # the set covers the statuses the agent meets: plans, empty plans and dead ends
    assert statuses["unsolvable-hot-and-cold"] is PlanStatus.UNSOLVABLE
    assert statuses["unsolvable-no-microwave"] is PlanStatus.UNSOLVABLE
    assert statuses["unsolvable-one-of-two"] is PlanStatus.UNSOLVABLE
    assert default[[s for s, _ in saved_problems].index("satisfied-put")].plan == ()
    assert sum(1 for r in default if r.solved and r.plan) >= 50


def test_saved_set_covers_the_six_task_types_from_train_games(saved_problems) -> None:
    from tests.planners.planner_cases import SAVED_DIR

    kinds = {stem.split("-")[0] for stem, _ in saved_problems}
    assert {"put", "clean", "heat", "cool", "puttwo", "examine"} <= kinds
    for path in SAVED_DIR.glob("*.pddl"):
        first = path.read_text().splitlines()[0]
        assert "valid_unseen" not in first and "valid_train" not in first
    unseen = [stem for stem, p in saved_problems if any("_unseen" in o for o, _ in p.objects)]
    assert len(unseen) >= 20  # beliefs: objects not seen yet, placed at sampled receptacles
