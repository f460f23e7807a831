"""CookingWorld's goals: a rule-based reader (offline) and the LLM's prompt (``--language llm``).

The task comes in two parts, both in the game's own words: the objective at the start ("You
are hungry! Let's cook a delicious meal. Check the cookbook in the kitchen for the recipe..."),
whose goal is to read the cookbook, and the recipe printed by the cookbook, whose goal is each
ingredient cut and cooked as its directions say, then the meal eaten. The recipe's grammar is
TextWorld's own (`tw_cooking/cooking.py`): "Ingredients:" then one food per line, "Directions:"
then "<verb> the <food>" lines and "prepare meal".
"""

from __future__ import annotations

from llmdp.envs.tw_cooking.vocabulary import to_pddl
from llmdp.errors import TaskParseError

READ_GOAL = "(:goal (exists (?b - book) (read ?b)))"
OBJECTIVE_MARK = "Let's cook a delicious meal"
UNCUT, RAW = "uncut", "raw"


def translate(task: str) -> str:
    """The ``(:goal ...)`` for the objective or a recipe; TaskParseError for other text."""
    from llmdp.envs.tw_cooking.observe import parse_observation

    if not isinstance(task, str) or not task.strip():
        raise TaskParseError("the offline reader got an empty task: pass the game's objective "
                             "or the cookbook's recipe")
    recipe = parse_observation(task, "examine cookbook").recipe
    if recipe is not None and recipe.ingredients:
        return recipe_goal([(i.name, i.cut or UNCUT, i.cook or RAW) for i in recipe.ingredients])
    if OBJECTIVE_MARK in task or "cookbook" in task.lower():
        return READ_GOAL
    raise TaskParseError(
        f"the offline reader cannot read {task[:80]!r}: it knows tw-cooking's objective and "
        "its cookbook's recipes; use --language llm for other text")


def recipe_goal(recipe: list[tuple[str, str, str]]) -> str:
    """``[("red potato", "sliced", "roasted")]`` -> the goal: each step, then the meal eaten."""
    parts = []
    for food, cut, cooked in recipe:
        name = to_pddl(food)
        parts += [f"(cut {name} {cut})", f"(cooked {name} {cooked})"]
    return f"(:goal (and {' '.join(parts)} (meal-eaten)))"


# ----- the LLM's prompt for this domain -----

INSTRUCTIONS = (
    "You turn a cooking game's task into a PDDL goal for the domain below. Foods are named as "
    "constants with underscores (red_hot_pepper). Cuts are sliced, diced, chopped or uncut; "
    "cooking is roasted, fried, grilled or raw. Reply with the (:goal ...) expression only."
)

FEW_SHOT: tuple[tuple[str, str], ...] = (
    (
        "You are hungry! Let's cook a delicious meal. Check the cookbook in the kitchen for the "
        "recipe. Once done, enjoy your meal!",
        READ_GOAL,
    ),
    (
        'You open the copy of "Cooking: A Modern Approach (3rd Ed.)" and start reading:\n\n'
        "Recipe #1\n---------\nGather all following ingredients and follow the directions to "
        "prepare this tasty meal.\n\nIngredients:\nblock of cheese\n  purple potato\n\n"
        "Directions:\ndice the block of cheese\n  fry the block of cheese\n  slice the purple "
        "potato\n  roast the purple potato\n  prepare meal",
        "(:goal (and (cut block_of_cheese diced) (cooked block_of_cheese fried) "
        "(cut purple_potato sliced) (cooked purple_potato roasted) (meal-eaten)))",
    ),
)
