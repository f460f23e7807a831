"""Play walkthroughs (plus probes) and dump every observation: the fast engine's equivalence check.

Run once with `--as-shipped` and once without; the two outputs must be identical. Probes between
the expert's commands ("look", "inventory", an examine, a command the game rejects) reach the
grammar rules a walkthrough alone never derives.

    python -m tests.support.engine_trace --split valid_train [--per-type K] [--as-shipped]
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter

from llmdp.envs.alfworld.engine import AlfworldEnv
from llmdp.envs.alfworld.games import list_games
from llmdp.envs.alfworld.observe import parse_scene

PROBES = ("look", "inventory", "take moon 1 from sky 1")


def trace_game(env: AlfworldEnv) -> list:
    start = env.reset()
    rows: list = [[start.text, list(start.admissible), False]]
    receptacles = parse_scene(start.info["scene"])
    probe_examine = f"examine {receptacles[0]}" if receptacles else "look"
    for i, command in enumerate(env.walkthrough):
        for probe in (*PROBES, probe_examine) if i == 1 else ():
            step = env.step(probe)
            rows.append([probe, step.observation, list(step.admissible), step.won])
        step = env.step(command)
        rows.append([command, step.observation, list(step.admissible), step.won])
        if step.done:
            break
    return rows


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser()
    parser.add_argument("--split", default="valid_unseen")
    parser.add_argument("--data", default=None)
    parser.add_argument("--per-type", type=int, default=None, help="first K games of each type")
    parser.add_argument("--as-shipped", action="store_true", help="TextWorld without memos")
    args = parser.parse_args(argv)
    games, taken = [], Counter()
    for game in list_games(args.split, args.data):
        if args.per_type is None or taken[game.task_type] < args.per_type:
            taken[game.task_type] += 1
            games.append(game)
    for game in games:
        with AlfworldEnv(game, step_limit=200, fast_engine=not args.as_shipped) as env:
            sys.stdout.write(json.dumps({"game": game.name, "rows": trace_game(env)}) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
