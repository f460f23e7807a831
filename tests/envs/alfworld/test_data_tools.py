"""ALFWorld's data tools behind `llmdp data --rebuild`: the shipped files rebuilt from train
games, and the planner benchmark's problems from train scenes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from llmdp.cli import main
from llmdp.envs.alfworld import vocabulary_build
from llmdp.errors import DataError

TRAIN_GAMES = 3


def small_train_copy(games_dir: Path, root: Path) -> Path:
    """A data folder with links to the first few train games."""
    files = sorted((games_dir / "train").glob("*/*/game.tw-pddl"))[:TRAIN_GAMES]
    for file in files:
        link = root / "json_2.1.1" / file.relative_to(games_dir)
        link.parent.mkdir(parents=True)
        link.symlink_to(file)
    return root


def test_the_vocabulary_is_read_from_train_games(games_dir: Path, tmp_path: Path,
                                                 capsys) -> None:
    data = small_train_copy(games_dir, tmp_path / "data")
    out = tmp_path / "vocabulary.json"
    code = main(["data", "--env", "alfworld", "--rebuild", "vocabulary", "--data", str(data),
                 "--out", str(out)])
    printed = capsys.readouterr().out
    assert code == 0 and f"wrote {out}" in printed.replace("\n", "")
    vocabulary = json.loads(out.read_text())
    assert vocabulary["source"] == f"{TRAIN_GAMES} train games"
    shipped = vocabulary_build.build(data)
    assert out.read_text() == vocabulary_build.to_json(shipped)
    assert set(vocabulary["receptacles"]) and not set(vocabulary["items"]) & set(
        vocabulary["receptacles"])


def test_no_train_games_is_a_data_error(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="no train games under"):
        vocabulary_build.build(tmp_path)


def test_the_mangled_names_give_their_class() -> None:
    assert vocabulary_build.class_of("Sink_bar__plus_03_bar_SinkBasin") == "sinkbasin"
    assert vocabulary_build.class_of("Apple_bar__plus_01_bar__minus_00") == "apple"
