"""The resumable evaluation loop: one episode per game, one result line per finished episode.

Finished games (already in results.jsonl) are skipped, so re-running a command resumes it; an
interrupted episode is simply played again. A failure inside an episode is recorded with its
reason and the run goes on.
"""

from __future__ import annotations

import hashlib
import json
import random
import time
import traceback
from collections.abc import Callable, Iterable
from pathlib import Path

from llmdp.config import RunConfig
from llmdp.envs.alfworld import AlfworldEnv
from llmdp.envs.games import Game
from llmdp.eval.records import EpisodeResult, append_result, read_results

EpisodeFn = Callable[[Game, random.Random], tuple[EpisodeResult, list[dict]]]


def episode_rng(seed: int, game: Game) -> random.Random:
    """Each episode's randomness comes from the run seed and the game, never from run order."""
    digest = hashlib.sha256(f"{seed}:{game.name}".encode()).digest()
    return random.Random(int.from_bytes(digest[:8], "big"))


def pending_games(games: Iterable[Game], results: list[EpisodeResult]) -> list[Game]:
    """Games without a result yet (`--retry-errors` drops error results before asking)."""
    done = {r.game for r in results}
    return [g for g in games if g.name not in done]


def write_trace(out: Path, game: Game, trace: list[dict]) -> None:
    """One JSON line per trace record under runs/NAME/traces/."""
    folder = out / "traces"
    folder.mkdir(parents=True, exist_ok=True)
    tmp = folder / f"{game.slug}.jsonl.tmp"
    with tmp.open("w", encoding="utf-8") as handle:
        for record in trace:
            handle.write(json.dumps(record, sort_keys=True, default=str) + "\n")
    tmp.replace(folder / f"{game.slug}.jsonl")


def run_episode_safely(play: Callable[[AlfworldEnv, random.Random], object], game: Game,
                       config: RunConfig) -> tuple[EpisodeResult, list[dict]]:
    """Play one game; any exception becomes a recorded error, not a dead run."""
    rng = episode_rng(config.seed, game)
    start = time.perf_counter()
    base = {"game": game.name, "task_type": game.task_type, "agent": config.agent,
            "seed": config.seed}
    try:
        with AlfworldEnv(game, step_limit=config.step_limit,
                         fast_engine=config.fast_engine) as env:
            episode = play(env, rng)
    except KeyboardInterrupt:
        raise
    except Exception as exc:  # contained to this episode, with its reason
        reason = f"{type(exc).__name__}: {exc}".splitlines()[0][:300]
        trace = [{"kind": "episode", "game": game.name},
                 {"kind": "end", "success": False, "error": reason,
                  "traceback": traceback.format_exc(limit=5)}]
        return EpisodeResult(**base, success=False, steps=0, error=reason,
                             wall_s=round(time.perf_counter() - start, 3)), trace
    wall = round(time.perf_counter() - start, 3)
    result = EpisodeResult(
        **base, success=episode.success, steps=episode.steps, llm_tokens=episode.llm_tokens,
        prompt_tokens=episode.prompt_tokens, completion_tokens=episode.completion_tokens,
        planner_calls=episode.planner_calls, planner_s=round(episode.planner_s, 4),
        wall_s=wall, error=episode.error,
    )
    trace = list(episode.trace)
    if trace and trace[0].get("kind") == "episode":
        trace[0].update(game=game.name, task_type=game.task_type, agent=config.agent,
                        seed=config.seed)
    trace.append({"kind": "end", "success": result.success, "steps": result.steps,
                  "error": result.error, "llm_tokens": result.llm_tokens, "wall_s": wall})
    return result, trace


def results_path(out: Path) -> Path:
    return out / "results.jsonl"


def load_results(out: Path) -> list[EpisodeResult]:
    return read_results(results_path(out))


def record(out: Path, result: EpisodeResult, trace: list[dict]) -> None:
    """Trace first, then the result line: a result always has its trace."""
    write_trace(out, Game(result.game, Path(), result.task_type), trace)
    append_result(results_path(out), result)
