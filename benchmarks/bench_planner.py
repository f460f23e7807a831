"""Planner benchmark (same as ``llmdp bench planner``): python benchmarks/bench_planner.py [-h]."""

from __future__ import annotations

from llmdp.bench.planner import main

if __name__ == "__main__":
    raise SystemExit(main())
