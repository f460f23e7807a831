"""Observation parsing on real ALFWorld output, checked against the engine's own facts."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from llmdp.envs.alfworld.observe import (
    Kind,
    Observation,
    ObservationError,
    parse_observation,
    parse_scene,
    parse_task,
)

# One real observation of each shape found while playing train/valid_train games.
REAL = {
    "You arrive at dresser 1. On the dresser 1, you see a alarmclock 2, a desklamp 1, and a "
    "watch 1.": Observation(
        Kind.ARRIVE, "", receptacle="dresser 1", contents=("alarmclock 2", "desklamp 1", "watch 1")
    ),
    "You arrive at shelf 4. On the shelf 4, you see nothing.": Observation(
        Kind.ARRIVE, "", receptacle="shelf 4", contents=()
    ),
    "You arrive at drawer 4. The drawer 4 is closed.": Observation(
        Kind.ARRIVE, "", receptacle="drawer 4", opened=False
    ),
    "You arrive at fridge 1. The fridge 1 is open. In it, you see a egg 2, and a tomato 1.": (
        Observation(
            Kind.ARRIVE, "", receptacle="fridge 1", contents=("egg 2", "tomato 1"), opened=True
        )
    ),
    "You open the cabinet 5. The cabinet 5 is open. In it, you see a bowl 2.": Observation(
        Kind.OPEN, "", receptacle="cabinet 5", contents=("bowl 2",), opened=True
    ),
    "You open the cabinet 3. The cabinet 3 is open. In it, you see nothing.": Observation(
        Kind.OPEN, "", receptacle="cabinet 3", contents=(), opened=True
    ),
    "On the sinkbasin 1, you see a fork 1, and a spatula 2.": Observation(
        Kind.EXAMINE_RECEPTACLE, "", receptacle="sinkbasin 1", contents=("fork 1", "spatula 2")
    ),
    "The microwave 1 is closed.": Observation(
        Kind.EXAMINE_RECEPTACLE, "", receptacle="microwave 1", opened=False
    ),
    "The cabinet 3 is open. In it, you see a kettle 2.": Observation(
        Kind.EXAMINE_RECEPTACLE, "", receptacle="cabinet 3", contents=("kettle 2",), opened=True
    ),
    "You close the drawer 1.": Observation(Kind.CLOSE, "", receptacle="drawer 1", opened=False),
    "You pick up the cd 2 from the dresser 1.": Observation(
        Kind.PICKUP, "", obj="cd 2", receptacle="dresser 1"
    ),
    "You move the cloth 2 to the cart 1.": Observation(
        Kind.PUT, "", obj="cloth 2", receptacle="cart 1"
    ),
    "You clean the ladle 2 using the sinkbasin 1.": Observation(
        Kind.CLEAN, "", obj="ladle 2", receptacle="sinkbasin 1"
    ),
    "You heat the apple 2 using the microwave 1.": Observation(
        Kind.HEAT, "", obj="apple 2", receptacle="microwave 1"
    ),
    "You cool the bowl 2 using the fridge 1.": Observation(
        Kind.COOL, "", obj="bowl 2", receptacle="fridge 1"
    ),
    "You turn on the desklamp 1.": Observation(
        Kind.TOGGLE, "", obj="desklamp 1", states=frozenset({"on"})
    ),
    "You are carrying: a apple 2.": Observation(Kind.INVENTORY, "", inventory=("apple 2",)),
    "You are not carrying anything.": Observation(Kind.INVENTORY, "", inventory=()),
    "This is a hot apple 2.": Observation(
        Kind.EXAMINE_OBJECT, "", obj="apple 2", states=frozenset({"hot"})
    ),
    "This is a cold tomato 1.": Observation(
        Kind.EXAMINE_OBJECT, "", obj="tomato 1", states=frozenset({"cool"})
    ),
    "This is a cool and clean apple 1.": Observation(
        Kind.EXAMINE_OBJECT, "", obj="apple 1", states=frozenset({"cool", "clean"})
    ),
    "This is a normal bowl 2. In it, you see nothing.": Observation(
        Kind.EXAMINE_OBJECT, "", obj="bowl 2", contents=()
    ),
    "There's nothing special about cd 2.": Observation(Kind.EXAMINE_OBJECT, "", obj="cd 2"),
    "You are facing the cabinet 5, and cabinet 4. Next to it, you see nothing.": Observation(
        Kind.LOOK, "", receptacles=("cabinet 5", "cabinet 4"), contents=()
    ),
    "You are facing the countertop 1, stoveburner 2, and toaster 1. Next to it, you see "
    "nothing.": Observation(
        Kind.LOOK, "", receptacles=("countertop 1", "stoveburner 2", "toaster 1"), contents=()
    ),
    "You are in the middle of a room. Looking quickly around you, you see nothing.": Observation(
        Kind.SCENE, "", receptacles=()
    ),
    "Nothing happens.": Observation(Kind.NOTHING, ""),
}

# Shapes the game's grammar can produce that our play did not meet (kept parseable).
GRAMMAR_ONLY = {
    "You turn off the desklamp 1.": Observation(
        Kind.TOGGLE, "", obj="desklamp 1", states=frozenset({"off"})
    ),
    "You don't see any switch on the mug 1.": Observation(Kind.NO_SWITCH, "", obj="mug 1"),
    "This desklamp 1 is on.": Observation(
        Kind.EXAMINE_OBJECT, "", obj="desklamp 1", states=frozenset({"on"})
    ),
    "This is a hot and clean sliced apple 1.": Observation(
        Kind.EXAMINE_OBJECT, "", obj="apple 1", states=frozenset({"hot", "clean", "sliced"})
    ),
    "This is a sliced tomato 2.": Observation(
        Kind.EXAMINE_OBJECT, "", obj="tomato 2", states=frozenset({"sliced"})
    ),
    "You sliced the apple 1 with the knife 1.": Observation(Kind.SLICE, "", obj="apple 1"),
    "PickupObjectFromReceptacleObject: You pick up the apple 1.": Observation(
        Kind.PICKUP, "", obj="apple 1"
    ),
    "PutObjectInReceptacleObject: You put the apple 1 in the bowl 1.": Observation(
        Kind.PUT, "", obj="apple 1", receptacle="bowl 1"
    ),
    # The previous ALFWorld release spelled PutObject "put O in/on R".
    "You put the mug 1 in/on the desk 1.": Observation(
        Kind.PUT, "", obj="mug 1", receptacle="desk 1"
    ),
}


def _same(got: Observation, want: Observation) -> None:
    assert got.kind is want.kind
    for field in ("receptacle", "obj", "contents", "opened", "inventory", "receptacles", "states"):
        assert getattr(got, field) == getattr(want, field), field


@pytest.mark.parametrize("text", list(REAL) + list(GRAMMAR_ONLY))
def test_each_shape_parses_to_its_meaning(text: str) -> None:
    want = REAL.get(text) or GRAMMAR_ONLY[text]
    got = parse_observation(text)
    _same(got, want)
    assert got.text == text


def test_the_real_examples_are_real(observations: list[dict]) -> None:
    """Every shape in REAL occurs in the recorded games (same shape, maybe other names)."""
    recorded = {parse_observation(r["text"]).kind for r in observations}
    assert {o.kind for o in REAL.values()} <= recorded
    assert Kind.UNKNOWN not in recorded


def test_recorded_observations_agree_with_the_engine(observations: list[dict]) -> None:
    """Contents, open state, inventory and spot as the engine's facts had them after each step."""
    checked = 0
    for record in observations:
        obs = parse_observation(record["text"])
        truth = record["truth"]
        assert obs.kind is not Kind.UNKNOWN, record["text"]
        if obs.seen:
            assert sorted(obs.contents) == truth["contents"][obs.receptacle], record
            checked += 1
        if obs.opened is not None and obs.kind is not Kind.CLOSE:
            assert (obs.receptacle in truth.get("opened", [])) == obs.opened, record
        if obs.kind is Kind.INVENTORY:
            assert sorted(obs.inventory) == truth.get("holds", []), record
        if obs.kind is Kind.LOOK:
            assert sorted(obs.receptacles) == truth["at"], record
        if obs.kind in (Kind.PICKUP, Kind.PUT) and obs.receptacle:
            assert obs.receptacle in truth["at"], record
    assert checked >= 20


def test_reset_text_gives_scene_and_task(observations: list[dict]) -> None:
    resets = [r for r in observations if r["command"] is None]
    assert resets
    for record in resets:
        text = record["text"]
        scene = parse_scene(text)
        assert scene and all(name.split()[1].isdigit() for name in scene)
        assert parse_task(text).startswith("Your task is to: ")
        obs = parse_observation(text)
        assert obs.kind is Kind.SCENE and obs.receptacles == scene
        assert obs.task == parse_task(text)


def test_scene_of_a_known_room() -> None:
    text = (
        "-= Welcome to TextWorld, ALFRED! =-\n\nYou are in the middle of a room. Looking quickly "
        "around you, you see a bed 1, a desk 1, a drawer 2, and a shelf 1.\n\n"
        "Your task is to: look at alarmclock under the desklamp."
    )
    assert parse_scene(text) == ("bed 1", "desk 1", "drawer 2", "shelf 1")
    assert parse_task(text) == "Your task is to: look at alarmclock under the desklamp."


@pytest.mark.parametrize(
    "text",
    [
        "",
        "Nothing happens.",
        "You are in the middle of a room. Looking quickly around you, you see nothing.",
    ],
)
def test_scene_and_task_refuse_text_without_them(text: str) -> None:
    with pytest.raises(ObservationError, match="env.reset"):
        parse_scene(text)
    with pytest.raises(ObservationError, match="Your task is to"):
        parse_task(text)


def test_observation_must_be_text() -> None:
    with pytest.raises(TypeError):
        parse_observation(None)  # type: ignore[arg-type]


def test_surrounding_whitespace_is_ignored() -> None:
    assert parse_observation("\n Nothing happens. \n").kind is Kind.NOTHING


@pytest.mark.parametrize(
    "text",
    [
        "You arrive at dresser 1. Something odd.",
        "On the dresser 1, you see a bunch of things.",
        "You are carrying: a lot.",
        "dance",
    ],
)
def test_unknown_text_is_unknown(text: str) -> None:
    assert parse_observation(text).kind is Kind.UNKNOWN


@settings(max_examples=2000, deadline=None)
@given(st.text())
def test_any_text_parses_without_error(text: str) -> None:
    obs = parse_observation(text)
    assert isinstance(obs.kind, Kind)


_names = st.builds(
    lambda c, n: f"{c} {n}",
    st.from_regex(r"[a-z][a-z0-9]{0,11}", fullmatch=True),
    st.integers(min_value=1, max_value=40),
)


def _listing(names: list[str]) -> str:
    items = [f"a {n}" for n in names]
    if not items:
        return "nothing"
    if len(items) == 1:
        return items[0]
    return ", ".join(items[:-1]) + ", and " + items[-1]


@given(_names, st.lists(_names, max_size=8, unique=True), st.sampled_from(["on", "in", "closed"]))
def test_views_round_trip(receptacle: str, contents: list[str], how: str) -> None:
    view = {
        "on": f"On the {receptacle}, you see {_listing(contents)}.",
        "in": f"The {receptacle} is open. In it, you see {_listing(contents)}.",
        "closed": f"The {receptacle} is closed.",
    }[how]
    for prefix, kind in (
        ("", Kind.EXAMINE_RECEPTACLE),
        (f"You arrive at {receptacle}. ", Kind.ARRIVE),
        (f"You open the {receptacle}. ", Kind.OPEN),
    ):
        obs = parse_observation(prefix + view)
        assert obs.kind is kind and obs.receptacle == receptacle
        assert obs.contents == (None if how == "closed" else tuple(contents))
        assert obs.opened == {"on": None, "in": True, "closed": False}[how]


@given(st.lists(_names, min_size=1, max_size=30, unique=True))
def test_scene_round_trip(receptacles: list[str]) -> None:
    text = (
        "-= Welcome to TextWorld, ALFRED! =-\n\nYou are in the middle of a room. Looking quickly "
        f"around you, you see {_listing(receptacles)}.\n\nYour task is to: put a mug in desk."
    )
    assert parse_scene(text) == tuple(receptacles)
    assert parse_task(text) == "Your task is to: put a mug in desk."


def test_live_game_observations_parse(live_game) -> None:
    """A real game played now (not a recording): every answer parses and matches the engine."""
    game = live_game(
        "valid_train/pick_and_place_simple-Tomato-None-DiningTable-26/trial_T20190908_010933_200567"
    )
    assert parse_scene(game.reset())
    for command in [*game.walkthrough, "look", "inventory", "examine diningtable 1", "dance"]:
        obs = parse_observation(game.step(command))
        assert obs.kind is not Kind.UNKNOWN, (command, obs.text)
        if obs.seen:
            truth = sorted(o for o, r in game.facts("inreceptacle") if r == obs.receptacle)
            assert sorted(obs.contents) == truth
    assert game.won


@pytest.mark.parametrize(("word", "state"), [("hot", "hot"), ("cool", "cool"), ("cold", "cool"),
                                             ("clean", "clean"), ("sliced", "sliced")])
def test_examining_an_object_reads_each_state_alone_and_with_the_others(word, state) -> None:
    text = f"This is a {word} mug 3."
    assert parse_observation(text) == Observation(
        Kind.EXAMINE_OBJECT, text, obj="mug 3", states=frozenset({state}))
    others = [w for w in ("hot", "cold", "clean", "sliced") if w != word]
    both = parse_observation(f"This is a {others[0]} and {word} mug 3.")
    assert both.obj == "mug 3" and both.states == frozenset({state, "cool" if others[0] == "cold"
                                                            else others[0]})


@pytest.mark.parametrize("switch", ["on", "off"])
def test_examining_a_lamp_reads_whether_it_is_on(switch) -> None:
    text = f"This floorlamp 2 is {switch}."
    assert parse_observation(text) == Observation(
        Kind.EXAMINE_OBJECT, text, obj="floorlamp 2", states=frozenset({switch}))


def test_an_unknown_state_word_is_no_examine_answer() -> None:
    assert parse_observation("This is a dirty mug 3.").kind is Kind.UNKNOWN
