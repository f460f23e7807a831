"""Build envs/tw_cooking/data/react_examples.json: ReAct's worked example for CookingWorld.

The example is a TRAIN seed of the hardest setting (10001 by default) played by its own
walkthrough through the real game, every observation the game's text, with a few thoughts
where a player would think (after the intro, after reading the recipe, before preparing the
meal). One example, as in the anchor's setup.

    llmdp data --env tw-cooking --rebuild react-examples [--seed 10001] [--data DIR] [--out FILE]
"""

from __future__ import annotations

import json

from llmdp.envs.tw_cooking import ENVIRONMENT
from llmdp.envs.tw_cooking.settings import SPLITS
from llmdp.errors import ConfigError, DataError

SEED = 10001  # the first train seed
#: The command that rebuilds the shipped file, as its "built_by" line says.
BUILT_BY = "llmdp data --env tw-cooking --rebuild react-examples"
THOUGHTS = {
    0: "I need the cookbook, in the kitchen. First I check what I carry, then I find the kitchen.",
    "examine cookbook": "The recipe says which ingredients to fetch and how to cut and cook each. "
                        "I can carry only a few things, so I drop what the recipe does not need.",
    "prepare meal": "Everything is cut and cooked as the recipe says: time to prepare the meal.",
}


def build(seed: int, data: str | None) -> dict:
    """One example: the seed's game played by its walkthrough, with the thoughts above."""
    (game,) = ENVIRONMENT.list_games(f"seeds:{seed}", data)
    env = ENVIRONMENT.make(game)
    try:
        start = env.reset()
        turns = [("think", THOUGHTS[0], "")]
        for command in env.walkthrough:
            if command == "prepare meal":
                turns.append(("think", THOUGHTS["prepare meal"], ""))
            step = env.step(command)
            turns.append(("act", command, step.observation))
            if command == "examine cookbook":
                turns.append(("think", THOUGHTS["examine cookbook"], ""))
            if step.done:
                break
        if not step.won:
            raise DataError(f"the walkthrough of {game.name} did not win: not an example")
    finally:
        env.close()
    return {"game": f"train/{game.name}", "opening": start.text.strip(), "turns": turns}


def build_file(seed: int, data: str | None) -> dict:
    """The examples file's content: one example, from train seed ``seed``."""
    if seed not in SPLITS["train"]:
        raise ConfigError(f"the example must come from a train seed ({SPLITS['train'].start}-"
                          f"{SPLITS['train'].stop - 1}), not {seed}")
    return {"built_by": BUILT_BY, "examples": [build(seed, data)]}


def to_json(payload: dict) -> str:
    """The file's text, as shipped."""
    return json.dumps(payload, indent=1) + "\n"
