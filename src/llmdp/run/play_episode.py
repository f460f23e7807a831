"""One episode, played safely: the result line and the trace of a game, whatever happens.

A failure inside an episode (an exception in the agent or the engine) is recorded with its
reason instead of ending the run; `failed_result` is the one way every executor records a game
it could not finish (a crashed worker, a lost Ray actor). Each episode's randomness comes from
the run seed and the game (`episode_rng`), never from run order or the worker that plays it.
"""

from __future__ import annotations

import hashlib
import random
import time
import traceback
from typing import TYPE_CHECKING

from llmdp.envs.contract import Environment, Game
from llmdp.episode import EpisodeEnd, EpisodeStart, Record, failed_trace
from llmdp.printable import clip
from llmdp.run.records import EpisodeResult

if TYPE_CHECKING:
    from llmdp.build import Agent
    from llmdp.config import RunConfig


def episode_rng(seed: int, game: Game) -> random.Random:
    """Each episode's randomness comes from the run seed and the game, never from run order."""
    digest = hashlib.sha256(f"{seed}:{game.name}".encode()).digest()
    return random.Random(int.from_bytes(digest[:8], "big"))


def failed_result(game: Game, config: RunConfig, reason: str, wall_s: float = 0.0,
                  traceback_text: str | None = None) -> tuple[EpisodeResult, list[Record]]:
    """The result line and trace of a game that ended in ``reason`` outside the agent."""
    result = EpisodeResult(game=game.name, task_type=game.task_type, success=False, steps=0,
                           error=reason, wall_s=wall_s, agent=config.agent, seed=config.seed)
    return result, failed_trace(game.name, reason, traceback_text)


def play_episode(agent: Agent, environment: Environment, game: Game,
                 config: RunConfig) -> tuple[EpisodeResult, list[Record]]:
    """Play one game; any exception becomes a recorded error, not a dead run."""
    rng = episode_rng(config.seed, game)
    start = time.perf_counter()
    env = None
    try:
        env = environment.make(game, step_limit=config.step_limit,
                               fast_engine=config.fast_engine)
        episode = agent.run(env, rng)
    except KeyboardInterrupt:
        raise
    except Exception as exc:  # contained to this episode, with its reason
        reason = clip(f"{type(exc).__name__}: {exc}".splitlines()[0])
        return failed_result(game, config, reason, round(time.perf_counter() - start, 3),
                             traceback.format_exc(limit=5))
    finally:
        if env is not None:
            env.close()
    wall = round(time.perf_counter() - start, 3)
    result = EpisodeResult(
        game=game.name, task_type=game.task_type, agent=config.agent, seed=config.seed,
        success=episode.success, steps=episode.steps, llm_tokens=episode.llm_tokens,
        prompt_tokens=episode.prompt_tokens, completion_tokens=episode.completion_tokens,
        reasoning_tokens=episode.reasoning_tokens, goal_repairs=episode.goal_repairs,
        planner_calls=episode.planner_calls, planner_s=round(episode.planner_s, 4),
        wall_s=wall, error=episode.error, score=episode.score, best_score=episode.best_score,
    )
    trace = list(episode.trace)
    if trace and isinstance(trace[0], EpisodeStart):
        trace[0].game, trace[0].task_type = game.name, game.task_type
        trace[0].agent, trace[0].seed = config.agent, config.seed
    trace.append(EpisodeEnd(success=result.success, steps=result.steps, error=result.error,
                            llm_tokens=result.llm_tokens, wall_s=wall))
    return result, trace
