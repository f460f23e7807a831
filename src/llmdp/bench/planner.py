"""``llmdp bench planner``: time each planning path on the saved realistic problems.

Paths, side by side on the same problems:

- ``bfsf`` (the default): our grounding fed to LAPKT's BFS(f), in process;
- ``pool``: the same through a `PlannerPool` (throughput per problem with N workers);
- ``bfsf-pddl``: PDDL text, Tarski + clingo grounding, BFS(f), in process;
- ``cli``: a cold ``lapkt_cmd.py BFS_f_Planner`` process per problem (what the paper's code ran).

It checks that the in-process paths agree on solvability and that every plan validates, and
ends with one machine-readable line:
``planner median_ms=<bfsf> p95_ms=<bfsf> cli_median_ms=<cli> speedup=<cli/bfsf>``.
"""

from __future__ import annotations

import argparse
import math
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from llmdp.envs.alfworld.planning import DOMAIN
from llmdp.errors import ConfigError
from llmdp.pddl.model import Problem
from llmdp.pddl.reader import read_problem
from llmdp.pddl.simulate import validate_plan
from llmdp.planners import get_planner
from llmdp.planners.base import PlanResult
from llmdp.planners.lapkt_pddl import compiled_pddl
from llmdp.planners.pool import PlannerPool

DEFAULT_PROBLEMS = Path("benchmarks/planner_problems")


@dataclass
class PathTimes:
    """Per-problem wall times (seconds) of one path."""

    name: str
    times: list[float] = field(default_factory=list)

    def median_ms(self) -> float:
        return statistics.median(self.times) * 1000 if self.times else math.nan

    def p95_ms(self) -> float:
        if not self.times:
            return math.nan
        ordered = sorted(self.times)
        return ordered[min(len(ordered) - 1, math.ceil(0.95 * len(ordered)) - 1)] * 1000


@dataclass
class BenchReport:
    """What `run` measured, and what it found wrong (an empty list when all is well)."""

    paths: dict[str, PathTimes]
    problems: int
    problems_by_status: dict[str, int]
    problems_found: list[str]
    invalid: list[str] = field(default_factory=list)

    def summary_line(self) -> str:
        """The machine-readable last line."""
        default, cli = self.paths["bfsf"], self.paths.get("cli")
        cli_ms = cli.median_ms() if cli and cli.times else math.nan
        speedup = cli_ms / default.median_ms() if default.times else math.nan
        return (f"planner median_ms={default.median_ms():.2f} p95_ms={default.p95_ms():.2f} "
                f"cli_median_ms={cli_ms:.1f} speedup={speedup:.0f}")


def load_problems(folder: Path) -> list[tuple[str, Problem]]:
    """The saved problems, by file stem, sorted."""
    files = sorted(folder.glob("*.pddl"))
    if not files:
        raise ConfigError(f"no .pddl problems in {folder}; run from the repository root or pass "
                          "--problems (regenerate them with llmdp data --env alfworld --rebuild "
                          "planner-problems)")
    return [(f.stem, read_problem(f, DOMAIN)) for f in files]


def _lapkt_cli() -> list[str]:
    script = shutil.which("lapkt_cmd.py") or str(Path(sys.executable).parent / "lapkt_cmd.py")
    if not Path(script).exists():
        raise ConfigError("lapkt_cmd.py not found next to this Python; install lapkt==0.2.1")
    return [sys.executable, script]


def time_cli(problem: Problem, workdir: Path) -> float:
    """Wall seconds of one cold ``lapkt_cmd.py BFS_f_Planner`` process on ``problem``."""
    texts = compiled_pddl(problem, DOMAIN)
    if texts is None:
        return math.nan
    domain, instance = workdir / "domain.pddl", workdir / "problem.pddl"
    domain.write_text(texts[0])
    instance.write_text(texts[1])
    command = [*_lapkt_cli(), "BFS_f_Planner", "-d", str(domain), "-p", str(instance),
               "--plan_file", str(workdir / "plan.ipc"), "--log_file", str(workdir / "log")]
    start = time.perf_counter()
    subprocess.run(command, cwd=workdir, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                   check=False, timeout=600)
    return time.perf_counter() - start


def _best_of(planner, problem: Problem, repeats: int) -> tuple[PlanResult, float]:
    results = [planner.solve(problem, 60.0) for _ in range(repeats)]
    return results[0], statistics.median(r.wall_s for r in results)


class _Steps:
    """One line per tenth of a phase on stderr ("bench planner: cold CLI 12/59 (0:14)"), so a
    benchmark of minutes shows it is alive; stdout keeps the table and the summary line."""

    def __init__(self, phase: str, total: int, log) -> None:
        self.phase, self.total, self.log = phase, total, log
        self.started, self.shown = time.monotonic(), 0
        print(f"bench planner: {phase}: {total} ...", file=log, flush=True)

    def step(self, done: int) -> None:
        if done == self.total or 10 * done // self.total > 10 * self.shown // self.total:
            self.shown = done
            seconds = int(time.monotonic() - self.started)
            print(f"bench planner: {self.phase} {done}/{self.total} "
                  f"({seconds // 60}:{seconds % 60:02d})", file=self.log, flush=True)


def run(problems_dir: Path = DEFAULT_PROBLEMS, *, repeats: int = 5, workers: int = 2,
        pddl: bool = True, cli: bool = True, cli_limit: int | None = None,
        out=None, log=None) -> BenchReport:
    """Measure every path on the problems in ``problems_dir``; print a table to ``out`` and
    the progress to ``log`` (default: stderr)."""
    out, log = out or sys.stdout, log or sys.stderr
    problems = load_problems(problems_dir)
    paths = {name: PathTimes(name) for name in ("bfsf", "pool", "bfsf-pddl", "cli")}
    invalid: list[str] = []
    statuses: dict[str, int] = {}
    _time_in_process(problems, repeats, pddl, paths, statuses, invalid, log)
    _time_pool(problems, repeats, workers, paths["pool"], log)
    if cli:
        step = 1 if not cli_limit else max(1, len(problems) // cli_limit)
        chosen = problems[::step][: cli_limit or len(problems)]
        steps = _Steps("cold CLI processes", len(chosen), log)
        with tempfile.TemporaryDirectory(prefix="llmdp-bench-cli-") as tmp:
            for done, (_, problem) in enumerate(chosen, 1):
                seconds = time_cli(problem, Path(tmp))
                if not math.isnan(seconds):
                    paths["cli"].times.append(seconds)
                steps.step(done)
    report = BenchReport(paths, len(problems), statuses, [s for s, _ in problems], invalid)
    _print_table(report, workers, out)
    return report


def _time_in_process(problems: list[tuple[str, Problem]], repeats: int, pddl: bool,
                     paths: dict[str, PathTimes], statuses: dict[str, int], invalid: list[str],
                     log) -> None:
    """bfsf (and bfsf-pddl) on every problem: times, statuses, and what disagreed."""
    direct = get_planner("bfsf", DOMAIN)
    reference = get_planner("bfsf-pddl", DOMAIN) if pddl else None
    steps = _Steps("bfsf" + (" and bfsf-pddl" if pddl else "") + " problems", len(problems), log)
    for done, (stem, problem) in enumerate(problems, 1):
        result, wall = _best_of(direct, problem, repeats)
        paths["bfsf"].times.append(wall)
        statuses[result.status.value] = statuses.get(result.status.value, 0) + 1
        if result.solved and not validate_plan(problem, result.plan, DOMAIN):
            invalid.append(f"{stem}: the bfsf plan does not validate")
        if reference is not None:
            ref = reference.solve(problem, 60.0)
            paths["bfsf-pddl"].times.append(ref.wall_s)
            if ref.status != result.status:
                invalid.append(f"{stem}: bfsf says {result.status.value}, bfsf-pddl says "
                               f"{ref.status.value}")
            if ref.solved and not validate_plan(problem, ref.plan, DOMAIN):
                invalid.append(f"{stem}: the bfsf-pddl plan does not validate")
        steps.step(done)


def _time_pool(problems: list[tuple[str, Problem]], repeats: int, workers: int,
               times: PathTimes, log) -> None:
    """Every problem as one batch through a `PlannerPool`, ``repeats`` times: wall / n."""
    steps = _Steps(f"PlannerPool({workers}) batches", repeats, log)
    with PlannerPool(workers, domain=DOMAIN.name) as pool:
        batch = [p for _, p in problems]
        pool.solve_all(batch[:workers])  # warm every worker once
        for done in range(1, repeats + 1):
            start = time.perf_counter()
            pool.solve_all(batch, 60.0)
            per_problem = (time.perf_counter() - start) / len(batch)
            times.times.extend([per_problem] * len(batch))
            steps.step(done)


def _print_table(report: BenchReport, workers: int, out) -> None:
    labels = {"bfsf": "bfsf (default, in process)",
              "pool": f"bfsf via PlannerPool({workers}): batch wall / n",
              "bfsf-pddl": "bfsf-pddl (PDDL text + Tarski + clingo)",
              "cli": "cold lapkt_cmd.py BFS_f_Planner process"}
    print(f"{report.problems} problems; statuses {report.problems_by_status}", file=out)
    print(f"{'path':46s} {'n':>4s} {'median ms':>10s} {'p95 ms':>9s}", file=out)
    for name, times in report.paths.items():
        if times.times:
            print(f"{labels[name]:46s} {len(times.times):4d} {times.median_ms():10.2f} "
                  f"{times.p95_ms():9.2f}", file=out)
    for problem in report.invalid:
        print(f"PROBLEM: {problem}", file=out)
    print(report.summary_line(), file=out)


def build_parser() -> argparse.ArgumentParser:
    """`llmdp bench planner`'s options."""
    from llmdp.cli.parser import Parser

    parser = Parser(prog="llmdp bench planner", description=__doc__.splitlines()[0])
    parser.add_argument("--problems", type=Path, default=DEFAULT_PROBLEMS,
                        help="folder of saved .pddl problems (default: %(default)s)")
    parser.add_argument("--repeats", type=int, default=5,
                        help="runs per problem for the fast paths (default: %(default)s)")
    parser.add_argument("--workers", type=int, default=2, help="pool workers (default: 2)")
    parser.add_argument("--cli-limit", type=int, default=None,
                        help="time the cold CLI on at most this many problems (default: all)")
    parser.add_argument("--no-cli", action="store_true", help="skip the cold CLI path")
    parser.add_argument("--no-pddl", action="store_true", help="skip the bfsf-pddl path")
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``llmdp bench planner``; 1 if a plan failed to validate or paths disagreed."""
    args = build_parser().parse_args(argv)
    report = run(args.problems, repeats=args.repeats, workers=args.workers,
                 pddl=not args.no_pddl, cli=not args.no_cli, cli_limit=args.cli_limit)
    return 1 if report.invalid else 0


if __name__ == "__main__":
    raise SystemExit(main())
