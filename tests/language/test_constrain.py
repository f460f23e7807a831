"""The goal language as a grammar and a schema: both from the domain, and a JSON answer written
back as the PDDL goal the validator reads."""

from __future__ import annotations

import json

from llmdp.envs.alfworld.goals import translate
from llmdp.language.constrain import goal_grammar, goal_schema, json_goal_text
from llmdp.registry import ENVIRONMENTS
from tests.support.alfred import DOMAIN, parse_goal
from tests.support.scripted_model import goal_json

TASKS = ("put a clean mug in coffeemachine.", "put two pencil in drawer.",
         "examine the alarmclock with the desklamp.")


def test_the_grammar_names_every_public_predicate_with_its_arity_and_the_types() -> None:
    grammar = goal_grammar(DOMAIN)
    assert grammar.startswith('root ::= "(:goal " formula ")"')
    assert '"(" "inReceptacle" " " term " " term ")"' in grammar
    assert '"(" "holds" " " term ")"' in grammar
    assert "handEmpty" not in grammar  # internal: never in a goal
    assert '"coffeemachine"' in grammar.splitlines()[-1]


def test_cooking_s_goal_grammar_has_its_nullary_predicate() -> None:
    cooking = ENVIRONMENTS.get("tw-cooking").domain
    assert '"(" "meal-eaten" ")"' in goal_grammar(cooking)


def test_json_goals_read_back_as_the_same_goal() -> None:
    for task in TASKS:
        text = translate(task)
        written = json_goal_text(goal_json(text))
        assert written is not None and parse_goal(written).text == parse_goal(text).text


def test_the_schema_is_strict_and_bounds_each_fact_s_arguments() -> None:
    schema = goal_schema(DOMAIN)
    assert schema["additionalProperties"] is False and schema["required"] == ["exists", "facts"]
    facts = schema["properties"]["facts"]["items"]["anyOf"]
    by_name = {f["properties"]["predicate"]["enum"][0]: f["properties"]["args"] for f in facts}
    assert by_name["inReceptacle"]["minItems"] == by_name["inReceptacle"]["maxItems"] == 2
    assert by_name["="]["maxItems"] == 2


def test_answers_that_are_not_goal_json_go_to_the_validator_as_they_are() -> None:
    for answer in ("(:goal (holds ?t))", "[]", "{}", '{"facts": []}', '{"facts": [3]}',
                   '{"facts": [{"predicate": "holds", "args": [1]}]}',
                   json.dumps({"facts": [{"predicate": "holds", "args": ["?t"]}],
                               "exists": "x"})):
        assert json_goal_text(answer) is None
