"""ScienceWorld's games: names, folds, the split forms, simplifications (no JVM)."""

from __future__ import annotations

import pytest

from llmdp.envs.scienceworld.games import (
    BY_ID,
    TASK_TYPES,
    TASKS,
    check_simplifications,
    find_game,
    list_games,
    parse_name,
    split_variations,
)
from llmdp.errors import ConfigError, DataError


def test_the_folds_split_each_task_in_quarters_like_getsets() -> None:
    boil = BY_ID["1-1"]  # 30 variations: quarters of 7, the remainder goes to test
    assert list(boil.fold("train")) == list(range(14))
    assert list(boil.fold("dev")) == list(range(14, 21))
    assert list(boil.fold("test")) == list(range(21, 30))
    for task in TASKS:
        folds = [list(task.fold(f)) for f in ("train", "dev", "test")]
        assert sorted(sum(folds, [])) == list(range(task.variations)), task.id


def test_the_test_split_has_the_measured_1819_variations() -> None:
    assert len(split_variations("test")) == 1819
    assert len(TASKS) == 30 and TASK_TYPES[:2] == ("1-1", "1-2") and TASK_TYPES[-1] == "10-2"


def test_a_fold_can_be_narrowed_to_tasks_by_id_topic_or_name() -> None:
    pairs = split_variations("test:1-1,4-x,melt")
    assert sorted({t.id for t, _ in pairs}) == ["1-1", "1-2", "4-1", "4-2", "4-3", "4-4"]
    assert len(pairs) == 9 + 9 + 4 * 75
    assert split_variations("dev:boil") == [(BY_ID["1-1"], i) for i in range(14, 21)]


def test_chosen_variations_of_one_or_more_tasks() -> None:
    pairs = split_variations("variations:4-2:225-227,229;7-1:93")
    assert [(t.id, i) for t, i in pairs] == [("4-2", 225), ("4-2", 226), ("4-2", 227),
                                            ("4-2", 229), ("7-1", 93)]


@pytest.mark.parametrize("split", ["valid", "test:nothing", "test:11-x", "variations:4-2:x",
                                   "variations:4-2:300", "variations:4-2:5-3",
                                   "variations:fly:1"])
def test_a_bad_split_is_one_config_error(split: str) -> None:
    with pytest.raises(ConfigError, match="ScienceWorld"):
        split_variations(split)


def test_names_round_trip_and_carry_the_simplifications() -> None:
    games = list_games("variations:1-1:21", "easy")
    assert [g.name for g in games] == ["easy/1-1-boil/var-21"]
    assert games[0].task_type == "1-1" and games[0].path.name == "scienceworld.jar"
    plain = find_game("4-2-find-non-living-thing/var-225")
    assert plain.name == "4-2-find-non-living-thing/var-225"
    assert parse_name(plain.name).simplifications == ""
    assert parse_name("easy/1-1-boil/var-21").simplifications == "easy"


@pytest.mark.parametrize("name", ["boil/var-1", "1-1-melt/var-1", "1-1-boil/var-30",
                                  "hard/1-1-boil/var-1", "../../etc/passwd", ""])
def test_a_bad_game_name_is_one_data_error(name: str) -> None:
    with pytest.raises(DataError, match="ScienceWorld game"):
        find_game(name)


def test_simplifications_are_checked() -> None:
    assert check_simplifications("") == "" and check_simplifications("easy") == "easy"
    assert check_simplifications("openDoors, teleportAction") == "openDoors,teleportAction"
    with pytest.raises(ConfigError, match="easy only on its own"):
        check_simplifications("easy,openContainers")
    with pytest.raises(ConfigError, match="unknown ScienceWorld simplification"):
        check_simplifications("fast")


def test_no_electrical_actions_refuses_the_electrical_tasks() -> None:
    assert list_games("test:4-1", "noElectricalAction")
    with pytest.raises(ConfigError, match="3-1"):
        list_games("test:3-1", "noElectricalAction")
