"""Generating, caching and finding CookingWorld games; the task type; damaged data."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import pytest

from llmdp.envs.tw_cooking import games as games_module
from llmdp.envs.tw_cooking import generate
from llmdp.envs.tw_cooking.engine import CookingEnv
from llmdp.envs.tw_cooking.games import (
    data_folder,
    find_game,
    list_games,
    read_game_json,
    task_type,
)
from llmdp.envs.tw_cooking.settings import PRESETS
from llmdp.errors import ConfigError, DataError
from tests.envs.tw_cooking.small_games import PRESET, SPLIT, copy_data, data_root, small_games

SLUG = PRESETS["small"].slug


def opening(path: Path) -> str:
    with CookingEnv(find_game(path)) as env:
        return env.reset().text


def test_list_games_layout_names_and_task_types() -> None:
    games = small_games()
    assert [g.name for g in games] == ["small/seed-1", "small/seed-2"]
    assert games[0].path == data_root() / SLUG / "seed-1" / "game.z8"
    assert all(g.path.is_file() and g.task_type == "kitchen" for g in games)
    assert {p.name for p in games[0].path.parent.iterdir()} == {"game.z8", "game.json", "game.ni"}
    assert (data_root() / SLUG).stat().st_mode & 0o077 == 0  # private


def test_the_cache_is_reused(monkeypatch) -> None:
    small_games()
    monkeypatch.setattr(generate, "_run_pool", lambda *a, **k: pytest.fail("generated again"))
    assert generate.ensure_games(PRESETS["small"], [1, 2], data_root() / SLUG) == []
    assert len(list_games(SPLIT, data_root(), PRESET)) == 2


def test_a_damaged_folder_is_made_again_and_the_same(tmp_path: Path) -> None:
    """Determinism: the regenerated seed is the same game (walkthrough, opening text, and a
    byte-identical Inform source); another seed is another game."""
    root = copy_data(tmp_path / "data")
    one = root / SLUG / "seed-1"
    original = tmp_path / "original"
    shutil.copytree(one, original)
    (one / "game.z8").unlink()  # as if interrupted or damaged later
    leftover = root / SLUG / ".seed-1-leftover"  # a killed run's temp folder
    leftover.mkdir()
    assert generate.ensure_games(PRESETS["small"], [1, 2], root / SLUG, progress=False) == [1]
    again = read_game_json(one / "game.json")["metadata"]
    first = read_game_json(original / "game.json")["metadata"]
    assert again["walkthrough"] == first["walkthrough"] and again["recipe"] == first["recipe"]
    assert (one / "game.ni").read_bytes() == (original / "game.ni").read_bytes()
    assert opening(one) == opening(original)
    other = read_game_json(root / SLUG / "seed-2" / "game.json")["metadata"]
    assert (other["walkthrough"], opening(root / SLUG / "seed-2")) != \
        (first["walkthrough"], opening(original))


def test_find_game_by_name_and_by_path() -> None:
    game = small_games()[0]
    assert find_game("small/seed-1", data_root()) == game
    assert find_game(f"{SLUG}/seed-1", data_root()) == game
    assert find_game(game.path) == game
    assert find_game(game.path.parent) == game
    with pytest.raises(DataError, match="neither a path nor a name like hard/seed-7"):
        find_game("small/seven", data_root())
    with pytest.raises(DataError, match="unknown key 'huge'"):
        find_game("huge/seed-1", data_root())


def test_damaged_json_is_a_data_error(tmp_path: Path) -> None:
    folder = copy_data(tmp_path / "data") / SLUG / "seed-1"
    (folder / "game.json").write_text("{not json", encoding="utf-8")
    with pytest.raises(DataError, match=f"not valid JSON.*delete the folder {folder}"):
        read_game_json(folder / "game.json")
    with pytest.raises(DataError, match="not valid JSON"):
        find_game(folder)
    (folder / "game.json").write_text(json.dumps({"metadata": {}}), encoding="utf-8")
    with pytest.raises(DataError, match="not a tw-cooking game"):
        read_game_json(folder / "game.json")
    with pytest.raises(DataError, match="does not exist"):
        read_game_json(folder / "absent.json")


def test_data_folder_choices(monkeypatch, tmp_path: Path) -> None:
    monkeypatch.delenv(games_module.DATA_ENV, raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert data_folder() == tmp_path / "xdg" / "llmdp" / "tw-cooking"
    monkeypatch.setenv(games_module.DATA_ENV, str(tmp_path / "env"))
    assert data_folder() == tmp_path / "env"
    assert data_folder(tmp_path / "flag") == tmp_path / "flag"
    (tmp_path / "file").write_text("x")
    with pytest.raises(DataError, match="is not a folder"):
        data_folder(tmp_path / "file")


def test_a_missing_compiler_and_a_failing_seed_are_data_errors(monkeypatch, tmp_path) -> None:
    monkeypatch.setenv("INFORM_HOME", str(tmp_path / "no-inform"))
    with pytest.raises(DataError, match="Inform 7 compiler .* is missing.*reinstall TextWorld"):
        generate.ensure_games(PRESETS["small"], [3], tmp_path / SLUG, progress=False)
    monkeypatch.delenv("INFORM_HOME")
    import textworld.challenges

    def broken(**kwargs):
        raise ValueError("no world fits")

    monkeypatch.setitem(textworld.challenges.CHALLENGES, "tw-cooking", (None, broken, None))
    with pytest.raises(DataError, match=r"seed 3 \(r1-t1-g1-open-cook-cut\) failed "
                                        r"\(ValueError: no world fits\)"):
        generate.generate_game(PRESETS["small"], 3, tmp_path / SLUG / "seed-3")
    assert not list((tmp_path / SLUG).iterdir())  # no half game, no temp folder left
    with pytest.raises(ConfigError, match="--workers must be at least 1"):
        generate.ensure_games(PRESETS["small"], [3], tmp_path / SLUG, workers=0)


def test_a_full_disk_and_a_linked_seed_folder_name_their_cause(monkeypatch, tmp_path) -> None:
    """Not "reinstall TextWorld": the file system's reason, or the link, and the fix."""
    import errno

    import textworld.challenges

    def full(**kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setitem(textworld.challenges.CHALLENGES, "tw-cooking", (None, full, None))
    with pytest.raises(DataError) as caught:
        generate.generate_game(PRESETS["small"], 3, tmp_path / SLUG / "seed-3")
    assert "(No space left on device): free space" in str(caught.value)
    assert "reinstall" not in str(caught.value)

    def failing(**kwargs):  # Inform 7 only says that it failed
        raise RuntimeError("compilation failed")

    monkeypatch.setitem(textworld.challenges.CHALLENGES, "tw-cooking", (None, failing, None))
    monkeypatch.setattr(generate.shutil, "disk_usage", lambda path: shutil._ntuple_diskusage(
        10**9, 10**9 - 1000, 1000))
    with pytest.raises(DataError, match=r"seed 3 into .* \(the disk is full\): free space"):
        generate.generate_game(PRESETS["small"], 3, tmp_path / SLUG / "seed-3")
    assert not list((tmp_path / SLUG).iterdir())
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    (tmp_path / SLUG / "seed-4").symlink_to(elsewhere)
    with pytest.raises(DataError, match="seed-4 is a symbolic link, not a game folder llmdp "
                                        "made: remove the link"):
        generate.generate_game(PRESETS["small"], 4, tmp_path / SLUG / "seed-4")
    assert list(elsewhere.iterdir()) == []


def test_a_seed_failing_in_a_worker_stops_the_run(monkeypatch, tmp_path: Path) -> None:
    """A compiler that fails: the worker's error names the seed, and no half game is left."""
    fake = tmp_path / "inform" / "share" / "inform7" / "Compilers" / "ni"
    fake.parent.mkdir(parents=True)
    fake.write_text("#!/bin/sh\necho 'Problem: the fake compiler' >&2\nexit 1\n")
    fake.chmod(0o755)
    monkeypatch.setenv("INFORM_HOME", str(tmp_path / "inform"))
    folder = copy_data(tmp_path / "data") / SLUG  # with its parsed grammars: a quick start
    with pytest.raises(DataError, match=r"seed 3 \(r1-t1-g1-open-cook-cut\) failed"):
        generate.ensure_games(PRESETS["small"], [3], folder, workers=1, progress=False)
    assert sorted(p.name for p in folder.iterdir()) == ["seed-1", "seed-2"]


def fake_game(places: dict[str, str], grilled: str = "") -> dict:
    """A minimal game JSON: ingredients at places ("I" = held), a BBQ in the backyard."""
    rooms = {"r_0": "kitchen", "r_1": "garden", "r_2": "backyard", "r_3": "supermarket"}
    infos = [[k, {"type": "r", "name": v}] for k, v in rooms.items()]
    infos += [["c_0", {"type": "c", "name": "fridge"}], ["s_3", {"type": "s", "name": "showcase"}],
              ["toaster_0", {"type": "toaster", "name": "BBQ"}]]
    world = [("at", "c_0", "r_0"), ("at", "s_3", "r_3"), ("at", "toaster_0", "r_2")]
    for i, (food, place) in enumerate(places.items()):
        infos.append([f"f_{i}", {"type": "f", "name": food}])
        world.append(("at" if place.startswith("r_") else "in", f"f_{i}", place))
    ingredients = [[food, "grilled" if food == grilled else "fried", "sliced"] for food in places]
    return {"infos": infos, "metadata": {"ingredients": ingredients, "walkthrough": []},
            "world": [{"name": n, "arguments": [{"name": a}, {"name": b}]} for n, a, b in world]}


def test_task_type_counts_the_rooms_besides_the_kitchen() -> None:
    assert task_type(fake_game({"carrot": "c_0", "tomato": "I"})) == "kitchen"
    assert task_type(fake_game({"carrot": "r_1", "tomato": "I"})) == "1 room"
    assert task_type(fake_game({"carrot": "r_1", "tomato": "c_0"}, grilled="tomato")) == "2 rooms"
    assert task_type(fake_game({"carrot": "r_1", "tuna": "s_3"}, grilled="carrot")) == "3 rooms"


def _ingredients_five(data: dict) -> None:
    data["metadata"]["ingredients"] = 5


def _infos_of_numbers(data: dict) -> None:
    data["infos"] = [[1]]


def _a_fact_without_arguments(data: dict) -> None:
    del data["world"][0]["arguments"]


def _walkthrough_of_numbers(data: dict) -> None:
    data["metadata"]["walkthrough"] = [1, 2]


DAMAGES = {
    "ingredients: 5": (_ingredients_five, "metadata.ingredients is not a list"),
    "infos: [[1]]": (_infos_of_numbers, "an infos entry is not an [id, {name, type}] pair"),
    "a fact without arguments": (_a_fact_without_arguments, "a world fact is not"),
    "a walkthrough of numbers": (_walkthrough_of_numbers, "metadata.walkthrough is not a list"),
    "nested 100k deep": (None, "nests too deep for a game"),
}


@pytest.mark.parametrize("damage", list(DAMAGES))
def test_a_game_json_of_another_shape_is_one_line_for_play_and_eval(damage: str, tmp_path: Path,
                                                                    capsys) -> None:
    from llmdp.cli import main as llmdp

    change, message = DAMAGES[damage]
    root = copy_data(tmp_path / "data")
    path = root / SLUG / "seed-1" / "game.json"
    if change is None:
        path.write_text("[" * 100_000 + "]" * 100_000, encoding="utf-8")
    else:
        data = json.loads(path.read_text(encoding="utf-8"))
        change(data)
        path.write_text(json.dumps(data), encoding="utf-8")
    with pytest.raises(DataError, match=re.escape(message)):
        read_game_json(path)
    assert llmdp(["play", str(path.parent), "--env", "tw-cooking"]) == 2
    assert llmdp(["eval", "--env", "tw-cooking", "--settings", PRESET, "--split", SPLIT,
                  "--data", str(root), "--workers", "1", "--no-progress",
                  "--out", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 2 and "Traceback" not in err, err
    assert err.count(message) == 2 and err.count(f"delete the folder {path.parent}") == 2, err
