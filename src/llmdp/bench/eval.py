"""`llmdp bench eval`: the environment alone vs the agent with 1 worker and with all cores.

In one run on the same games it measures the expert replay (the floor under any agent; with and
without the memoised TextWorld internals of `envs.translate_cache` and `envs.textgen_cache`),
then `llmdp eval` with one worker and with every core, each in a fresh subprocess so that their
peak memory can be read from the kernel (`RUSAGE_CHILDREN` keeps the largest resident size of
any waited-for child). Each of these is a first run (an empty on-disk translation memo); a last
row repeats the all-cores eval with the memo its first run filled. The replay and the
1-worker eval run `--repeats` times, alternating, and the fastest of each counts. It ends with one
machine-readable line:

    eval overhead=<eval 1 worker / replay> speedup=<1 worker / all cores> peak_rss_mb=<max>
"""

from __future__ import annotations

import argparse
import itertools
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from rich.table import Table

from llmdp.console import LogConsole
from llmdp.registry import DEFAULT_ENVIRONMENT, ENVIRONMENTS
from llmdp.run.run_folder import RunFolder


def _run(cmd: list[str], translations: Path) -> tuple[float, float]:
    """Wall seconds of a child command and the peak RSS (MB) of any child so far.

    `translations` is the child's on-disk translation memo (envs.translate_cache): a fresh
    folder times a first run over the games, a filled one a repeat run.
    """
    env = {**os.environ, "LLMDP_TRANSLATIONS": str(translations)}
    start = time.perf_counter()
    done = subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL, env=env)
    # a replay whose walkthroughs do not all win (a gold path past the step limit) exits 1:
    # that is a result, timed like any other; anything else is a failure
    if done.returncode not in ((0, 1) if "replay" in cmd else (0,)):
        raise subprocess.CalledProcessError(done.returncode, cmd)
    wall = time.perf_counter() - start
    peak_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return wall, peak_kb / 1024


def _tries(walls: list[float]) -> str:
    """The note suffix ' (fastest of 2: 61.3, 58.5)' when a measurement was repeated."""
    if len(walls) < 2:
        return ""
    return f" (fastest of {len(walls)}: {', '.join(f'{w:.1f}' for w in walls)})"


def _planner_seconds(out: Path) -> tuple[float, int, int]:
    total, calls, won = 0.0, 0, 0
    for result in RunFolder(out).read_results():
        total += result.planner_s
        calls += result.planner_calls
        won += bool(result.success)
    return total, calls, won


def _table(title: str, rows: list[tuple[str, float, str]]) -> Table:
    table = Table(title=title)
    table.add_column("what")
    table.add_column("wall s", justify="right")
    table.add_column("notes")
    for name, wall, note in rows:
        table.add_row(name, f"{wall:.1f}", note)
    return table


def build_parser() -> argparse.ArgumentParser:
    """`llmdp bench eval`'s options."""
    from llmdp.cli.parser import Parser

    parser = Parser(prog="llmdp bench eval", description=__doc__.splitlines()[0])
    parser.add_argument("--env", default=DEFAULT_ENVIRONMENT, choices=ENVIRONMENTS.names(),
                        help="environment (default: %(default)s)")
    parser.add_argument("--split", default=None,
                        help="split to measure on (default: the environment's test split)")
    parser.add_argument("--settings", default=None,
                        help="the environment's game settings, as `llmdp eval --settings` "
                             "(default: the environment's)")
    parser.add_argument("--data", default=None,
                        help="data folder, as `llmdp eval --data` (default: the environment's)")
    parser.add_argument("--limit", type=int, default=None,
                        help="only K games, as `llmdp eval --limit` picks them (default: all)")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="the 'all cores' run (default: number of cores)")
    parser.add_argument("--repeats", type=int, default=2,
                        help="times the replay and the 1-worker eval are run, alternating; the "
                             "fastest of each counts (shared machines are noisy; default 2)")
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    llmdp = [sys.executable, "-m", "llmdp.cli"]
    common = ["--env", args.env]
    for flag, value in (("--split", args.split), ("--settings", args.settings),
                        ("--data", args.data)):
        common += [flag, value] if value else []
    limit = ["--limit", str(args.limit)] if args.limit else []
    console = LogConsole()
    rows: list[tuple[str, float, str]] = []
    if args.repeats < 1:
        parser.error("--repeats must be at least 1")
    with tempfile.TemporaryDirectory(prefix="llmdp-bench-") as tmp:
        fresh = (Path(tmp, f"translations-{i}") for i in itertools.count())  # first runs: cold
        memoised = ENVIRONMENTS.get(args.env).memoised_engine  # the engine memos
        if memoised:
            replay_slow, _ = _run([*llmdp, "replay", *common, *limit, "--no-fast-engine"],
                                  next(fresh))
            rows.append(("replay (TextWorld as shipped)", replay_slow, ""))
        replays, evals, peak1 = [], [], 0.0
        for attempt in range(args.repeats):
            replays.append(_run([*llmdp, "replay", *common, *limit], next(fresh))[0])
            out1 = Path(tmp, f"w1-{attempt}")
            wall, peak1 = _run([*llmdp, "eval", *common, *limit, "--out", str(out1),
                                "--workers", "1", "--no-progress"], next(fresh))
            evals.append(wall)
        replay, eval1 = min(replays), min(evals)
        rows.append(("replay (memoised engine)", replay,
                     f"{replay_slow / replay:.2f}x{_tries(replays)}") if memoised
                    else ("replay", replay, _tries(replays).strip()))
        plan1, calls1, won1 = _planner_seconds(out1)
        rows.append(("eval, 1 worker", eval1, f"won {won1}, planning {plan1:.1f} s in {calls1} "
                     f"problems{_tries(evals)}"))
        out_n, out_w = Path(tmp, "wn"), Path(tmp, "warm")
        filled = next(fresh)
        eval_n, peak = _run([*llmdp, "eval", *common, *limit, "--out", str(out_n),
                             "--workers", str(args.workers), "--no-progress"], filled)
        _, _, won_n = _planner_seconds(out_n)
        rows.append((f"eval, {args.workers} workers", eval_n, f"won {won_n}"))
        if memoised:
            warm, _ = _run([*llmdp, "eval", *common, *limit, "--out", str(out_w),
                            "--workers", str(args.workers), "--no-progress"], filled)
            rows.append((f"eval, {args.workers} workers, a repeat run", warm,
                         f"translations read from disk: {eval_n / warm:.2f}x"))
    split = args.split or "test split"
    scope = f"{args.env} {split}" + (f", {args.limit} games" if args.limit else "")
    console.print(_table(f"llmdp bench eval ({scope})", rows))
    overhead, speedup = eval1 / replay, eval1 / eval_n
    console.print(f"agent overhead over the environment: {overhead:.2f}x; "
                  f"parallel speed-up with {args.workers} workers: {speedup:.2f}x; "
                  f"peak RSS per process: {max(peak1, peak):.0f} MB", highlight=False)
    print(f"eval overhead={overhead:.3f} speedup={speedup:.3f} peak_rss_mb={max(peak1, peak):.0f}")
    return 0
