"""The find tasks' knowledge: the loader (derived categories, base names, unknown names, a
damaged file in one line), the shipped file, the data tool's wiring, and a small learner run
on a train variation."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from llmdp.envs.scienceworld import ENVIRONMENT, jvm, knowledge
from llmdp.envs.scienceworld.knowledge_build import build, default_plan
from llmdp.envs.scienceworld.knowledge_learn import Player, Probe, explore, printed_name, probe
from llmdp.errors import ConfigError, DataError


def _file(tmp_path: Path, things: dict, **top) -> Path:
    payload = {"format": knowledge.FORMAT, "version": knowledge.VERSION,
               "source": {"split": "train"}, "categories": list(knowledge.CATEGORIES),
               "things": things, **top}
    path = tmp_path / "knowledge.json"
    path.write_text(json.dumps(payload), encoding="utf-8")
    return path


def _cats(living=None, nonliving=None, plant=None, animal=None) -> dict:
    return {"living": living, "non-living": nonliving, "plant": plant, "animal": animal}


@pytest.fixture
def small(tmp_path: Path) -> knowledge.Knowledge:
    return knowledge.read(_file(tmp_path, {
        "baby wolf": _cats(animal=True), "adult wolf": _cats(living=True, animal=True),
        "apple tree": _cats(nonliving=False, plant=True), "axe": _cats(nonliving=True),
        "red apple": _cats(living=False), "agent": _cats()}))


def test_categories_are_derived_from_what_the_game_answered(small) -> None:
    assert small.categories("baby wolf") == _cats(True, False, False, True)
    assert small.categories("apple tree") == _cats(True, False, True, False)
    assert small.categories("axe") == _cats(False, True, False, False)
    assert small.is_living("red apple") is False and small.is_plant("red apple") is False
    assert small.categories("agent") == _cats()  # the game ignored its focus


def test_names_are_looked_up_as_printed_then_by_base_name(small) -> None:
    assert small.is_animal("a baby wolf") is True
    assert small.is_animal("Wolf") is True  # both wolves agree
    assert small.is_plant("apple tree in the adult stage with a tall height") is True
    assert small.is_living("wolf egg") is True


def test_another_life_stage_fills_what_the_game_never_answered(small) -> None:
    assert small.categories("wolf egg")["plant"] is False  # from baby/adult wolf
    assert small.categories("juvenile wolf") == _cats(True, False, False, True)


def test_a_focus_the_game_ignored_is_no_target(tmp_path: Path) -> None:
    sink = {**_cats(living=False), "evidence": [
        {"task": "4-1", "variation": 0, "focus": "wrong", "score": [17, -100]},
        {"task": "4-2", "variation": 1, "focus": "ignored", "score": [17, 17]}]}
    known = knowledge.read(_file(tmp_path, {"sink": sink, "table": _cats(nonliving=True)}))
    assert known.is_living("sink") is False and known.ignored_in("sink") == ("4-2",)
    assert not known.target("sink", "non-living", "4-2")
    assert known.target("table", "non-living", "4-2")
    assert not known.target("table", "living", "4-1")


def test_unknown_names_are_none(small) -> None:
    assert small.answered("unicorn") is None
    assert small.categories("unicorn") == _cats()
    assert small.is_living("unicorn") is None and small.is_animal("") is None


def test_base_names_keep_the_printed_name_apart() -> None:
    assert knowledge.base_name("baby wolf") == "wolf"
    assert knowledge.base_name("butterfly egg") == "butterfly"
    assert knowledge.base_name("adult bee") == "bee"
    assert knowledge.base_name("egg") == "egg" and knowledge.base_name("apple tree") == "apple tree"
    assert printed_name("pea plant in the adult stage with a tall height", None) == \
        ("pea plant", "adult")


@pytest.mark.parametrize(("text", "says"), [
    ("{not json", "is not JSON"), ('{"format": "other"}', "damaged"),
    ('{"format": "llmdp-scienceworld-knowledge", "version": 99, "things": {}, "source": {}}',
     "version 99"),
    ('{"format": "llmdp-scienceworld-knowledge", "version": 1, "source": {}, '
     '"things": {"axe": {"living": "yes"}}}', "not true/false/null"),
])
def test_a_damaged_file_is_one_line_naming_the_rebuild(tmp_path: Path, text: str,
                                                       says: str) -> None:
    path = tmp_path / "knowledge.json"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(DataError, match=says) as caught:
        knowledge.read(path)
    assert "\n" not in str(caught.value) and "--rebuild knowledge" in str(caught.value)


def test_a_missing_file_is_one_line(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="cannot read") as caught:
        knowledge.read(tmp_path / "none.json")
    assert "\n" not in str(caught.value)


def test_the_shipped_file_reads_and_knows_the_usual_things() -> None:
    shipped = knowledge.read()
    assert shipped.source["split"] == "train" and shipped.source["scienceworld"]
    assert all(index < 150 for ids in shipped.source["variations"].values() for index in ids)
    assert knowledge.is_animal("butterfly egg") is True
    assert knowledge.is_plant("apple tree") is True
    assert knowledge.is_living("axe") is False
    assert knowledge.categories("table")["non-living"] is True
    assert shipped.ignored_in("sink") == ("4-2",)
    assert shipped.is_animal("hatchling giant tortoise") is True  # another stage answered


def test_the_environment_rebuilds_knowledge_and_refuses_other_names() -> None:
    assert ENVIRONMENT.rebuilds == ("knowledge", "react-examples", "house-map")
    with pytest.raises(ConfigError, match="choose one of knowledge, react-examples"):
        ENVIRONMENT.rebuild("priors")


def test_the_default_plan_plays_train_variations_only() -> None:
    plan = default_plan()
    assert {task for task, _ in plan} == {"4-1", "4-2", "4-3", "4-4"}
    assert all(0 <= index < 150 for _, index in plan)
    assert sorted(index for _, index in plan) == list(range(150))  # each house once


def test_a_small_learner_run_labels_from_the_game(deadline: jvm.Simulator) -> None:
    player = Player(jvm.shared(), "4-4", 3)  # a train variation of find-animal (shared():
    # an earlier test may have stopped the session's JVM)
    seen = {s.name: s for s in explore(player)}
    assert {"butterfly egg", "axe", "table"} <= set(seen)
    right, wrong = probe(player, seen["butterfly egg"]), probe(player, seen["axe"])
    assert (right.outcome, wrong.outcome) == ("right", "wrong")
    assert right.after > right.before and wrong.after == -100
    payload = build([right, wrong], [("4-4", 3, seen["butterfly egg"]),
                                     ("4-4", 3, seen["axe"])], [("4-4", 3)], 1.0)
    assert payload["things"]["butterfly egg"]["animal"] is True
    assert payload["things"]["axe"]["animal"] is False
    assert payload["things"]["butterfly egg"]["evidence"][0]["variation"] == 3


def test_probe_outcomes() -> None:
    assert Probe("x", "4-1", 0, 17, 67, "You focus on the x.").outcome == "right"
    assert Probe("x", "4-1", 0, 17, -100, "You focus on the x.").outcome == "wrong"
    assert Probe("x", "4-2", 0, 17, 17, "You focus on the x.").outcome == "ignored"
    assert Probe("x", "4-2", 0, 17, 17, "No known action matches that input.").outcome == \
        "unmatched"
