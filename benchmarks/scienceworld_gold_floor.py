"""The gold-path floor per ScienceWorld task: how many commands each variation's gold path
takes, on the same variations an eval ran, so an agent's actions are compared like for like.

The gold paths serve this floor only (the agent never sees them). Each variation's length is
appended to a JSONL file as it is made (0.2-27 s each), so a stopped run resumes where it was.

    python benchmarks/scienceworld_gold_floor.py SPLIT OUT.jsonl [--simplifications easy]
    # e.g. SPLIT = test:1-x,2-x,3-x,4-x,5-x
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path

from llmdp.envs.scienceworld import jvm
from llmdp.envs.scienceworld.engine import ScienceWorldEnv
from llmdp.envs.scienceworld.games import list_games, parse_name


def _done(out: Path) -> dict[str, int]:
    seen: dict[str, int] = {}
    if out.exists():
        for line in out.read_text().splitlines():
            try:
                row = json.loads(line)
                seen[str(row["game"])] = int(row["gold_actions"])
            except (ValueError, KeyError, TypeError):
                continue  # a line cut by a crash: made again
    return seen


def _table(lengths: dict[str, int]) -> str:
    by_task: dict[str, list[int]] = defaultdict(list)
    for game, n in lengths.items():
        by_task[parse_name(game).task.id].append(n)
    rows = [f"{'task':<6} {'variations':>10} {'gold mean':>10} {'min':>5} {'max':>5}"]
    for task in sorted(by_task, key=lambda t: tuple(int(p) for p in t.split("-"))):
        ns = by_task[task]
        rows.append(f"{task:<6} {len(ns):>10} {sum(ns) / len(ns):>10.1f} {min(ns):>5} "
                    f"{max(ns):>5}")
    return "\n".join(rows)


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("split")
    ap.add_argument("out", type=Path)
    ap.add_argument("--simplifications", default="")
    args = ap.parse_args(argv)
    games = list_games(args.split, args.simplifications)
    lengths = _done(args.out)
    todo = [g for g in games if g.name not in lengths]
    print(f"{len(games)} variations, {len(todo)} to make", file=sys.stderr, flush=True)
    try:
        with args.out.open("a") as f:
            for i, game in enumerate(todo, 1):
                env = ScienceWorldEnv(game)
                n = len(env.walkthrough)
                lengths[game.name] = n
                f.write(json.dumps({"game": game.name, "gold_actions": n}) + "\n")
                f.flush()
                print(f"[{i}/{len(todo)}] {game.name}: {n}", file=sys.stderr, flush=True)
    finally:
        jvm.close_shared()
    print(_table({g.name: lengths[g.name] for g in games if g.name in lengths}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
