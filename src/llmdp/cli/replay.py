"""`llmdp replay`: play each game's expert walkthrough, the first smoke test of the stack.

It also measures the environment's own speed (load+reset and step times), the floor under any
agent's wall time.
"""

from __future__ import annotations

import argparse
import time
from dataclasses import dataclass

from rich.progress import track
from rich.text import Text

from llmdp.config import DEFAULTS, add_run_options, check_selection, check_values
from llmdp.console import LogConsole
from llmdp.envs.contract import Environment, Game
from llmdp.registry import ENVIRONMENTS
from llmdp.run.game_selection import select_games


@dataclass(frozen=True)
class ReplayResult:
    """One replayed walkthrough."""

    game: str
    won: bool
    steps: int
    reset_s: float
    step_s: float
    score: float | None = None  # the game's score at the end (0-100), for games that keep one


def replay_game(environment: Environment, game: Game, fast_engine: bool = True,
                step_limit: int | None = None) -> ReplayResult:
    """Play one game's walkthrough through the environment (cut at the step limit: the
    environment's unless given)."""
    start = time.perf_counter()
    env = environment.make(game, fast_engine=fast_engine, step_limit=step_limit)
    try:
        env.reset()
        reset_s = time.perf_counter() - start
        won, steps, score = False, 0, None
        walkthrough = env.walkthrough
        start = time.perf_counter()
        for command in walkthrough:
            step = env.step(command)
            steps += 1
            won, score = step.won, step.score
            if step.done:
                break
        return ReplayResult(game.name, won, steps, reset_s, time.perf_counter() - start, score)
    finally:
        env.close()


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_run_options(parser, ["env", "split", "settings", "data", "limit", "first", "fast_engine",
                             "step_limit"])


def main(args: argparse.Namespace) -> int:
    console = LogConsole()
    environment = ENVIRONMENTS.get(args.env or DEFAULTS.env)
    split = args.split or environment.default_split
    check_selection(args.limit, args.first)
    check_values({"step_limit": args.step_limit})
    split_games = environment.list_split(split, args.data, args.settings or "")
    games = environment.make_games(select_games(split_games, environment.task_types, args.limit,
                                                args.first), args.data, args.settings or "")
    start = time.perf_counter()
    results = [
        replay_game(environment, game, args.fast_engine, args.step_limit)
        for game in track(games, description=f"replay {split}", console=console,
                          disable=not console.is_terminal)
    ]
    wall = time.perf_counter() - start
    won = sum(r.won for r in results)
    steps = sum(r.steps for r in results)
    for result in results:
        if not result.won:
            score = "" if result.score is None else f" (score {result.score:g})"
            console.print(Text.assemble(("not won", "red"), f" {result.game} after "
                                        f"{result.steps} steps{score}"))
    scores = [r.score for r in results if r.score is not None]
    console.print(
        f"won {won}/{len(results)}  wall {wall:.1f} s  "
        f"reset {sum(r.reset_s for r in results) / len(results):.3f} s/game  "
        f"step {1000 * sum(r.step_s for r in results) / max(steps, 1):.1f} ms/step  "
        f"({steps / len(results):.2f} steps/game)"
        + (f"  score {sum(scores) / len(scores):.1f}" if scores else ""),
        highlight=False, soft_wrap=True,
    )
    return 0 if won == len(results) else 1
