"""`llmdp eval`: run an agent on every game of a split, resumably, and print the paper's table."""

from __future__ import annotations

import argparse

from llmdp.config import RunConfig, add_run_options


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_run_options(parser)


def main(args: argparse.Namespace) -> int:
    from llmdp.eval.run import run

    return run(RunConfig.from_args(args))
