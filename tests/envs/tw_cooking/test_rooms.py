"""Room descriptions and inventories read from real text agree with TextWorld's hidden facts."""

from __future__ import annotations

import pytest

from llmdp.envs.tw_cooking.items import Item, parse_item, parse_items
from llmdp.envs.tw_cooking.observe import Kind, parse_observation
from llmdp.envs.tw_cooking.rooms import Exit, Holder, RoomView, parse_room
from tests.envs.tw_cooking.recorded import BY_KIND, ROOM_KINDS, TRUTH, preset

ROOM_TRUTH = [r for r in TRUTH if "inventory" not in r["truth"]]
INVENTORY_TRUTH = [r for r in TRUTH if "inventory" in r["truth"]]


def _things(items) -> list:
    """Things as the truth lists them: [name, sorted state words], sorted (facts have no order)."""
    return sorted([name, sorted(states)] for name, states in items)


def as_truth(room: RoomView) -> dict:
    return {
        "room": room.name,
        "exits": {e.direction: [e.door, e.door_open] for e in room.exits},
        "holders": {
            h.name: {
                "open": h.is_open,
                "contents": None if h.contents is None
                else _things((i.name, i.states) for i in h.contents),
            }
            for h in room.holders
        },
        "floor": _things((i.name, i.states) for i in room.floor),
    }


def normalised(truth: dict) -> dict:
    holders = {
        name: {
            "open": h["open"],
            "contents": None if h["contents"] is None else _things(h["contents"]),
        }
        for name, h in truth["holders"].items()
    }
    return {**truth, "holders": holders, "floor": _things(truth["floor"])}


def test_the_truth_fixture_is_varied() -> None:
    rooms = {r["truth"]["room"] for r in ROOM_TRUTH}
    assert len(rooms) == 12 and len(ROOM_TRUTH) >= 60 and len(INVENTORY_TRUTH) >= 10
    floors = [r for r in ROOM_TRUTH if r["truth"]["floor"]]
    states = {s for r in floors for _, ss in r["truth"]["floor"] for s in ss}
    assert {"raw", "sliced", "roasted", "burned"} <= states
    open_fridges = [r for r in ROOM_TRUTH if r["truth"]["holders"].get("fridge", {}).get("open")]
    assert open_fridges and any(r["truth"]["holders"]["fridge"]["contents"] for r in open_fridges)


@pytest.mark.parametrize("row", ROOM_TRUTH, ids=lambda r: f"{r['game']}:{r['command']}")
def test_room_views_match_the_hidden_facts(row: dict) -> None:
    obs = parse_observation(row["observation"], row["command"])
    assert obs.kind in (Kind.INTRO, Kind.ROOM, Kind.LOOK)
    assert as_truth(obs.room) == normalised(row["truth"])
    assert obs.room.unplaced == ()


def test_inventories_match_the_hidden_facts() -> None:
    for row in INVENTORY_TRUTH:
        obs = parse_observation(row["observation"], "inventory")
        assert _things((i.name, i.states) for i in obs.inventory) == _things(
            row["truth"]["inventory"]), row["observation"]


def test_every_recorded_room_description_is_read_whole() -> None:
    for kind in ROOM_KINDS:
        for row in BY_KIND[kind]:
            room = parse_observation(row["observation"], row["command"]).room
            assert room is not None and room.unplaced == (), row["observation"]
            # one-room games have no exits at all
            assert bool(room.exits) == (preset(row) != "small1"), row["observation"]
            assert room.name in row["observation"].lower()


KITCHEN = (
    "\n\n-= Kitchen =-\nYou arrive in a kitchen. A normal kind of place.\n\nYou can make out an "
    "opened fridge here. The fridge contains a red bell pepper, a red hot pepper and a raw red "
    "tuna. You can make out an oven. You can see a table. The table is massive. On the table "
    "you can make out a cookbook and a block of cheese. If you haven't noticed it already, "
    "there seems to be something there by the wall, it's a counter. On the counter you see a "
    "knife. You can see a stove. But the thing is empty.\n\nThere is a closed frosted-glass door "
    "leading west. There is an exit to the east. You don't like doors? Why not try going south, "
    "that entranceway is not blocked by one.\n\nThere is a raw red potato and a sliced roasted "
    "red apple on the floor.\n\n\n\n>      -= Kitchen =-2/20"
)


def test_a_kitchen_read_part_by_part() -> None:
    obs = parse_observation(KITCHEN, "go west")
    room = obs.room
    assert (obs.kind, room.name) == (Kind.ROOM, "kitchen")
    assert room.exits == (Exit("west", "frosted-glass door", False), Exit("east"), Exit("south"))
    assert not room.exit("west").passable and room.exit("east").passable
    assert room.exit("north") is None
    assert [h.name for h in room.holders] == ["fridge", "oven", "table", "counter", "stove"]
    assert room.holder("fridge") == Holder("fridge", "container", True, (
        Item("red bell pepper"), Item("red hot pepper"), Item("red tuna", ("raw",))))
    assert room.holder("oven") == Holder("oven", "container", False, None)
    assert room.holder("table").contents == (Item("cookbook"), Item("block of cheese"))
    assert room.holder("stove") == Holder("stove", "supporter", None, ())
    assert room.floor == (Item("red potato", ("raw",)), Item("red apple", ("sliced", "roasted")))
    assert ("floor", Item("red potato", ("raw",))) in room.items()
    assert ("counter", Item("knife")) in room.items()
    assert parse_observation(KITCHEN, "look").kind is Kind.LOOK


def test_an_empty_container_reaction_that_names_nothing() -> None:
    room = parse_room("-= Shed =-\nYou are in a shed.\n\nYou can make out an opened toolbox. "
                      "Empty! What kind of nightmare TextWorld is this? You see a workbench. "
                      "The workbench appears to be empty.\n\nThere is an exit to the north.\n")
    assert room.holder("toolbox") == Holder("toolbox", "container", True, ())
    assert room.holder("workbench") == Holder("workbench", "supporter", None, ())
    assert parse_room("no header here") is None


@pytest.mark.parametrize(
    ("text", "names"),
    [
        ("a red hot pepper, a red bell pepper and a red potato",
         ["red hot pepper", "red bell pepper", "red potato"]),
        ("a green hot pepper and a green bell pepper", ["green hot pepper", "green bell pepper"]),
        ("a block of cheese, a raw white tuna and a white onion",
         ["block of cheese", "white tuna", "white onion"]),
        ("an orange bell pepper and a yellow bell pepper",
         ["orange bell pepper", "yellow bell pepper"]),
        ("a frobozz, a glowing orb and some dust", ["frobozz", "glowing orb", "dust"]),
    ],
)
def test_overlapping_names_are_never_confused(text: str, names: list[str]) -> None:
    assert [i.name for i in parse_items(text)] == names


def test_one_thing_with_its_state_words() -> None:
    assert parse_item("a chopped grilled block of cheese") == Item(
        "block of cheese", ("chopped", "grilled"))
    assert parse_item("the red hot pepper") == Item("red hot pepper")
    assert parse_item("a diced burned red potato") == Item("red potato", ("diced", "burned"))
    assert parse_item("  ") is None
