"""Compare two run roots: results.jsonl (timing aside) and traces (timing, trace_version aside)."""
import json, sys
from pathlib import Path

TIMING = {"wall_s", "planner_s", "ms", "trace_version"}

def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if k not in TIMING}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x

def results(folder):
    out = {}
    for line in (folder / "results.jsonl").read_text().splitlines():
        r = json.loads(line); out[r["game"]] = strip(r)
    return out

def traces(folder):
    out = {}
    for f in sorted((folder / "traces").glob("*.jsonl")):
        out[f.name] = [strip(json.loads(l)) for l in f.read_text().splitlines()]
    return out

args = [a for a in sys.argv[1:] if not a.startswith('--')]
a_root, b_root = Path(args[0]), Path(args[1])
bad = 0
for a in sorted(p for p in a_root.iterdir() if p.is_dir()):
    b = b_root / a.name
    if not b.exists() and "--subset" in sys.argv:
        continue
    if not b.exists():
        print(f"{a.name}: missing in {b_root}"); bad += 1; continue
    ra, rb = results(a), results(b)
    ta, tb = traces(a), traces(b)
    if "--subset" in sys.argv:  # compare only the games the second root played
        ra = {g: r for g, r in ra.items() if g in rb}
        ta = {g: t for g, t in ta.items() if g in tb}
    diff_r = [g for g in ra if ra[g] != rb.get(g)] + [g for g in rb if g not in ra]
    diff_t = [g for g in ta if ta[g] != tb.get(g)] + [g for g in tb if g not in ta]
    won = sum(r["success"] for r in ra.values())
    steps = sum(r["steps"] for r in ra.values() if r["success"]) / max(won, 1)
    status = "identical" if not diff_r and not diff_t else f"DIFFER: {len(diff_r)} results, {len(diff_t)} traces"
    print(f"{a.name}: {len(ra)} games, won {won}, {steps:.2f} steps; results+traces {status}")
    if diff_r or diff_t:
        bad += 1
        g = (diff_t or diff_r)[0]
        print("  first:", g)
print("ALL IDENTICAL" if not bad else f"{bad} run(s) differ")
sys.exit(1 if bad else 0)
