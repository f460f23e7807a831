"""The location prior: fitting on real train games, smoothing, back-off, storage, and provenance."""

from __future__ import annotations

import argparse
import hashlib
import json
import math
from pathlib import Path

import pytest

from llmdp.cli import prior as prior_cli
from llmdp.envs.alfworld import priors
from llmdp.envs.alfworld.games import list_games, read_game_file
from llmdp.errors import ConfigError, DataError
from llmdp.sampling import location_prior

FEW = 8  # train games fitted in these tests (reading them takes milliseconds)


@pytest.fixture(scope="module")
def few_games() -> list[tuple[str, str]]:
    return [(g.name, read_game_file(g.path)["pddl_problem"]) for g in list_games("train")[:FEW]]


def hand_prior(alpha: float = 1.0) -> priors.LocationPrior:
    """Mugs: 9 of 10 drawers, 1 of 10 countertops, never in 10 coffeemachines; cups elsewhere."""
    found = {"mug": {"drawer": 9, "countertop": 1, "coffeemachine": 0},
             "cup": {"shelf": 4, "drawer": 0}}
    instances = {"mug": {"drawer": 10, "countertop": 10, "coffeemachine": 10},
                 "cup": {"shelf": 8, "drawer": 2}}
    return priors.LocationPrior(found, instances, alpha)


def classes(names: list[str]) -> dict[str, str]:
    """Receptacle instance -> class, as the prior reads a scene."""
    return {name: priors.vocabulary.class_of(name) for name in names}


def run_prior(*argv: str) -> int:
    parser = argparse.ArgumentParser(prog="llmdp prior")
    prior_cli.add_arguments(parser)
    return prior_cli.main(parser.parse_args(list(argv)))


# ----- parsing and counting -----


def test_scene_of_a_real_game_lists_receptacles_and_item_places(few_games) -> None:
    name, problem = few_games[0]
    scene = priors.parse_scene(problem)
    assert scene.receptacles and all(c == c.lower() for c in scene.receptacles.values())
    assert set(scene.receptacles.values()) <= priors.vocabulary.receptacle_types()
    assert scene.placed
    for item, holders in scene.placed.items():
        assert item in priors.vocabulary.item_types()
        assert holders <= set(scene.receptacles)
    assert priors.scene_group(name) == name.split("/")[1].rsplit("-", 1)[1]


def test_counts_are_instances_holding_the_item_over_scenes_with_it(few_games) -> None:
    scenes = [priors.parse_scene(p) for _, p in few_games]
    prior = priors.fit(few_games, "train", alpha=2.0)
    item = next(iter(scenes[0].placed))
    with_item = [s for s in scenes if item in s.placed]
    for cls in {c for s in with_item for c in s.receptacles.values()}:
        expected_m = sum(s.instances()[cls] for s in with_item)
        expected_k = sum(1 for s in with_item for r in s.placed[item] if s.receptacles[r] == cls)
        assert prior.instances[item][cls] == expected_m
        assert prior.found[item].get(cls, 0) == expected_k
        assert expected_k <= expected_m


def test_fit_picks_the_alpha_with_the_best_held_out_likelihood(few_games) -> None:
    prior = priors.fit(few_games, "train")
    assert set(prior.selection) == set(location_prior.ALPHAS)
    assert prior.selection[prior.alpha] == max(prior.selection.values())
    assert all(v < 0 for v in prior.selection.values())
    assert prior.source["split"] == "train" and prior.source["games"] == FEW


# ----- smoothing and back-off -----


def test_rates_follow_counts_with_smoothing() -> None:
    prior = hand_prior(alpha=1.0)
    drawer, counter, machine = (prior.rate("mug", c) for c in ("drawer", "countertop",
                                                               "coffeemachine"))
    assert drawer > counter > machine > 0  # never seen there: small, but not impossible
    base = prior.base_rate("drawer")
    assert drawer == pytest.approx((9 + 1.0 * base) / (10 + 1.0))
    assert 0 < base < 1
    # More smoothing pulls every rate towards the receptacle's pooled rate.
    strong = hand_prior(alpha=1000.0)
    assert abs(strong.rate("mug", "drawer") - base) < abs(drawer - base)


def test_never_seen_together_gets_the_receptacle_pooled_rate() -> None:
    prior = hand_prior()
    assert "shelf" not in prior.instances["mug"]
    assert prior.rate("mug", "shelf") == pytest.approx(prior.base_rate("shelf"))


def test_unknown_item_and_unknown_receptacle_back_off() -> None:
    prior = hand_prior()
    assert not prior.known_item("teapot")
    for c in ("drawer", "shelf", "countertop"):
        assert prior.rate("teapot", c) == pytest.approx(prior.base_rate(c))
    # A receptacle class train never showed backs off to the item's own pooled rate.
    pooled = (9 + 1 + 4) / (30 + 10)  # every item in every receptacle
    assert prior.rate("mug", "spaceship") == pytest.approx((10 + pooled) / (30 + 1))
    assert prior.rate("teapot", "spaceship") > 0


def test_distribution_is_per_instance_not_per_class() -> None:
    prior = hand_prior()
    one = prior.distribution("mug", classes(["drawer_1", "countertop_1"]))
    many = prior.distribution("mug", classes([f"drawer_{i}" for i in range(1, 13)]
                                             + ["countertop_1"]))
    assert math.fsum(one.values()) == pytest.approx(1.0)
    assert math.fsum(many.values()) == pytest.approx(1.0)
    # Each of 12 drawers keeps the per-instance rate: the countertop's share shrinks, and the
    # ratio drawer : countertop is the same in both scenes.
    assert many["countertop_1"] < one["countertop_1"]
    assert many["drawer_3"] / many["countertop_1"] == pytest.approx(
        one["drawer_1"] / one["countertop_1"])


def test_bad_alpha_is_refused() -> None:
    with pytest.raises(DataError, match="alpha"):
        hand_prior(alpha=0.0)


# ----- storage -----


def test_json_round_trip_and_version_check(tmp_path: Path) -> None:
    prior = hand_prior(alpha=2.0)
    again = priors.LocationPrior.from_json(prior.to_json())
    assert again.rate("mug", "drawer") == pytest.approx(prior.rate("mug", "drawer"))
    assert again.alpha == 2.0
    data = json.loads(prior.to_json())
    data["version"] = location_prior.VERSION + 1
    with pytest.raises(DataError, match="llmdp prior fit --split train"):
        priors.LocationPrior.from_json(json.dumps(data))
    with pytest.raises(DataError, match="not an"):
        priors.LocationPrior.from_json("{}")
    with pytest.raises(DataError, match="not valid JSON"):
        priors.LocationPrior.from_json("{")
    with pytest.raises(DataError, match="does not exist"):
        priors.load(str(tmp_path / "missing.json"))


def test_shipped_file_was_fitted_on_exactly_the_train_split() -> None:
    prior = priors.load()
    names = sorted(g.name for g in list_games("train"))
    assert prior.source["split"] == "train"
    assert prior.source["games"] == len(names)
    digest = hashlib.sha256("\n".join(names).encode()).hexdigest()[:16]
    assert prior.source["games_sha256"] == digest
    assert all(n.startswith("train/") for n in names)
    assert prior.rate("mug", "coffeemachine") > prior.rate("mug", "garbagecan")


# ----- the command -----


@pytest.mark.parametrize("split", ["valid_unseen", "valid_train"])
def test_fit_refuses_evaluation_splits_unless_forced(split: str, tmp_path: Path) -> None:
    out = tmp_path / "p.json"
    with pytest.raises(ConfigError, match="--force"):
        run_prior("fit", "--split", split, "--out", str(out))
    assert not out.exists()
    # forcing passes the guard (no games read here)
    location_prior.check_fit_split(split, force=True, is_train=False)


def test_fit_command_writes_a_loadable_file(tmp_path: Path) -> None:
    out = tmp_path / "p.json"
    assert run_prior("fit", "--split", "train", "--limit", "5", "--alpha", "2",
                     "--out", str(out)) == 0
    prior = priors.LocationPrior.from_json(out.read_text())
    assert prior.source == {**prior.source, "split": "train", "games": 5}
    assert prior.alpha == 2.0 and prior.selection == {}


def test_show_command_ranks_receptacles(capsys) -> None:
    assert run_prior("show", "mug", "--scene", "coffeemachine 1, garbagecan 1", "--top", "2") == 0
    out = capsys.readouterr().out
    assert out.index("coffeemachine_1") < out.index("garbagecan_1")


# ----- the goal's own receptacle -----


def test_the_goal_section_is_not_read_as_a_start_fact(few_games) -> None:
    for _, problem in few_games:
        scene = priors.parse_scene(problem)
        assert not any(name.startswith("?") for name in scene.receptacles)
        assert not any(r.startswith("?") for holders in scene.placed.values() for r in holders)


def test_goal_kind_and_task_of_a_game_name() -> None:
    assert priors.goal_kind("(and (inReceptacle ?t ?r) (isHot ?t))", {"egg": 1}) == "heat"
    assert priors.goal_kind("(examined ?t ?l)", {"book": 1, "desklamp": 1}) == "examine"
    assert priors.goal_kind("(inReceptacle ?t ?r)", {"mug": 2}) == "puttwo"
    assert priors.goal_kind("(inReceptacle ?t ?r)", {"mug": 1}) == "put"
    name = "train/pick_heat_then_place_in_recep-Egg-None-GarbageCan-10/trial_T1"
    assert priors.task_of(name) == ("heat", "egg", "garbagecan")
    assert priors.task_of("train/look_at_obj_in_light-Book-None-DeskLamp-302/t") is None


def test_put_targets_never_start_in_their_goal_receptacle() -> None:
    """ALFRED's rule, learned from the train games: the shipped factors show it."""
    prior = priors.load()
    found, expected = prior.goal_counts["put"]
    assert found == 0 and expected > 10
    assert prior.goal_factor("put") < 0.05 and prior.goal_factor("puttwo") < 0.05
    assert 0.5 < prior.goal_factor("clean") < 2
    assert prior.goal_factor("examine") == 1.0  # no goal receptacle: no evidence, no change


def test_goal_counts_survive_the_file() -> None:
    prior = priors.load()
    again = priors.LocationPrior.from_json(prior.to_json())
    assert again.goal_factor("put") == pytest.approx(prior.goal_factor("put"))
