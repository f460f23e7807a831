"""CookingWorld settings, presets, slugs and splits: every spelling and every bad input."""

from __future__ import annotations

import pytest

from llmdp.envs.tw_cooking.settings import (
    PRESETS,
    CookingSettings,
    parse_settings,
    settings_name,
    split_seeds,
)
from llmdp.errors import ConfigError

HARD = "r3-t2-g12-open-cook-cut-drop"


def test_presets_and_their_slugs() -> None:
    assert PRESETS["hard"].slug == HARD
    assert PRESETS["hard"].flags() == "--recipe 3 --take 2 --go 12 --open --cook --cut --drop"
    assert PRESETS["small"].slug == "r1-t1-g1-open-cook-cut"
    assert PRESETS["medium"].slug == "r2-t1-g6-open-cook-cut-drop"
    assert PRESETS["hard"].for_textworld() == {
        "recipe": 3, "take": 2, "go": 12, "open": True, "cook": True, "cut": True,
        "drop": True, "recipe_seed": 0, "split": None}


@pytest.mark.parametrize("spec", [
    "hard",
    "recipe=3,take=2,go=12,open,cook,cut,drop",
    " recipe=3, take=2, go=12, drop, cut, cook, open ",
    "--recipe 3 --take 2 --go 12 --open --cook --cut --drop",
    "--recipe=3 --take=2 --go=12 --open --cook --cut --drop",
    HARD,
])
def test_every_spelling_of_the_hard_setting_is_the_same(spec: str) -> None:
    assert parse_settings(spec) == PRESETS["hard"]
    assert settings_name(parse_settings(spec)) == "hard"


def test_slugs_round_trip_and_custom_names() -> None:
    for preset in PRESETS.values():
        assert parse_settings(preset.slug) == preset
    custom = parse_settings("recipe=2,go=9,cook")
    assert custom == CookingSettings(recipe=2, take=0, go=9, cook=True)
    assert settings_name(custom) == custom.slug == "r2-t0-g9-cook"
    assert parse_settings(custom) is custom


@pytest.mark.parametrize(("spec", "message"), [
    ("recipe=2,colour=red", "unknown key 'colour'; the keys are recipe, take, go, open"),
    ("go=5", "go=5: choose one of 1, 6, 9, 12"),
    ("recipe=6", "recipe=6: choose 1 to 5"),
    ("recipe=0", "recipe=0: choose 1 to 5"),
    ("recipe=2,take=3", "take=3: choose 0 to recipe (2)"),
    ("recipe=two", "recipe needs a whole number"),
    ("recipe=\u00b2", "recipe needs a whole number"),  # "²".isdigit(), but int("²") fails
    ("recipe=1,take=\u00b9", "take needs a whole number"),
    ("recipe=" + "1" * 5000, "recipe needs a whole number"),  # int() takes 4300 digits
    ("r" + "1" * 5000 + "-t1-g1", "recipe needs a whole number"),
    ("open=no", "open is a switch"),
    ("--recipe 2 3", "stray value '3'"),
    ("", "empty tw-cooking settings"),
    ("extreme", "unknown key 'extreme'"),
])
def test_bad_settings_say_what_is_allowed(spec: str, message: str) -> None:
    with pytest.raises(ConfigError, match=message.replace("(", r"\(").replace(")", r"\)")):
        parse_settings(spec)


def test_named_splits() -> None:
    assert split_seeds("test") == list(range(1, 101))
    assert split_seeds("dev") == list(range(1001, 1101))
    assert split_seeds("train") == list(range(10001, 10501))


def test_seed_ranges_by_name() -> None:
    assert split_seeds("seeds:201-300") == list(range(201, 301))
    assert split_seeds("seeds:7") == [7]
    assert split_seeds("seeds:9,1,5") == [1, 5, 9]
    assert split_seeds("seeds:3-5, 1, 4") == [1, 3, 4, 5]


@pytest.mark.parametrize(("split", "message"), [
    ("valid_unseen", "split 'valid_unseen': choose test .*dev.*train.*seeds:A-B"),
    ("seeds:", "'' is not a seed or a range"),
    ("seeds:a-b", "'a-b' is not a seed or a range"),
    ("seeds:9-3", "low to high"),
    ("seeds:1-999999999", "over 100000 games"),
    ("seeds:" + "7" * 5000, "is not a seed or a range"),
    ("seeds:1-" + "7" * 5000, "is not a seed or a range"),
    ("seeds:\u0663", "is not a seed or a range"),  # an Arabic-Indic 3: not written as a seed
])
def test_bad_splits_name_the_choices(split: str, message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        split_seeds(split)


def test_a_huge_value_is_not_echoed_whole() -> None:
    for call, text in ((parse_settings, "recipe=" + "1" * 5000),
                       (split_seeds, "seeds:" + "7" * 5000)):
        with pytest.raises(ConfigError) as caught:
            call(text)
        assert len(str(caught.value)) < 300
