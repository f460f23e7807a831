"""ReAct episodes on real ALFWorld games, with the real client against the scripted server."""

from __future__ import annotations

import re
from contextlib import ExitStack

import pytest

from llmdp.baselines.react import (
    ADMISSIBLE_PREFIX,
    DEFAULT_MAX_ANSWER_TOKENS,
    FORMAT_REMINDER,
    SYSTEM_PROMPT,
    ReactAgent,
    react_agent,
)
from llmdp.config import RunConfig
from llmdp.envs.alfworld import ENVIRONMENT
from llmdp.envs.alfworld.engine import AlfworldEnv
from llmdp.envs.alfworld.games import TASK_PREFIXES
from llmdp.envs.alfworld.react_examples import THINK_REPLY, load_examples, opening
from llmdp.episode import Episode
from llmdp.errors import ConfigError
from llmdp.llm.usage import count_message_tokens
from llmdp.parts import Parts
from tests.support.openai_server import Reply

TASK_TYPES = sorted(set(TASK_PREFIXES.values()))
_MOVE = re.compile(r"^move (\w+ \d+) to (\w+ \d+)$")


def chat_spelling(command: str, task_type: str) -> str:
    """How a chat model tends to write the put: the paper's "in"/"on" instead of the game's own."""
    match = _MOVE.match(command)
    if not match:
        return command
    preposition = "on" if task_type in ("put", "examine", "heat") else "in"
    return f"put {match.group(1)} {preposition} {match.group(2)}"


@pytest.mark.parametrize("task_type", TASK_TYPES)
def test_walkthrough_with_thoughts_wins(task_type, games, client, openai_server):
    game = games[task_type]
    with AlfworldEnv(game) as env:
        walkthrough = env.walkthrough
        for command in walkthrough:
            openai_server.push(f"> think: Next I need to {command}.",
                               f"> {chat_spelling(command, task_type)}")
        episode = ReactAgent(client, ENVIRONMENT).run(env, None)

    assert isinstance(episode, Episode)
    assert episode.success and episode.error is None
    assert episode.steps == len(walkthrough)  # thoughts are not steps
    # Tokens are the server's own usage, call by call.
    assert episode.prompt_tokens == openai_server.reported_prompt_tokens
    assert episode.completion_tokens == openai_server.reported_completion_tokens

    head, *steps = episode.trace_dicts()
    assert head["kind"] == "episode" and head["task"] and head["scene"]
    assert head["think_steps"] == len(walkthrough) and head["invalid_answers"] == 0
    assert [s["kind"] for s in steps] == ["step"] * len(walkthrough)
    assert [s["step"] for s in steps] == list(range(1, len(walkthrough) + 1))
    assert [s["action"] for s in steps] == list(walkthrough)  # the game's own put spelling
    for step, command in zip(steps, walkthrough, strict=True):
        assert step["thought"] == f"Next I need to {command}."
        assert [c["purpose"] for c in step["llm_calls"]] == ["think", "act"]
        assert all(c["cached"] is False for c in step["llm_calls"])
    assert sum(c["prompt_tokens"] for s in steps for c in s["llm_calls"]) == episode.prompt_tokens

    # The prompt: the paper's system message, the two examples of this task type, the episode.
    requests = openai_server.chat_requests
    assert len(requests) == 2 * len(walkthrough)
    first = requests[0].messages
    assert first[0] == {"role": "system", "content": SYSTEM_PROMPT}
    openings = [m["content"] for m in first
                if m["role"] == "user" and "Your task is to" in m["content"]]
    examples = load_examples()[task_type]
    assert openings[:2] == [opening(e.scene, e.task) for e in examples]
    assert openings[2] == opening(head["scene"], head["task"])
    assert first[-1]["content"] == openings[2]
    assert head["react_examples"] == [e.game for e in examples]
    # A thought is answered "OK." without a game step; an action by the game's observation.
    second = requests[1].messages
    assert second[-2:] == [
        {"role": "assistant", "content": f"> think: Next I need to {walkthrough[0]}."},
        {"role": "user", "content": THINK_REPLY},
    ]
    third = requests[2].messages
    assert third[-2] == {"role": "assistant", "content": f"> {walkthrough[0]}"}
    assert third[-1] == {"role": "user", "content": steps[0]["observation"]}


def test_step_limit_loses(games, client, openai_server):
    openai_server.handler = lambda messages: "> look"
    with AlfworldEnv(games["put"], step_limit=3) as env:
        episode = ReactAgent(client, ENVIRONMENT).run(env, None)
    assert not episode.success
    assert episode.steps == 3
    assert episode.error == "step limit (3) reached"
    assert [s["action"] for s in episode.trace_dicts()[1:]] == ["look"] * 3
    assert len(openai_server.chat_requests) == 3


def test_apologies_are_counted_and_stop_the_episode(games, client, openai_server):
    openai_server.push(
        "> go to cabinet 1",  # any command is sent as written, even one that does nothing
        "Sorry, that was wrong.",
        "> go to drawer 1",  # an action ends the streak
        "I apologize for the confusion.",
        "> think: I should look elsewhere.",  # a thought does not
        "I apologize, I cannot find it.",
        "My apologies. Let me try again.",
    )
    with AlfworldEnv(games["put"]) as env:
        episode = ReactAgent(client, ENVIRONMENT, max_invalid=3).run(env, None)

    assert not episode.success
    assert episode.steps == 2
    assert "apologised" in episode.error and "3 answers in a row" in episode.error
    assert "4 in the episode" in episode.error
    head = episode.trace_dicts()[0]
    assert head["invalid_answers"] == 4 and head["apologies"] == 4 and head["think_steps"] == 1
    steps = [r for r in episode.trace_dicts() if r["kind"] == "step"]
    assert [s["action"] for s in steps] == ["go to cabinet 1", "go to drawer 1"]
    assert steps[1]["invalid"] == ["Sorry, that was wrong."]
    assert [c["purpose"] for c in steps[1]["llm_calls"]] == ["invalid", "act"]
    pending = episode.trace_dicts()[-1]  # what the model said after its last action
    assert pending["kind"] == "pending"
    assert pending["thought"] == "I should look elsewhere."
    assert len(pending["invalid"]) == 3
    assert [c["purpose"] for c in pending["llm_calls"]] == ["invalid", "think", "invalid",
                                                            "invalid"]
    # An invalid answer is not sent to the game: the model is reminded of the format.
    after = openai_server.chat_requests[2].messages
    assert after[-2:] == [{"role": "assistant", "content": "Sorry, that was wrong."},
                          {"role": "user", "content": FORMAT_REMINDER}]
    assert openai_server.pending == 0
    assert episode.prompt_tokens == openai_server.reported_prompt_tokens


def test_off_format_answers_stop_with_their_reason(games, client, openai_server):
    openai_server.handler = lambda messages: "The keychain is probably on the dresser."
    with AlfworldEnv(games["put"]) as env:
        episode = ReactAgent(client, ENVIRONMENT, max_invalid=2).run(env, None)
    assert episode.steps == 0 and not episode.success
    assert "answered off the action format" in episode.error
    assert len(openai_server.chat_requests) == 2


def test_endless_thinking_stops(games, client, openai_server):
    openai_server.handler = lambda messages: "> think: Hmm."
    with AlfworldEnv(games["examine"]) as env:
        episode = ReactAgent(client, ENVIRONMENT, max_thoughts=4).run(env, None)
    assert episode.steps == 0
    assert "thought 4 times in a row without acting" in episode.error
    assert episode.trace_dicts()[0]["think_steps"] == 4


def test_context_overflow_stops_with_a_reason(games, client, openai_server):
    openai_server.handler = lambda messages: "> look"
    with AlfworldEnv(games["heat"]) as env:
        start = env.reset()
        agent = ReactAgent(client, ENVIRONMENT)
        opening_tokens = count_message_tokens(
            agent.prompt("heat", start))
        # Room for the first answer only: after one action and its observation, no more.
        agent.max_context_tokens = opening_tokens + DEFAULT_MAX_ANSWER_TOKENS
        episode = agent.run(env, None)
    assert episode.steps == 1
    assert episode.error.startswith("context overflow:")
    assert f"over the limit of {agent.max_context_tokens}" in episode.error
    assert len(openai_server.chat_requests) == 1
    assert openai_server.reported_prompt_tokens == opening_tokens  # we count what is sent


def test_server_context_refusal_is_an_overflow(games, client, openai_server):
    openai_server.push("> look", Reply.error(
        400, "This model's maximum context length is 4097 tokens. However, you requested 5000."))
    with AlfworldEnv(games["cool"]) as env:
        episode = ReactAgent(client, ENVIRONMENT).run(env, None)
    assert episode.steps == 1
    assert episode.error.startswith("context overflow (refused by the server)")
    assert episode.prompt_tokens == openai_server.reported_prompt_tokens  # the first call's


def test_show_admissible_appends_the_games_commands(games, client, openai_server):
    openai_server.push("> look", "> inventory")
    with AlfworldEnv(games["clean"], step_limit=2) as env:
        episode = ReactAgent(client, ENVIRONMENT, show_admissible=True).run(env, None)
    assert episode.steps == 2
    first, second = (r.messages for r in openai_server.chat_requests)
    assert first[0]["content"].startswith(SYSTEM_PROMPT + "\n")
    start = first[-1]["content"]
    head = episode.trace_dicts()[0]
    assert start.startswith(opening(head["scene"], head["task"]))
    assert f"\n{ADMISSIBLE_PREFIX}go to " in start
    observation = second[-1]["content"]
    look = episode.trace_dicts()[1]["observation"]
    assert observation.startswith(look + "\n" + ADMISSIBLE_PREFIX)
    assert "look" in observation.split(ADMISSIBLE_PREFIX, 1)[1].split(", ")
    # The trace keeps the game's observation alone; the examples are shown as they are.
    assert ADMISSIBLE_PREFIX not in look
    assert not any(ADMISSIBLE_PREFIX in m["content"] for m in first[1:-1])


def built(config: RunConfig) -> ReactAgent:
    with ExitStack() as stack:
        return stack.enter_context(react_agent(Parts(config, ENVIRONMENT)))


def test_factory_builds_from_the_run_config(openai_server, monkeypatch):
    config = RunConfig(agent="react", model="scripted", base_url=openai_server.url,
                       no_cache=True, react_show_admissible=True, react_max_context=8000)
    agent = built(config)
    assert agent.show_admissible and agent.max_context_tokens == 8000
    assert agent.client.model == "scripted"
    plain = built(RunConfig(agent="react", model="scripted", base_url=openai_server.url,
                            no_cache=True))
    assert not plain.show_admissible  # off by default


def test_factory_without_an_endpoint_says_what_to_set(monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    monkeypatch.delenv("OPENAI_BASE_URL", raising=False)
    with pytest.raises(ConfigError, match="--agent react needs an LLM endpoint"):
        built(RunConfig(agent="react"))


def test_a_rerun_is_answered_from_the_cache(games, client, openai_server, tmp_path):
    # Temperature 0 and a fixed prompt: resuming a run costs no tokens for episodes seen before.
    from llmdp.llm.cache import CachedChatClient, ResponseCache

    # The answer depends on the whole conversation: the third request ends with the same
    # observation as the second (that of a look) but is answered otherwise, so a cache that
    # keyed on less than every message would replay "look" to it.
    opening: list[int] = []  # the first request's length: the prompt before any turn

    def by_turns(messages):
        opening.append(opening[0] if opening else len(messages))
        turns = (len(messages) - opening[0]) // 2
        return "> look" if turns < 2 else "> inventory"

    openai_server.handler = by_turns
    cached = CachedChatClient(client, ResponseCache(tmp_path / "responses.sqlite"))
    episodes = []
    for _ in range(2):
        with AlfworldEnv(games["puttwo"], step_limit=3) as env:
            episodes.append(ReactAgent(cached, ENVIRONMENT).run(env, None))
    first, again = episodes
    assert first.llm_tokens > 0 and again.llm_tokens == 0
    actions = [[s["action"] for s in e.trace_dicts()[1:]] for e in (first, again)]
    assert actions[0] == ["look", "look", "inventory"]
    assert actions[1] == actions[0]
    assert all(c["cached"] for s in again.trace_dicts()[1:] for c in s["llm_calls"])
    assert len(openai_server.chat_requests) == 3
