"""Where the ALFWorld games are: the data folder, its splits, and one `Game` per game file."""

from __future__ import annotations

import json
import os
import stat
from pathlib import Path

from llmdp.envs.contract import Game
from llmdp.errors import DataError

SPLITS = ("valid_unseen", "valid_seen", "valid_train", "train")
JSON_DIR = "json_2.1.1"
GAME_FILE = "game.tw-pddl"
REQUIRED_KEYS = ("pddl_domain", "grammar", "pddl_problem")

# The paper's table columns, in its order.
TASK_TYPES = ("clean", "cool", "examine", "heat", "put", "puttwo")
# Folder-name prefix -> the paper's task-type label.
TASK_PREFIXES = {
    "pick_and_place_simple": "put",
    "look_at_obj_in_light": "examine",
    "pick_clean_then_place_in_recep": "clean",
    "pick_heat_then_place_in_recep": "heat",
    "pick_cool_then_place_in_recep": "cool",
    "pick_two_obj_and_place": "puttwo",
}

FIX_DATA = (
    "set ALFWORLD_DATA to the folder that holds json_2.1.1/, pass --data DIR, "
    "or run `alfworld-download` to fetch ALFWorld's data to its default place"
)


def resolve_data_dir(data: str | os.PathLike | None = None) -> Path:
    """The data folder: `--data`, else $ALFWORLD_DATA, else ALFWorld's default."""
    if data:
        source, folder = "--data", Path(data)
    elif os.environ.get("ALFWORLD_DATA"):
        source, folder = "ALFWORLD_DATA", Path(os.environ["ALFWORLD_DATA"])
    else:
        source, folder = "ALFWorld's default", _alfworld_default()
    folder = folder.expanduser()
    if not folder.is_dir():
        raise DataError(f"ALFWorld data folder {folder} (from {source}) does not exist: "
                        f"{_fix(source)}")
    if folder.name == JSON_DIR and not (folder / JSON_DIR).is_dir():
        parent = folder.resolve().parent
        given = f"--data {parent}" if source == "--data" else f"ALFWORLD_DATA={parent}"
        raise DataError(f"ALFWorld data folder {folder} (from {source}) is the {JSON_DIR}/ "
                        f"folder itself: name the folder that holds it ({given})")
    if not (folder / JSON_DIR).is_dir():
        raise DataError(
            f"ALFWorld data folder {folder} (from {source}) has no {JSON_DIR}/ inside: "
            f"{_fix(source)}"
        )
    return folder.resolve()


def _fix(source: str) -> str:
    """FIX_DATA, naming the games beside the repo (`make` sets ALFWORLD_DATA to them) when the
    command runs from a checkout that has them."""
    beside = Path("..") / "shared" / "alfworld"
    if source != "--data" and (beside / JSON_DIR).is_dir():
        return (f"{FIX_DATA}; the games beside this checkout: --data {beside}, or "
                f"`export ALFWORLD_DATA={beside.resolve()}` (as `make` does)")
    return FIX_DATA


def _alfworld_default() -> Path:
    try:
        from alfworld.info import ALFWORLD_DATA
    except ImportError:  # pragma: no cover - alfworld is a hard dependency
        return Path("~/.cache/alfworld")
    return Path(ALFWORLD_DATA)


def task_type_of(folder_name: str) -> str:
    """`pick_two_obj_and_place-Book-None-Bed-302` -> `puttwo`."""
    for prefix, label in TASK_PREFIXES.items():
        if folder_name.startswith(prefix):
            return label
    raise DataError(
        f"game folder {folder_name!r} does not start with a known ALFWorld task type "
        f"({', '.join(TASK_PREFIXES)}): is this an ALFWorld json_2.1.1 folder?"
    )


def list_games(split: str, data: str | os.PathLike | None = None) -> list[Game]:
    """Every game of a split, sorted by name, each with its task type."""
    if split not in SPLITS:
        raise DataError(f"unknown split {split!r}: choose one of {', '.join(SPLITS)}")
    root = resolve_data_dir(data) / JSON_DIR
    split_dir = root / split
    if not split_dir.is_dir():
        present = sorted(p.name for p in root.iterdir() if p.is_dir())
        raise DataError(
            f"split {split!r} is not in {root} (present: {', '.join(present) or 'none'}): "
            f"{FIX_DATA}"
        )
    games = [
        Game(str(path.parent.relative_to(root)), path, task_type_of(path.parent.parent.name))
        for path in sorted(split_dir.glob(f"*/*/{GAME_FILE}"))
    ]
    if not games:
        raise DataError(f"split folder {split_dir} holds no */*/{GAME_FILE} files: {FIX_DATA}")
    return games


MAX_GAME_BYTES = 50_000_000  # ALFWorld's game files are under 1 MB


def read_game_file(path: Path) -> dict:
    """The game's JSON, checked for the keys the engine needs, or a DataError naming the file
    (a folder, a device or a file over MAX_GAME_BYTES is refused before it is read)."""
    try:
        info = path.stat()
        if not stat.S_ISREG(info.st_mode) or info.st_size > MAX_GAME_BYTES:
            raise DataError(f"game file {path} is not a plain file of at most {MAX_GAME_BYTES} "
                            "bytes: restore it from the ALFWorld data (alfworld-download)")
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise DataError(f"game file {path} does not exist: {FIX_DATA}") from None
    except OSError as exc:
        raise DataError(f"cannot read game file {path} ({exc.strerror}): {FIX_DATA}") from None
    except (ValueError, RecursionError) as exc:
        raise DataError(
            f"game file {path} is not valid JSON ({exc}): restore it from the ALFWorld data "
            "(alfworld-download) or remove its folder"
        ) from None
    if not isinstance(data, dict):
        raise DataError(f"game file {path} is not a JSON object: restore it from the ALFWorld data")
    missing = [key for key in REQUIRED_KEYS if key not in data]
    if missing:
        raise DataError(
            f"game file {path} lacks {', '.join(missing)}: it is not an ALFWorld game.tw-pddl "
            "file; restore it from the ALFWorld data (alfworld-download)"
        )
    return data


def find_game(game: str | os.PathLike, data: str | os.PathLike | None = None) -> Game:
    """A game by path (its folder or game.tw-pddl file), else by its name as results.jsonl
    records it (relative to the data folder's json_2.1.1); DataError if neither exists."""
    path = Path(game).expanduser()
    if not path.exists():
        root = resolve_data_dir(data) / JSON_DIR
        if not (root / str(game)).exists():
            raise DataError(
                f"game {str(game)!r} is neither a path nor a game under {root}: pass a game "
                "folder, its game.tw-pddl file, or a `game` value from a results.jsonl"
            )
        path = root / str(game)
    if path.is_dir():
        path = path / GAME_FILE
    folder = path.parent
    parts = folder.resolve().parts
    name = "/".join(parts[parts.index(JSON_DIR) + 1:]) if JSON_DIR in parts else str(folder)
    return Game(name, path, task_type_of(folder.parent.name))
