"""The house's doors learned from train variations: the shipped map, what W assumes from it, and
a damaged file in one line (no JVM)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from llmdp.envs.scienceworld.house_map import FORMAT, VERSION, assumed_doors, shipped_doors
from llmdp.errors import DataError


def test_the_shipped_map_is_the_ten_room_house() -> None:
    doors = shipped_doors()
    rooms = {room for door in doors for room in door}
    assert len(rooms) == 10 and frozenset({"hallway", "kitchen"}) in doors
    assert frozenset({"kitchen", "foundry"}) not in doors


def test_a_room_seen_keeps_only_the_doors_it_printed() -> None:
    doors = shipped_doors()
    seen = {"kitchen": {"hallway", "outside"}}  # as if the bathroom door were not printed
    assumed = assumed_doors(seen, doors)
    assert frozenset({"kitchen", "bathroom"}) not in assumed
    assert frozenset({"hallway", "workshop"}) in assumed  # rooms not seen keep the map's


def test_a_damaged_map_is_one_line_naming_the_fix(tmp_path: Path) -> None:
    bad = tmp_path / "house_map.json"
    bad.write_text(json.dumps({"format": FORMAT, "version": VERSION, "doors": [["a", "b", "c"]]}))
    with pytest.raises(DataError, match="rebuild house-map") as error:
        shipped_doors(str(bad))
    assert "\n" not in str(error.value)
    bad.write_text("{")
    with pytest.raises(DataError, match="unreadable"):
        shipped_doors(str(bad) + "")
