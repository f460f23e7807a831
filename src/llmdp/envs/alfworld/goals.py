"""ALFWorld's offline goals: a rule-based stand-in for the LLM, task sentences -> PDDL goals.

It reads the six task types in every phrasing the ALFWorld data uses (all of them are spelled by
each game's ``grammar``; tests/language checks every sentence of train, valid_train and
valid_unseen), and writes the goal shapes of the paper's few-shot examples:

    put a clean plate in microwave.  (exists (?t - plate ?r - microwave)
                                       (and (inReceptacle ?t ?r) (isClean ?t)))
    examine the alarmclock with the desklamp.  (exists (?t - alarmclock ?l - desklamp)
                                                 (and (examined ?t ?l) (holds ?t)))
    put two cellphone in bed.  (exists (?t1 - cellphone ?t2 - cellphone ?r - bed)
                                 (and (inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r)
                                      (not (= ?t1 ?t2))))

A sentence outside these shapes, or naming a class outside the vocabulary, raises
`TaskParseError`, which suggests the LLM module (``--language llm``). The LLM's own prompt for
this domain (predicates and three worked examples) is `llm_prompt` below.
"""

from __future__ import annotations

import difflib
import re

from llmdp.envs.alfworld import vocabulary
from llmdp.errors import TaskParseError

_PREFIX = re.compile(r"^\s*your task is to\s*:\s*", re.IGNORECASE)
_DET = r"(?:(?:a|an|some|the)\s+)?"
_IN = r"(?:in|on|into|onto|in/on|inside)"
# Adjectives and verbs of the changed-object tasks -> the domain's state predicate.
_STATE = {
    "clean": "isClean",
    "cleaned": "isClean",
    "hot": "isHot",
    "heated": "isHot",
    "heat": "isHot",
    "warm": "isHot",
    "cool": "isCool",
    "cooled": "isCool",
    "cold": "isCool",
    "chilled": "isCool",
}
_VERB_STATE = {"clean": "isClean", "heat": "isHot", "cool": "isCool", "chill": "isCool"}
_ADJ = "|".join(k for k in _STATE if k != "heat")
_VERB = "|".join(_VERB_STATE)
_X = r"([a-z][a-z ]*?)"  # a class phrase; spaces are joined ("alarm clock" -> alarmclock)

_PATTERNS: tuple[tuple[str, re.Pattern[str]], ...] = tuple(
    (kind, re.compile(pattern))
    for kind, pattern in (
        ("two", rf"(?:put|place) two {_X} {_IN} {_DET}{_X}"),
        ("two", rf"find two {_X} and (?:put|place) them {_IN} {_DET}{_X}"),
        ("state", rf"(?:put|place) {_DET}({_ADJ}) {_X} {_IN} {_DET}{_X}"),
        ("verb", rf"({_VERB}) {_DET}{_X} and (?:then )?(?:put|place) it {_IN} {_DET}{_X}"),
        ("examine", rf"examine {_DET}{_X} (?:with|under|using|by) {_DET}{_X}"),
        ("examine", rf"look at {_DET}{_X} (?:under|with|using|by) {_DET}{_X}"),
        ("put", rf"(?:put|place|move) {_DET}{_X} {_IN} {_DET}{_X}"),
    )
)

def _refuse(task: str, why: str) -> TaskParseError:
    return TaskParseError(
        f"the offline translator cannot read the task {task!r}: {why}. It knows ALFWorld's six "
        "task phrasings (put/clean/heat/cool/examine/put two); use --language llm for other "
        "sentences"
    )


def _normalise(task: str) -> str:
    text = _PREFIX.sub("", task.strip().lower())
    # Trailing punctuation and quotes (the paper's own example ends in '",').
    text = re.sub(r"[.,;:!?\"'\s]+$", "", text)
    return " ".join(text.replace(",", " ").split())


def _class(phrase: str, allowed: frozenset[str], role: str, task: str) -> str:
    """The vocabulary class a phrase names ("alarm clock", "mugs" -> alarmclock, mug)."""
    joined = phrase.replace(" ", "")
    for candidate in (
        joined,
        joined[:-1] if joined.endswith("s") else "",
        joined[:-2] if joined.endswith("es") else "",
    ):
        if candidate and candidate in allowed:
            return candidate
    close = difflib.get_close_matches(joined, sorted(allowed), n=2, cutoff=0.75)
    hint = f" (did you mean {' or '.join(close)}?)" if close else ""
    raise _refuse(task, f"{phrase!r} is not a known {role} class{hint}")


def translate(task: str) -> str:
    """The ``(:goal ...)`` text for one ALFWorld task sentence; TaskParseError if unreadable."""
    if not isinstance(task, str) or not task.strip():
        raise _refuse(str(task), "the sentence is empty")
    text = _normalise(task)
    items = vocabulary.item_types()
    places = vocabulary.receptacle_types()
    for kind, pattern in _PATTERNS:
        m = pattern.fullmatch(text)
        if not m:
            continue
        if kind == "examine":
            obj = _class(m.group(1), items, "object", task)
            light = _class(m.group(2), vocabulary.light_types(), "light", task)
            return f"(:goal (exists (?t - {obj} ?l - {light}) (and (examined ?t ?l) (holds ?t))))"
        if kind == "two":
            obj = _class(m.group(1), items, "object", task)
            place = _class(m.group(2), places, "receptacle", task)
            return (
                f"(:goal (exists (?t1 - {obj} ?t2 - {obj} ?r - {place}) "
                "(and (inReceptacle ?t1 ?r) (inReceptacle ?t2 ?r) (not (= ?t1 ?t2)))))"
            )
        if kind in ("state", "verb"):
            word, obj_phrase, place_phrase = m.groups()
            state = (_STATE if kind == "state" else _VERB_STATE)[word]
            obj = _class(obj_phrase, items, "object", task)
            place = _class(place_phrase, places, "receptacle", task)
            return (
                f"(:goal (exists (?t - {obj} ?r - {place}) "
                f"(and (inReceptacle ?t ?r) ({state} ?t))))"
            )
        obj = _class(m.group(1), items, "object", task)
        place = _class(m.group(2), places, "receptacle", task)
        return f"(:goal (exists (?t - {obj} ?r - {place}) (inReceptacle ?t ?r)))"
    raise _refuse(task, "it matches none of the known phrasings")


# ----- the LLM's prompt for this domain (``--language llm``) -----

INSTRUCTIONS = (
    "You turn household tasks into PDDL goals for the domain below. Variables are typed by "
    "object class (mug, countertop, desklamp, ...). Reply with the (:goal ...) expression only."
)

# Three fixed examples (ours, not the paper's): a changed object put somewhere, a look under a
# light, and two objects of one class; together they show exists, and, not and =. One line
# each: indentation costs tokens in every prompt and in every answer that imitates it.
FEW_SHOT: tuple[tuple[str, str], ...] = (
    (
        "Your task is to: put a cool tomato in countertop.",
        "(:goal (exists (?o - tomato ?r - countertop) (and (inReceptacle ?o ?r) (isCool ?o))))",
    ),
    (
        "Your task is to: look at bowl under the desklamp.",
        "(:goal (exists (?o - bowl ?l - desklamp) (and (examined ?o ?l) (holds ?o))))",
    ),
    (
        "Your task is to: find two pen and put them in drawer.",
        "(:goal (exists (?o1 - pen ?o2 - pen ?r - drawer)"
        " (and (inReceptacle ?o1 ?r) (inReceptacle ?o2 ?r) (not (= ?o1 ?o2)))))",
    ),
)

TASK_PREFIX = "Your task is to: "
