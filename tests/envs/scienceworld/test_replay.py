"""`llmdp replay --env scienceworld`: gold paths replayed in-process, their score reported."""

from __future__ import annotations

import pytest

from llmdp.cli import main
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
