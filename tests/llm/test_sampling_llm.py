"""LLM belief ranking through the real client: prompts, lenient parsing, hallucinations, tokens."""

from __future__ import annotations

import random

import pytest

from llmdp.llm.cache import CachedChatClient, ResponseCache
from llmdp.llm.client import ChatClient, RetryPolicy
from llmdp.sampling.llm import choose_values, parse_list, rank_candidates
from tests.support.openai_server import count_tokens, prompt_tokens

FACTS = "(isReceptacle cabinet_1)\n(isReceptacle countertop_1)\n(atReceptacleLocation drawer_2)"
OPTIONS = ["cabinet_1", "cabinet_10", "countertop_1", "drawer_2", "fridge_1"]


@pytest.fixture
def client(openai_server) -> ChatClient:
    return ChatClient(
        "scripted", openai_server.url, "sk-test", retry=RetryPolicy(1, 0.01), sleep=lambda _: None
    )


def rank(client, top_n=3, seed=0):
    return rank_candidates(
        client, FACTS, "inReceptacle", "mug_1", OPTIONS, top_n, rng=random.Random(seed)
    )


def test_valid_ranking_and_the_question_asked(openai_server, client):
    openai_server.push('["fridge_1", "countertop_1", "cabinet_10"]')
    ranking = rank(client)
    assert ranking.values == ("fridge_1", "countertop_1", "cabinet_10")
    assert (ranking.hallucinated, ranking.filled, ranking.cached) == (0, 0, False)
    (request,) = openai_server.chat_requests
    system, user = request.messages
    assert FACTS in system["content"]
    assert "(inReceptacle mug_1 ?x)" in user["content"]
    assert "Options for ?x: " + " ".join(OPTIONS) in user["content"]
    assert "3 likeliest" in user["content"]
    assert request.params["temperature"] == 0.0
    assert ranking.prompt_tokens == prompt_tokens(request.messages)
    assert ranking.completion_tokens == count_tokens('["fridge_1", "countertop_1", "cabinet_10"]')


def test_hallucinated_values_are_replaced_and_counted(openai_server, client):
    openai_server.push("['countertop_1', 'kitchen_table_1', 'cabinet_1']")
    ranking = rank(client)
    assert ranking.hallucinated == 1 and ranking.filled == 0
    assert ranking.values[0] == "countertop_1" and ranking.values[2] == "cabinet_1"
    assert ranking.values[1] in OPTIONS and len(set(ranking.values)) == 3


def test_garbage_answer_is_filled_from_the_options(openai_server, client):
    openai_server.push("I am sorry, as an AI I cannot see the room.")
    ranking = rank(client)
    assert len(ranking.values) == 3 and set(ranking.values) <= set(OPTIONS)
    assert (ranking.hallucinated, ranking.filled) == (0, 3)  # no list at all: nothing named
    assert ranking.answer.startswith("I am sorry")


def test_short_and_repetitive_answers_are_topped_up(openai_server, client):
    openai_server.push('["drawer_2", "drawer_2"]')
    ranking = rank(client)
    assert ranking.values[0] == "drawer_2" and ranking.filled == 2
    assert len(set(ranking.values)) == 3


def test_top_n_is_capped_by_the_options(openai_server, client):
    openai_server.push('["b", "a"]')
    ranking = rank_candidates(client, FACTS, "inReceptacle", "mug_1", ["a", "b"], 5)
    assert ranking.values == ("b", "a")
    assert "2 likeliest" in openai_server.chat_requests[0].messages[1]["content"]
    assert rank_candidates(client, FACTS, "inReceptacle", "mug_1", [], 3).values == ()
    assert len(openai_server.chat_requests) == 1  # no options: no call


def test_replacements_follow_the_rng(openai_server, client):
    openai_server.handler = lambda messages: '["nowhere", "nowhere_else", "void"]'
    assert rank(client, seed=7).values == rank(client, seed=7).values


def test_a_repeated_query_comes_from_the_cache(openai_server, client, tmp_path):
    openai_server.push('["cabinet_1", "fridge_1", "drawer_2"]')
    cached = CachedChatClient(client, ResponseCache(tmp_path / "c.sqlite"))
    first, second = rank(cached), rank(cached)
    assert first.values == second.values and second.cached and second.tokens == 0
    assert len(openai_server.chat_requests) == 1


@pytest.mark.parametrize(
    "answer, items",
    [
        ('["cabinet_1", "drawer_2"]', ["cabinet_1", "drawer_2"]),
        ("['cabinet 10', 'Drawer 2']", ["cabinet 10", "Drawer 2"]),
        ('```json\n["countertop_1",\n "cabinet_1"]\n```', ["countertop_1", "cabinet_1"]),
        ("Likely: [cabinet_1, drawer_2, sofa_3].", ["cabinet_1", "drawer_2", "sofa_3"]),
        ("I would check drawer 2 first, then cabinet_10.", ["drawer_2", "cabinet_10"]),
        ("1. fridge_1\n2. cabinet_1", ["fridge_1", "cabinet_1"]),
        ("sofa_1, bed_2", ["sofa_1", "bed_2"]),
        ("Sorry, I cannot tell.", []),
        ("", []),
    ],
)
def test_parse_list(answer, items):
    assert parse_list(answer, OPTIONS) == items


def test_names_match_options_across_spellings():
    values, hallucinated, filled = choose_values(
        ["Cabinet 10", "drawer-2", "(fridge_1)"], OPTIONS, 3, random.Random(0)
    )
    assert (values, hallucinated, filled) == (["cabinet_10", "drawer_2", "fridge_1"], 0, 0)
