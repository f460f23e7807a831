"""Build envs/alfworld/data/vocabulary.json: ALFWorld's receptacle and item classes (train games).

The classes (and which receptacle classes open, which items are light sources) are properties of
the environment, read from the training games' own PDDL so that no test game is consulted.

    llmdp data --env alfworld --rebuild vocabulary [--data DIR] [--out FILE]
"""

from __future__ import annotations

import json
import re
from collections import Counter
from pathlib import Path

from llmdp.errors import DataError


def class_of(mangled: str) -> str:
    """`Sink_bar__plus_03..._bar_SinkBasin` -> `sinkbasin`; `Apple_bar__plus_01...` -> `apple`."""
    parts = mangled.split("_bar_")
    head = parts[-1] if not parts[-1].startswith("_") else parts[0]
    return head.lower()


def build(data_dir: Path) -> dict:
    """The vocabulary of the train games under ``data_dir``."""
    games = sorted(Path(data_dir, "json_2.1.1", "train").glob("*/*/game.tw-pddl"))
    receptacles: set[str] = set()
    items: set[str] = set()
    openable: Counter[str] = Counter()
    toggleable: Counter[str] = Counter()
    if not games:
        raise DataError(f"no train games under {data_dir}/json_2.1.1/train: set --data or "
                        "$ALFWORLD_DATA to ALFWorld's data folder")
    for game in games:
        problem = json.loads(game.read_text())["pddl_problem"]
        receptacles |= {m.lower() for m in re.findall(r"(\w+)Type - rtype", problem)}
        items |= {m.lower() for m in re.findall(r"(\w+)Type - otype", problem)}
        openable.update(class_of(m) for m in re.findall(r"\(openable (\S+)\)", problem))
        toggleable.update(class_of(m) for m in re.findall(r"\(toggleable (\S+)\)", problem))
    return {
        "source": f"{len(games)} train games",
        "receptacles": sorted(receptacles),
        "items": sorted(items - receptacles),
        "openable": sorted(c for c in openable if c in receptacles),
        "lights": sorted(c for c in toggleable if c in items and "lamp" in c),
    }


def to_json(vocabulary: dict) -> str:
    """The file's text, as shipped."""
    return json.dumps(vocabulary, indent=1) + "\n"


def summary(vocabulary: dict) -> list[str]:
    """What was found, to print."""
    return [f"{len(vocabulary['receptacles'])} receptacle and {len(vocabulary['items'])} item "
            "classes",
            f"openable: {vocabulary['openable']}",
            f"lights: {vocabulary['lights']}"]
