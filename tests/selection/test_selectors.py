"""Action selectors: the paper's shortest plan, and the expected-search-steps rule."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from llmdp.config import RunConfig
from llmdp.envs.alfworld import ENVIRONMENT
from llmdp.envs.alfworld.games import list_games
from llmdp.envs.alfworld.goals import translate
from llmdp.envs.alfworld.looking import defer_opening
from llmdp.envs.alfworld.priors import AlfworldPrior, LocationPrior
from llmdp.envs.alfworld.world import WorldState
from llmdp.pddl.model import Action
from llmdp.planners.base import PlanResult, PlanStatus
from llmdp.registry import SELECTORS
from llmdp.run.play_episode import play_episode
from llmdp.sampling.prior import PriorSampler
from llmdp.sampling.uniform import RandomSampler
from llmdp.selection.base import SelectionContext
from llmdp.selection.expected import ExpectedStepsSelector
from llmdp.selection.shortest import ShortestPlanSelector
from tests.support.alfred import parse_goal, validate_plan

SCENE = ["countertop 1", "drawer 1", "coffeemachine 1"]
TASK = "put some mug on coffeemachine."


def drawer_prior() -> LocationPrior:
    """Mugs sit in 9 of 10 drawers and 1 of 10 countertops, never in a coffeemachine."""
    return LocationPrior(
        {"mug": {"drawer": 9, "countertop": 1, "coffeemachine": 0}},
        {"mug": {"drawer": 10, "countertop": 10, "coffeemachine": 10}},
        alpha=1.0,
    )


@pytest.fixture(scope="module")
def pool() -> Iterator[object]:
    from llmdp.planners.pool import PlannerPool

    with PlannerPool(workers=1, domain="alfred") as p:
        yield p


@pytest.fixture
def world() -> WorldState:
    return WorldState(SCENE, parse_goal(translate(TASK)).required_items())


def plans_for(world: WorldState, worlds: list[dict[str, str]], pool) -> list[PlanResult]:
    goal = parse_goal(translate(TASK))
    return pool.solve_all([world.to_problem(goal, w) for w in worlds], timeout=10.0)


def solved(*plans: tuple[Action, ...]) -> list[PlanResult]:
    return [PlanResult(PlanStatus.SOLVED, p) for p in plans]


def go(r: str) -> Action:
    return Action("GotoReceptacle", (r,))


def test_registry_keeps_shortest_and_adds_expected() -> None:
    assert SELECTORS.get("shortest") is ShortestPlanSelector
    assert SELECTORS.get("expected") is ExpectedStepsSelector


def test_likely_closed_drawer_beats_the_shorter_plan(world: WorldState, pool) -> None:
    """The hand-built case where expected cost and plan length disagree, on real plans."""
    worlds = [{"mug_h1": "countertop_1"}, {"mug_h1": "drawer_1"}]
    results = plans_for(world, worlds, pool)
    assert all(r.status is PlanStatus.SOLVED for r in results)
    assert len(results[0].plan) < len(results[1].plan)  # the drawer must be opened first
    shortest = ShortestPlanSelector().choose(results, worlds)
    assert shortest is not None and shortest.world_index == 0
    context = SelectionContext(world, PriorSampler(AlfworldPrior(drawer_prior())))
    choice = ExpectedStepsSelector().choose(results, worlds, context=context)
    assert choice is not None and choice.world_index == 1
    assert choice.plan[0] == go("drawer_1") and "drawer_1" in choice.reason


def test_expected_steps_by_hand(world: WorldState) -> None:
    context = SelectionContext(world, PriorSampler(AlfworldPrior(drawer_prior())))
    marginals = context.marginals()["mug_h1"]
    p_d, p_c, p_m = (marginals[r] for r in ("drawer_1", "countertop_1", "coffeemachine_1"))
    selector = ExpectedStepsSelector()
    drawer_plan = (go("drawer_1"), Action("OpenReceptacle", ("drawer_1",)),
                   Action("PickupObjectFromReceptacle", ("mug_h1", "drawer_1")))
    counter_plan = (go("countertop_1"),
                    Action("PickupObjectFromReceptacle", ("mug_h1", "countertop_1")))
    all_marginals = context.marginals()
    e_drawer, _ = selector.expected_steps(drawer_plan, {"mug_h1": "drawer_1"}, all_marginals,
                                          context)
    e_counter, _ = selector.expected_steps(counter_plan, {"mug_h1": "countertop_1"},
                                           all_marginals, context)
    # Drawer first: 2 actions, then (if empty) the open countertop and coffeemachine, 1 each,
    # the likelier one first.
    second = min(p_c, p_m)  # P(found only at the second place looked)
    assert e_drawer == pytest.approx(2 + (1 - p_d) * (1 + second / (1 - p_d)))
    # Countertop first: 1 action, then the coffeemachine (p/1) or the drawer (p/2).
    rest = {"drawer_1": p_d / (1 - p_c), "coffeemachine_1": p_m / (1 - p_c)}
    if rest["drawer_1"] / 2 >= rest["coffeemachine_1"]:
        later = 2 + (1 - rest["drawer_1"]) * 1
    else:
        later = 1 + (1 - rest["coffeemachine_1"]) * 2
    assert e_counter == pytest.approx(1 + (1 - p_c) * later)
    assert e_drawer < e_counter


def test_without_probabilities_the_cheaper_look_wins(world: WorldState) -> None:
    """The random sampler has no marginals: uniform beliefs, so a closed drawer costs more."""
    worlds = [{"mug_h1": "drawer_1"}, {"mug_h1": "countertop_1"}]
    results = solved(
        (go("drawer_1"), Action("OpenReceptacle", ("drawer_1",)),
         Action("PickupObjectFromReceptacle", ("mug_h1", "drawer_1"))),
        (go("countertop_1"), Action("PickupObjectFromReceptacle", ("mug_h1", "countertop_1"))),
    )
    choice = ExpectedStepsSelector().choose(
        results, worlds, context=SelectionContext(world, RandomSampler()))
    assert choice is not None and choice.world_index == 1


def test_an_opened_drawer_or_one_at_hand_costs_less(world: WorldState) -> None:
    context = SelectionContext(world, None)
    away = frozenset({"countertop_1"})
    assert context.state.look_cost("drawer_1", away) == 2
    assert context.state.look_cost("countertop_1", away) == 1  # already there: "examine"
    world.opened.add("drawer_1")
    assert context.state.look_cost("drawer_1", away) == 1
    assert context.state.look_cost("drawer_1", frozenset({"drawer_1"})) == 1


def test_plans_without_search_cost_their_length(world: WorldState) -> None:
    results = solved((go("coffeemachine_1"), go("countertop_1"), go("drawer_1")),
                     (go("countertop_1"),))
    choice = ExpectedStepsSelector().choose(results, [{}, {}],
                                            context=SelectionContext(world, None))
    assert choice is not None and choice.world_index == 1 and "no search" in choice.reason


def test_no_usable_plan_gives_none(world: WorldState) -> None:
    results = [PlanResult(PlanStatus.UNSOLVABLE), PlanResult(PlanStatus.SOLVED, ())]
    context = SelectionContext(world, None)
    assert ExpectedStepsSelector().choose(results, [{}, {}], context=context) is None
    assert ShortestPlanSelector().choose(results, [{}, {}], context=context) is None


def test_without_context_expected_is_shortest(world: WorldState) -> None:
    results = solved((go("drawer_1"), go("countertop_1")), (go("countertop_1"),))
    a = ExpectedStepsSelector().choose(results, [{}, {}])
    b = ShortestPlanSelector().choose(results, [{}, {}], context=SelectionContext(world, None))
    assert a is not None and b is not None and a.world_index == b.world_index == 1


def test_agent_wins_a_real_game_with_prior_and_expected(tmp_path: Path) -> None:
    from llmdp.build import build_agent

    game = list_games("valid_train")[0]
    config = RunConfig(out=str(tmp_path), split="valid_train", sampler="prior",
                       selector="expected", n=3, workers=1)
    with build_agent(config) as agent:
        result, trace = play_episode(agent, ENVIRONMENT, game, config)
    assert result.success, result.error
    reasons = [r.chosen["reason"] for r in trace if getattr(r, "chosen", None)]
    assert any(reason.startswith("expected") for reason in reasons)


def test_deferred_opening_is_a_valid_shorter_plan() -> None:
    """The reordering on a real problem, checked by the domain simulator."""
    goal = parse_goal(translate("cool some tomato and put it in microwave."))
    world = WorldState(["countertop 1", "fridge 1", "microwave 1"], goal.required_items())
    world.observe("You arrive at countertop 1. On the countertop 1, you see a tomato 1.")
    problem = world.to_problem(goal, {})
    detour = (go("microwave_1"), Action("OpenReceptacle", ("microwave_1",)),
              Action("PickupObjectFromReceptacle", ("tomato_1", "countertop_1")))
    plan = (Action("PickupObjectFromReceptacle", ("tomato_1", "countertop_1")),
            go("microwave_1"), Action("OpenReceptacle", ("microwave_1",)), go("fridge_1"),
            Action("CoolObject", ("tomato_1", "fridge_1")), go("microwave_1"),
            Action("PutObject", ("tomato_1", "microwave_1")))
    assert validate_plan(problem, plan)
    shorter = defer_opening(plan, world.location)
    assert len(shorter) == len(plan) - 1 and validate_plan(problem, shorter)
    assert shorter[-2] == Action("OpenReceptacle", ("microwave_1",))
    # Going back to where the agent stands is dropped with the detour.
    back = (go("microwave_1"), Action("OpenReceptacle", ("microwave_1",)), go("countertop_1"),
            plan[0], *plan[3:])
    assert world.location == "countertop_1" and validate_plan(problem, back)
    trimmed = defer_opening(back, world.location)
    assert validate_plan(problem, trimmed) and len(trimmed) == len(back) - 2
    assert defer_opening(detour, world.location) == detour  # no later visit: nothing to defer


def test_expected_selector_defers_a_detour_before_the_look(world: WorldState) -> None:
    worlds = [{"mug_h1": "countertop_1"}]
    plan = (go("drawer_1"), Action("OpenReceptacle", ("drawer_1",)), go("countertop_1"),
            Action("PickupObjectFromReceptacle", ("mug_h1", "countertop_1")),
            go("coffeemachine_1"), Action("PutObject", ("mug_h1", "coffeemachine_1")))
    choice = ExpectedStepsSelector().choose(solved(plan), worlds,
                                            context=SelectionContext(world, None))
    assert choice is not None and choice.plan[0] == go("countertop_1")
    assert "deferred" in choice.reason


def test_a_plan_acting_on_an_unseen_lamp_here_opens_first() -> None:
    """Standing at a closed safe, "use desklamp_h1" would answer "Nothing happens." forever."""
    goal = parse_goal(translate("look at book under the desklamp."))
    world = WorldState(["safe 1", "desk 1", "bed 1"], goal.required_items())
    world.observe("You arrive at bed 1. On the bed 1, you see a book 1.")
    world.apply(Action("PickupObjectFromReceptacle", ("book_1", "bed_1")),
                "You pick up the book 1 from the bed 1.")
    world.apply(go("safe_1"), "You arrive at safe 1. The safe 1 is closed.")
    assert world.location == "safe_1" and "safe_1" in world.beliefs()["desklamp_h1"]
    use = Action("examineObjectInLight", ("book_1", "desklamp_h1", "safe_1"))
    worlds = [{"desklamp_h1": "safe_1"}, {"desklamp_h1": "desk_1"}]
    results = solved((use,), (go("desk_1"), Action("examineObjectInLight",
                                                   ("book_1", "desklamp_h1", "desk_1"))))
    choice = ExpectedStepsSelector().choose(results, worlds,
                                            context=SelectionContext(world, None))
    assert choice is not None
    assert choice.plan[0] in (Action("OpenReceptacle", ("safe_1",)), go("desk_1"))
    assert not any(x.endswith("_h1") for x in choice.plan[0].args)


def test_a_lamp_assumed_in_a_closed_drawer_is_looked_for_by_opening_it() -> None:
    goal = parse_goal(translate("look at book under the desklamp."))
    world = WorldState(["drawer 1", "drawer 2", "bed 1"], goal.required_items())
    world.observe("You arrive at bed 1. On the bed 1, you see a book 1.")
    world.apply(Action("PickupObjectFromReceptacle", ("book_1", "bed_1")),
                "You pick up the book 1 from the bed 1.")
    use = Action("examineObjectInLight", ("book_1", "desklamp_h1", "drawer_2"))
    choice = ExpectedStepsSelector().choose(solved((go("drawer_2"), use)),
                                            [{"desklamp_h1": "drawer_2"}],
                                            context=SelectionContext(world, None))
    assert choice is not None
    assert choice.plan == (go("drawer_2"), Action("OpenReceptacle", ("drawer_2",)), use)
    assert "2 to look" in choice.reason


def test_shortest_ties_go_to_the_earliest_world(world: WorldState) -> None:
    two = (go("drawer_1"), go("countertop_1"))
    results = [PlanResult(PlanStatus.TIMEOUT), *solved((go("coffeemachine_1"), *two), two, two)]
    choice = ShortestPlanSelector().choose(results, [{}, {}, {}, {}])
    assert choice is not None and (choice.world_index, choice.plan) == (2, two)
    assert choice.reason == "shortest of 3 plans (2 steps)"


def test_expected_ties_go_to_the_shorter_plan_then_the_earliest_world(world: WorldState) -> None:
    # No search in any plan: each costs its length; equal costs, then equal lengths.
    context = SelectionContext(world, None)
    one, other = (go("countertop_1"),), (go("drawer_1"),)
    choice = ExpectedStepsSelector().choose(solved((go("drawer_1"), go("countertop_1")), one,
                                                   other), [{}, {}, {}], context=context)
    assert choice is not None and (choice.world_index, choice.plan) == (1, one)
    assert choice.reason == "expected 1.00 steps of 3 plans: no search"
    # The same expected search cost, found through plans of different length: the shorter
    # plan wins however the worlds are ordered.
    worlds = [{"mug_h1": "drawer_1"}, {"mug_h1": "drawer_1"}]
    look = (go("drawer_1"), Action("OpenReceptacle", ("drawer_1",)),
            Action("PickupObjectFromReceptacle", ("mug_h1", "drawer_1")))
    longer = (*look, go("coffeemachine_1"))
    for results, shorter_world in ((solved(longer, look), 1), (solved(look, longer), 0)):
        choice = ExpectedStepsSelector().choose(results, worlds, context=context)
        assert choice is not None and choice.world_index == shorter_world


def _open(r: str) -> Action:
    return Action("OpenReceptacle", (r,))


def _take(obj: str, r: str) -> Action:
    return Action("PickupObjectFromReceptacle", (obj, r))


def _chosen(world: WorldState, plan: tuple[Action, ...], sample: dict[str, str]):
    choice = ExpectedStepsSelector().choose(solved(plan), [sample],
                                            context=SelectionContext(world, None))
    assert choice is not None
    return choice


def test_without_a_sampler_beliefs_are_uniform(world: WorldState) -> None:
    third = 1 / 3
    assert SelectionContext(world, None).marginals() == {
        "mug_h1": {"countertop_1": third, "drawer_1": third, "coffeemachine_1": third}}


def test_expected_steps_with_two_sought_objects_by_hand() -> None:
    """Two objects, each with its own beliefs (one never on the countertop): after an empty
    countertop, the coffeemachine (p 0.7, 1 step), the shelf (1 - 0.5 * 0.9, 1 step), the
    closed drawer (1 - 0.5 * 0.8, 2 steps), in that order."""
    world = WorldState([*SCENE, "shelf 1"], {"mug": 1})
    marginals = {"mug_h1": {"countertop_1": 0.5, "drawer_1": 0.25, "shelf_1": 0.25},
                 "cup_h1": {"drawer_1": 0.2, "coffeemachine_1": 0.7, "shelf_1": 0.1}}
    plan = (go("countertop_1"), _take("mug_h1", "countertop_1"))
    cost, why = ExpectedStepsSelector().expected_steps(
        plan, {"mug_h1": "countertop_1"}, marginals, SelectionContext(world, None))
    # p(found on the countertop) = 0.5; then, conditioned on that: mug {drawer .5, shelf .5},
    # cup {drawer .2, coffeemachine .7, shelf .1}; later = 1 + 0.3 * 1 + (0.5 * 0.2) * 2.
    assert cost == pytest.approx(1 + 0.5 * (1 + 0.3 + 0.2))
    assert why == "look in countertop_1 (p=0.50, 1 to look)"


def test_a_place_sharing_the_looked_ones_spot_costs_no_walk() -> None:
    """drawer 2 turned out to stand where drawer 1 does: after drawer 1, opening drawer 2 is one
    step, so it comes before the shelf (same chance, one step too)."""
    world = WorldState(["drawer 1", "drawer 2", "shelf 1"], {"mug": 1})
    world.apply(go("drawer_1"), "You arrive at drawer 1. The drawer 1 is closed.")
    world.apply(go("drawer_2"), "Nothing happens.")  # already here: the same spot
    world.apply(go("shelf_1"), "You arrive at shelf 1. On the shelf 1, you see nothing.")
    assert world.spot("drawer_1") == {"drawer_1", "drawer_2"}
    marginals = {"mug_h1": {"drawer_1": 0.5, "drawer_2": 0.25, "shelf_1": 0.25}}
    plan = (go("drawer_1"), _open("drawer_1"), _take("mug_h1", "drawer_1"))
    cost, _ = ExpectedStepsSelector().expected_steps(
        plan, {"mug_h1": "drawer_1"}, marginals, SelectionContext(world, None))
    assert cost == pytest.approx(2 + 0.5 * (1 + 0.5 * 1))
    # Going to drawer 2 brings the agent to drawer 1: that walk is the look, not a detour.
    walk = (go("drawer_2"), _open("drawer_1"), _take("mug_h1", "drawer_1"))
    choice = _chosen(world, walk, {"mug_h1": "drawer_1"})
    assert choice.plan == walk
    assert choice.reason == "expected 2.50 steps of 1 plans: look in drawer_1 (p=0.50, 2 to look)"


def test_the_reason_gives_the_expected_cost_to_the_hundredth(world: WorldState) -> None:
    plan = (go("countertop_1"), _take("mug_h1", "countertop_1"), go("coffeemachine_1"),
            Action("PutObject", ("mug_h1", "coffeemachine_1")))
    choice = _chosen(world, plan, {"mug_h1": "countertop_1"})
    # 1 step, p 1/3; then the coffeemachine (1 step) before the closed drawer (2): 1 + 0.5 * 2.
    assert choice.reason == ("expected 2.33 steps of 1 plans: "
                             "look in countertop_1 (p=0.33, 1 to look)")


def test_a_one_move_detour_before_the_look_is_deferred(world: WorldState) -> None:
    look = (go("drawer_1"), _open("drawer_1"), _take("mug_h1", "drawer_1"))
    choice = _chosen(world, (go("coffeemachine_1"), *look), {"mug_h1": "drawer_1"})
    assert choice.plan == look
    assert choice.reason == ("expected 3.00 steps of 1 plans: "
                             "look in drawer_1 (p=0.33, 2 to look), 1 moves deferred")


def test_what_is_not_a_bare_move_or_is_the_look_itself_is_not_deferred() -> None:
    # Standing at the closed drawer: opening it is the look.
    world = WorldState(SCENE, {"mug": 1})
    world.apply(go("drawer_1"), "You arrive at drawer 1. The drawer 1 is closed.")
    plan = (_open("drawer_1"), _take("mug_h1", "drawer_1"))
    choice = _chosen(world, plan, {"mug_h1": "drawer_1"})
    assert choice.plan == plan
    assert choice.reason == "expected 2.00 steps of 1 plans: look in drawer_1 (p=0.33, 1 to look)"
    # Taking the book first is no bare move: the plan keeps its order.
    world = WorldState(SCENE, {"mug": 1, "book": 1})
    world.observe("You arrive at countertop 1. On the countertop 1, you see a book 1.")
    plan = (_take("book_1", "countertop_1"), go("drawer_1"), _open("drawer_1"),
            _take("mug_h1", "drawer_1"))
    choice = _chosen(world, plan, {"mug_h1": "drawer_1"})
    assert choice.plan == plan and "deferred" not in choice.reason


def test_a_step_on_an_object_the_world_does_not_place_is_no_search(world: WorldState) -> None:
    plan = (go("drawer_1"), _open("drawer_1"), _take("mug_h1", "drawer_1"))
    choice = _chosen(world, plan, {})
    assert choice.plan == plan
    assert choice.reason == "expected 3.00 steps of 1 plans: no search"
