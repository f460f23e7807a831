"""`--language llm` on the real client: the prompt, valid goals, one correction, then failure."""

from __future__ import annotations

import pytest

from llmdp.envs.alfworld import ENVIRONMENT
from llmdp.envs.alfworld.goals import FEW_SHOT, TASK_PREFIX
from llmdp.errors import GoalError, LLMError
from llmdp.language.llm import (
    LLMLanguage,
    domain_predicates,
    extract_goal,
    goal_messages,
    task_line,
)
from llmdp.llm.cache import CachedChatClient, ResponseCache
from llmdp.llm.client import ChatClient, RetryPolicy
from tests.support.alfred import DOMAIN, parse_goal
from tests.support.openai_server import Reply, count_tokens, prompt_tokens

PROMPT = ENVIRONMENT.goal_prompt()

TASK = "put a clean plate in microwave."
GOOD = (
    "(:goal\n  (exists (?t - plate ?r - microwave)\n"
    "    (and (inReceptacle ?t ?r)\n         (isClean ?t))))"
)
# The paper's known failure (its appendix): a mug treated as a receptacle.
PAPER_FAILURE = (
    "(:goal (exists (?m - mug ?c - coffeemachine)"
    " (and (isReceptacle ?m) (isHot ?m) (inReceptacle ?m ?c))))"
)
HOT_MUG = "(:goal (exists (?m - mug ?c - coffeemachine) (and (isHot ?m) (inReceptacle ?m ?c))))"


def standin_validator(text: str) -> None:
    """A small stand-in for llmdp.pddl.goal.parse_goal, for the retry logic only.

    It knows just enough to reject the paper's failure and non-goals; the tests marked
    ``real_validator`` check the same flows with the real parser.
    """
    if not text.startswith("(:goal"):
        raise GoalError(f"expected a (:goal ...) expression, got {text[:30]!r}")
    if text.count("(") != text.count(")"):
        raise GoalError("unbalanced parentheses")
    if "(isReceptacle ?m)" in text:
        raise GoalError("isReceptacle expects a receptacle, but ?m is a mug (an item)")


def language(client, **kw) -> LLMLanguage:
    """`--language llm` on ALFWorld's prompt and domain."""
    return LLMLanguage(client, PROMPT, DOMAIN, **kw)


@pytest.fixture
def client(openai_server) -> ChatClient:
    return ChatClient(
        "scripted", openai_server.url, "sk-test", retry=RetryPolicy(1, 0.01), sleep=lambda _: None
    )


def test_prompt_follows_the_paper_design():
    messages = goal_messages(TASK, PROMPT, DOMAIN)
    assert [m["role"] for m in messages] == ["system"] + ["user", "assistant"] * 3 + ["user"]
    system = messages[0]["content"]
    assert "(inReceptacle ?o - item ?r - receptacle)" in system and "(isClean" in system
    assert "handEmpty" not in system  # internal to the planner side, never in goals
    assert messages[-1]["content"] == "Your task is to: put a clean plate in microwave."
    assert [m["content"] for m in messages[1:-1:2]] == [q for q, _ in FEW_SHOT]
    block = domain_predicates(DOMAIN)
    assert block.startswith("(:predicates") and block.endswith(")")
    assert system.endswith(f"(define (domain alfred)\n{block})")


def test_task_line_normalises_the_sentence():
    assert (
        task_line("Your task is to:  put a mug in cabinet.", TASK_PREFIX)
        == "Your task is to: put a mug in cabinet."
    )
    assert task_line(" put a  mug in cabinet. \n", TASK_PREFIX) == \
        "Your task is to: put a mug in cabinet."


def test_task_line_keeps_a_recipes_lines():
    recipe = "Ingredients:\n  red potato\n\n  pork chop\nDirections:\n  slice the red potato"
    assert task_line(recipe) == \
        "Ingredients:\nred potato\npork chop\nDirections:\nslice the red potato"


@pytest.mark.parametrize(
    "answer",
    [
        GOOD,
        f"```pddl\n{GOOD}\n```",
        f"Here is the goal:\n{GOOD}\nLet me know if you need more.",
    ],
)
def test_extract_goal(answer):
    assert extract_goal(answer) == GOOD


def test_extract_goal_keeps_an_unbalanced_rest_for_the_validator():
    assert extract_goal("(:goal (exists (?t - mug)") == "(:goal (exists (?t - mug)"
    assert extract_goal("no parentheses here") == "no parentheses here"


def test_a_correct_goal_in_one_call(openai_server, client):
    openai_server.push(GOOD)
    answer = language(client, validate=standin_validator).goal(TASK)
    assert answer.goal_text == GOOD
    (request,) = openai_server.chat_requests
    assert answer.prompt_tokens == prompt_tokens(request.messages)
    assert answer.completion_tokens == count_tokens(GOOD)
    assert request.params["temperature"] == 0.0


def test_an_invalid_goal_is_sent_back_once_with_the_reason(openai_server, client):
    openai_server.push(PAPER_FAILURE, HOT_MUG)
    writer = language(client, validate=standin_validator)
    answer = writer.goal("heat some mug and put it in coffeemachine.")
    assert answer.goal_text == HOT_MUG
    first, second = openai_server.chat_requests
    assert second.messages[: len(first.messages)] == first.messages
    assert second.messages[-2] == {"role": "assistant", "content": PAPER_FAILURE}
    assert "isReceptacle expects a receptacle" in second.messages[-1]["content"]
    assert answer.prompt_tokens == prompt_tokens(first.messages) + prompt_tokens(second.messages)
    assert answer.completion_tokens == count_tokens(PAPER_FAILURE) + count_tokens(HOT_MUG)
    assert len(writer.last_completions) == 2


def test_invalid_twice_is_a_goal_error_with_the_reason(openai_server, client):
    openai_server.push("Sure! The robot should heat the mug.", PAPER_FAILURE)
    with pytest.raises(GoalError) as caught:
        language(client, validate=standin_validator).goal(
            "heat some mug and put it in coffeemachine."
        )
    message = str(caught.value)
    assert "even after one correction" in message
    assert "isReceptacle expects a receptacle" in message and "Fix:" in message
    assert len(openai_server.chat_requests) == 2
    assert "expected a (:goal" in openai_server.chat_requests[1].messages[-1]["content"]


def test_endpoint_failure_is_an_llm_error_not_a_goal_error(openai_server, client):
    openai_server.handler = lambda messages: Reply.error(503, "overloaded")
    with pytest.raises(LLMError, match="HTTP 503"):
        language(client, validate=standin_validator).goal(TASK)


def test_the_same_task_again_is_served_by_the_cache(openai_server, client, tmp_path):
    openai_server.push(GOOD)
    writer = language(
        CachedChatClient(client, ResponseCache(tmp_path / "c.sqlite")), validate=standin_validator
    )
    writer.goal(TASK)
    again = writer.goal(TASK)
    assert again.goal_text == GOOD and again.prompt_tokens == again.completion_tokens == 0
    assert len(openai_server.chat_requests) == 1


# -- with the real validator ----------------------------------------------------------------


def test_few_shot_answers_pass_the_real_validator():
    for _, answer in FEW_SHOT:
        parse_goal(answer)


def test_the_real_validator_drives_the_correction(openai_server, client):
    openai_server.push(PAPER_FAILURE, HOT_MUG)
    answer = language(client, validate=parse_goal).goal(
        "heat some mug and put it in coffeemachine."
    )
    assert answer.goal_text == HOT_MUG
    assert len(openai_server.chat_requests) == 2
    assert "That goal is invalid:" in openai_server.chat_requests[1].messages[-1]["content"]


def test_the_default_validator_is_the_real_one(openai_server, client):
    openai_server.push(PAPER_FAILURE, PAPER_FAILURE)
    with pytest.raises(GoalError, match="isReceptacle"):
        language(client).goal(TASK)
    openai_server.push(GOOD)
    assert language(client).goal(TASK).goal_text == GOOD


def test_build_llm_language_from_config_and_env(openai_server, tmp_path, monkeypatch):
    from rich.console import Console

    from llmdp.config import RunConfig
    from llmdp.errors import ConfigError
    from llmdp.parts import Parts

    def build(config: RunConfig, console=None) -> LLMLanguage:
        return LLMLanguage.build(Parts(config, ENVIRONMENT, console))

    monkeypatch.delenv("OPENAI_BASE_URL", raising=False)
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    config = RunConfig(model="scripted", cache=str(tmp_path / "c.sqlite"))
    with pytest.raises(ConfigError, match="OPENAI_BASE_URL"):
        build(config)
    monkeypatch.setenv("OPENAI_BASE_URL", openai_server.url)
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test-SECRET123")
    console = Console(record=True, width=200, soft_wrap=True)
    writer = build(config, console)
    shown = console.export_text()
    assert openai_server.url in shown and str(tmp_path / "c.sqlite") in shown
    assert "SECRET123" not in shown
    openai_server.push(GOOD)
    assert writer.goal(TASK).goal_text == GOOD
    assert writer.goal(TASK).prompt_tokens == 0  # cached by default at temperature 0
    no_cache = build(RunConfig(model="scripted", no_cache=True))
    assert not hasattr(no_cache.client, "cache")


def test_an_answer_longer_than_the_token_counter_takes_is_a_goal_error_with_a_reason(
        openai_server, client):
    """A 1.2-million-character answer without usage counts: its tokens are estimated (no
    ValueError from the offline counter) and the goal is refused for its length."""
    openai_server.push(Reply(text="(" * 1_200_000, usage=False), Reply(text="x" * 1_200_000,
                                                                       usage=False))
    with pytest.raises(GoalError) as caught:
        language(client).goal(TASK)
    assert "characters long, over the" in str(caught.value)
    assert caught.value.completion_tokens > 0
