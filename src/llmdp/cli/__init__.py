"""The `llmdp` command: one module per subcommand, named after it (`llmdp.registry.COMMANDS`).

Each module has ``add_arguments(parser)`` and ``main(args) -> exit code``; modules are imported
when the parser is built, their heavy parts only when a subcommand runs.
"""

from __future__ import annotations

import argparse
import importlib
import sys
import threading
import traceback
from types import TracebackType

from llmdp.errors import LLMDPError
from llmdp.registry import COMMANDS, ENVIRONMENTS

HELP = {
    "eval": "run the agent on a split and print the paper's table",
    "report": "the paper's tables and an HTML report for one or more runs",
    "play": "play one game in the terminal, with the agent's hints",
    "replay": "play each game's expert walkthrough (smoke test, env speed)",
    "ablate": "a sampler x selector x n grid on a split, as one table",
    "paper": "the paper's Table 1 (LLM-DP, LLM-DP-random, ReAct) over seeds on your endpoint",
    "prior": "fit the location prior on train games, or show what it believes",
    "bench": "speed benchmarks: planner paths, or env vs agent and workers",
    "data": "make or check an environment's games, or rebuild its shipped data (--rebuild)",
    "list": "what there is: environments (splits, sizes), samplers, selectors, agents, ...",
}


def one_line(text: str) -> str:
    """An error as one line, cleaned of secrets and control characters: what the terminal
    (and its logs) get."""
    from llmdp.printable import printable
    from llmdp.redact import clean_text

    return clean_text(" ".join(printable(text, lines=False).split()))


def build_parser() -> argparse.ArgumentParser:
    """The `llmdp` parser: one subparser per command, each with its defaults in --help."""
    from llmdp.cli.parser import Parser

    parser = Parser(
        prog="llmdp", description="LLM Dynamic Planner: an LLM and a classical planner playing "
        "text games (environments: " + ", ".join(ENVIRONMENTS.names()) + ").")
    from llmdp import __version__

    parser.add_argument("--version", action="version", version=f"llmdp {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in COMMANDS:
        module = COMMANDS[name]
        command = sub.add_parser(name, help=HELP[name], description=HELP[name])
        importlib.import_module(module).add_arguments(command)
        command.set_defaults(_module=module, _parser=command)
    return parser


def print_uncaught(kind: type[BaseException], value: BaseException | None,
                   tb: TracebackType | None) -> None:
    """An exception nothing caught (a bug): its traceback, cleaned of secrets and control
    characters, since its message may hold a URL, a key or a game's text."""
    from llmdp.printable import printable
    from llmdp.redact import clean_text

    text = "".join(traceback.format_exception(kind, value, tb))
    sys.stderr.write(clean_text(printable(text)))
    sys.stderr.flush()


def _print_uncaught_in_thread(args: threading.ExceptHookArgs) -> None:
    if args.exc_type is not SystemExit:
        print_uncaught(args.exc_type, args.exc_value, args.exc_traceback)


def main(argv: list[str] | None = None) -> int:
    """The `llmdp` command (its arguments from ``sys.argv`` unless given): the exit code."""
    if argv is None:  # the process is this command: nothing it prints unredacted, bugs too
        sys.excepthook = print_uncaught
        threading.excepthook = _print_uncaught_in_thread
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return importlib.import_module(args._module).main(args)
    except LLMDPError as exc:
        print(f"llmdp: error: {one_line(str(exc))}", file=sys.stderr)
        return 2
    except OSError as exc:  # a file or folder llmdp did not expect to fail on
        where = f": {exc.filename}" if exc.filename else ""
        print(f"llmdp: error: {one_line(exc.strerror or str(exc))}{where}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("llmdp: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
