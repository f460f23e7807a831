"""Listing splits and games, and every bad-input case of the data folder and game files."""

from __future__ import annotations

import json
import shutil
from collections import Counter
from pathlib import Path

import pytest

from llmdp.envs.alfworld.games import list_games, read_game_file, resolve_data_dir, task_type_of
from llmdp.errors import DataError


def test_valid_unseen_has_134_games_with_task_types(data_dir: Path) -> None:
    games = list_games("valid_unseen", data_dir)
    assert len(games) == 134
    counts = Counter(g.task_type for g in games)
    assert counts == {"put": 24, "examine": 18, "clean": 31, "heat": 23, "cool": 21, "puttwo": 17}
    assert games[0].name.startswith("valid_unseen/")
    assert games[0].path.name == "game.tw-pddl"


def test_data_dir_from_env_then_flag(monkeypatch, data_dir: Path, tmp_path: Path) -> None:
    monkeypatch.setenv("ALFWORLD_DATA", str(data_dir))
    assert resolve_data_dir() == data_dir
    with pytest.raises(DataError, match="--data"):
        resolve_data_dir(tmp_path / "nowhere")


def test_missing_data_folder_names_the_fixes(monkeypatch, tmp_path: Path) -> None:
    monkeypatch.setenv("ALFWORLD_DATA", str(tmp_path / "missing"))
    with pytest.raises(DataError) as info:
        list_games("valid_unseen")
    message = str(info.value)
    assert str(tmp_path / "missing") in message
    assert "ALFWORLD_DATA" in message and "--data" in message and "alfworld-download" in message


def test_the_json_folder_itself_is_refused_with_its_parent(data_dir: Path, monkeypatch) -> None:
    with pytest.raises(DataError) as info:
        resolve_data_dir(data_dir / "json_2.1.1")
    assert f"(--data {data_dir})" in str(info.value)
    monkeypatch.setenv("ALFWORLD_DATA", str(data_dir / "json_2.1.1"))
    with pytest.raises(DataError, match=f"ALFWORLD_DATA={data_dir}"):
        resolve_data_dir()


def test_a_missing_data_folder_names_the_games_beside_the_checkout(
        data_dir: Path, tmp_path: Path, monkeypatch) -> None:
    # `make` sets ALFWORLD_DATA to ../shared/alfworld; a command typed outside make must say so.
    checkout = tmp_path / "repo"
    checkout.mkdir()
    (tmp_path / "shared").mkdir()
    (tmp_path / "shared" / "alfworld").symlink_to(data_dir)
    monkeypatch.chdir(checkout)
    monkeypatch.setenv("ALFWORLD_DATA", str(tmp_path / "empty-cache"))
    (tmp_path / "empty-cache").mkdir()
    with pytest.raises(DataError) as info:
        resolve_data_dir()
    message = str(info.value)
    assert "--data ../shared/alfworld" in message
    assert f"export ALFWORLD_DATA={data_dir.resolve()}" in message


def test_empty_data_folder(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="no json_2.1.1"):
        list_games("valid_unseen", tmp_path)
    (tmp_path / "json_2.1.1" / "valid_unseen").mkdir(parents=True)
    with pytest.raises(DataError, match="holds no"):
        list_games("valid_unseen", tmp_path)


def test_unknown_and_absent_splits(data_dir: Path) -> None:
    with pytest.raises(DataError, match="unknown split 'test'"):
        list_games("test", data_dir)
    with pytest.raises(DataError, match="valid_seen.*present: train, valid_train, valid_unseen"):
        list_games("valid_seen", data_dir)


def test_task_type_from_folder_name() -> None:
    assert task_type_of("pick_two_obj_and_place-Book-None-Bed-302") == "puttwo"
    assert task_type_of("look_at_obj_in_light-CD-None-DeskLamp-308") == "examine"
    with pytest.raises(DataError, match="known ALFWorld task type"):
        task_type_of("juggle-Ball-None-Floor-1")


def _copy_game(data_dir: Path, tmp_path: Path) -> Path:
    source = list_games("valid_unseen", data_dir)[0].path
    target = tmp_path / "json_2.1.1" / "valid_unseen" / source.parent.parent.name / "trial_x"
    target.mkdir(parents=True)
    shutil.copy(source, target / "game.tw-pddl")
    return target / "game.tw-pddl"


def test_game_file_not_json(data_dir: Path, tmp_path: Path) -> None:
    path = _copy_game(data_dir, tmp_path)
    path.write_text("{not json")
    with pytest.raises(DataError, match=f"{path} is not valid JSON"):
        read_game_file(path)


def test_game_file_missing_key(data_dir: Path, tmp_path: Path) -> None:
    path = _copy_game(data_dir, tmp_path)
    data = json.loads(path.read_text())
    del data["grammar"]
    path.write_text(json.dumps(data))
    with pytest.raises(DataError, match=f"{path} lacks grammar"):
        read_game_file(path)
