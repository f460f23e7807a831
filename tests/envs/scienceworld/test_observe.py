"""The parser on real ScienceWorld text (fixtures/observations.jsonl, recorded by
fixtures/record.py from gold paths and a few typed commands) and on damaged text."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from llmdp.envs.scienceworld.observe import (
    Kind,
    ambiguity_options,
    kind_of,
    no_effect,
    parse_entry,
    parse_inventory,
    parse_room,
    split_items,
    task_text,
    temperature,
)

ROWS = [json.loads(line) for line in
        (Path(__file__).parent / "fixtures" / "observations.jsonl").read_text().splitlines()]
EXPECTED_KINDS = {  # the first word of the command -> the kinds its answer may have
    "look": {Kind.ROOM, Kind.OTHER}, "inventory": {Kind.INVENTORY}, "task": {Kind.TASK},
    "open": {Kind.OPENED, Kind.ALREADY}, "close": {Kind.CLOSED}, "go": {Kind.MOVED_TO,
                                                                      Kind.REFUSED},
    "focus": {Kind.FOCUS}, "move": {Kind.MOVED, Kind.AMBIGUOUS}, "pick": {Kind.MOVED,
                                                                         Kind.REFUSED},
    "activate": {Kind.ACTIVATED, Kind.REFUSED}, "deactivate": {Kind.DEACTIVATED},
    "pour": {Kind.POURED}, "wait": {Kind.WAITED}, "wait1": {Kind.WAITED},
    "connect": {Kind.CONNECTED}, "use": {Kind.MEASURED, Kind.AMBIGUOUS},
    "0": {Kind.MOVED}, "examine": {Kind.OTHER}, "eat": {Kind.OTHER},
    "teleport": {Kind.UNKNOWN}, "fly": {Kind.UNKNOWN},
}


def _rows(command: str) -> list[dict]:
    return [r for r in ROWS if r["command"] == command]


def _room(name: str):
    return next(room for r in ROWS if (room := parse_room(r["observation"])) and
                room.name == name)


def test_the_fixture_is_real_and_varied() -> None:
    assert len(ROWS) > 200 and len({r["game"] for r in ROWS}) >= 8
    assert all(r["observation"] for r in ROWS)


@pytest.mark.parametrize("row", [r for r in ROWS if r["command"]],
                         ids=lambda r: f"{r['game'].split('/')[0]}-{r['step']}")
def test_every_answer_has_the_kind_its_command_gives(row: dict) -> None:
    word = row["command"].split()[0]
    if row["command"] == "use thermometer in inventory on orange in inventory":
        expected = {Kind.UNKNOWN}  # typed while the ambiguity prompt waited for a number
    else:
        expected = EXPECTED_KINDS[word]
    assert kind_of(row["observation"]) in expected, row["observation"][:200]


def test_every_room_reads_with_its_doors_and_clean_names() -> None:
    rooms = [room for r in ROWS if (room := parse_room(r["observation"]))]
    assert {room.name for room in rooms} >= {"art studio", "hallway", "kitchen", "outside",
                                             "greenhouse", "workshop", "foundry", "bathroom",
                                             "living room"}
    for room in rooms:
        assert room.doors and room.things[0].name == "agent"
        for thing, _depth in room.walk():
            assert thing.name and not thing.name.startswith(("a ", "an ", "the "))
            for residue in ("containing", ", which", ". ", "currently", "door is"):
                assert residue not in thing.name, thing.text
    hallway = _room("hallway")
    assert set(hallway.doors) == {"art studio", "bedroom", "greenhouse", "kitchen",
                                  "living room", "workshop"}
    assert _room("outside").outside and not hallway.outside


def test_the_kitchen_nests_contents_states_and_readings() -> None:
    kitchen = {t.name: t for t in _room("kitchen").things}
    counter = kitchen["counter"]
    assert counter.relation == "on" and [t.name for t in counter.contents] == ["bowl", "drawer"]
    bowl = counter.contents[0]
    assert bowl.relation == "in"
    assert [t.name for t in bowl.contents] == ["red apple", "banana", "orange", "potato"]
    assert kitchen["fridge"].is_open is False and kitchen["fridge"].contents is None
    assert kitchen["stove"].on is False and kitchen["stove"].contents == ()
    assert kitchen["thermometer"].temperature == 10.0
    assert kitchen["glass jar"].contents[0].name == "sodium chloride"
    assert kitchen["glass jar"].contents[0].substance and kitchen["soap"].substance
    assert kitchen["stopwatch"].states == ("deactivated",)


def test_devices_on_a_table_keep_their_states() -> None:
    table = next(t for t in _room("workshop").things if t.name == "table")
    states = {t.name: t.on for t in table.contents}
    assert states == {"battery": None, "black wire": None, "green light bulb": False,
                      "orange light bulb": False, "orange wire": None,
                      "red light bulb": False, "red wire": None, "switch": False}


def test_inventory_with_nested_contents() -> None:
    texts = [r["observation"] for r in _rows("inventory")]
    assert all(parse_inventory(text) is not None for text in texts)
    assert [t.name for t in parse_inventory(texts[0])] == ["orange"]
    pot = next(inv for text in texts if (inv := parse_inventory(text)) and
               inv[0].name == "metal pot" and inv[0].contents)
    assert pot[0].contents[0].name == "tin" and pot[0].contents[0].substance
    assert pot[2].name == "thermometer" and pot[2].temperature == 10.0
    assert parse_inventory("You move to the kitchen.") is None


def test_a_plant_in_a_pot_has_its_stage_and_what_grows_on_it() -> None:
    text = next(r["observation"] for r in _rows("inventory") if "peach tree" in
                r["observation"] and "flower." in r["observation"])
    pot = parse_inventory(text)[0]
    tree, soil = pot.contents
    assert (pot.name, tree.name, tree.stage, soil.name) == ("flower pot 3", "peach tree",
                                                            "reproducing", "soil")
    assert tree.relation == "on" and [t.name for t in tree.contents] == ["flower"]


def test_look_at_and_look_in_read_the_list_under_them() -> None:
    counter = parse_entry(_rows("look at counter")[0]["observation"])
    assert counter.name == "counter" and [t.name for t in counter.contents] == ["bowl", "drawer"]
    assert counter.contents[0].contents[1].name == "banana"
    bowl = parse_entry(_rows("look in bowl")[0]["observation"])
    assert bowl.relation == "in" and len(bowl.contents) == 4
    fridge = parse_entry(_rows("look at fridge")[0]["observation"])
    assert fridge.is_open and fridge.contents[0].name == "wood cup"
    assert fridge.contents[0].contents[0].name == "orange juice"
    stoves = [parse_entry(r["observation"]) for r in _rows("look at stove")]
    assert [s.on for s in stoves] == [False, True, True]
    assert parse_entry(_rows("look at air")[0]["observation"]).substance


def test_thermometer_readings() -> None:
    readings = [temperature(r["observation"]) for r in ROWS
                if kind_of(r["observation"]) is Kind.MEASURED]
    assert len(readings) >= 5 and all(isinstance(t, float) for t in readings)
    assert 55.0 in readings and 368.0 in readings
    assert temperature("the thermometer measures a temperature of -18.5 degrees celsius") \
        == -18.5
    assert temperature("You focus on the thermometer.") is None
    examined = parse_entry(_rows("examine thermometer")[0]["observation"])
    assert examined.temperature == 10.0


def test_the_ambiguity_prompt_lists_numbered_options() -> None:
    prompts = [r["observation"] for r in ROWS if kind_of(r["observation"]) is Kind.AMBIGUOUS]
    options = [ambiguity_options(text) for text in prompts]
    assert sorted(len(o) for o in options) == [2, 5]
    two = next(o for o in options if len(o) == 2)
    assert two[1] == ("use thermometer (in inventory, in agent, in kitchen) on orange (in bowl, "
                      "in counter, in kitchen)")
    assert ambiguity_options("You move to the kitchen.") is None


def test_commands_that_do_nothing() -> None:
    for text in ("No known action matches that input.", "The door is not open.",
                 "The fridge is already open.", "The stove is not moveable.",
                 "The stove appears broken, and can't be activated or deactivated.",
                 "Unknown action.  Type 'help' for a list of actions, and 'objects' for a "
                 "list of possible object referents."):
        assert no_effect(text), text
    for text in ("The door is now open.", "You move to the kitchen.", "a substance called air",
                 "You focus on the air."):
        assert not no_effect(text), text


def test_the_task_sentence() -> None:
    first = ROWS[0]["observation"]
    assert task_text(first).startswith("Your task is to find a(n) non-living thing.")
    assert "\n" not in task_text(first)
    assert task_text(_rows("task")[0]["observation"]).startswith("Your task is to measure")
    assert task_text("You move to the kitchen.") is None


@pytest.mark.parametrize("text", ["", "(((((", ")))) , , . .", "a (containing " * 3000,
                                  "On the x is: " * 2000,
                                  "Inside the x is: " * 3000, "a b (containing " * 3000 + ")",
                                  "a b, which, , , . On the: is: ",
                                  "\x00\ud800 a \t\n", "This room is called the . In it, "
                                  "you see:\n\t\nYou also see:\n\tA door to the  (that is )"])
def test_damaged_text_never_raises(text: str) -> None:
    parse_entry(text)
    parse_room(text)
    parse_inventory(text)
    split_items(text)
    kind_of(text)
    ambiguity_options(text)


def test_a_life_stage_with_a_trait_after_it_is_read_off_the_name() -> None:
    from llmdp.envs.scienceworld.observe import parse_entry

    thing = parse_entry("a pea plant in the adult stage with a tall height")
    assert thing is not None and (thing.name, thing.stage) == ("pea plant", "adult")


def test_a_plant_that_looks_unwell_keeps_its_name() -> None:
    # the inventory printed this after a first-step pick-up (4-1 var 152, train): the game
    # takes "focus on apple tree", not the whole line
    thing = parse_entry("a apple tree in the adult stage (that looks unwell)")
    assert thing is not None and (thing.name, thing.stage) == ("apple tree", "adult")
