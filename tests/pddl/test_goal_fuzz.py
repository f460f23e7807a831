"""Property-based tests of the goal parser: arbitrary text fails only with GoalError; goals
built from the domain's vocabulary parse, print and parse again to the same goal."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from llmdp.envs.alfworld import vocabulary
from llmdp.errors import GoalError
from llmdp.pddl.goal import Goal
from tests.support.alfred import parse_goal

ITEMS = sorted(vocabulary.item_types())
RECEPTACLES = sorted(vocabulary.receptacle_types())
SYMBOLS = st.sampled_from(["(", ")", "(:goal", "(exists", "(and", "(not", "(=", "?t", "?r", " ",
                           "- ", "mug", "microwave", "inReceptacle", "isHot", ":action", "\n"])


@settings(max_examples=2000, deadline=None)
@given(st.text())
def test_arbitrary_text_fails_only_with_goal_error(text: str) -> None:
    try:
        assert isinstance(parse_goal(text), Goal)
    except GoalError as exc:
        assert str(exc)  # every rejection says why


@settings(max_examples=2000, deadline=None)
@given(st.lists(SYMBOLS, max_size=30).map("".join))
def test_pddl_looking_text_fails_only_with_goal_error(text: str) -> None:
    try:
        parse_goal(text)
    except GoalError as exc:
        assert str(exc)


@st.composite
def goals(draw) -> str:
    item = draw(st.sampled_from(ITEMS))
    place = draw(st.sampled_from(RECEPTACLES))
    states = draw(st.lists(st.sampled_from(["isClean", "isHot", "isCool"]), max_size=2,
                           unique=True))
    two = draw(st.booleans())
    variables = "(?t1 - {i} ?t2 - {i} ?r - {p})" if two else "(?t1 - {i} ?r - {p})"
    parts = ["(inReceptacle ?t1 ?r)", *(f"({s} ?t1)" for s in states)]
    if two:
        parts += ["(inReceptacle ?t2 ?r)", "(not (= ?t1 ?t2))"]
    return (f"(:goal (exists {variables.format(i=item, p=place)} "
            f"(and {' '.join(parts)})))")


@settings(max_examples=500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(goals())
def test_vocabulary_goals_parse_and_round_trip(text: str) -> None:
    goal = parse_goal(text)
    assert parse_goal(goal.text) == goal
    needed = goal.required_items()
    assert sum(needed.values()) in (1, 2)


@settings(max_examples=300, deadline=None)
@given(goals(), st.sampled_from([" (:action hack :parameters () :effect (holds ?t1))",
                                 " (:init (holds mug_1))", ")", "(", " (and"]))
def test_smuggled_pddl_after_a_goal_is_rejected(text: str, extra: str) -> None:
    try:
        parse_goal(text + extra)
    except GoalError as exc:
        assert str(exc)
    else:
        raise AssertionError(f"accepted {text + extra!r}")
