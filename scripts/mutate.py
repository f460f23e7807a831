"""Mutation testing of the core with mutmut (`make mutate`, docs/mutation.md); slow: not in the
default `make test`.

    python scripts/mutate.py [GROUP ...] [--children N] [--report FILE]

Each group (below) is a part of the core and the tests that speak for it. mutmut reads its
configuration from the project folder, so each group runs in a copy of the repository under
build/mutate/GROUP/ with that group's `[mutmut]` section in setup.cfg: only its modules are
mutated, only its tests are run (and of those, for each mutant, only the tests that reach the
mutated function, fastest first, stopping at the first failure). Subprocesses that tests start
import the mutated copy too (PYTHONPATH), so a mutant is exercised wherever the code runs.
At the end: a table of mutants, killed (a test failed, or the mutant hung past mutmut's timeout),
survived, "no tests" (no test of the group calls the function in-process: not killed either) and
the score per module, also written to build/mutate/report.md; the survivors are
listed under it, to be killed by a test or explained in docs/mutation.md. Results are kept, and
mutmut does not re-check a survivor when only the tests changed: `--recheck` tests the mutants
not killed last time again (or delete build/mutate/GROUP to measure a group from scratch).
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
from collections import Counter, defaultdict
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
WORK = REPO / "build" / "mutate"

# group -> (modules to mutate, tests to run). Module paths are files or globs under src/.
GROUPS: dict[str, tuple[list[str], list[str]]] = {
    "world": (["src/llmdp/world/base.py", "src/llmdp/envs/alfworld/world.py",
               "src/llmdp/envs/alfworld/world_updates.py"],
              ["tests/envs/alfworld/test_world.py", "tests/envs/alfworld/test_observe.py",
               "tests/selection", "tests/sampling"]),
    "goal": (["src/llmdp/pddl/goal.py"],
             ["tests/pddl/test_goal.py", "tests/pddl/test_hostile_goals.py",
              "tests/envs/alfworld/test_goals.py"]),
    "records": (["src/llmdp/run/records.py"],
                ["tests/run/test_records.py", "tests/run/test_damaged_run_folders.py"]),
    "selection": (["src/llmdp/selection/*"], ["tests/selection"]),
    "cache": (["src/llmdp/llm/cache.py"], ["tests/llm/test_cache.py"]),
    "agent": (["src/llmdp/agent.py"],
              ["tests/test_agent.py", "tests/test_hint.py", "tests/llm/test_failed_call_tokens.py",
               "tests/run/test_failures.py",
               "tests/envs/tw_cooking/test_end_to_end.py::test_the_llm_reads_the_recipe_into_the_goal"]),
    "run": (["src/llmdp/run/run.py"],
            ["tests/run/test_runner.py", "tests/run/test_faults.py",
             "tests/run/test_damaged_run_folders.py", "tests/run/test_resume_lines.py",
             "tests/run/test_run_endings.py", "tests/llm/test_probe.py",
             "tests/run/test_failures.py::test_a_server_failing_mid_run_stops_it_after_k_episodes"]),
}

KILLED = {"killed", "timeout"}  # a hang past mutmut's timeout is a caught mutant too


def _copy(group: str) -> Path:
    """The repository as it is now (src, tests, pyproject.toml), with the group's config."""
    folder = WORK / group
    folder.mkdir(parents=True, exist_ok=True)
    for part in ("src", "tests"):
        if (folder / part).exists():
            shutil.rmtree(folder / part)
        shutil.copytree(REPO / part, folder / part,
                        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    shutil.copy(REPO / "pyproject.toml", folder / "pyproject.toml")
    modules, tests = GROUPS[group]
    lines = ["[mutmut]", "only_mutate ="] + [f"    {m}" for m in modules]
    lines += ["pytest_add_cli_args_test_selection ="] + [f"    {t}" for t in tests]
    lines += ["pytest_add_cli_args =", "    -p", "    no:cacheprovider", ""]
    (folder / "setup.cfg").write_text("\n".join(lines))
    return folder


def _mutmut() -> str:
    found = shutil.which("mutmut", path=str(Path(sys.executable).parent)) or shutil.which("mutmut")
    if not found:
        sys.exit("mutmut is not installed: pip install -e '.[mutation]' (see docs/mutation.md)")
    return found


def _statuses(folder: Path, env: dict[str, str]) -> dict[str, str]:
    listed = subprocess.run([_mutmut(), "results", "--all", "true"], cwd=folder, env=env,
                            capture_output=True, text=True, check=True).stdout
    statuses = {}
    for line in listed.splitlines():
        name, sep, status = line.strip().rpartition(": ")
        if sep:
            statuses[name] = status.strip()
    return statuses


def run_group(group: str, children: int, recheck: bool = False) -> dict[str, str]:
    """Run mutmut on one group; mutant name -> status. With ``recheck``, the mutants not
    killed last time are tested again afterwards (after new tests: mutmut keeps a result
    while its function is unchanged, and a killed mutant stays killed when tests are added)."""
    folder = _copy(group)
    env = dict(os.environ)
    # The mutated copy, for the subprocesses tests start too; made now, since Python skips a
    # PYTHONPATH folder that does not exist when it starts (mutmut writes it later).
    (folder / "mutants" / "src").mkdir(parents=True, exist_ok=True)
    env["PYTHONPATH"] = str(folder / "mutants" / "src")
    env.setdefault("ALFWORLD_DATA", str(REPO.parent / "shared" / "alfworld"))
    command = [_mutmut(), "run", "--max-children", str(children)]
    with (folder / "mutmut.log").open("w") as log:  # its progress, for whoever wonders
        subprocess.run(command, cwd=folder, env=env, stdout=log, stderr=subprocess.STDOUT,
                       check=False)
        missed = sorted(n for n, s in _statuses(folder, env).items() if s not in KILLED)
        if recheck and missed:
            subprocess.run([*command, *missed], cwd=folder, env=env, stdout=log,
                           stderr=subprocess.STDOUT, check=False)
    return _statuses(folder, env)


def module_of(mutant: str) -> str:
    """`llmdp.selection.polish.x__eliminate__mutmut_30` -> `llmdp.selection.polish`."""
    return re.split(r"\.x[_ǁ]", mutant, maxsplit=1)[0]


def table(statuses: dict[str, str]) -> str:
    by_module: dict[str, Counter[str]] = defaultdict(Counter)
    for name, status in statuses.items():
        by_module[module_of(name)][status] += 1
        if ".x_cache_key__" in name:  # the cache key on its own: the part of cache.py in scope
            by_module["llmdp.llm.cache (cache_key)"][status] += 1
    rows = ["| module | mutants | killed | survived | no tests | other | score |",
            "| --- | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for module in sorted(by_module):
        counts = by_module[module]
        total = sum(counts.values())
        killed = sum(counts[s] for s in KILLED)
        survived = counts["survived"]
        untested = counts["no tests"]  # no test of the group reaches it: a survivor too
        other = total - killed - survived - untested
        missed = survived + untested
        score = killed / (killed + missed) if killed + missed else 1.0
        rows.append(f"| {module} | {total} | {killed} | {survived} | {untested} | {other} "
                    f"| {score:.1%} |")
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("groups", nargs="*", metavar="GROUP",
                        help=f"groups to run (default: all of {', '.join(GROUPS)})")
    parser.add_argument("--children", type=int, default=2, help="mutants tested at once")
    parser.add_argument("--report", default=str(WORK / "report.md"))
    parser.add_argument("--recheck", action="store_true",
                        help="test the mutants not killed last time again (after adding tests)")
    parser.add_argument("--report-only", action="store_true",
                        help="run nothing: the table of the results kept in build/mutate/")
    args = parser.parse_args(argv)
    unknown = [g for g in args.groups if g not in GROUPS]
    if unknown:
        parser.error(f"unknown group(s) {', '.join(unknown)}: choose from {', '.join(GROUPS)}")
    statuses: dict[str, str] = {}
    for group in args.groups or list(GROUPS):
        if args.report_only:
            if not (WORK / group / "mutants").is_dir():
                continue
            env = {**os.environ, "PYTHONPATH": str(WORK / group / "mutants" / "src")}
            found = _statuses(WORK / group, env)
        else:
            print(f"mutate: {group} ...", flush=True)
            found = run_group(group, args.children, args.recheck)
        statuses.update(found)
        print(table(found), flush=True)
    if args.report_only and not statuses:
        print(f"mutate: no results kept in {WORK}: run `make mutate` first", file=sys.stderr)
        return 1
    report = table(statuses)
    survivors = sorted(n for n, s in statuses.items() if s not in KILLED)
    text = report + "\n\nNot killed:\n" + "\n".join(
        f"- {n}: {statuses[n]}" for n in survivors) + "\n"
    Path(args.report).parent.mkdir(parents=True, exist_ok=True)
    Path(args.report).write_text(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
