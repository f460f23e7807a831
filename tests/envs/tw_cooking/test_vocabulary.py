"""The closed vocabulary is TextWorld's own, and game names round-trip through PDDL constants."""

from __future__ import annotations

import ast
import importlib.util
from functools import cache
from pathlib import Path

import pytest

from llmdp.envs.tw_cooking import vocabulary as v


@cache
def generator_source() -> dict:
    """The literal tables of the installed generator (read, not imported: importing TextWorld's
    challenges takes seconds)."""
    spec = importlib.util.find_spec("textworld")
    assert spec is not None and spec.submodule_search_locations
    path = Path(spec.submodule_search_locations[0]) / "challenges" / "tw_cooking" / "cooking.py"
    tables = {}
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.Assign) and isinstance(node.targets[0], ast.Name):
            try:
                tables[node.targets[0].id] = ast.literal_eval(node.value)
            except ValueError:
                continue  # computed, not a table
    return tables


def test_foods_match_the_generator() -> None:
    # As cooking.py l.351-358 expands it: an entry with "names" stands for each of them.
    foods = {
        name: info
        for key, info in generator_source()["FOODS_COMPACT"].items()
        for name in info.get("names", [key])
    }
    assert set(v.FOODS) == set(foods)
    assert v.NEEDS_COOKING == {
        f for f, info in foods.items() if "needs_cooking" in info["properties"]
    }
    assert v.COOK_CUT_FOODS == {
        f for f, info in foods.items() if {"cookable", "cuttable"} <= set(info["properties"])
    }


def test_furniture_rooms_and_doors_match_the_generator() -> None:
    source = generator_source()
    furniture = {k: e for k, e in source["ENTITIES"].items() if k not in ("cookbook", "knife")}
    assert set(v.FURNITURE) == set(furniture)
    for name, entity in furniture.items():
        assert [f"{v.FURNITURE[name].room}"] == [loc.split(".")[0] for loc in entity["locations"]]
        is_container = entity["type"] in ("c", "oven", "toaster")
        assert (v.FURNITURE[name].kind == v.CONTAINER) == is_container, name
    assert list(v.ROOMS) == [room for group in source["ROOMS"] for room in group]
    assert {k: tuple(n) for k, n in source["NEIGHBORS"].items()} == dict(v.NEIGHBORS)
    assert {frozenset(d["path"]): tuple(d["names"]) for d in source["DOORS"]} == dict(v.DOORS)
    assert dict(v.COOK_VERBS) == source["TYPES_OF_COOKING_VERBS"]
    assert dict(v.CUT_VERBS) == source["TYPES_OF_CUTTING_VERBS"]
    assert set(v.COOK_STATES) == set(source["TYPES_OF_COOKING"]) - {"raw"}
    assert set(v.CUT_STATES) == set(source["TYPES_OF_CUTTING"]) - {"uncut"}


@pytest.mark.parametrize(
    ("name", "constant"),
    [("red hot pepper", "red_hot_pepper"), ("BBQ", "bbq"),
     ("frosted-glass door", "frosted_glass_door"), ("block of cheese", "block_of_cheese"),
     ("patio table", "patio_table"), ("Kitchen", "kitchen")],
)
def test_to_pddl(name: str, constant: str) -> None:
    assert v.to_pddl(name) == constant


def test_every_vocabulary_name_round_trips() -> None:
    constants = [v.to_pddl(name) for name in v.NAMES]
    assert len(set(constants)) == len(set(v.NAMES)), "two names share a constant"
    for name, constant in zip(v.NAMES, constants, strict=True):
        assert v.to_game(constant) == name
        assert constant.replace("_", "").isalnum() and constant == constant.lower()
    assert v.to_game("glowing_orb") == "glowing orb"


def test_class_of() -> None:
    assert v.class_of("red_potato") == "red_potato"
    assert v.class_of("red_potato_h2") == "red_potato"
    assert v.class_of("block_of_cheese_h10") == "block_of_cheese"
    assert v.class_of("frontier_kitchen_north") == "frontier"
    assert v.class_of("sliding_patio_door") == "sliding_patio_door"
    assert v.class_of("bbq") == "bbq"


def test_tables_agree_with_each_other() -> None:
    assert v.COOK_CUT_FOODS <= set(v.FOODS) and v.NEEDS_COOKING <= set(v.FOODS)
    assert {v.HEAT_SOURCE_FOR[style] for style in v.COOK_STATES} == set(v.HEAT_SOURCES)
    assert all(v.FURNITURE[h].room == v.KITCHEN for h in ("oven", "stove"))
    assert all(v.OPPOSITE[v.OPPOSITE[d]] == d for d in v.DIRECTIONS)
    assert all(a in v.NEIGHBORS[b] for a in v.NEIGHBORS for b in v.NEIGHBORS[a])
