"""The goal parser: the paper's goals in, every kind of bad goal out with a useful message."""

from __future__ import annotations

import pytest

from llmdp.errors import GoalError
from llmdp.pddl.goal import Goal
from llmdp.pddl.model import And, Atom, Equals, Exists, Not
from tests.support.alfred import parse_goal

# The paper's three few-shot goals and the valid generated ones (appendix, Tables 4 and 5).
PAPER_GOALS = {
    "clean plate in microwave": """(:goal
        (exists (?t - plate ?r - microwave)
        (and (inReceptacle ?t ?r)
        (isClean ?t)
        )))""",
    "examine alarmclock": """(:goal
        (exists (?t - alarmclock ?l - desklamp)
        (and (examined ?t ?l) (holds ?t)
        )))""",
    "two cellphones in bed": """(:goal
        (exists (?t1 - cellphone ?t2 - cellphone ?r - bed)
        (and (inReceptacle ?t1 ?r)
        (inReceptacle ?t2 ?r)
        (not (= ?t1 ?t2))
        )))""",
    "peppershaker on drawer": """(:goal
        (exists (?t - peppershaker ?r - drawer)
            (inReceptacle ?t ?r)
        ))""",
    "clean mug in coffeemachine": """(:goal
        (exists (?t - mug ?r - coffeemachine)
            (and (inReceptacle ?t ?r)
                 (isClean ?t)
        )))""",
    "two cds in safe": """(:goal
        (exists (?t1 - cd ?t2 - cd ?r - safe)
            (and (inReceptacle ?t1 ?r)
                 (inReceptacle ?t2 ?r)
                 (not (= ?t1 ?t2))
        )))""",
}


@pytest.mark.parametrize("name", sorted(PAPER_GOALS))
def test_paper_goals_are_accepted(name: str) -> None:
    goal = parse_goal(PAPER_GOALS[name])
    assert isinstance(goal, Goal) and isinstance(goal.formula, Exists)
    assert parse_goal(goal.text) == goal  # the canonical text reads back to the same goal


def test_structure_of_the_puttwo_goal() -> None:
    goal = parse_goal(PAPER_GOALS["two cellphones in bed"])
    assert goal.formula == Exists(
        (("?t1", "cellphone"), ("?t2", "cellphone"), ("?r", "bed")),
        And((Atom("inReceptacle", ("?t1", "?r")), Atom("inReceptacle", ("?t2", "?r")),
             Not(Equals("?t1", "?t2")))),
    )
    assert goal.text == ("(:goal (exists (?t1 - cellphone ?t2 - cellphone ?r - bed) (and "
                         "(inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r) (not (= ?t1 ?t2)))))")


def test_required_items_and_receptacle_types() -> None:
    assert parse_goal(PAPER_GOALS["two cellphones in bed"]).required_items() == {"cellphone": 2}
    examine = parse_goal(PAPER_GOALS["examine alarmclock"])
    assert examine.required_items() == {"alarmclock": 1, "desklamp": 1}
    assert examine.receptacle_types() == set()
    assert parse_goal(PAPER_GOALS["clean plate in microwave"]).receptacle_types() == {"microwave"}
    negated = parse_goal("(and (exists (?t - mug) (holds ?t)) "
                         "(not (exists (?p - plate) (holds ?p))))")
    assert negated.required_items() == {"mug": 1}


def test_bare_formula_any_case_and_llm_wrapping() -> None:
    bare = parse_goal("(EXISTS (?T - Mug) (HOLDS ?T))")
    assert bare.formula == Exists((("?t", "mug"),), Atom("holds", ("?t",)))
    answer = ("Sure! Here is the goal:\n```pddl\n"
              "(:goal (exists (?t - mug ?r - countertop) (and (inreceptacle ?t ?r) "
              "(ishot ?t)))) ; hot mug\n```\nLet me know if you need more.")
    goal = parse_goal(answer)
    assert goal.text == ("(:goal (exists (?t - mug ?r - countertop) (and (inReceptacle ?t ?r) "
                         "(isHot ?t))))")


def test_constants_of_known_classes_are_allowed() -> None:
    goal = parse_goal("(:goal (and (holds mug_1) (isHot mug_1)))")
    assert goal.formula == And((Atom("holds", ("mug_1",)), Atom("isHot", ("mug_1",))))


BAD_GOALS = {
    # the paper's known failure: a mug is an item, not a receptacle
    "(:goal (exists (?m - mug ?c - coffeemachine) (and (isReceptacle ?m) (isHot ?m) "
    "(inReceptacle ?m ?c))))": ("wrong type", "isReceptacle", "?m is a mug", "receptacle"),
    "(:goal (exists (?t - mug ?r - countertop) (inReceptacle ?r ?t)))":
        ("wrong type", "inReceptacle"),
    "(:goal (exists (?t - mug) (isHeated ?t)))": ("unknown predicate `isHeated`", "isHot"),
    "(:goal (exists (?t - mug) (handEmpty)))": ("unknown predicate", "handEmpty"),
    "(:goal (exists (?t - mug) (inReceptacle ?t)))":
        ("wrong arity", "inReceptacle takes 2 arguments", "?o - item ?r - receptacle"),
    "(:goal (exists (?t - mug) (holds ?t ?t)))": ("wrong arity", "holds takes 1 argument"),
    "(:goal (exists (?t - mugg) (holds ?t)))": ("unknown type `mugg`", "did you mean mug"),
    "(:goal (exists (?t - mug) (holds ?t))": ("unbalanced parentheses", "never closed"),
    "(:goal (exists (?t - mug) (holds ?t))))": ("unbalanced parentheses", "closes nothing"),
    "(:goal (exists (?t - mug) (holds ?x)))": ("free variable ?x", "exists"),
    "(:goal (holds ?t))": ("free variable ?t",),
    "(:goal (exists (?t) (holds ?t)))": ("?t has no type",),
    "(:goal (exists (?t - mug ?t - cup) (holds ?t)))": ("declared twice",),
    # every argument is type-checked, not only the first: an apple is not a receptacle
    "(:goal (exists (?t - mug ?r - apple) (inReceptacle ?t ?r)))":
        ("wrong type", "argument 2 of inReceptacle", "?r is an apple"),
    "(:goal (exists (?t - mug ?d - desk) (examined ?t ?d)))":
        ("wrong type", "argument 2 of examined", "?d is a desk"),
    # a nested exists may not reuse a name the outer one bound (the inner mug would shadow it)
    "(:goal (exists (?t - mug) (exists (?t - cup) (holds ?t))))": ("declared twice", "?t"),
    # a variable is bound only inside its exists
    "(:goal (and (exists (?t - mug) (holds ?t)) (isHot ?t)))": ("free variable ?t",),
    "(:goal (or (exists (?t - mug) (holds ?t))))": ("`or` is not allowed",),
    "(:goal (forall (?t - mug) (isClean ?t)))": ("`forall` is not allowed",),
    "(:goal (exists (?t - mug) (imply (holds ?t) (isHot ?t))))": ("`imply` is not allowed",),
    "(:goal (exists (?t - mug) (holds ?t))) (:init (holds mug_1))": ("(:init ...)", "only a goal"),
    "(:goal (exists (?t - mug) (holds ?t)))\n(:action cheat :effect (holds mug_1))":
        ("(:action ...)",),
    "(define (problem p) (:goal (exists (?t - mug) (holds ?t))))": ("(define ...)",),
    "(:goal (and (holds mug_1) (:init (holds mug_1))))": ("cannot appear inside a goal",),
    "(:goal (exists (?t - mug) (holds ?t))) (:goal (exists (?c - cup) (holds ?c)))":
        ("2 top-level goal forms", "exactly one"),
    "(exists (?t - mug) (holds ?t))\n(exists (?c - cup) (holds ?c))": ("2 top-level goal forms",),
    "(:goal (exists (?t - mug) (holds ?t)) (exists (?c - cup) (holds ?c)))":
        ("exactly one formula",),
    "(:goal (and))": ("`(and)` has no conditions",),
    "(:goal (not (holds mug_1) (holds cup_1)))": ("`not` takes exactly one formula",),
    "(:goal (exists (?t - mug) (holds widget_9)))": ("unknown object `widget_9`",),
    "I could not find a goal for this task.": ("no goal found",),
    "": ("no goal found",),
}


@pytest.mark.parametrize("text", list(BAD_GOALS), ids=range(len(BAD_GOALS)))
def test_bad_goals_are_rejected_with_a_message_that_says_why(text: str) -> None:
    with pytest.raises(GoalError) as info:
        parse_goal(text)
    message = str(info.value)
    for fragment in BAD_GOALS[text]:
        assert fragment in message, message


def test_extra_types_can_be_allowed() -> None:
    with pytest.raises(GoalError):
        parse_goal("(exists (?t - spaceship) (holds ?t))")
    goal = parse_goal("(exists (?t - spaceship) (holds ?t))", types=["spaceship"])
    assert goal.required_items() == {"spaceship": 1}


# The validator's messages go back to the LLM that wrote the goal (and to the user): each names
# what is wrong, where, and how to write it.
REFUSED_GOALS = [
    ("(:goal (exists () (holds mug_1)))",
     "`exists` declares no variables; write (exists (?t - mug) ...)"),
    ("(:goal (exists ((?t - mug)) (holds ?t)))",
     "variable list `((?t - mug))` contains a list; write (?t - mug ?r - countertop)"),
    ("(:goal (exists (?t -) (holds ?t)))",
     "misplaced `-` in `(?t -)`; write (?t - mug ?r - countertop)"),
    ("(:goal (exists (- mug ?t) (holds ?t)))",
     "misplaced `-` in `(- mug ?t)`; write (?t - mug ?r - countertop)"),
    ("(:goal (exists (?t ?r - mugg) (holds ?t)))",
     "unknown type `mugg` for ?t ?r (did you mean mug?); use an ALFWorld class such as mug, "
     "countertop or desklamp (or item / receptacle)"),
    ("```lisp\n(:goal (exists (?t - mug) (holds ?t))\n```",  # fences blanked, offsets kept
     "unbalanced parentheses: 1 '(' never closed, the first at offset 8 near "
     "`(:goal (exists (?t - mug) (hol`; balance every '(' with a ')'"),
    ("(:goal (exists (?t - pat) (holds ?t)))",  # five classes are close: the best three
     "unknown type `pat` for ?t (did you mean plate or potato or pot?); use an ALFWorld class "
     "such as mug, countertop or desklamp (or item / receptacle)"),
    ("(:goal (exists (?t - mug) (inReceptacle ?t ?t)))",  # the atom as written, both arguments
     "wrong type: argument 2 of inReceptacle must be a receptacle, but ?t is a mug; receptacles "
     "are the fixed places (countertop, fridge, cabinet, ...) and a mug is a movable item, so "
     "drop `(inReceptacle ?t ?t)` or use a variable of a receptacle class"),
    ("(:goal (exists (t - mug) (holds t)))",
     "`t` in `(t - mug)` is not a variable; variables start with ? as in ?t"),
    ("(:goal (exists (? - mug) (holds ?t)))",
     "`?` in `(? - mug)` is not a variable; variables start with ? as in ?t"),
    ("(:goal (exists (?t ?r) (holds ?t)))",
     "variable ?t ?r has no type; write (?t - mug) with the object's class"),
    ("(:goal (exists (?a - mug ?b - mug ?c - mug ?d - mug ?e - mug ?f - mug ?g - mug ?h - mug "
     "?i - mug) (holds ?a)))",
     "the goal declares over 8 variables; declare only the objects the task names, each used "
     "by an atom"),
    ("(:goal (exists (?a - mug ?b - mug ?c - mug ?d - mug ?e - mug) (exists (?f - mug ?g - mug "
     "?h - mug ?i - mug) (holds ?a))))",
     "the goal declares over 8 variables; declare only the objects the task names, each used "
     "by an atom"),
    ("(:goal (holds mug_1) (holds mug_2))",
     "(:goal ...) must hold exactly one formula, found 2 in `(:goal (holds mug_1) (holds "
     "mug_2))`; combine conditions with (and ...)"),
    ("(:goal (holds mug_1)) (:goal (holds mug_2))",
     "found 2 top-level goal forms; answer with exactly one (:goal ...) that combines every "
     "condition with (and ...)"),
    ("(:goal (holds mug_1)) (holds mug_2)",
     "found 2 top-level goal forms; answer with exactly one (:goal ...) that combines every "
     "condition with (and ...)"),
    ("Sure! (:goal (holds mug_1",
     "unbalanced parentheses: 2 '(' never closed, the first at offset 13 near `Sure! (:goal "
     "(holds mug_1`; balance every '(' with a ')'"),
    ("Here is my long answer with some words before the goal ((( (:goal (holds mug_1)",
     "unbalanced parentheses: 4 '(' never closed, the first at offset 59 near `ome words before "
     "the goal ((( (:goal (holds mug_1)`; balance every '(' with a ')'"),
]


PREDICATES = ("atReceptacleLocation, inReceptacle, openable, opened, isReceptacle, isLight, "
              "examined, holds, isClean, isHot, isCool, isSink, isMicrowave, isFridge")
REFUSED_GOALS += [
    ("(:goal mug_1)", "expected a formula in parentheses, found `mug_1`"),
    ("(:goal ())", "empty parentheses `()` are not a formula"),
    ("(:goal ((holds mug_1)))",
     "`((holds mug_1))` starts with a list; a formula starts with a predicate or one of exists, "
     "and, not, = and the domain's predicates"),
    ("(:goal (and))", "`(and)` has no conditions; list at least one inside it"),
    ("(:goal (exists (?a - mug) (= ?a)))", "`=` compares exactly two terms, got 1 in `(= ?a)`"),
    ("(:goal (exists (?a - mug) (= ?a (holds ?a))))",
     "`(= ?a (holds ?a))` has a nested list as an argument; arguments are variables like ?t"),
    ("(:goal (?t mug_1))",
     "`(?t mug_1)` uses the variable ?t as a predicate; start the atom with a predicate such as "
     "(holds ?t)"),
    ("(:goal (exists (?t - mug)))",
     "`exists` takes a list of typed variables and one formula: (exists (?t - mug) (holds ?t)); "
     "got `(exists (?t - mug))`"),
    ("(:goal (holds (mug_1)))",
     "`(holds (mug_1))` has a nested list as an argument; arguments are variables like ?t"),
    ("(:goal (hold mug_1))",
     f"unknown predicate `hold` (did you mean holds?); use one of: {PREDICATES}"),
    ("(:goal (qqqqq mug_1))", f"unknown predicate `qqqqq`; use one of: {PREDICATES}"),
    ("(:goal (opend drawer_1))",
     f"unknown predicate `opend` (did you mean opened or openable?); use one of: {PREDICATES}"),
    ("(:goal ?t)", "expected a formula in parentheses, found `?t`"),
    ("(foo bar)", f"unknown predicate `foo`; use one of: {PREDICATES}"),  # the one list: the goal
    ("Here: (hold ?t)",  # a list with a variable in prose: the goal
     f"unknown predicate `hold` (did you mean holds?); use one of: {PREDICATES}"),
    ("Answer: (foo bar)",
     "no goal found in the answer; write one such as (:goal (exists (?t - plate ?r - microwave) "
     "(and (inReceptacle ?t ?r) (isClean ?t))))"),
    ("(:goal (holds mug_1) with a long tail of prose after it, and more",
     "unbalanced parentheses: 1 '(' never closed, the first at offset 0 near `(:goal (holds "
     "mug_1) with a lo`; balance every '(' with a ')'"),
    ("(:goal (holds mug_1 mug_2))",
     "wrong arity: holds takes 1 argument (?o - item), got 2 in `(holds mug_1 mug_2)`"),
    ("(:goal (inReceptacle mug_1))",
     "wrong arity: inReceptacle takes 2 arguments (?o - item ?r - receptacle), got 1 in "
     "`(inReceptacle mug_1)`"),
    ("(:goal (exists (?r - countertop) (holds ?r)))",
     "wrong type: argument 1 of holds must be an item, but ?r is a countertop; countertop is a "
     "receptacle (a fixed place), so use a variable of an item class such as mug here"),
    ("(:goal ((holds mug_1) (holds mug_2) (holds mug_3) (holds mug_4) (holds mug_5)))",
     "`((holds mug_1) (holds mug_2) (holds mug_3) (holds mug_4) (holds mug_5))` starts with a "
     "list; a formula starts with a predicate or one of exists, and, not, = and the domain's "
     "predicates"),  # 73 characters: whole
    ("(:goal ((holds mug_1) (holds mug_2) (holds mug_3) (holds mug_4) (holds mug_5) (abcd e)))",
     "`((holds mug_1) (holds mug_2) (holds mug_3) (holds mug_4) (holds mug_5) (abcd e))` starts "
     "with a list; a formula starts with a predicate or one of exists, and, not, = and the "
     "domain's predicates"),  # 80 characters: still whole
    ("(:goal ((holds mug_1) (holds mug_2) (holds mug_3) (holds mug_4) (holds mug_5) (holds "
     "mug_6)))",
     "`((holds mug_1) (holds mug_2) (holds mug_3) (holds mug_4) (holds mug_5) (holds...` starts "
     "with a list; a formula starts with a predicate or one of exists, and, not, = and the "
     "domain's predicates"),  # 89 characters: cut to 80
]


@pytest.mark.parametrize(("text", "message"), REFUSED_GOALS)
def test_a_refused_goal_is_told_what_to_fix(text: str, message: str) -> None:
    with pytest.raises(GoalError) as refused:
        parse_goal(text)
    assert str(refused.value) == message


def test_exactly_eight_variables_and_a_fenced_or_bare_goal_are_accepted() -> None:
    eight = " ".join(f"?{v} - mug" for v in "abcdefgh")
    assert len(parse_goal(f"(:goal (exists ({eight}) (holds ?a)))").formula.variables) == 8
    assert parse_goal("(:goal (holds mug_1)) (see bar)").formula == Atom("holds", ("mug_1",))
    longest = "(:goal (holds mug_1))".ljust(8_000)  # the longest answer read
    for text in ("```pddl\n(:goal (holds mug_1))\n```", "(holds mug_1)", longest):
        assert parse_goal(text).formula == Atom("holds", ("mug_1",))


def test_items_to_find_are_the_variables_under_an_even_number_of_negations() -> None:
    nested = parse_goal("(:goal (exists (?t - mug) (and (holds ?t) (exists (?r - countertop) "
                        "(inReceptacle ?t ?r)))))")
    assert nested.required_items() == {"mug": 1} and nested.receptacle_types() == {"countertop"}
    twice = parse_goal("(:goal (not (not (exists (?m - mug) (holds ?m)))))")
    assert twice.required_items() == {"mug": 1}
    inside = parse_goal("(:goal (not (exists (?a - mug) (exists (?b - apple) "
                        "(and (holds ?a) (holds ?b))))))")
    assert inside.required_items() == {}
    once = parse_goal("(:goal (not (and (exists (?m - mug) (holds ?m)))))")
    assert once.required_items() == {} and once.receptacle_types() == set()


def test_the_size_limits_are_inclusive() -> None:
    """16 levels of parentheses ((:goal ...) included) and 400 symbols and lists are allowed;
    one more is refused with the limit named."""
    deep = "(:goal " + "(not " * 14 + "(holds mug_1)" + ")" * 14 + ")"
    parse_goal(deep)
    with pytest.raises(GoalError, match="nests parentheses over 16 deep"):
        parse_goal("(:goal " + "(not " * 15 + "(holds mug_1)" + ")" * 15 + ")")
    atoms = " ".join(f"(holds mug_{i})" for i in range(132))  # 4 + 3 * 132 = 400 parts
    parse_goal(f"(:goal (and {atoms}))")
    with pytest.raises(GoalError, match="over 400 symbols and lists"):
        parse_goal(f"(:goal (and {atoms} (holds mug_x)))")


def test_a_domain_without_type_advice_gets_the_generic_hint() -> None:
    """CookingWorld's domain gives no advice of its own for a wrong type: the message says
    which class the argument needs."""
    from llmdp.envs.tw_cooking.domain import DOMAIN as COOKING
    from llmdp.pddl.goal import parse_goal as parse

    with pytest.raises(GoalError) as refused:
        parse("(:goal (exists (?r - room) (read ?r)))", COOKING)
    assert str(refused.value) == ("wrong type: argument 1 of read must be a book, but ?r is a "
                                  "room; declare ?r with a class that is a book")
