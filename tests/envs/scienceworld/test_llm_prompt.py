"""ScienceWorld's LLM goal prompt: train sentences only, each with the offline goal, all valid."""

from __future__ import annotations

from llmdp.envs.scienceworld import ENVIRONMENT
from llmdp.envs.scienceworld.games import parse_name
from llmdp.envs.scienceworld.llm_prompt import train_tasks
from llmdp.pddl.goal import parse_goal


def test_the_examples_are_train_sentences_with_goals_the_domain_accepts() -> None:
    prompt = ENVIRONMENT.goal_prompt()
    assert len(prompt.few_shot) >= 4
    sentences = {sentence: game for game, sentence in train_tasks().items()}
    for sentence, goal in prompt.few_shot:
        variation = parse_name(sentences[sentence])
        assert variation.index in variation.task.fold("train")
        assert goal == ENVIRONMENT.offline_goal(sentence)
        parse_goal(goal, ENVIRONMENT.domain)
    assert "wrong focus" in prompt.instructions
