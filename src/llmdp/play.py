"""`llmdp play GAME`: play one ALFWorld game in the terminal, with the agent's hint on request.

Handy to see what the agent sees, to reproduce a failed episode by hand, and for demos. Commands
may also be piped in (`llmdp play GAME < commands.txt`); the exit code is 0 when the game is won.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TextIO

from llmdp.envs.alfworld import DEFAULT_STEP_LIMIT, NOTHING_HAPPENS, AlfworldEnv, Reset
from llmdp.envs.games import JSON_DIR, resolve_data_dir
from llmdp.errors import DataError, LLMDPError

HELP = """\
Type a game command, e.g. `go to fridge 1`, `open fridge 1`, `take egg 1 from countertop 1`,
`move egg 1 to garbagecan 1`, `heat egg 1 with microwave 1`, `use desklamp 1`, `look`,
`inventory`. Besides those:
  commands   list the commands the game accepts right now
  hint       the agent's suggested next action
  restart    start the game again
  help       this text
  quit       leave (Ctrl-D too)"""
NO_HINT = "hint: not available yet (the agent's suggestion is not wired into `llmdp play`)"


@dataclass(frozen=True)
class PlayState:
    """What a suggester needs to propose the next action: the start and every step so far."""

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
        help="a game folder or its game.tw-pddl, or a game as results.jsonl names it (relative "
        "to the data folder's json_2.1.1), e.g. valid_unseen/pick_heat_then_place_in_recep-"
        "Egg-None-GarbageCan-10/trial_T20190908_113432_673307",
    )
    parser.add_argument("--data", default=None, help="ALFWorld data folder (else $ALFWORLD_DATA)")
    parser.add_argument("--step-limit", type=int, default=DEFAULT_STEP_LIMIT,
                        help=f"end the episode after this many commands ({DEFAULT_STEP_LIMIT})")


def resolve_game(game: str, data: str | None = None) -> Path:
    """A path as given, else a game name under the data folder; DataError if neither exists."""
    path = Path(game).expanduser()
    if path.exists():
        return path
    root = resolve_data_dir(data) / JSON_DIR
    if (root / game).exists():
        return root / game
    raise DataError(
        f"game {game!r} is neither a path nor a game under {root}: pass a game folder, its "
        "game.tw-pddl file, or a `game` value from a results.jsonl"
    )


def main(
    args: argparse.Namespace,
    *,
    stdin: TextIO | None = None,
    stdout: TextIO | None = None,
    suggest: Suggest | None = None,
) -> int:
    """Play until the game is won, over, or the player quits; 0 if won, else 1."""
    stdin = stdin if stdin is not None else sys.stdin
    out = stdout if stdout is not None else sys.stdout
    suggest = suggest if suggest is not None else getattr(args, "suggest", None)
    if suggest is None:
        from llmdp.hint import agent_suggestion

        suggest = agent_suggestion
    interactive = stdin.isatty() and out.isatty()
    game = resolve_game(args.game, getattr(args, "data", None))
    env = AlfworldEnv(game, step_limit=getattr(args, "step_limit", DEFAULT_STEP_LIMIT))

    def say(text: str = "") -> None:
        out.write(text + "\n")
        out.flush()

    def read(prompt: str) -> str | None:
        if interactive:
            try:
                return input(prompt)
            except EOFError:
                return None
        line = stdin.readline()
        if not line:
            return None
        say(prompt + line.rstrip("\n"))  # echo, so a piped transcript reads like a session
        return line

    try:
        reset = env.reset()
        history: list[tuple[str, str]] = []
        admissible = reset.admissible
        name = env.game.name.split(f"{JSON_DIR}/", 1)[-1]
        say(f"Playing {name} ({env.game.task_type}). `help` for commands, `hint` for "
            "the agent's suggestion, `quit` to leave.")
        say()
        say(reset.text.strip())
        while True:
            line = read(f"\n[{len(history)}] > ")
            if line is None:
                say("\nleft the game without winning")
                return 1
            command = " ".join(line.strip().split())
            if not command:
                continue
            word = command.lower()
            if word in ("quit", "exit", "q"):
                say("left the game without winning")
                return 1
            if word in ("help", "?"):
                say(HELP)
                continue
            if word in ("commands", "admissible"):
                say("\n".join(f"  {c}" for c in admissible) or "  (none)")
                continue
            if word == "restart":
                reset = env.reset()
                history, admissible = [], reset.admissible
                say(reset.text.strip())
                continue
            if word == "hint":
                say(_hint(suggest, PlayState(game, reset, tuple(history), admissible)))
                continue
            applied = command in admissible
            step = env.step(command)
            history.append((command, step.observation))
            admissible = step.admissible or admissible
            say(step.observation)
            if step.observation == NOTHING_HAPPENS and not applied:
                say("(that command does not apply here: `commands` lists those that do)")
            if step.won:
                say(f"\nYou won in {len(history)} steps.")
                return 0
            if step.done:
                say(f"\nThe episode is over after {len(history)} steps without winning "
                    f"(step limit {env.step_limit}).")
                return 1
    finally:
        env.close()


def _hint(suggest: Suggest | None, state: PlayState) -> str:
    if suggest is None:
        return NO_HINT
    try:
        return f"hint: {suggest(state)}"
    except LLMDPError as exc:
        return f"hint: not available ({exc})"
