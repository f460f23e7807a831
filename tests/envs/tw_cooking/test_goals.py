"""The offline reader of tw-cooking's objective and recipes, against every recorded cookbook.

The expected goals come from the recipe text itself, read here with a few lines of our own
(the "Directions:" lines are "<verb> the <food>"), not from the reader under test.
"""

from __future__ import annotations

import re

import pytest

from llmdp.envs.tw_cooking.domain import DOMAIN
from llmdp.envs.tw_cooking.goals import FEW_SHOT, READ_GOAL, translate
from llmdp.envs.tw_cooking.recipe_goal import RecipeGoal
from llmdp.errors import TaskParseError
from llmdp.pddl.goal import parse_goal
from tests.envs.tw_cooking.recorded import BY_KIND

STYLE = {"slice": "sliced", "dice": "diced", "chop": "chopped",
         "roast": "roasted", "fry": "fried", "grill": "grilled"}
CUTS = {"sliced", "diced", "chopped"}
COOKBOOKS = BY_KIND["read_cookbook"]


def expected_recipe(text: str) -> list[tuple[str, str, str]]:
    """(food, cut, cooked) per ingredient, in the order the recipe lists them."""
    ingredients = text.split("Ingredients:")[1].split("Directions:")[0]
    foods = [line.strip() for line in ingredients.splitlines() if line.strip()]
    steps: dict[str, dict[str, str]] = {food: {} for food in foods}
    for verb, food in re.findall(r"^\s*(\w+) the (.+?)\s*$", text.split("Directions:")[1], re.M):
        style = STYLE[verb]
        steps[food]["cut" if style in CUTS else "cooked"] = style
    return [(f.replace(" ", "_"), steps[f].get("cut", "uncut"), steps[f].get("cooked", "raw"))
            for f in foods]


def test_the_objective_asks_to_read_the_cookbook() -> None:
    (intro,) = BY_KIND["intro"][:1]
    objective = intro["observation"].split("$$")[-1].split("-=")[0].strip()
    assert translate(objective) == READ_GOAL
    goal = parse_goal(READ_GOAL, DOMAIN)
    assert RecipeGoal.of(goal).wants_reading and not RecipeGoal.of(goal).recipe


@pytest.mark.parametrize("row", COOKBOOKS, ids=lambda r: f"{r['game']}-{r['moves']}")
def test_every_recorded_recipe_becomes_its_goal(row: dict) -> None:
    text = row["observation"]
    goal = parse_goal(translate(text), DOMAIN)
    read = RecipeGoal.of(goal)
    assert list(read.recipe) == expected_recipe(text)
    assert read.wants_meal and not read.wants_reading


def test_recorded_recipes_cover_every_cut_and_cooking() -> None:
    seen = {style for row in COOKBOOKS for _, cut, cooked in expected_recipe(row["observation"])
            for style in (cut, cooked)}
    assert seen >= {"sliced", "diced", "chopped", "roasted", "fried", "grilled"}


def test_the_prompts_worked_examples_are_valid_goals() -> None:
    for task, goal in FEW_SHOT:
        parse_goal(goal, DOMAIN)
        assert translate(task) == goal


@pytest.mark.parametrize("text", ["", "   ", "Your task is to: put a mug in the fridge.",
                                  "Ingredients:\n\nDirections:\n  prepare meal"])
def test_other_text_is_a_clear_error(text: str) -> None:
    with pytest.raises(TaskParseError, match="offline reader"):
        translate(text)
