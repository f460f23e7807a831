"""`llmdp play GAME`: play one game in the terminal, with the agent's hint on request.

Handy to see what the agent sees, to reproduce a failed episode by hand, and for demos. Commands
may also be piped in (`llmdp play GAME < commands.txt`); the exit code is 0 when the game is won.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import textwrap
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TextIO

from llmdp.config import DEFAULTS, add_run_options, check_values
from llmdp.envs.contract import Environment, Game, GameEnv, Reset
from llmdp.errors import LLMDPError
from llmdp.printable import printable
from llmdp.registry import ENVIRONMENTS

HELP = """\
Type a game command, e.g. {examples}. Besides those:
  commands   list the commands the game accepts right now
  hint       the agent's suggested next action
  restart    start the game again
  help       this text
  quit       leave (Ctrl-D too)"""


@dataclass(frozen=True)
class PlayState:
    """What a suggester needs to propose the next action: the start and every step so far."""

    environment: Environment
    game: Path
    reset: Reset
    history: tuple[tuple[str, str], ...]  # (command, observation)
    admissible: tuple[str, ...]

    @property
    def steps(self) -> int:
        return len(self.history)


Suggest = Callable[[PlayState], str]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "game",
        help="a game folder (or its game file), or a game as results.jsonl names it: for "
        "ALFWorld <split>/<task folder>/<trial folder> under the data folder's json_2.1.1 "
        "(example below); for tw-cooking <preset or settings>/seed-<N>, e.g. hard/seed-7 "
        "(generated if missing); for scienceworld <id>-<task>/var-<N>, e.g. "
        "4-1-find-living-thing/var-3",
    )
    parser.epilog = ("example: llmdp play valid_unseen/pick_and_place_simple-Mug-None-Desk-308/"
                     "trial_T20190908_125200_737896")
    add_run_options(parser, ["env", "data", "step_limit"])


class Session:
    """One terminal session on one game: what was played, and the console's input and output."""

    def __init__(self, environment: Environment, game: Game, env: GameEnv, stdin: TextIO,
                 out: TextIO, suggest: Suggest, width: int | None = None) -> None:
        """``width``: wrap what is said at word boundaries to this many columns (None: never,
        as for a piped transcript)."""
        self.environment, self.game, self.env = environment, game, env
        self.stdin, self.out, self.suggest = stdin, out, suggest
        self.interactive = stdin.isatty() and out.isatty()
        self.width = width
        self.restart()

    def restart(self) -> None:
        self.reset = self.env.reset()
        self.history: list[tuple[str, str]] = []
        self.admissible = self.reset.admissible

    def say(self, text: str = "") -> None:
        """Show ``text`` (game output, echoed input: no escape sequence reaches the terminal)."""
        text = printable(text)
        self.out.write((wrap(text, self.width) if self.width else text) + "\n")
        self.out.flush()

    def read(self, prompt: str) -> str | None:
        if self.interactive:
            try:
                return input(prompt)
            except EOFError:
                return None
        line = self.stdin.readline()
        if not line:
            return None
        self.say(prompt + line.rstrip("\n"))  # echo, so a piped transcript reads like a session
        return line

    def play(self) -> int:
        """Until the game is won, over, or the player quits; 0 if won, else 1."""
        self.say(f"Playing {self.game.name} ({self.game.task_type}). `help` for commands, "
                 "`hint` for the agent's suggestion, `quit` to leave.")
        self.say()
        self.say(self.reset.text.strip())
        while True:
            line = self.read(f"\n[{len(self.history)}] > ")
            if line is None:
                self.say("\nleft the game without winning")
                return 1
            command = " ".join(line.strip().split())
            if not command:
                continue
            if command.lower() in ("quit", "exit", "q"):
                self.say("left the game without winning")
                return 1
            if not self.meta(command.lower()):
                code = self.send(command)
                if code is not None:
                    return code

    def meta(self, word: str) -> bool:
        """The session's own commands (help, commands, restart, hint); True if it was one."""
        if word in ("help", "?"):
            examples = ", ".join(f"`{c}`" for c in self.environment.example_commands)
            self.say(wrap(HELP.format(examples=examples or "`look`"), 96))
        elif word in ("commands", "admissible"):
            self.say("\n".join(f"  {c}" for c in self.admissible)
                     or "  (this game lists none: `help` shows a few)")
        elif word == "restart":
            self.restart()
            self.say(self.reset.text.strip())
        elif word == "hint":
            state = PlayState(self.environment, self.game.path, self.reset,
                              tuple(self.history), self.admissible)
            self.say(_hint(self.suggest, state))
        else:
            return False
        return True

    def send(self, command: str) -> int | None:
        """One game command; the exit code when the episode ends, else None."""
        applied = command in self.admissible
        step = self.env.step(command)
        self.history.append((command, step.observation))
        self.admissible = step.admissible or self.admissible
        self.say(step.observation)
        if step.no_effect and not applied and not step.info.get("ambiguous"):
            listed = ": `commands` lists those that do" if self.admissible else ""
            self.say(f"(that command does not apply here{listed})")
        if step.won:
            self.say(f"\nYou won in {len(self.history)} steps.")
            return 0
        if step.done:
            why = f"step limit {self.env.step_limit}" if step.truncated else "the game is lost"
            self.say(f"\nThe episode is over after {len(self.history)} steps without winning "
                     f"({why}).")
            return 1
        return None


def main(
    args: argparse.Namespace,
    *,
    stdin: TextIO | None = None,
    stdout: TextIO | None = None,
    suggest: Suggest | None = None,
) -> int:
    """Play until the game is won, over, or the player quits; 0 if won, else 1."""
    suggest = suggest if suggest is not None else getattr(args, "suggest", None)
    if suggest is None:
        from llmdp.hint import agent_suggestion

        suggest = agent_suggestion
    check_values({"step_limit": getattr(args, "step_limit", None)})
    environment = ENVIRONMENTS.get(getattr(args, "env", None) or DEFAULTS.env)
    game = environment.find_game(args.game, getattr(args, "data", None))
    env = environment.make(game, step_limit=getattr(args, "step_limit", None))
    out = stdout if stdout is not None else sys.stdout
    width = shutil.get_terminal_size().columns - 1 if out.isatty() else None
    try:
        return Session(environment, game, env, stdin if stdin is not None else sys.stdin,
                       out, suggest, width).play()
    finally:
        env.close()


def wrap(text: str, width: int) -> str:
    """Each line wrapped at word boundaries (a terminal would cut "drawer" into "draw er"),
    continuation lines indented like their first."""
    lines = []
    for line in text.split("\n"):
        indent = line[: len(line) - len(line.lstrip())]
        lines.extend(textwrap.wrap(line, max(width, 20), subsequent_indent=indent,
                                   break_long_words=False, break_on_hyphens=False,
                                   drop_whitespace=True) or [""])
    return "\n".join(lines)


def _hint(suggest: Suggest, state: PlayState) -> str:
    try:
        return f"hint: {suggest(state)}"
    except LLMDPError as exc:
        return f"hint: not available ({exc})"
