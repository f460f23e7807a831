"""Observation parsing on real recorded tw-cooking game text: every kind, status, answers."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from llmdp.envs.tw_cooking.items import Item
from llmdp.envs.tw_cooking.kinds import LOSING, NO_EFFECT, REPORTS, Kind, is_lost_kind
from llmdp.envs.tw_cooking.observe import (
    Observation,
    ScoreReport,
    Status,
    parse_observation,
    score_delta,
    split_status,
)
from llmdp.envs.tw_cooking.recipe import Ingredient, parse_recipe
from tests.envs.tw_cooking.recorded import BY_KIND, MESSAGES, preset

STATUS = "\n\n\n>" + " " * 128 + "-= Kitchen =-2/20"


def parse(row: dict) -> Observation:
    return parse_observation(row["observation"], row["command"])


def test_the_fixture_holds_every_kind_the_games_print() -> None:
    # LOST (a loss after an unexpected message) and UNKNOWN have no recording by design.
    assert set(BY_KIND) == {k.value for k in Kind} - {Kind.LOST, Kind.UNKNOWN}


@pytest.mark.parametrize("kind", sorted(BY_KIND))
def test_every_recorded_message_parses_to_its_kind(kind: str) -> None:
    wrong = [(r["command"], parse(r).kind, r["observation"][:160]) for r in BY_KIND[kind]]
    assert [w for w in wrong if w[1] != kind] == []


def test_status_line_is_split_off_with_room_and_score() -> None:
    for row in MESSAGES:
        obs = parse(row)
        assert obs.status is not None, row["observation"]
        assert ">" not in obs.text.splitlines()[-1], row["observation"]
        ended = row["won"] or row["lost"] or row["kind"] in ("game_over_prompt", "no_undo")
        if not ended:  # the status line is not refreshed once the game has ended
            assert obs.status.score == row["score"], row
    text, status = split_status("\nYou drop the knife on the ground.\n\n\n>     -= Kitchen =-6/26")
    assert text.strip() == "You drop the knife on the ground."
    assert status == Status("kitchen", 6, 26)
    assert split_status("no status line") == ("no status line", None)


def test_won_lost_and_score_changes_match_the_recording() -> None:
    for row in MESSAGES:
        obs = parse(row)
        assert (obs.won, obs.lost) == (row["won"], row["lost"]), row
        assert obs.lost == is_lost_kind(obs.kind), row
        raised = "Your score has just gone up by one point." in row["observation"]
        assert obs.score_delta == (1 if raised else 0)
    assert score_delta("Your score has just gone up by two points.") == 2
    assert score_delta("Your score has just gone down by one point.") == -1
    assert score_delta("nothing") == 0


def test_the_end_carries_the_final_score() -> None:
    won = parse(BY_KIND["won"][0])
    assert won.scored is not None and won.scored.score == won.scored.out_of
    lost = parse(next(r for r in BY_KIND["lose_burned"] if preset(r) == "hard"))
    assert lost.scored is not None and lost.scored.out_of == 10
    asked = parse(BY_KIND["score_cmd"][0])
    assert asked.scored == ScoreReport(0, asked.scored.out_of, 2)


def test_refusals_change_nothing_and_losses_say_why() -> None:
    assert not NO_EFFECT & LOSING and not NO_EFFECT & REPORTS and not LOSING & REPORTS
    for kind in NO_EFFECT:
        for row in BY_KIND[kind.value]:
            obs = parse(row)
            assert obs.no_effect and obs.score_delta == 0 and obs.lost_reason is None
    reasons = {k: parse(BY_KIND[k][0]) for k in BY_KIND if k.startswith("lose_")}
    for kind, obs in reasons.items():
        assert obs.lost_reason and obs.target in obs.lost_reason, kind
    fried = parse_observation(
        "\nYou fried the red bell pepper.\n\n\n\n      *** You lost! ***\n" + STATUS,
        "cook red bell pepper with stove",
    )
    assert fried.lost_reason == (
        "fried the red bell pepper: a recipe ingredient cooked the wrong way"
    )
    assert parse_observation("\nYou are carrying nothing.\n" + STATUS).lost_reason is None


@pytest.mark.parametrize(
    ("text", "command", "fields"),
    [
        ("You take the yellow bell pepper from the fridge.\n\n\n\nYour score has just gone up by "
         "one point.", "take yellow bell pepper from fridge",
         {"kind": Kind.TAKE_FROM, "target": "yellow bell pepper", "source": "fridge",
          "score_delta": 1}),
        ("You pick up the block of cheese from the ground.", "take block of cheese",
         {"kind": Kind.TAKE_FLOOR, "target": "block of cheese"}),
        ("You open sliding patio door.", "open sliding patio door",
         {"kind": Kind.OPEN_DOOR, "target": "sliding patio door"}),
        ("You close the fridge.", "close fridge",
         {"kind": Kind.CLOSE_CONTAINER, "target": "fridge"}),
        ("You have to open the frosted-glass door first.", "go west",
         {"kind": Kind.GO_DOOR_CLOSED, "target": "frosted-glass door"}),
        ("You slice the red hot pepper.", "slice red hot pepper with knife",
         {"kind": Kind.CUT_OK, "target": "red hot pepper", "result": "sliced"}),
        ("The pork chop is already diced.", "chop pork chop with knife",
         {"kind": Kind.CUT_ALREADY, "target": "pork chop", "result": "diced"}),
        ("You grilled the white tuna.", "cook white tuna with BBQ",
         {"kind": Kind.COOK_OK, "target": "white tuna", "result": "grilled"}),
        ("You burned the red apple!", "cook red apple with oven",
         {"kind": Kind.COOK_BURNED, "target": "red apple", "result": "burned"}),
        ("You put the red bell pepper into the fridge.", "insert red bell pepper into fridge",
         {"kind": Kind.INSERT_INTO, "target": "red bell pepper", "source": "fridge"}),
        ("You need to take the knife first.", "slice carrot with knife",
         {"kind": Kind.NEED_TAKE_FIRST, "target": "knife"}),
        ("Can only prepare meal in the -= Kitchen =-.", "prepare meal",
         {"kind": Kind.PREPARE_WRONG_ROOM, "target": "kitchen"}),
        ("You should cook the purple potato first.", "eat purple potato",
         {"kind": Kind.EAT_NEEDS_COOKING, "target": "purple potato"}),
    ],
)
def test_answers_name_what_they_acted_on(text: str, command: str, fields: dict) -> None:
    obs = parse_observation("\n" + text + STATUS, command)
    assert {k: getattr(obs, k) for k in fields} == fields


def test_answers_that_list_things() -> None:
    opened = parse_observation(
        "\nYou open the fridge, revealing a yellow bell pepper, a yellow onion and a raw red "
        "tuna." + STATUS, "open fridge")
    assert opened.kind is Kind.OPEN_CONTAINER_REVEALING and opened.target == "fridge"
    assert opened.items == (Item("yellow bell pepper"), Item("yellow onion"),
                            Item("red tuna", ("raw",)))
    which = parse_observation(
        "\nWhich do you mean, the red potato or the purple potato?\n\n>  -= Backyard =-0/1",
        "drop potato")
    assert which.kind is Kind.DISAMBIGUATION
    assert [i.name for i in which.items] == ["red potato", "purple potato"]
    three = parse_observation("\nWhich do you mean, the red hot pepper, the red bell pepper or "
                              "the red potato?" + STATUS, "take red")
    assert [i.name for i in three.items] == ["red hot pepper", "red bell pepper", "red potato"]
    for row in BY_KIND["drop_all"]:
        dropped = parse(row)
        assert len(dropped.items) == row["observation"].count("You drop the"), row
        assert all(f"You drop the {i.name} on" in row["observation"] for i in dropped.items)


def test_inventories_with_state_words() -> None:
    obs = parse_observation(
        "\nYou are carrying: a sliced roasted red bell pepper, a chopped fried yellow bell "
        "pepper, a burned red hot pepper and a raw purple potato." + STATUS, "inventory")
    assert obs.kind is Kind.INVENTORY
    assert obs.inventory == (Item("red bell pepper", ("sliced", "roasted")),
                             Item("yellow bell pepper", ("chopped", "fried")),
                             Item("red hot pepper", ("burned",)), Item("purple potato", ("raw",)))
    pepper, potato = obs.inventory[0], obs.inventory[3]
    assert (pepper.cut, pepper.cooked, pepper.burned) == ("sliced", "roasted", False)
    assert not pepper.raw
    assert (potato.cut, potato.cooked, potato.raw) == (None, None, True)
    assert obs.inventory[2].burned and obs.inventory[2].cooked is None
    assert parse_observation("\nYou are carrying nothing.\n" + STATUS).inventory == ()
    for row in BY_KIND["inventory"]:
        held = parse(row).inventory
        assert held and len(held) == row["observation"].count(", ") + 1 + row[
            "observation"].count(" and "), row


def test_every_recorded_cookbook_gives_its_recipe() -> None:
    for row in BY_KIND["read_cookbook"]:
        recipe = parse(row).recipe
        n = {"hard": 3, "small1": 1, "small2": 2}[preset(row)]
        assert recipe is not None and len(recipe.ingredients) == n, row["observation"]
        for ingredient in recipe.ingredients:  # --cook --cut: one cut and one cooking each
            assert ingredient.cut in ("sliced", "diced", "chopped")
            assert ingredient.cook in ("roasted", "fried", "grilled")
        assert len(recipe.directions) == 2 * n + 1 and recipe.directions[-1] == "prepare meal"
    text = next(r["observation"] for r in BY_KIND["read_cookbook"] if r["game"] == "hard/game1")
    assert parse_observation(text, "examine cookbook").recipe.ingredients == (
        Ingredient("red bell pepper", "sliced", "roasted"),
        Ingredient("red potato", "diced", "roasted"),
        Ingredient("yellow bell pepper", "chopped", "fried"),
    )


def test_a_recipe_without_a_cut_or_a_cooking_leaves_it_out() -> None:
    # Presets without --cut/--cook print no direction for an uncut/raw ingredient.
    text = ("You open the copy of 'Cooking: A Modern Approach (3rd Ed.)' and start reading:\n\n"
            "Recipe #1\n---------\nGather all following ingredients and follow the directions "
            "to prepare this tasty meal.\n\nIngredients:\nblock of cheese\n  red hot pepper\n\n"
            "Directions:\ndice the block of cheese\n  grill the red hot pepper\n  prepare meal\n")
    obs = parse_observation(text, "read cookbook")
    assert obs.kind is Kind.READ_COOKBOOK
    assert obs.recipe.ingredients == (Ingredient("block of cheese", "diced", None),
                                      Ingredient("red hot pepper", None, "grilled"))
    assert obs.recipe.ingredient("red hot pepper").cook == "grilled"
    assert parse_recipe("nothing") is None
    assert parse_recipe("Ingredients:\n\nDirections:\n") is None


def test_objective_from_the_intro_and_the_goal_command() -> None:
    objective = ("You are hungry! Let's cook a delicious meal. Check the cookbook in the kitchen "
                 "for the recipe. Once done, enjoy your meal!")
    for row in BY_KIND["intro"]:
        intro = parse(row)
        assert intro.objective == objective and intro.room is not None
    assert parse(BY_KIND["goal"][0]).objective == objective


def test_examine_answers_are_told_apart_by_the_command() -> None:
    for row in BY_KIND["examine_door"] + BY_KIND["examine_container"]:
        obs = parse(row)
        text = row["observation"]
        if "It is closed" in text or "can't see inside" in text:
            assert obs.opened is False, text
        elif "It is open" in text or "can see inside" in text:
            assert obs.opened is True, text
    fridge = parse_observation(
        "\nThe fridge looks grand. It is open.\n\nIn the fridge are a yellow onion, a green bell "
        "pepper and a raw red tuna." + STATUS, "examine fridge")
    assert (fridge.kind, fridge.target, fridge.source, fridge.opened) == (
        Kind.EXAMINE_CONTAINER, "fridge", "fridge", True)
    assert [i.name for i in fridge.items] == ["yellow onion", "green bell pepper", "red tuna"]
    food = parse_observation("\nYou couldn't pay me to eat that raw red potato." + STATUS,
                             "examine red potato")
    assert (food.kind, food.items) == (Kind.EXAMINE_FOOD, (Item("red potato", ("raw",)),))
    bbq = parse_observation("\nUseful for grilling things." + STATUS, "examine bbq")
    assert (bbq.kind, bbq.target) == (Kind.EXAMINE_CONTAINER, "BBQ")
    assert parse_observation("\nUseful for grilling things." + STATUS).kind is Kind.UNKNOWN


def test_unknown_text_is_unknown() -> None:
    for text in ["", "zorg glorp.", "-= =-", "You are carrying", "There is  leading .",
                 "\x00\x01", ">  -= Kitchen =-" + "9" * 5000]:
        assert parse_observation(text, "frobnicate the foo").kind is Kind.UNKNOWN, text
    with pytest.raises(TypeError):
        parse_observation(None)  # type: ignore[arg-type]


_REAL = [r["observation"] for r in MESSAGES[::3]]
_COMMANDS = sorted({r["command"] for r in MESSAGES if r["command"]})


def _splice(parts: tuple[str, int, str]) -> str:
    # One integer places the cut (drawing fewer values keeps 2000 examples fast).
    real, n, noise = parts
    start = n % (len(real) + 1)
    return real[:start] + noise + real[min(len(real), start + (n >> 12) % 300) :]


observations = st.one_of(
    st.text(),
    st.tuples(st.sampled_from(_REAL), st.integers(0, 1 << 24), st.text(max_size=20)).map(_splice),
)


@settings(max_examples=2000, deadline=None)
@given(observations, st.one_of(st.none(), st.sampled_from(_COMMANDS), st.text(max_size=20)))
def test_parse_observation_never_raises(text: str, command: str | None) -> None:
    obs = parse_observation(text, command)
    assert isinstance(obs.kind, Kind)
