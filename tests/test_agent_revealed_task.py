"""The agent loop when the game reveals the task mid-episode: CookingWorld's recipe, read in the
cookbook, becomes the goal, the sampler starts again on it and the agent replans; a recipe the
language module gives no valid goal for ends the episode right there, saying why.

In-process on a real generated game (the "small" preset, a train seed shared with the other
tw-cooking tests), with the offline language module, the prior sampler, the expected-steps
selector and LAPKT in planner processes; where a failure is needed, it is put in front of the
real language module, as an LLM that gives up or writes a bad goal would.
"""

from __future__ import annotations

import random
from collections.abc import Iterator

import pytest

from llmdp.agent import LLMDPAgent
from llmdp.envs.tw_cooking import ENVIRONMENT
from llmdp.episode import EpisodeStart, LLMCall, StepRecord
from llmdp.errors import LLMError
from llmdp.language.base import GoalAnswer
from llmdp.language.offline import OfflineLanguage
from llmdp.pddl.goal import parse_goal
from llmdp.sampling.prior import PriorSampler
from llmdp.selection.expected import ExpectedStepsSelector
from tests.envs.tw_cooking.small_games import small_games

READ = "examine cookbook"


@pytest.fixture(scope="module")
def pool() -> Iterator[object]:
    from llmdp.planners.pool import PlannerPool

    with PlannerPool(workers=2, domain=ENVIRONMENT.domain.name) as p:
        yield p


@pytest.fixture(scope="module")
def game():
    return small_games()[0]


class Recipe:
    """The offline language module for the opening task; for the recipe (any later task) it
    answers as ``answer`` says: the offline goal at a token cost, a bad goal, or an error."""

    name = "recipe"

    def __init__(self, answer: str = "goal", prompt: int = 0, completion: int = 0) -> None:
        self.inner, self.answer = OfflineLanguage(ENVIRONMENT), answer
        self.prompt, self.completion, self.tasks = prompt, completion, []

    def goal(self, task: str) -> GoalAnswer:
        self.tasks.append(task)
        if len(self.tasks) == 1:
            return self.inner.goal(task)
        if self.answer == "error":
            raise LLMError("the endpoint gave up after 3 attempts")
        text = "(:goal (meal-eaten cookbook_1))" if self.answer == "bad" else \
            self.inner.goal(task).goal_text
        return GoalAnswer(text, self.prompt, self.completion)


class Starts(PriorSampler):
    """The prior sampler, keeping the (world, goal) of every episode start."""

    def start_episode(self, world, goal) -> None:
        self.starts = [*getattr(self, "starts", []), (world, goal)]
        super().start_episode(world, goal)


def play(pool, game, language, step_limit: int | None = None):
    sampler = Starts(ENVIRONMENT.location_prior())
    agent = LLMDPAgent(ENVIRONMENT, language, sampler, ExpectedStepsSelector(),
                       solve_all=lambda problems: pool.solve_all(problems, timeout=10.0), n=3)
    with ENVIRONMENT.make(game, step_limit=step_limit) as env:
        episode = agent.run(env, random.Random(1))
    return episode, sampler


def steps(episode) -> list[StepRecord]:
    return [r for r in episode.trace if isinstance(r, StepRecord)]


def test_the_recipe_read_becomes_the_goal_and_the_agent_replans_on_it(pool, game) -> None:
    language = Recipe(prompt=40, completion=9)
    episode, sampler = play(pool, game, language)
    assert episode.success and episode.error is None
    records = steps(episode)
    (read,) = [i for i, r in enumerate(records) if r.action == READ]
    recipe_goal = ENVIRONMENT.offline_goal(language.tasks[1])
    opening = episode.trace[0]
    assert isinstance(opening, EpisodeStart) and opening.goal != recipe_goal
    assert len(language.tasks) == 2 and "recipe" in language.tasks[1].lower()
    # the reading step records the new goal and what writing it cost; the episode keeps both
    assert records[read].goal == episode.goal == recipe_goal
    assert records[read].llm_calls == [LLMCall("goal", 40, 9)]
    assert (episode.prompt_tokens, episode.completion_tokens) == (40, 9)
    assert all(r.goal is None for i, r in enumerate(records) if i != read)
    # the sampler starts again, on the same world, with the recipe's goal; then a replan
    (first, second) = sampler.starts
    assert first[1] == parse_goal(opening.goal, ENVIRONMENT.domain)
    assert second[0] is first[0] and second[1] == parse_goal(recipe_goal, ENVIRONMENT.domain)
    assert records[read + 1].replanned
    assert [r.action for r in records[-2:]] == ["prepare meal", "eat meal"]


def test_an_offline_recipe_goal_records_no_llm_call(pool, game) -> None:
    episode, _ = play(pool, game, Recipe(), step_limit=12)
    (read,) = [r for r in steps(episode) if r.action == READ]
    assert read.goal and read.llm_calls is None
    assert (episode.prompt_tokens, episode.completion_tokens) == (0, 0)


def test_a_recipe_the_language_module_gives_up_on_ends_the_episode_there(pool, game) -> None:
    episode, sampler = play(pool, game, Recipe("error"))
    records = steps(episode)
    assert not episode.success and records[-1].action == READ
    assert episode.steps == len(records)
    assert episode.error == "goal: the endpoint gave up after 3 attempts"
    assert len(sampler.starts) == 1


def test_a_recipe_goal_the_validator_refuses_ends_the_episode_with_the_text(pool, game) -> None:
    bad = "(:goal (meal-eaten cookbook_1))"
    episode, sampler = play(pool, game, Recipe("bad", prompt=30, completion=6))
    records = steps(episode)
    assert not episode.success and records[-1].action == READ
    assert episode.error.startswith("goal: ") and episode.error.endswith(f"(goal text: {bad!r})")
    assert "meal-eaten" in episode.error
    # what the refused goal cost is counted, and the step shows the goal that was refused
    assert records[-1].goal == episode.goal == bad
    assert records[-1].llm_calls == [LLMCall("goal", 30, 6)]
    assert (episode.prompt_tokens, episode.completion_tokens) == (30, 6)
    assert len(sampler.starts) == 1
