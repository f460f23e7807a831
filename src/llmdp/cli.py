"""The `llmdp` command. Each subcommand lives in its own module with `add_arguments` and `main`."""

from __future__ import annotations

import argparse
import importlib
import sys

from llmdp.errors import LLMDPError

# subcommand -> (module, help); modules are imported only when their subcommand runs.
COMMANDS = {
    "eval": ("llmdp.evaluate", "run the agent on a split and print the paper's table"),
    "report": ("llmdp.eval.report", "the paper's tables and an HTML report for one or more runs"),
    "play": ("llmdp.play", "play one game in the terminal, with the agent's hints"),
    "bench": ("llmdp.bench_cli", "speed benchmarks: planner paths, or env vs agent and workers"),
    "prior": ("llmdp.prior_cli", "fit the location prior on train games, or show what it believes"),
    "ablate": ("llmdp.ablation", "a sampler x selector x n grid on a split, as one table"),
    "replay": ("llmdp.replay", "play each game's expert walkthrough (smoke test, env speed)"),
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="llmdp", description="LLM Dynamic Planner on the ALFWorld text engine."
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, (module, help_text) in COMMANDS.items():
        command = sub.add_parser(name, help=help_text, description=help_text)
        importlib.import_module(module).add_arguments(command)
        command.set_defaults(_module=module)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return importlib.import_module(args._module).main(args)
    except LLMDPError as exc:
        print(f"llmdp: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("llmdp: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
