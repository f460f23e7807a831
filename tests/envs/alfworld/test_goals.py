"""The offline translator on every task sentence of the data, the paper's examples, and refusals."""

from __future__ import annotations

from pathlib import Path

import pytest

from llmdp.envs.alfworld import ENVIRONMENT, vocabulary
from llmdp.envs.alfworld.goals import translate
from llmdp.errors import LLMDPError, TaskParseError
from llmdp.language.base import GoalAnswer, LanguageModel
from llmdp.language.offline import OfflineLanguage
from llmdp.pddl.model import And, Atom, Equals, Exists, Not
from tests.envs.alfworld.tasks import task_sentences
from tests.support.alfred import parse_goal

SPLIT_SIZES = {"train": 1185, "valid_train": 200, "valid_unseen": 134}
# Folder prefix -> the state predicate its goal must ask for (None: none).
STATE_OF = {
    "pick_and_place_simple": None,
    "pick_clean_then_place_in_recep": "isClean",
    "pick_heat_then_place_in_recep": "isHot",
    "pick_cool_then_place_in_recep": "isCool",
    "pick_two_obj_and_place": None,
    "look_at_obj_in_light": None,
}


def _atoms(formula) -> list[Atom]:
    if isinstance(formula, Atom):
        return [formula]
    if isinstance(formula, Exists):
        return _atoms(formula.body)
    if isinstance(formula, Not):
        return _atoms(formula.arg)
    if isinstance(formula, And):
        return [a for p in formula.parts for a in _atoms(p)]
    return []


@pytest.mark.parametrize("split", list(SPLIT_SIZES))
def test_every_task_sentence_translates_to_the_games_goal(games_root: Path, split: str) -> None:
    """Each game's folder names its task type, object and receptacle: the goal must match."""
    tasks = task_sentences(games_root, split)
    assert len(tasks) == SPLIT_SIZES[split]
    items, places = vocabulary.item_types(), vocabulary.receptacle_types()
    for folder, sentence in tasks.items():
        assert sentence.startswith("Your task is to: ")
        goal = parse_goal(translate(sentence))
        kind, obj, _, place = folder.split("/")[1].split("-")[:4]
        obj, place = obj.lower(), place.lower()
        predicates = {a.predicate for a in _atoms(goal.formula)}
        assert set(goal.required_items()) <= items and goal.receptacle_types() <= places
        if kind == "look_at_obj_in_light":
            assert goal.required_items() == {obj: 1, place: 1}, (folder, sentence)
            assert place in vocabulary.light_types()
            assert predicates == {"examined", "holds"}
            continue
        copies = 2 if kind == "pick_two_obj_and_place" else 1
        assert goal.required_items() == {obj: copies}, (folder, sentence)
        assert goal.receptacle_types() == {place}, (folder, sentence)
        want = {"inReceptacle"} | ({STATE_OF[kind]} if STATE_OF[kind] else set())
        assert predicates == want, (folder, sentence)


def test_the_papers_few_shot_examples() -> None:
    assert parse_goal(translate("Your task is to: put a clean plate in microwave.")) == parse_goal(
        "(:goal (exists (?t - plate ?r - microwave) (and (inReceptacle ?t ?r) (isClean ?t))))"
    )
    assert parse_goal(
        translate('Your task is to: examine an alarmclock with the desklamp",')
    ) == parse_goal(
        "(:goal (exists (?t - alarmclock ?l - desklamp) (and (examined ?t ?l) (holds ?t))))"
    )
    two = parse_goal(translate("Your task is to: put two cellphone in bed"))
    assert two == parse_goal(
        "(:goal (exists (?t1 - cellphone ?t2 - cellphone ?r - bed) (and (inReceptacle ?t1 ?r) "
        "(inReceptacle ?t2 ?r) (not (= ?t1 ?t2)))))"
    )
    assert Equals("?t1", "?t2") in [p.arg for p in two.formula.body.parts if isinstance(p, Not)]


@pytest.mark.parametrize(
    ("sentence", "goal"),
    [
        (
            "put some spraybottle on toilet.",
            "(exists (?t - spraybottle ?r - toilet) (inReceptacle ?t ?r))",
        ),
        (
            "heat some egg and put it in garbagecan.",
            "(exists (?t - egg ?r - garbagecan) (and (inReceptacle ?t ?r) (isHot ?t)))",
        ),
        (
            "put a cool tomato in microwave.",
            "(exists (?t - tomato ?r - microwave) (and (inReceptacle ?t ?r) (isCool ?t)))",
        ),
        (
            "cool some pot and put it in countertop.",
            "(exists (?t - pot ?r - countertop) (and (inReceptacle ?t ?r) (isCool ?t)))",
        ),
        (
            "put a hot apple in fridge.",
            "(exists (?t - apple ?r - fridge) (and (inReceptacle ?t ?r) (isHot ?t)))",
        ),
        (
            "clean some kettle and put it in cabinet.",
            "(exists (?t - kettle ?r - cabinet) (and (inReceptacle ?t ?r) (isClean ?t)))",
        ),
        (
            "look at cd under the desklamp.",
            "(exists (?t - cd ?l - desklamp) (and (examined ?t ?l) (holds ?t)))",
        ),
        (
            "find two keychain and put them in ottoman.",
            "(exists (?t1 - keychain ?t2 - keychain ?r - ottoman) (and (inReceptacle ?t1 ?r) "
            "(inReceptacle ?t2 ?r) (not (= ?t1 ?t2))))",
        ),
        # Loose spellings a person might type: case, no prefix, spaces in a class, a plural.
        (
            "  PUT A MUG IN THE Coffee Machine  ",
            "(exists (?t - mug ?r - coffeemachine) (inReceptacle ?t ?r))",
        ),
        (
            "put two pencils in drawer",
            "(exists (?t1 - pencil ?t2 - pencil ?r - drawer) (and "
            "(inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r) (not (= ?t1 ?t2))))",
        ),
    ],
)
def test_each_phrasing(sentence: str, goal: str) -> None:
    assert parse_goal(translate(sentence)) == parse_goal(goal)


@pytest.mark.parametrize(
    "sentence",
    [
        "",
        "   ",
        "Your task is to: ",
        "dance with the fridge",
        "put a unicorn in fridge.",
        "put a fridge in mug.",
        "examine the mug with the fridge.",
        "put a mug in the toaster and dance",
        "heat some mug",
        "put three mug in cabinet.",
    ],
)
def test_unreadable_sentences_are_refused_with_the_way_out(sentence: str) -> None:
    with pytest.raises(TaskParseError, match="--language llm") as caught:
        OfflineLanguage(ENVIRONMENT).goal(sentence)
    assert isinstance(caught.value, LLMDPError)


def test_a_near_miss_class_gets_a_suggestion() -> None:
    with pytest.raises(TaskParseError, match="did you mean alarmclock"):
        translate("put a alarmclok in desk.")


def test_offline_language_is_a_language_model_at_no_token_cost() -> None:
    language = OfflineLanguage(ENVIRONMENT)
    assert isinstance(language, LanguageModel) and language.name == "offline"
    assert "stand-in" in language.description
    answer = language.goal("put a mug in desk.")
    assert isinstance(answer, GoalAnswer)
    assert (answer.prompt_tokens, answer.completion_tokens, answer.tokens) == (0, 0, 0)
    assert answer.goal_text.startswith("(:goal")
