"""The recorded real tw-cooking messages the tests read (see fixtures/collect_*.py)."""

from __future__ import annotations

import collections
import json
from pathlib import Path

FIXTURES = Path(__file__).resolve().parent / "fixtures"


def _load(name: str) -> list[dict]:
    with (FIXTURES / name).open() as f:
        return [json.loads(line) for line in f]


MESSAGES = _load("messages.jsonl")
BY_KIND: dict[str, list[dict]] = collections.defaultdict(list)
for _row in MESSAGES:
    BY_KIND[_row["kind"]].append(_row)
ROOM_KINDS = ("intro", "room", "look")
# Room descriptions and inventories with the truth from TextWorld's hidden facts.
TRUTH = _load("room_truth.jsonl")


def preset(row: dict) -> str:
    """"hard", "small1" (one room, one ingredient) or "small2" (six rooms, two)."""
    return row["game"].split("/")[0]
