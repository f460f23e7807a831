"""`llmdp data`: a tw-cooking split made (or found) ahead of time; ALFWorld's folder checked."""

from __future__ import annotations

import pytest

from llmdp.cli import main
from llmdp.envs.tw_cooking.data_tools import describe_seeds
from tests.envs.tw_cooking.small_games import SPLIT, data_root


def run(capsys, *args: str) -> tuple[int, str, str]:
    code = main(["data", *args])
    out, err = capsys.readouterr()
    return code, out, err


def test_a_made_split_is_found_and_reported(capsys) -> None:
    code, out, _ = run(capsys, "--env", "tw-cooking", "--preset", "small", "--split", SPLIT,
                       "--data", str(data_root()))
    assert code == 0
    assert "tw-cooking small (--recipe 1 --take 1 --go 1 --open --cook --cut)" in out
    assert "2 games, seeds 1-2" in out and "all were there already" in out
    assert str(data_root() / "r1-t1-g1-open-cook-cut") in out.replace("\n", "")


def test_custom_settings_reach_the_same_folder(capsys) -> None:
    code, out, _ = run(capsys, "--env", "tw-cooking", "--settings", "recipe=1,take=1,go=1,open,"
                       "cook,cut", "--split", "seeds:2", "--data", str(data_root()))
    assert code == 0 and "1 game, seeds 2" in out and "small" in out


@pytest.mark.parametrize(("args", "message"), [
    (("--env", "tw-cooking", "--split", "valid_unseen"), "unknown tw-cooking split"),
    (("--env", "tw-cooking", "--settings", "go=7"), "choose one of 1, 6, 9, 12"),
    (("--env", "tw-cooking", "--split", "seeds:1", "--workers", "0"), "--workers must be"),
    (("--env", "alfworld", "--preset", "hard"), "ALFWorld's games are downloaded"),
    (("--env", "alfworld", "--workers", "2"), "drop --preset, --settings and --workers"),
    (("--env", "alfworld", "--seed", "3"), "--seed is an option of --rebuild"),
    (("--env", "alfworld", "--rebuild", "vocabulary", "--split", "train"), "drop --split"),
    (("--env", "alfworld", "--rebuild", "priors"), "rebuilds no 'priors': choose one of "
                                                   "react-examples, vocabulary"),
    (("--env", "alfworld", "--rebuild", "vocabulary", "--seed", "1"), "--seed means nothing"),
    (("--env", "tw-cooking", "--rebuild", "react-examples", "--seed", "5"),
     "must come from a train seed"),
    (("--env", "scienceworld", "--rebuild", "priors"),
     "scienceworld environment rebuilds no 'priors': choose one of knowledge, react-examples"),
    (("--env", "scienceworld", "--rebuild", "react-examples", "--seed", "3"),
     "--seed means nothing to react-examples"),
    (("--env", "alfworld", "--data", "/nonexistent/alfworld"), "does not exist"),
])
def test_bad_input_is_one_line(capsys, args: tuple[str, ...], message: str) -> None:
    code, _, err = run(capsys, *args)
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1 and message in lines[0], err


def test_alfworld_is_downloaded_not_made(capsys) -> None:
    code, out, _ = run(capsys, "--env", "alfworld")
    assert code == 0 and "alfworld-download" in out and "valid_unseen 134 games" in out


def test_describe_seeds() -> None:
    assert describe_seeds([1, 2, 3, 7, 9, 10]) == "1-3,7,9-10"
    assert describe_seeds([5]) == "5"


def test_scienceworld_has_nothing_to_make_and_lists_its_split(capsys) -> None:
    code, out, _ = run(capsys, "--env", "scienceworld", "--split", "dev")
    assert code == 0 and "nothing to make" in out and "; dev " in out and " games" in out
