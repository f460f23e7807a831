"""`--limit K` spreads K games over the task types; `--first K` is the old first-K-by-name."""

from __future__ import annotations

from collections import Counter

import pytest

from llmdp.cli import main as llmdp
from llmdp.envs.alfworld.games import TASK_TYPES, list_games
from llmdp.run.game_selection import select_games, spread


@pytest.fixture(scope="module")
def unseen():
    return list_games("valid_unseen")


def test_limit_12_on_valid_unseen_plays_two_games_of_each_task_type(unseen) -> None:
    chosen = select_games(unseen, TASK_TYPES, limit=12)
    assert Counter(g.task_type for g in chosen) == {t: 2 for t in TASK_TYPES}
    assert chosen == sorted(chosen)  # played in name order, as a full run is
    assert len({g.name.split("/")[1] for g in chosen}) == 12  # not two trials of one task
    assert {g.task_type for g in unseen[:12]} == {"examine"}  # what --limit 12 used to play


def test_a_limit_is_a_prefix_of_a_larger_one_and_covers_small_types_then_the_rest(unseen) -> None:
    order = spread(unseen, TASK_TYPES)
    assert sorted(order) == sorted(unseen)  # every game once
    for k in (1, 5, 6, 40, 133):
        assert set(select_games(unseen, TASK_TYPES, limit=k)) <= set(
            select_games(unseen, TASK_TYPES, limit=k + 1))
    counts = Counter(g.task_type for g in select_games(unseen, TASK_TYPES, limit=110))
    assert counts["puttwo"] == 17 and counts["examine"] == 18  # all of the small types
    assert select_games(unseen, TASK_TYPES, limit=500) == unseen


def test_first_keeps_the_old_choice(unseen) -> None:
    assert select_games(unseen, TASK_TYPES, first=5) == unseen[:5]
    assert select_games(unseen, TASK_TYPES) == unseen


def test_limit_and_first_together_are_refused(capsys) -> None:
    assert llmdp(["eval", "--limit", "3", "--first", "3"]) == 2
    assert "pass one of them" in capsys.readouterr().err
    assert llmdp(["replay", "--limit", "3", "--first", "3"]) == 2
