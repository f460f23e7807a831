"""`LLMSampler` on the real client: one ranking per object and episode, reused; the paper's mode."""

from __future__ import annotations

import json
import random

import pytest

from llmdp.envs.alfworld.world import WorldState
from llmdp.llm.cache import CachedChatClient, ResponseCache
from llmdp.llm.client import ChatClient, RetryPolicy
from llmdp.registry import SAMPLERS
from llmdp.sampling.llm import NOTHING_KNOWN, LLMSampler, known_facts
from tests.support.openai_server import count_tokens, prompt_tokens

ROOM = ("cabinet 1", "cabinet 2", "cabinet 3", "countertop 1", "drawer 1", "drawer 2",
        "fridge 1", "shelf 1", "sinkbasin 1")
RANKING = ["fridge_1", "drawer_2", "cabinet_3", "shelf_1", "countertop_1", "cabinet_1"]


@pytest.fixture
def client(openai_server) -> ChatClient:
    return ChatClient("scripted", openai_server.url, "sk-test", retry=RetryPolicy(0),
                      sleep=lambda _: None)


def drained(sampler: LLMSampler) -> list[dict]:
    """The sampler's LLM calls as their trace records."""
    return [call.to_dict() for call in sampler.drain_calls()]


def world_needing(**needs: int) -> WorldState:
    return WorldState(ROOM, needs)


def start(sampler: LLMSampler, **needs: int) -> WorldState:
    world = world_needing(**needs)
    sampler.start_episode(world, None)
    return world


def look_into(world: WorldState, receptacle: str) -> None:
    """The agent arrives at ``receptacle`` (a name like "cabinet 3") and sees it is empty."""
    assert world.observe(f"You arrive at {receptacle}. On the {receptacle}, you see nothing.")


def sample(sampler: LLMSampler, world: WorldState, n: int = 3, seed: int = 0):
    return sampler.sample(world.beliefs(), n, random.Random(seed))


def test_one_ranking_per_object_is_reused_as_candidates_are_ruled_out(openai_server, client):
    openai_server.push(json.dumps(RANKING))
    sampler = LLMSampler(client)
    world = start(sampler, mug=1)
    assert sample(sampler, world) == [{"mug_h1": r} for r in RANKING[:3]]
    (call,) = drained(sampler)
    (request,) = openai_server.chat_requests
    assert call["purpose"] == "belief" and call["object"] == "mug"
    assert call["prompt_tokens"] == prompt_tokens(request.messages)
    assert call["completion_tokens"] == count_tokens(json.dumps(RANKING))
    assert (call["cached"], call["hallucinated"], call["values"]) == (False, 0, RANKING)
    user = request.messages[-1]["content"]
    assert "(inReceptacle mug ?x)" in user and "6 likeliest" in user  # two replans' worth
    assert NOTHING_KNOWN in request.messages[0]["content"]

    look_into(world, "drawer 2")  # the second choice is ruled out: the rest move up
    assert sample(sampler, world) == [{"mug_h1": r} for r in ("fridge_1", "cabinet_3", "shelf_1")]
    for name in ("fridge 1", "cabinet 3", "shelf 1", "countertop 1", "cabinet 1"):
        look_into(world, name)
    worlds = sample(sampler, world)  # ranking used up: the other candidates, at random
    assert {w["mug_h1"] for w in worlds} <= {"cabinet_2", "drawer_1", "sinkbasin_1"}
    assert len(worlds) == 3
    assert drained(sampler) == [] and len(openai_server.chat_requests) == 1


def test_copies_of_a_class_share_one_question_and_classes_combine(openai_server, client):
    lamps = ["shelf_1", "countertop_1", "cabinet_1", "drawer_1", "fridge_1", "sinkbasin_1"]
    openai_server.handler = (
        lambda messages: json.dumps(lamps if "desklamp" in messages[-1]["content"] else RANKING))
    sampler = LLMSampler(client)
    world = start(sampler, pen=2, desklamp=1)
    worlds = sample(sampler, world)
    assert worlds == [
        {"desklamp_h1": lamps[i], "pen_h1": RANKING[i], "pen_h2": RANKING[i]} for i in range(3)
    ]
    assert sorted(c["object"] for c in drained(sampler)) == ["desklamp", "pen"]
    assert len(openai_server.chat_requests) == 2


def test_hallucinated_values_are_replaced_and_counted(openai_server, client):
    openai_server.push('["garage_1", "fridge_1", "the attic", "drawer_2"]')
    sampler = LLMSampler(client, ranking_size=4)
    world = start(sampler, mug=1)
    worlds = sample(sampler, world)
    (call,) = drained(sampler)
    assert call["hallucinated"] == 2 and len(set(call["values"])) == 4
    assert call["values"][1] == "fridge_1" and call["values"][3] == "drawer_2"
    assert all(w["mug_h1"] in world.beliefs()["mug_h1"] for w in worlds)


def test_resample_every_replan_asks_each_time_with_what_is_known(openai_server, client):
    openai_server.handler = lambda messages: json.dumps(RANKING[:3])
    sampler = LLMSampler(client, resample_every_replan=True)
    world = start(sampler, mug=1, pen=2)
    sample(sampler, world)
    assert len(drained(sampler)) == 2  # mug, pen (its two copies share the question)
    assert world.observe("You arrive at cabinet 3. On the cabinet 3, you see a pen 1.")
    sample(sampler, world)
    calls = drained(sampler)
    assert [c["object"] for c in calls] == ["mug", "pen"]
    requests = openai_server.chat_requests
    assert len(requests) == 4
    assert "3 likeliest" in requests[-1].messages[-1]["content"]  # the paper's top-N
    facts = requests[-1].messages[0]["content"]
    assert "(atReceptacleLocation cabinet_3)" in facts and "(inReceptacle pen_1 cabinet_3)" in facts
    assert "cabinet_3" not in requests[-1].messages[-1]["content"]  # ruled out: no option


def test_a_new_episode_asks_again_and_a_repeat_comes_from_the_cache(openai_server, client,
                                                                    tmp_path):
    openai_server.handler = lambda messages: json.dumps(RANKING)
    sampler = LLMSampler(CachedChatClient(client, ResponseCache(tmp_path / "c.sqlite")))
    first = sample(sampler, start(sampler, mug=1))
    assert [c["cached"] for c in drained(sampler)] == [False]
    again = sample(sampler, start(sampler, mug=1))
    (call,) = drained(sampler)
    assert again == first and call["cached"] and call["prompt_tokens"] == 0
    assert len(openai_server.chat_requests) == 1


def test_a_replan_that_learned_nothing_tries_other_places(openai_server, client):
    openai_server.push(json.dumps(RANKING))
    sampler = LLMSampler(client)
    world = start(sampler, desklamp=1)
    # Standing at the closed fridge: a plan may "use" a lamp assumed inside without opening it.
    assert world.observe("You arrive at fridge 1. The fridge 1 is closed.")
    assert sample(sampler, world)[0] == {"desklamp_h1": "fridge_1"}
    # The step did nothing and nothing was learned: the fridge goes to the back of the order.
    assert sample(sampler, world) == [{"desklamp_h1": r} for r in RANKING[1:4]]
    look_into(world, "drawer 2")  # progress again: the order stays as it is now
    assert sample(sampler, world) == [{"desklamp_h1": r} for r in RANKING[2:5]]


def test_walking_back_and_forth_without_learning_moves_on(openai_server, client):
    ranking = ["drawer_1", "drawer_2", "cabinet_3", "shelf_1", "countertop_1", "fridge_1"]
    openai_server.push(json.dumps(ranking))
    sampler = LLMSampler(client)
    world = start(sampler, mug=1)

    def at(name: str) -> list:
        world.observe(f"You arrive at {name}. The {name} is closed.")
        return [w["mug_h1"] for w in sample(sampler, world)]

    assert at("drawer 1") == at("drawer 2") == ranking[:3]
    # Back at drawer 1 knowing nothing more: the worlds offered there led nowhere.
    assert at("drawer 1") == ranking[1:4]
    assert at("drawer 2") == ranking[2:5]


def test_nothing_to_place_and_the_registry(openai_server, client):
    sampler = SAMPLERS.get("llm")(client)
    assert isinstance(sampler, LLMSampler) and sampler.name == "llm"
    world = start(sampler)
    assert sampler.sample(world.beliefs(), 3, random.Random(0)) == [{}]
    assert drained(sampler) == [] and openai_server.chat_requests == []
    assert known_facts(None) == NOTHING_KNOWN
