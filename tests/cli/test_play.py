"""`llmdp play`: a person plays a real ALFWorld game through stdin, with hints on request."""

from __future__ import annotations

import argparse
import io
import json
import os
from pathlib import Path

import pytest

from llmdp.cli import play
from llmdp.errors import DataError, LLMDPError

# put some alarmclock on desk; walkthrough: go to sidetable 1, take alarmclock 3 from
# sidetable 1, go to desk 1, move alarmclock 3 to desk 1
GAME = "valid_train/pick_and_place_simple-AlarmClock-None-Desk-307/trial_T20190907_072317_014092"
WALKTHROUGH = ("go to sidetable 1", "take alarmclock 3 from sidetable 1", "go to desk 1",
               "move alarmclock 3 to desk 1")


@pytest.fixture(scope="module")
def data_dir() -> Path:
    from llmdp.envs.alfworld.games import resolve_data_dir

    # $ALFWORLD_DATA, else the shared data beside the repo (as the Makefile sets it)
    return resolve_data_dir(os.environ.get("ALFWORLD_DATA")
                            or Path(__file__).resolve().parents[3] / "shared" / "alfworld")


class Terminal(io.StringIO):
    """Output that says it is a terminal (its width comes from $COLUMNS)."""

    def isatty(self) -> bool:
        return True


def session(data_dir: Path, lines: list[str], *extra: str, suggest=None,
            out: io.StringIO | None = None) -> tuple[int, str]:
    parser = argparse.ArgumentParser()
    play.add_arguments(parser)
    args = parser.parse_args([GAME, "--data", str(data_dir), *extra])
    out = out if out is not None else io.StringIO()
    code = play.main(args, stdin=io.StringIO("".join(f"{line}\n" for line in lines)),
                     stdout=out, suggest=suggest)
    return code, out.getvalue()


def test_piped_walkthrough_wins(data_dir: Path) -> None:
    code, out = session(data_dir, list(WALKTHROUGH))
    assert code == 0 and out.rstrip().endswith("You won in 4 steps.")
    assert "Your task is to: put some alarmclock on desk." in out
    assert "[2] > go to desk 1" in out and "You move the alarmclock 3 to the desk 1." in out


def test_help_commands_and_the_agents_hint(data_dir: Path) -> None:
    code, out = session(data_dir, ["help", "commands", "hint", "fly to the moon", "restart",
                                   "go to desk 1", "quit"])
    assert code == 1 and out.rstrip().endswith("left the game without winning")
    assert "`commands`" in out and "  go to sidetable 1\n" in out
    assert "hint: go to " in out  # the agent's own suggestion (llmdp.hint)
    assert "Nothing happens.\n(that command does not apply here" in out
    assert "[0] > go to desk 1" in out  # restart started the count again


def test_hint_asks_the_suggester_with_the_history(data_dir: Path) -> None:
    seen: list[play.PlayState] = []

    def suggest(state: play.PlayState) -> str:
        seen.append(state)
        return WALKTHROUGH[state.steps]

    code, out = session(data_dir, ["hint", WALKTHROUGH[0], "hint"], suggest=suggest)
    assert code == 1  # input ended before winning
    assert "hint: go to sidetable 1" in out and "hint: take alarmclock 3 from sidetable 1" in out
    assert seen[0].steps == 0 and seen[0].reset.task == "put some alarmclock on desk."
    assert seen[1].history[0][0] == "go to sidetable 1"
    assert "take alarmclock 3 from sidetable 1" in seen[1].admissible

    def failing(state: play.PlayState) -> str:
        raise LLMDPError("no LLM endpoint configured")

    _, out = session(data_dir, ["hint"], suggest=failing)
    assert "hint: not available (no LLM endpoint configured)" in out


def test_step_limit_ends_the_episode(data_dir: Path) -> None:
    code, out = session(data_dir, ["look", "inventory", "look"], "--step-limit", "2")
    assert code == 1 and "over after 2 steps without winning (step limit 2)" in out


def test_unknown_game_names_the_fix(data_dir: Path) -> None:
    from llmdp.envs.alfworld import ENVIRONMENT

    with pytest.raises(DataError, match="neither a path nor a game under"):
        ENVIRONMENT.find_game("valid_train/no-such-game", str(data_dir))
    assert ENVIRONMENT.find_game(GAME, str(data_dir)).path.is_file()
    code, out = session(data_dir, [], "--step-limit", "2")  # a game by name plays
    assert code == 1 and "Playing valid_train/" in out


def test_a_terminal_wraps_at_word_boundaries(data_dir: Path, monkeypatch) -> None:
    monkeypatch.setenv("COLUMNS", "41")
    _, wrapped = session(data_dir, ["help"], out=Terminal())
    _, plain = session(data_dir, ["help"])
    assert wrapped.split() == plain.split()  # the same words, none cut in two
    assert all(len(line) <= 40 or " " not in line.strip() for line in wrapped.splitlines())
    assert max(len(line) for line in plain.splitlines()) > 40  # a piped transcript: unwrapped
    words = set(plain.split())
    for line in wrapped.splitlines():
        assert all(word in words for word in line.split()), line
    assert "    step\n" not in wrapped and "  commands   list the commands the game" in wrapped


def test_wrap_keeps_indents_and_long_words() -> None:
    text = "  commands   list the commands the game accepts right now\n\nYou see a drawer 3."
    assert play.wrap(text, 24) == ("  commands   list the\n  commands the game\n"
                                   "  accepts right now\n\nYou see a drawer 3.")
    assert play.wrap("a " + "x" * 30, 20) == "a\n" + "x" * 30
def _odd_game(tmp_path: Path, content: bytes | dict | None) -> Path:
    folder = tmp_path / "pick_and_place_simple-Mug-None-Desk-1" / "trial_T1"
    folder.mkdir(parents=True)
    game = folder / "game.tw-pddl"
    if content is None:
        game.mkdir()
    elif isinstance(content, dict):
        game.write_text(__import__("json").dumps(content))
    else:
        game.write_bytes(content)
    return folder


@pytest.mark.parametrize("content", [
    b"", b"\xff\xfe", b"[1, 2]", b"[" * 100_000, {"pddl_problem": 5}, None,
    {"pddl_domain": "(define (domain nothing))", "grammar": "", "pddl_problem": "(x",
     "walkthrough": []},
    {"pddl_domain": 5, "grammar": 5, "pddl_problem": 5},
])
def test_odd_game_files_are_one_line(tmp_path: Path, capsys, content) -> None:
    from llmdp.cli import main as llmdp

    assert llmdp(["play", str(_odd_game(tmp_path, content))]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("llmdp: error: "), err


def test_odd_numbers_are_one_line(data_dir: Path, capsys) -> None:
    from llmdp.cli import main as llmdp

    for limit in ("0", "-3", "100000000"):
        assert llmdp(["play", GAME, "--data", str(data_dir), "--step-limit", limit]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "--step-limit must be" in err, err


def test_a_cooking_game_is_played_by_name_with_its_own_help() -> None:
    from tests.envs.tw_cooking.small_games import PRESET, data_root, small_games

    game = small_games()[0]
    commands = json.loads(game.path.with_name("game.json").read_text())["metadata"]["walkthrough"]
    parser = argparse.ArgumentParser()
    play.add_arguments(parser)
    args = parser.parse_args([f"{PRESET}/seed-1", "--env", "tw-cooking",
                              "--data", str(data_root())])
    out = io.StringIO()
    code = play.main(args, stdin=io.StringIO("help\nhint\n" + "".join(f"{c}\n" for c in commands)),
                     stdout=out)
    assert code == 0, out.getvalue()[-400:]
    text = out.getvalue()
    assert "`examine cookbook`" in text and "go to fridge 1" not in text
    assert "hint: " in text and f"You won in {len(commands)} steps." in text


def test_echoed_input_and_game_text_carry_no_terminal_escapes(data_dir: Path) -> None:
    """`play < file` echoes each line: a window title (OSC 0), a clipboard write (OSC 52) or a
    screen clear in the file never reaches the terminal."""
    code, out = session(data_dir, ["\x1b]0;owned\x07look\x1b]52;c;ZXZpbA==\x07",
                                   "\x1b[2J\x1b[Hquit"])
    assert code == 1 and "look" in out and "quit" in out
    assert not any(c in out for c in "\x1b\x07\x9b\x9d"), repr(out)
