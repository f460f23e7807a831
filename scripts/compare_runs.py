"""Compare two run roots: results.jsonl (timing aside) and traces (timing, trace_version aside).

For each run folder under the first root, the folder of the same name under the second: the
results line of every game and every trace record must be equal once timing fields are left
out. `--subset` compares only the games the second root played (a quick check on --limit runs).

    python scripts/compare_runs.py runs/before runs/after [--subset]
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from llmdp.run.run_folder import RunFolder

TIMING = {"wall_s", "planner_s", "ms", "trace_version"}


def strip(value):
    if isinstance(value, dict):
        return {k: strip(v) for k, v in value.items() if k not in TIMING}
    if isinstance(value, list):
        return [strip(v) for v in value]
    return value


def results(folder: Path) -> dict[str, dict]:
    lines = RunFolder(folder).results.read_text().splitlines()
    return {record["game"]: strip(record) for record in map(json.loads, lines)}


def traces(folder: Path) -> dict[str, list]:
    return {f.name: [strip(json.loads(line)) for line in f.read_text().splitlines()]
            for f in RunFolder(folder).trace_files()}


def compare(a: Path, b: Path, subset: bool) -> tuple[list[str], list[str], dict[str, dict]]:
    ra, rb, ta, tb = results(a), results(b), traces(a), traces(b)
    if subset:
        ra = {g: r for g, r in ra.items() if g in rb}
        ta = {g: t for g, t in ta.items() if g in tb}
    diff_r = [g for g in ra if ra[g] != rb.get(g)] + [g for g in rb if g not in ra]
    diff_t = [g for g in ta if ta[g] != tb.get(g)] + [g for g in tb if g not in ta]
    return diff_r, diff_t, ra


def main(argv: list[str]) -> int:
    subset = "--subset" in argv
    first, second = (Path(a) for a in argv if not a.startswith("--"))
    bad = 0
    for a in sorted(p for p in first.iterdir() if p.is_dir()):
        b = second / a.name
        if not b.exists():
            if not subset:
                print(f"{a.name}: missing in {second}")
                bad += 1
            continue
        diff_r, diff_t, ra = compare(a, b, subset)
        won = sum(r["success"] for r in ra.values())
        steps = sum(r["steps"] for r in ra.values() if r["success"]) / max(won, 1)
        status = ("identical" if not diff_r and not diff_t
                  else f"DIFFER: {len(diff_r)} results, {len(diff_t)} traces")
        print(f"{a.name}: {len(ra)} games, won {won}, {steps:.2f} steps; results+traces {status}")
        if diff_r or diff_t:
            bad += 1
            print("  first:", (diff_t or diff_r)[0])
    print("ALL IDENTICAL" if not bad else f"{bad} run(s) differ")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
