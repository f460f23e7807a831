"""Rebuild envs/tw_cooking/data/react_examples.json: ReAct's worked example for CookingWorld.

The example is a TRAIN seed of the hardest setting (10001 by default) played by its own
walkthrough through the real game, every observation the game's text, with a few thoughts
where a player would think (after the intro, after reading the recipe, before preparing the
meal). One example, as in the anchor's setup.

    python scripts/build_cooking_react_examples.py [--seed 10001] [--data DIR]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from llmdp.envs.tw_cooking import ENVIRONMENT
from llmdp.envs.tw_cooking.react_examples import FILE_NAME

OUT = (Path(__file__).resolve().parents[1] / "src" / "llmdp" / "envs" / "tw_cooking" / "data"
       / FILE_NAME)
THOUGHTS = {
    0: "I need the cookbook, in the kitchen. First I check what I carry, then I find the kitchen.",
    "examine cookbook": "The recipe says which ingredients to fetch and how to cut and cook each. "
                        "I can carry only a few things, so I drop what the recipe does not need.",
    "prepare meal": "Everything is cut and cooked as the recipe says: time to prepare the meal.",
}


def build(seed: int, data: str | None) -> dict:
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
            raise SystemExit(f"the walkthrough of {game.name} did not win: not an example")
    finally:
        env.close()
    return {"game": f"train/{game.name}", "opening": start.text.strip(), "turns": turns}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=10001, help="a train seed (10001-10500)")
    parser.add_argument("--data", default=None)
    parser.add_argument("--out", type=Path, default=OUT)
    args = parser.parse_args()
    if not 10001 <= args.seed <= 10500:
        parser.error("the example must come from a train seed (10001-10500)")
    data = {"built_by": "scripts/build_cooking_react_examples.py",
            "examples": [build(args.seed, args.data)]}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
