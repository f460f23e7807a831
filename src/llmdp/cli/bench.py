"""`llmdp bench planner|eval`: speed measurements (numbers for notes, never test assertions)."""

from __future__ import annotations

import argparse
import importlib

from llmdp.registry import Registry

BENCHES = Registry("benchmark", {"planner": "llmdp.bench.planner", "eval": "llmdp.bench.eval"})


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("bench", choices=BENCHES.names(), help="what to measure")
    parser.add_argument("rest", nargs=argparse.REMAINDER, help="options of that benchmark")


def main(args: argparse.Namespace) -> int:
    return importlib.import_module(BENCHES[args.bench]).main(args.rest)
