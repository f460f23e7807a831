"""The house kept from recorded real play (fixtures/observations.jsonl): rooms, doors,
frontiers, paths, inventory, focus, and the ambiguity prompt."""

from __future__ import annotations

import json
from pathlib import Path

from llmdp.envs.scienceworld.house import House, door_key
from llmdp.envs.scienceworld.observe import Kind

ROWS = [json.loads(line) for line in
        (Path(__file__).parent / "fixtures" / "observations.jsonl").read_text().splitlines()]


def _episode(game: str) -> list[dict]:
    """The game's gold-path rows (its typed probes, recorded after them, start again at 1)."""
    rows = [r for r in ROWS if r["game"] == game]
    ends = [i for i in range(1, len(rows)) if rows[i]["step"] < rows[i - 1]["step"]]
    return rows[: ends[0]] if ends else rows


def _played(game: str, until: int | None = None) -> House:
    house = House()
    for row in _episode(game)[:until]:
        house.observe(row["command"], row["observation"].split("\n\n", 1)[-1])
    return house


def test_the_start_room_and_its_door() -> None:
    house = _played("4-2-find-non-living-thing/var-225", 1)
    assert house.here == "art studio" and set(house.rooms) == {"art studio"}
    assert house.doors == {door_key("art studio", "hallway"): False}
    assert house.frontier() == {"hallway"}


def test_doors_opened_rooms_walked_and_frontiers() -> None:
    house = _played("4-2-find-non-living-thing/var-225")
    assert house.here == "living room"
    assert set(house.rooms) == {"art studio", "hallway", "living room"}
    assert house.doors[door_key("hallway", "living room")] is True
    assert house.doors[door_key("hallway", "kitchen")] is False
    assert house.frontier() == {"bedroom", "greenhouse", "kitchen", "workshop"}
    assert house.path("art studio", "living room") == ["art studio", "hallway", "living room"]
    assert house.path("living room", "kitchen") == ["living room", "hallway", "kitchen"]
    assert house.path("art studio", "foundry") is None
    assert house.neighbours("art studio") == {"hallway": True}
    assert house.focused == ["couch"]


def test_where_things_were_seen() -> None:
    house = _played("2-1-use-thermometer/var-405")
    assert ("kitchen", ("counter", "bowl")) in house.where("banana")
    assert house.where("unicorn") == []
    assert [t.name for t in house.inventory] == ["orange", "thermometer"]
    assert house.inventory[1].temperature == 10.0


def test_the_inventory_and_the_focus_follow_the_game() -> None:
    house = _played("4-3-find-plant/var-225")
    pot = house.inventory[0]
    assert pot.name == "flower pot 3" and pot.contents[0].name == "peach tree"
    assert house.focused == ["peach tree"]


def test_an_ambiguity_prompt_waits_until_answered() -> None:
    house = House()
    rows = _episode("5-1-grow-plant/var-93")
    at = next(i for i, r in enumerate(rows) if r["command"].startswith("move orange seed"))
    for row in rows[: at + 1]:
        house.observe(row["command"], row["observation"])
    assert house.pending is not None and len(house.pending) == 5
    assert house.observe(rows[at + 1]["command"], rows[at + 1]["observation"]) is Kind.MOVED
    assert house.pending is None


def test_closing_a_door_is_kept() -> None:
    house = House()
    house.observe("", "This room is called the kitchen. In it, you see: \n\tthe agent\n"
                      "You also see:\n\tA door to the hallway (that is open)")
    house.observe("close door to hallway", "The door is now closed.")
    assert house.doors == {door_key("kitchen", "hallway"): False}
    house.observe("open door to hallway", "The door is already open.")
    assert house.doors == {door_key("kitchen", "hallway"): True}
