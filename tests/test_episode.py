"""An episode's LLM totals are the sum of the calls on its trace records, counted in one place."""

from __future__ import annotations

from llmdp.episode import Episode, EpisodeStart, LLMCall, Pending, StepRecord


def test_calls_go_on_their_record_and_into_the_totals() -> None:
    episode = Episode()
    start, step, pending = EpisodeStart(), StepRecord(step=1), Pending()
    goal = LLMCall("goal", 100, 20, detail={"repairs": 1}, reasoning_tokens=5)
    belief = LLMCall("belief", 50, 7, reasoning_tokens=3)
    episode.add_calls(start, [goal])
    episode.add_calls(step, [belief, belief])
    episode.add_calls(pending, [belief])
    episode.add_calls(step, [])
    assert start.llm_calls == [goal] and step.llm_calls == [belief, belief]
    assert pending.llm_calls == [belief]
    records = [start, step, pending]
    calls = [c for r in records for c in r.llm_calls or []]
    assert episode.prompt_tokens == sum(c.prompt_tokens for c in calls) == 250
    assert episode.completion_tokens == sum(c.completion_tokens for c in calls) == 41
    assert episode.reasoning_tokens == 14 and episode.goal_repairs == 1
    assert episode.llm_tokens == 291


def test_no_calls_leave_the_record_without_any() -> None:
    episode, step = Episode(), StepRecord(step=1)
    episode.add_calls(step, [])
    assert step.llm_calls is None and "llm_calls" not in step.to_dict()
    assert episode.llm_tokens == 0


def test_an_episode_keeps_the_best_score_it_reached_beside_the_last() -> None:
    from llmdp.envs.contract import Step

    def step(n: int, info: dict) -> Step:
        return Step("", False, False, (), n, {"max_score": 100, **info})

    episode = Episode()
    for n, info in enumerate([{"score": 40}, {"score": 75}, {"score": 20}], 1):
        episode.record_step(step(n, info))
    assert (episode.steps, episode.score, episode.best_score) == (3, 20.0, 75.0)
    episode.record_step(step(4, {"score": -100, "best_score": 90}))  # the game says its best
    assert (episode.score, episode.best_score) == (-100.0, 90.0)
    unscored = Episode()
    unscored.record_step(Step("", False, False, (), 1, {}))
    assert unscored.score is None and unscored.best_score is None


def test_an_episode_that_never_steps_keeps_the_games_starting_score() -> None:
    from llmdp.envs.contract import Reset

    episode = Episode()
    episode.record_start(Reset("", "", (), {"score": 0, "max_score": 100}))
    assert (episode.score, episode.best_score) == (0.0, 0.0)
    unscored = Episode()
    unscored.record_start(Reset("", "", (), {}))
    assert unscored.score is None and unscored.best_score is None
