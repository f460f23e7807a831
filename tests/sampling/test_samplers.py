"""Belief samplers: the paper's random one, and the prior's weighted draw without replacement."""

from __future__ import annotations

import random
from collections import Counter

import pytest

from llmdp.envs.alfworld import ENVIRONMENT
from llmdp.envs.alfworld.goals import translate
from llmdp.envs.alfworld.priors import AlfworldPrior, LocationPrior
from llmdp.envs.alfworld.world import WorldState
from llmdp.registry import SAMPLERS
from llmdp.sampling.prior import JOINT_LIMIT, PriorSampler, PriorTopSampler
from llmdp.sampling.uniform import RandomSampler
from tests.support.alfred import parse_goal


def hand_prior() -> AlfworldPrior:
    """Mugs: in 8 of 10 drawers and 2 of 10 shelves; cups only on shelves."""
    return AlfworldPrior(LocationPrior(
        {"mug": {"drawer": 8, "shelf": 2}, "cup": {"shelf": 6, "drawer": 0}},
        {"mug": {"drawer": 10, "shelf": 10}, "cup": {"shelf": 10, "drawer": 10}},
        alpha=1.0,
    ))


def key(world: dict[str, str]) -> tuple:
    return tuple(sorted(world.items()))


def test_registry_offers_the_new_samplers_and_keeps_random() -> None:
    assert SAMPLERS.get("random") is RandomSampler
    assert SAMPLERS.get("prior") is PriorSampler
    assert SAMPLERS.get("prior-top") is PriorTopSampler


@pytest.mark.parametrize("sampler", [RandomSampler(), PriorSampler(hand_prior())])
def test_no_beliefs_gives_the_one_empty_world(sampler) -> None:
    assert sampler.sample({}, 3, random.Random(0)) == [{}]


def test_random_sampler_is_seeded_and_distinct() -> None:
    beliefs = {"mug_h1": frozenset({"drawer_1", "shelf_1", "shelf_2"})}
    a = RandomSampler().sample(beliefs, 5, random.Random(3))
    b = RandomSampler().sample(beliefs, 5, random.Random(3))
    assert a == b and len({key(w) for w in a}) == len(a)


def test_marginals_are_per_instance_and_normalised() -> None:
    beliefs = {"mug_h1": frozenset({"drawer_1", "drawer_2", "shelf_1"}),
               "cup_h1": frozenset({"drawer_1", "shelf_1"})}
    marginals = PriorSampler(hand_prior()).marginals(beliefs)
    for dist in marginals.values():
        assert sum(dist.values()) == pytest.approx(1.0)
    mug = marginals["mug_h1"]
    assert mug["drawer_1"] == pytest.approx(mug["drawer_2"])
    assert mug["drawer_1"] > mug["shelf_1"]
    assert marginals["cup_h1"]["shelf_1"] > marginals["cup_h1"]["drawer_1"]


def test_prior_draws_are_distinct_valid_and_seeded() -> None:
    beliefs = {"mug_h1": frozenset({"drawer_1", "drawer_2", "shelf_1", "shelf_2"}),
               "cup_h1": frozenset({"drawer_1", "shelf_1", "shelf_2"})}
    sampler = PriorSampler(hand_prior())
    worlds = sampler.sample(beliefs, 5, random.Random(7))
    assert len(worlds) == 5 and len({key(w) for w in worlds}) == 5
    for world in worlds:
        assert set(world) == set(beliefs)
        assert all(world[p] in beliefs[p] for p in world)
    assert sampler.sample(beliefs, 5, random.Random(7)) == worlds


def test_without_replacement_n_covering_every_world_returns_each_once() -> None:
    beliefs = {"mug_h1": frozenset({"drawer_1", "shelf_1", "shelf_2"})}
    worlds = PriorSampler(hand_prior()).sample(beliefs, 10, random.Random(1))
    assert sorted(w["mug_h1"] for w in worlds) == ["drawer_1", "shelf_1", "shelf_2"]


def test_first_draw_follows_the_prior() -> None:
    beliefs = {"mug_h1": frozenset({"drawer_1", "shelf_1"})}
    sampler = PriorSampler(hand_prior())
    p_drawer = sampler.marginals(beliefs)["mug_h1"]["drawer_1"]
    firsts = Counter(sampler.sample(beliefs, 1, random.Random(seed))[0]["mug_h1"]
                     for seed in range(2000))
    # Binomial sd at n=2000 is about 0.01: 0.04 is four of them.
    assert firsts["drawer_1"] / 2000 == pytest.approx(p_drawer, abs=0.04)
    assert firsts["shelf_1"] > 0  # every candidate keeps a chance


def test_two_copies_of_a_class_are_unordered() -> None:
    beliefs = {"mug_h1": frozenset({"drawer_1", "shelf_1"}),
               "mug_h2": frozenset({"drawer_1", "shelf_1"})}
    worlds = PriorSampler(hand_prior()).sample(beliefs, 10, random.Random(2))
    # {drawer, shelf} and {shelf, drawer} are one world: three worlds in all, not four.
    multisets = [tuple(sorted(w.values())) for w in worlds]
    assert len(worlds) == 3 and len(set(multisets)) == 3


def test_top_sampler_returns_the_most_probable_worlds_in_order() -> None:
    beliefs = {"mug_h1": frozenset({"shelf_1", "drawer_1", "shelf_2", "drawer_2"})}
    worlds = PriorTopSampler(hand_prior()).sample(beliefs, 3, random.Random(0))
    assert [w["mug_h1"] for w in worlds][:2] == ["drawer_1", "drawer_2"]
    assert worlds[2]["mug_h1"].startswith("shelf_")
    assert PriorTopSampler(hand_prior()).sample(beliefs, 3, random.Random(99)) == worlds


def test_huge_joints_are_drawn_one_at_a_time() -> None:
    places = frozenset(f"shelf_{i}" for i in range(30))
    beliefs = {"mug_h1": places, "cup_h1": places, "bowl_h1": places}
    assert 30 ** 3 > JOINT_LIMIT
    worlds = PriorSampler(hand_prior()).sample(beliefs, 5, random.Random(4))
    assert len(worlds) == 5 and len({key(w) for w in worlds}) == 5


def test_empty_candidates_are_left_out_like_random() -> None:
    beliefs = {"mug_h1": frozenset(), "cup_h1": frozenset({"shelf_1"})}
    assert PriorSampler(hand_prior()).sample(beliefs, 2, random.Random(0)) == [
        {"cup_h1": "shelf_1"}]
    assert RandomSampler().sample(beliefs, 1, random.Random(0)) == [{"cup_h1": "shelf_1"}]


def test_shipped_prior_samples_a_real_world_state() -> None:
    goal = parse_goal(translate("find two cellphone and put them in bed."))
    world = WorldState(["bed 1", "desk 1", "drawer 1", "drawer 2", "garbagecan 1"],
                       goal.required_items())
    sampler = PriorSampler(ENVIRONMENT.location_prior())
    samples = sampler.sample(world.beliefs(), 3, random.Random(5))
    # 15 placements of two cellphones in 5 places: room for 3 distinct worlds
    assert len(samples) == 3 and len({tuple(sorted(s.items())) for s in samples}) == 3
    for sample in samples:
        assert set(sample) == {"cellphone_h1", "cellphone_h2"}
        world.facts(sample)  # accepted: every placeholder placed among its candidates


def test_start_episode_makes_the_goal_receptacle_unlikely_for_put_tasks() -> None:
    goal = parse_goal(translate("put some mug on coffeemachine."))
    world = WorldState(["coffeemachine 1", "countertop 1", "cabinet 1"], goal.required_items())
    sampler = PriorSampler(ENVIRONMENT.location_prior())
    before = sampler.marginals(world.beliefs())["mug_h1"]
    sampler.start_episode(world, goal)
    after = sampler.marginals(world.beliefs())["mug_h1"]
    assert sum(after.values()) == pytest.approx(1.0)
    assert before["coffeemachine_1"] > before["countertop_1"]  # where mugs usually are...
    assert after["coffeemachine_1"] < 0.05 < after["countertop_1"]  # ...but not in this task
    heat = parse_goal(translate("heat some mug and put it in coffeemachine."))
    sampler.start_episode(world, heat)  # a new episode forgets the last goal
    assert sampler.marginals(world.beliefs())["mug_h1"]["coffeemachine_1"] > 0.3
