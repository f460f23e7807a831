"""W and B through a real hard game (a train seed), following its walkthrough step by step.

What is checked is what the planner and the sampler rely on: where the agent is, the map and
its frontiers, what is held, where an unseen thing may be, and which answers are news (a
replan) rather than the step's own predicted effect.
"""

from __future__ import annotations

import pytest

from llmdp.envs.tw_cooking import ENVIRONMENT
from llmdp.envs.tw_cooking.goals import translate
from llmdp.envs.tw_cooking.house_map import is_frontier
from llmdp.pddl.goal import parse_goal
from tests.envs.tw_cooking.small_games import preset_game

DOMAIN = ENVIRONMENT.domain


@pytest.fixture(scope="module")
def walk():
    """(world, steps): W after the reset, and a function playing the next walkthrough command
    that returns (command, observation, news)."""
    env = ENVIRONMENT.make(preset_game("hard"))
    start = env.reset()
    goal = parse_goal(translate(start.task), DOMAIN)
    world = ENVIRONMENT.new_world(start, goal)
    commands = iter(env.walkthrough)

    def play(until: str | None = None):
        while True:
            command = next(commands)
            action = ENVIRONMENT.to_action(command, world)
            step = env.step(command)
            news = world.update(action, command, step.observation)
            if until is None or command == until:
                return command, step.observation, news

    yield world, play, start
    env.close()


def test_the_start_room_and_its_exits_are_the_frontiers(walk) -> None:
    world, _, start = walk
    room = world.location
    assert room and room in world.map.rooms and room in start.text.lower()
    frontiers = {f"frontier_{r}_{d}" for r, d in world.map.frontiers()}
    assert frontiers == {f"frontier_{room}_{d}" for d in world.map.exits[room]}
    # before the recipe is read, the goal needs the cookbook; it may be behind any exit, or
    # carried (the start inventory is not shown)
    assert world.placeholders() == {"cookbook_h1": "cookbook"}
    assert world.candidates("cookbook") == frontiers | {"inventory"}


def test_the_inventory_answer_is_news_and_ends_the_carried_guess(walk) -> None:
    world, play, _ = walk
    command, observation, news = play()
    assert command == "inventory" and news
    assert world.inventory_known and "inventory" not in world.candidates("cookbook")
    assert world.held and all(name.replace("_", " ") in observation for name in world.held)


def test_opening_a_door_is_the_steps_own_effect_and_entering_a_room_is_news(walk) -> None:
    world, play, _ = walk
    before = world.location
    command, _, news = play()
    assert command.startswith("open ") and not news
    door = command[5:].replace(" ", "_").replace("-", "_")
    assert world.map.door_open[door]
    command, _, news = play()
    assert command.startswith("go ") and news
    direction = command.split()[1]
    assert world.location != before and world.map.neighbour(before, direction) == world.location
    back = {"north": "south", "south": "north", "east": "west", "west": "east"}[direction]
    assert world.map.neighbour(world.location, back) == before  # the way back is known
    assert not any(is_frontier(p) and p.startswith(f"frontier_{before}_{direction}")
                   for p in world.candidates("cookbook"))


def test_reading_the_cookbook_gives_the_recipe_once(walk) -> None:
    world, play, _ = walk
    _, observation, _ = play(until="examine cookbook")
    assert world.location == "kitchen" and world.read
    task = world.take_pending_task()
    assert task is not None and "Ingredients:" in task
    assert world.take_pending_task() is None
    goal = parse_goal(translate(task), DOMAIN)
    world.set_goal(goal)
    recipe = [food for food, _, _ in world.goal.recipe]
    assert len(recipe) == 3 and world.capacity == 3  # --drop: as many slots as ingredients
    assert "knife" not in world.placeholders().values()  # seen on arrival in the kitchen
    unseen = set(world.placeholders().values())
    assert unseen == {f for f in recipe if not world.known(f)}
    for thing in unseen:
        assert not {"oven", "stove", "bbq"} & world.candidates(thing)  # heat sources hold nothing


def test_drops_are_predicted_and_a_container_opened_is_news(walk) -> None:
    world, play, _ = walk
    command, _, news = play()
    assert command.startswith("drop ") and not news
    dropped = command[5:].replace(" ", "_")
    assert dropped not in world.held and world.where[dropped] == ("floor", "kitchen")
    play(until="drop white tuna")
    command, observation, news = play()
    assert command == "open fridge" and news and "revealing" in observation
    assert "fridge" in world.contents_seen and "fridge" in world.opened
    command, _, news = play()
    assert command == "take pork chop from fridge" and not news and "pork_chop" in world.held


def test_the_problem_of_w_and_b_has_a_plan_that_finishes_the_meal(walk) -> None:
    from llmdp.pddl.simulate import validate_plan
    from llmdp.planners.pool import PlannerPool

    world, _, _ = walk
    sample = {p: sorted(c)[0] for p, c in world.beliefs().items()}
    problem = world.to_problem(world.goal, sample)
    with PlannerPool(1, "bfsf", domain=DOMAIN.name) as pool:  # LAPKT never in the test process
        (result,) = pool.solve_all([problem])
    assert result.plan and validate_plan(problem, result.plan, DOMAIN)
    assert result.plan[-1].name == "eat-meal"
