"""Compiling exists goals into reach-goal disjuncts."""

from __future__ import annotations

from llmdp.pddl.model import Atom, Equals
from llmdp.planners.compile import Disjunct, Literal
from tests.support.alfred import goal_disjuncts, parse_goal

OBJECTS = {"mug_1": "mug", "mug_2": "mug", "cabinet_1": "cabinet"}


def disjuncts(text: str, objects=OBJECTS) -> list[Disjunct]:
    return goal_disjuncts(parse_goal(text).formula, objects)


def test_exists_becomes_parameters_of_one_conjunction() -> None:
    (d,) = disjuncts("(exists (?a - mug ?b - mug ?r - cabinet) (and (inReceptacle ?a ?r) "
                     "(inReceptacle ?b ?r) (not (= ?a ?b))))")
    assert d.variables == (("?a", "mug"), ("?b", "mug"), ("?r", "cabinet"))
    assert d.literals == (Literal(True, Atom("inReceptacle", ("?a", "?r"))),
                          Literal(True, Atom("inReceptacle", ("?b", "?r"))),
                          Literal(False, Equals("?a", "?b")))


def test_negated_exists_is_expanded_over_the_objects() -> None:
    (d,) = disjuncts("(not (exists (?t - mug) (holds ?t)))")
    assert d.variables == ()
    assert set(d.literals) == {Literal(False, Atom("holds", ("mug_1",))),
                               Literal(False, Atom("holds", ("mug_2",)))}


def test_negated_conjunction_splits_into_disjuncts() -> None:
    result = disjuncts("(exists (?t - mug) (not (and (isHot ?t) (isCool ?t))))")
    assert [d.literals for d in result] == [(Literal(False, Atom("isHot", ("?t",))),),
                                           (Literal(False, Atom("isCool", ("?t",))),)]


def test_contradictions_and_missing_types_give_no_disjunct() -> None:
    assert disjuncts("(exists (?t - mug) (and (holds ?t) (not (holds ?t))))") == []
    assert disjuncts("(exists (?t - mug ?m - microwave) (isClean ?t))") == []
    assert disjuncts("(not (= mug_1 mug_1))") == []


def test_unused_variables_are_dropped_when_their_type_has_objects() -> None:
    (d,) = disjuncts("(exists (?t - mug ?r - cabinet) (isClean ?t))")
    assert d.variables == (("?t", "mug"),)


def test_nested_exists_with_reused_names_stay_apart() -> None:
    (d,) = disjuncts("(and (exists (?t - mug) (holds ?t)) (exists (?t - mug) (isHot ?t)))")
    names = [v for v, _ in d.variables]
    assert len(set(names)) == 2
