"""Both in-process BFS(f) paths on hand-built problems: the six task types and the edge cases."""

from __future__ import annotations

import pytest

from llmdp.envs.alfworld.domain import ACTION_NAMES
from llmdp.errors import ConfigError
from llmdp.pddl.model import Atom
from llmdp.planners import PLANNERS, Planner, get_planner
from llmdp.planners.base import PlanStatus
from tests.planners.planner_cases import TASKS, room_problem
from tests.support.alfred import DOMAIN, validate_plan

PATHS = ["bfsf", "bfsf-pddl"]


@pytest.fixture(scope="module", params=PATHS)
def planner(request) -> Planner:
    return get_planner(request.param, DOMAIN)


@pytest.mark.parametrize("task", sorted(TASKS))
def test_every_task_type_is_solved_with_a_valid_plan(planner: Planner, task: str) -> None:
    problem = room_problem(TASKS[task])
    result = planner.solve(problem, 30.0)
    assert result.status is PlanStatus.SOLVED, result.message
    assert result.plan and validate_plan(problem, result.plan)
    assert all(a.name in ACTION_NAMES for a in result.plan)  # no hidden reach-goal step
    assert result.wall_s >= result.search_s >= 0 and result.ground_s >= 0


def test_plans_spell_actions_like_the_domain(planner: Planner) -> None:
    result = planner.solve(room_problem(TASKS["heat"]), 30.0)
    names = [a.name for a in result.plan]
    assert "HeatObject" in names and "PickupObjectFromReceptacle" in names
    assert result.plan[0].name == "GotoReceptacle" and result.plan[0].args == ("fridge_1",)


def test_a_lamp_behind_a_door_is_used_only_once_the_door_is_open(planner: Planner) -> None:
    """As in the game: a lamp in a closed drawer can't be switched on (the agent then opens the
    drawer, so a sampled world that puts the lamp there is checked, not walked past)."""
    problem = room_problem(TASKS["examine"],
                           drop={Atom("inReceptacle", ("desklamp_1", "sidetable_1"))},
                           extra={Atom("inReceptacle", ("desklamp_1", "drawer_1"))})
    result = planner.solve(problem, 30.0)
    assert result.status is PlanStatus.SOLVED and validate_plan(problem, result.plan)
    names = [a.name for a in result.plan]
    opened = names.index("OpenReceptacle")
    assert result.plan[opened].args == ("drawer_1",) and opened < names.index(
        "examineObjectInLight")
    shut = result.plan[:opened] + result.plan[opened + 1:]
    assert not validate_plan(problem, shut)  # the simulator agrees: no light through the door


def test_a_goal_that_already_holds_gives_an_empty_plan(planner: Planner) -> None:
    problem = room_problem(TASKS["put"], extra={Atom("inReceptacle", ("mug_1", "cabinet_2"))})
    result = planner.solve(problem, 30.0)
    assert result.status is PlanStatus.SOLVED and result.plan == ()


@pytest.mark.parametrize("goal", [
    "(exists (?t - mug ?r - safe) (inReceptacle ?t ?r))",  # nothing to ground
    "(exists (?t - apple) (and (isHot ?t) (isCool ?t)))",  # reachable relaxed, not for real
])
def test_unsolvable_goals(planner: Planner, goal: str) -> None:
    small = room_problem(goal)
    if "isHot" in goal:  # a small room, so that BFS(f) can exhaust the state space quickly
        keep = {"fridge_1", "microwave_1", "countertop_1", "apple_1"}
        small = type(small)(small.name, tuple(o for o in small.objects if o[0] in keep),
                            frozenset(a for a in small.init if set(a.args) <= keep), small.goal)
    result = planner.solve(small, 30.0)
    assert result.status is PlanStatus.UNSOLVABLE, result.message
    assert result.plan == () and result.message


def test_in_process_solving_keeps_the_cpp_output_away(capfd, planner: Planner) -> None:
    planner.solve(room_problem(TASKS["clean"]), 30.0)
    out, err = capfd.readouterr()
    assert out == ""


def test_the_registry() -> None:
    assert {"bfsf", "bfsf-pddl"} <= set(PLANNERS)
    assert isinstance(get_planner("bfsf", DOMAIN), Planner)
    with pytest.raises(ConfigError, match="bfsf-pddl"):
        get_planner("fast-downward", DOMAIN)


def test_errors_become_a_status_not_an_exception() -> None:
    broken = room_problem(TASKS["put"])
    broken = type(broken)(broken.name, broken.objects, broken.init, "not a formula")
    result = get_planner("bfsf", DOMAIN).solve(broken, 5.0)
    assert result.status is PlanStatus.ERROR and "formula" in result.message
