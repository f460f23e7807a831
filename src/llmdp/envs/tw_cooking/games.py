"""Where the CookingWorld games are, one `Game` per seed, generated on first use.

Layout: ``<data>/<settings slug>/seed-<N>/game.z8`` (with game.json and game.ni beside it),
where ``<data>`` is ``--data``, else ``$LLMDP_TW_COOKING``, else ``~/.cache/llmdp/tw-cooking``.
A game's name is ``<preset or slug>/seed-<N>`` (``hard/seed-7``).

Task type (table columns only; the agent never sees it): how many rooms besides the kitchen
the recipe makes the player visit, i.e. the distinct start rooms of the ingredients that are
not held at the start, plus the BBQ's room when an ingredient is to be grilled: "kitchen",
"1 room", "2 rooms", "3 rooms". It grows with the exploring a game needs once the map is known
(where the player starts, and the way to the kitchen, are left out: every game needs those).
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from llmdp.cache_dirs import cache_root, make_private_dirs
from llmdp.envs.contract import Game
from llmdp.envs.tw_cooking.generate import (
    GAME_FILE,
    JSON_FILE,
    ensure_games,
    is_complete,
    seed_folder,
)
from llmdp.envs.tw_cooking.settings import (
    DEFAULT_PRESET,
    DEFAULT_SPLIT,
    CookingSettings,
    parse_settings,
    settings_name,
    split_seeds,
)
from llmdp.errors import ConfigError, DataError

DATA_ENV = "LLMDP_TW_COOKING"
KITCHEN = "kitchen"
BBQ = "BBQ"
GRILLED = "grilled"
_SEED_FOLDER = re.compile(r"seed-(\d+)")


def data_folder(data: str | os.PathLike | None = None) -> Path:
    """The games' root folder: `--data`, else $LLMDP_TW_COOKING, else the llmdp cache."""
    if data:
        source, folder = "--data", Path(data)
    elif os.environ.get(DATA_ENV):
        source, folder = DATA_ENV, Path(os.environ[DATA_ENV])
    else:
        source, folder = "the default", cache_root() / "tw-cooking"
    folder = folder.expanduser()
    if folder.exists() and not folder.is_dir():
        raise DataError(f"tw-cooking data folder {folder} (from {source}) is not a folder: "
                        f"pass --data DIR or set {DATA_ENV} to a folder")
    return folder.resolve()


def settings_folder(settings: CookingSettings, data: str | os.PathLike | None = None) -> Path:
    """Where one setting's games live (created on demand, private)."""
    return data_folder(data) / settings.slug


def list_games(split: str = DEFAULT_SPLIT, data: str | os.PathLike | None = None,
               preset: str | CookingSettings = DEFAULT_PRESET, workers: int | None = None,
               progress: bool = True) -> list[Game]:
    """Every game of a split (a seed range) for a preset or settings, sorted by seed; the
    missing ones are generated first."""
    return make_games(list_split(split, data, preset), data, preset, workers, progress)


def list_split(split: str = DEFAULT_SPLIT, data: str | os.PathLike | None = None,
               preset: str | CookingSettings = DEFAULT_PRESET) -> list[Game]:
    """Every game of a split by name and place, sorted by seed, making none (task_type "": it
    is known once the game is made, `make_games`)."""
    settings = parse_settings(preset)
    folder = settings_folder(settings, data)
    return [Game(f"{settings_name(settings)}/seed-{seed}", seed_folder(folder, seed) / GAME_FILE,
                 "") for seed in split_seeds(split)]


def make_games(games: Sequence[Game], data: str | os.PathLike | None = None,
               preset: str | CookingSettings = DEFAULT_PRESET, workers: int | None = None,
               progress: bool = True) -> list[Game]:
    """Games of `list_split` (these settings), the missing ones generated first (only those:
    a run of 5 games of a 100-game split makes 5), with their task types."""
    settings = parse_settings(preset)
    folder = settings_folder(settings, data)
    try:
        make_private_dirs(folder)
    except OSError as exc:
        raise DataError(f"cannot create the tw-cooking data folder {folder} ({exc.strerror}): "
                        f"pass --data DIR or set {DATA_ENV} to a writable folder") from None
    seeds = [_seed_of(game) for game in games]
    ensure_games(settings, seeds, folder, workers=workers, progress=progress)
    return [game_at(seed_folder(folder, seed), settings, seed) for seed in seeds]


def _seed_of(game: Game) -> int:
    match = _SEED_FOLDER.fullmatch(game.path.parent.name)
    if match is None:
        raise DataError(f"tw-cooking game {game.name!r} is not one of a split's seeds")
    return int(match[1])


def game_at(folder: Path, settings: CookingSettings | None, seed: int | None) -> Game:
    """The `Game` of a generated game folder (its name from the settings and seed if known)."""
    name = f"{settings_name(settings)}/seed-{seed}" if settings and seed is not None \
        else str(folder)
    return Game(name, folder / GAME_FILE, task_type(read_game_json(folder / JSON_FILE)))


def find_game(game: str | os.PathLike, data: str | os.PathLike | None = None) -> Game:
    """A game by path (its folder, .z8 or .json), else by name (``hard/seed-7``, generated if
    missing); DataError if neither."""
    path = Path(game).expanduser()
    if path.exists():
        folder = path if path.is_dir() else path.parent
        if not is_complete(folder):
            raise DataError(f"{folder} is not a whole tw-cooking game folder (game.z8, "
                            "game.json, game.ni): pass a seed-<N> folder or a game name")
        return game_at(folder, *_settings_and_seed(folder.parent.name, folder.name))
    first, _, last = str(game).partition("/")
    match = _SEED_FOLDER.fullmatch(last)
    if not match:
        raise DataError(f"tw-cooking game {str(game)!r} is neither a path nor a name like "
                        "hard/seed-7 (<preset or settings slug>/seed-<N>)")
    try:
        settings = parse_settings(first)
    except ConfigError as exc:
        raise DataError(f"tw-cooking game {str(game)!r}: {exc}") from None
    seed = int(match[1])
    return list_games(f"seeds:{seed}", data, settings)[0]


def _settings_and_seed(parent: str, name: str) -> tuple[CookingSettings | None, int | None]:
    match = _SEED_FOLDER.fullmatch(name)
    try:
        settings = parse_settings(parent)
    except ConfigError:
        return None, None
    return (settings, int(match[1])) if match else (None, None)


def read_game_json(path: Path) -> dict[str, Any]:
    """A game's TextWorld JSON, checked for what llmdp reads, or a DataError naming the fix."""
    fix = f"delete the folder {path.parent} and it is generated again on next use"
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DataError(f"tw-cooking game file {path} does not exist: {fix}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise DataError(f"tw-cooking game file {path} is not valid JSON ({exc}): {fix}") from None
    except RecursionError:
        raise DataError(f"tw-cooking game file {path} nests too deep for a game: {fix}") from None
    metadata = data.get("metadata") if isinstance(data, dict) else None
    needed = ("walkthrough", "ingredients")
    if not isinstance(metadata, dict) or any(key not in metadata for key in needed) or \
            not isinstance(data.get("world"), list) or not isinstance(data.get("infos"), list):
        raise DataError(f"tw-cooking game file {path} lacks world, infos or the metadata's "
                        f"{' and '.join(needed)}: it is not a tw-cooking game; {fix}")
    if (wrong := _misshapen(data)) is not None:
        raise DataError(f"tw-cooking game file {path}: {wrong}; it is not a tw-cooking game as "
                        f"TextWorld writes one; {fix}")
    return data


def _texts(value: Any) -> bool:
    return isinstance(value, list) and all(isinstance(v, str) for v in value)


def _named(value: Any) -> bool:
    return isinstance(value, dict) and isinstance(value.get("name"), str)


def _misshapen(data: dict[str, Any]) -> str | None:
    """What in a game's JSON has another shape than llmdp reads (None: all of it fits)."""
    metadata = data["metadata"]
    if not _texts(metadata["walkthrough"]):
        return "metadata.walkthrough is not a list of commands"
    if not (isinstance(metadata["ingredients"], list)
            and all(_texts(i) and i for i in metadata["ingredients"])):
        return "metadata.ingredients is not a list of [food, preparation...] lists"
    if not isinstance(metadata.get("settings", {}), dict):
        return "metadata.settings is not an object"
    if not isinstance(data.get("objective", ""), str | None):
        return "objective is not text"
    for fact in data["world"]:
        if not (_named(fact) and isinstance(fact.get("arguments"), list)
                and all(_named(arg) for arg in fact["arguments"])):
            return "a world fact is not {name, arguments: [{name}...]}"
    for info in data["infos"]:
        if not (isinstance(info, list) and len(info) == 2 and isinstance(info[0], str)
                and isinstance(info[1], dict)
                and all(isinstance(info[1].get(k), str | None) for k in ("name", "type"))):
            return "an infos entry is not an [id, {name, type}] pair"
    return None


def rooms_to_visit(game_json: dict[str, Any]) -> set[str]:
    """The rooms besides the kitchen that the recipe needs (see the module's docstring)."""
    names = {key: info.get("name") for key, info in game_json["infos"]}
    rooms = {key for key, info in game_json["infos"] if info.get("type") == "r"}
    parent: dict[str, str] = {}
    for fact in game_json["world"]:
        args = [arg["name"] for arg in fact["arguments"]]
        if fact["name"] in ("at", "in", "on") and len(args) == 2:
            parent.setdefault(args[0], args[1])
    by_name = {name: key for key, name in names.items() if name}
    ingredients = game_json["metadata"]["ingredients"]
    wanted = [by_name.get(food) for food, *_ in ingredients]
    if any(prep == GRILLED for _, *preps in ingredients for prep in preps):
        wanted.append(by_name.get(BBQ))
    starts = {_start_room(key, parent, rooms) for key in wanted if key}
    return {names[room] for room in starts if room and names[room] != KITCHEN}


def _start_room(key: str, parent: dict[str, str], rooms: set[str]) -> str | None:
    """Follow at/in/on up to a room; None for the inventory ("I")."""
    seen = set()
    while key in parent and key not in seen and key not in rooms:
        seen.add(key)
        key = parent[key]
    return key if key in rooms else None


def task_type(game_json: dict[str, Any]) -> str:
    """"kitchen", "1 room", "2 rooms" or "3 rooms"."""
    count = len(rooms_to_visit(game_json))
    return KITCHEN if count == 0 else f"{count} room{'s' * (count != 1)}"
