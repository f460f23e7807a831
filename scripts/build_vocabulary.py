"""Rebuild envs/alfworld/data/vocabulary.json: ALFWorld's receptacle and item classes (train games).

The classes (and which receptacle classes open, which items are light sources) are properties of
the environment, read from the training games' own PDDL so that no test game is consulted.

    python scripts/build_vocabulary.py [--data DIR]
"""

from __future__ import annotations

import argparse
import json
import os
import re
from collections import Counter
from pathlib import Path

OUT = (Path(__file__).resolve().parents[1] / "src" / "llmdp" / "envs" / "alfworld" / "data"
       / "vocabulary.json")


def class_of(mangled: str) -> str:
    """`Sink_bar__plus_03..._bar_SinkBasin` -> `sinkbasin`; `Apple_bar__plus_01...` -> `apple`."""
    parts = mangled.split("_bar_")
    head = parts[-1] if not parts[-1].startswith("_") else parts[0]
    return head.lower()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.environ.get("ALFWORLD_DATA", "../shared/alfworld"))
    args = parser.parse_args()
    games = sorted(Path(args.data, "json_2.1.1", "train").glob("*/*/game.tw-pddl"))
    receptacles: set[str] = set()
    items: set[str] = set()
    openable: Counter[str] = Counter()
    toggleable: Counter[str] = Counter()
    for game in games:
        problem = json.loads(game.read_text())["pddl_problem"]
        receptacles |= {m.lower() for m in re.findall(r"(\w+)Type - rtype", problem)}
        items |= {m.lower() for m in re.findall(r"(\w+)Type - otype", problem)}
        openable.update(class_of(m) for m in re.findall(r"\(openable (\S+)\)", problem))
        toggleable.update(class_of(m) for m in re.findall(r"\(toggleable (\S+)\)", problem))
    vocabulary = {
        "source": f"{len(games)} train games",
        "receptacles": sorted(receptacles),
        "items": sorted(items - receptacles),
        "openable": sorted(c for c in openable if c in receptacles),
        "lights": sorted(c for c in toggleable if c in items and "lamp" in c),
    }
    OUT.write_text(json.dumps(vocabulary, indent=1) + "\n")
    print(f"wrote {OUT}: {len(vocabulary['receptacles'])} receptacle and "
          f"{len(vocabulary['items'])} item classes")
    print("openable:", vocabulary["openable"])
    print("lights:", vocabulary["lights"])


if __name__ == "__main__":
    main()
