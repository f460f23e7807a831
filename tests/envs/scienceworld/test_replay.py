"""`llmdp replay --env scienceworld` (gold paths replayed in-process, their score reported)
and `llmdp play --env scienceworld`."""

from __future__ import annotations

import argparse
import io

import pytest

from llmdp.cli import main, play
from llmdp.cli.replay import replay_game
from llmdp.envs.scienceworld import ENVIRONMENT, jvm
from llmdp.envs.scienceworld.games import find_game


def test_a_short_gold_path_replays_to_score_100(deadline: jvm.Simulator) -> None:
    result = replay_game(ENVIRONMENT, find_game("7-1-lifespan-longest-lived/var-93"))
    assert result.won and result.score == 100.0
    assert 3 <= result.steps <= 10


def test_the_replay_command_prints_the_mean_score(deadline: jvm.Simulator,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["replay", "--env", "scienceworld", "--split", "variations:4-2:226"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "won 1/1" in out and "score 100.0" in out


def test_a_person_can_play_a_variation_to_the_win(deadline: jvm.Simulator) -> None:
    commands = ["open door to hallway", "go to hallway", "open door to living room",
                "go to living room", "focus on couch", "move couch to orange box"]
    out = io.StringIO()
    args = argparse.Namespace(game="4-2-find-non-living-thing/var-225", env="scienceworld",
                              data=None, step_limit=None)
    code = play.main(args, stdin=io.StringIO("\n".join(commands) + "\n"), stdout=out,
                     suggest=lambda state: "no hint")
    assert code == 0, out.getvalue()[-500:]
    assert "You move the couch to the orange box." in out.getvalue()


def test_the_step_limit_cuts_a_replay_and_the_score_says_how_far_it_got(
        deadline: jvm.Simulator, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["replay", "--env", "scienceworld", "--split", "variations:4-2:227",
                 "--step-limit", "2"])
    out = capsys.readouterr().out
    assert code == 1, out
    assert "not won 4-2-find-non-living-thing/var-227 after 2 steps (score " in out
    assert "won 0/1" in out
