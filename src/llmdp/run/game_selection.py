"""Which games a limited run plays: `--limit K` spreads K games over the task types.

The first K games by name are one task type (ALFWorld's valid_unseen starts with 18 "examine"
games), which makes a quick check useless. `spread` deals the games out round-robin over the
task types in the table's column order, each type's games in a fixed shuffle (a hash of the
game's name, never of `--seed`, so that every seed plays the same games); so `--limit 12`
plays two games of each of six types, and K games are always the first K of K + 1, which is
what lets a resumed run grow its limit. `--first K` keeps the old choice: the first K by name.
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterable, Sequence
from pathlib import Path

from llmdp.envs.contract import Game
from llmdp.errors import ConfigError


def _shuffle_key(game: Game) -> str:
    return hashlib.sha256(game.name.encode()).hexdigest()


def spread(games: Sequence[Game], task_types: Sequence[str]) -> list[Game]:
    """Every game, dealt round-robin over the task types (known types first, in their order)."""
    order = list(task_types) + sorted({g.task_type for g in games} - set(task_types))
    queues = [sorted((g for g in games if g.task_type == t), key=_shuffle_key) for t in order]
    dealt: list[Game] = []
    for index in range(max((len(q) for q in queues), default=0)):
        dealt.extend(q[index] for q in queues if index < len(q))
    return dealt


def select_games(games: Sequence[Game], task_types: Sequence[str], limit: int | None = None,
                 first: int | None = None) -> list[Game]:
    """The games a run plays: all of them (sorted by name), the first ``first`` by name, or
    ``limit`` spread over the task types."""
    if first is not None:
        return list(games)[:first]
    if limit is None or limit >= len(games):
        return list(games)
    chosen = set(spread(games, task_types)[:limit])
    return [g for g in games if g in chosen]  # played in name order, as a full run is



def check_selection_holds(recorded: Iterable[str], games: Sequence[Game], out: Path,
                          limit: int | None, first: int | None) -> None:
    """Refuse a selection that leaves out games the run folder already recorded: its
    config.json and summary.json would then describe another selection than results.jsonl
    holds. A selection that keeps every recorded game (a raised --limit) resumes the run."""
    done = set(recorded)
    outside = done - {g.name for g in games}
    if outside:
        chosen = f"--limit {limit}" if limit else f"--first {first}" if first else "the split"
        raise ConfigError(
            f"{out} holds results of {len(done)} games, {len(outside)} of them not among the "
            f"{len(games)} that {chosen} selects: choose another --out for this selection, or "
            "repeat the options that made the folder to resume it")
