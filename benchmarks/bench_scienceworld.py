"""ScienceWorld stepping speed and JVM memory: one gold-path replay played twice in one JVM,
first with llmdp's fast stepping (the server's step, score and completion), then with the
stock ``ScienceWorldEnv.step`` (which also computes every valid action, look, inventory and
the task each step); the JVM's resident memory under llmdp's heap cap after each.

    python benchmarks/bench_scienceworld.py [GAME ...]   # default: 1-2-melt/var-21
"""

from __future__ import annotations

import sys
import time

from llmdp.envs.scienceworld import jvm
from llmdp.envs.scienceworld.engine import ScienceWorldEnv
from llmdp.envs.scienceworld.games import find_game, parse_name

DEFAULT = ("1-2-melt/var-21",)


def _stock_step(sim: jvm.Simulator, command: str) -> None:
    """What ``scienceworld.ScienceWorldEnv.step`` asks of the server for one command."""
    sim.call("step", command)
    sim.call("getScore")
    sim.call("getCompleted")
    sim.call("getNumMoves")
    sim.call("freeActionLook")
    sim.call("freeActionInventory")
    sim.call("freeActionTaskDesc")
    sim.strings("getValidActionObjectCombinations")


def bench(name: str) -> None:
    game = find_game(name)
    env = ScienceWorldEnv(game, step_limit=10_000)
    env.reset()
    walkthrough = env.walkthrough
    start = time.perf_counter()
    for command in walkthrough:
        if env.step(command).done:
            break
    fast = time.perf_counter() - start
    steps = env.steps
    sim = jvm.shared()
    rss_fast = sim.rss_bytes() or 0
    variation = parse_name(game.name)
    sim.load(variation.task.name, variation.index, variation.simplifications)
    start = time.perf_counter()
    for command in walkthrough[:steps]:
        _stock_step(sim, command)
    stock = time.perf_counter() - start
    rss = sim.rss_bytes() or 0
    print(f"{name}: {steps} steps; fast {steps / fast:.1f} steps/s, stock {steps / stock:.1f} "
          f"steps/s ({stock / fast:.1f}x); JVM RSS {rss_fast / 2**20:.0f} MB after fast, "
          f"{rss / 2**20:.0f} MB after stock (heap cap {' '.join(jvm.JAVA_OPTIONS)})")


def main(argv: list[str]) -> int:
    try:
        for name in argv or DEFAULT:
            bench(name)
    finally:
        jvm.close_shared()
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
