"""A scripted model that knows the answers, for the scripted OpenAI-compatible server.

Goal requests (the last message is ``Your task is to: ...``) get the correct goal, which the
offline translator computes: that plays a model that reads every task right. Belief requests
(``Options for ?x: a b c`` and ``the N likeliest``) get N distinct options in a random order,
seeded by the request itself, so the same question always gets the same answer. Anything else
is answered with a line that no parser accepts, so a test notices.

Reads the request text, not our prompt builders, so a change of prompt wording that a real
model would not follow either shows up here as a failure. Under a provider mode that honours a
constraint (`constrained`), goals come as the JSON object of the goal schema when decoding is
under a schema, and belief rankings inside ``{"ranking": [...]}``.

`SloppyModel` answers ill-formed goals (a parenthesis short) unless its decoding is constrained
or it is asked for a correction; `DraftingModel` drafts a wrong goal inside ``<think>`` and
gives the right one after it.
"""

from __future__ import annotations

import hashlib
import json
import random
import re
import threading
from collections import Counter
from typing import Any

from llmdp.envs.alfworld.goals import translate
from llmdp.pddl.model import And, Atom, Equals, Exists, Formula, Not

TASK = re.compile(r"^\s*Your task is to:\s*(.+)$", re.IGNORECASE | re.DOTALL)
OPTIONS = re.compile(r"^Options for \?x:\s*(.+)$", re.MULTILINE)
HOW_MANY = re.compile(r"\b(\d+) likeliest\b")


class KnowingModel:
    """``handler(messages) -> str`` for ``ScriptedOpenAIServer``; counts what it was asked."""

    def __init__(self, seed: int = 0, hallucinate: str | None = None) -> None:
        self.seed = seed
        self.hallucinate = hallucinate  # a name put first in every ranking (not an option)
        self.asked: Counter[str] = Counter()  # "goal" / "belief" / "other"
        self._lock = threading.Lock()

    def __call__(self, messages: list[dict[str, Any]]) -> str:
        return self.constrained(messages, None)

    def goal(self, task: str, messages: list[dict[str, Any]], kind: str | None) -> str:
        """The answer to a goal request: the right goal, as PDDL or (under a schema) JSON."""
        text = translate(task)
        return goal_json(text) if kind == "json" else text

    def constrained(self, messages: list[dict[str, Any]], kind: str | None) -> str:
        """The answer when decoding is under a grammar (``kind="grammar"``), a JSON schema
        (``"json"``) or nothing (None)."""
        last = str(messages[-1].get("content", "")) if messages else ""
        task = TASK.match(last.split("\nReply with the goal as JSON", 1)[0])
        if task:
            self._count("goal")
            return self.goal(task.group(1).strip(), messages, kind)
        options, many = OPTIONS.search(last), HOW_MANY.search(last)
        if options and many:
            self._count("belief")
            names = options.group(1).split()
            digest = hashlib.sha256(
                json.dumps([self.seed, messages], sort_keys=True).encode()
            ).digest()
            ranking = random.Random(digest).sample(names, min(int(many.group(1)), len(names)))
            if self.hallucinate:
                ranking = [self.hallucinate, *ranking[:-1]]
            return json.dumps({"ranking": ranking} if kind == "json" else ranking)
        self._count("other")
        return "I do not understand the question."

    def _count(self, kind: str) -> None:
        with self._lock:
            self.asked[kind] += 1


class SloppyModel(KnowingModel):
    """Drops the goal's last parenthesis unless constrained; asked to correct it, answers the
    task's goal whole."""

    def constrained(self, messages: list[dict[str, Any]], kind: str | None) -> str:
        last = str(messages[-1].get("content", "")) if messages else ""
        if last.startswith("That goal is invalid"):
            self._count("repair")
            asked = [TASK.match(str(m.get("content", ""))) for m in messages[:-1]]
            task = [m for m in asked if m][-1]
            return super().goal(task.group(1).strip(), messages, kind)
        return super().constrained(messages, kind)

    def goal(self, task: str, messages: list[dict[str, Any]], kind: str | None) -> str:
        text = super().goal(task, messages, kind)
        return text[:-1] if kind is None else text


class DraftingModel(KnowingModel):
    """Thinks aloud in ``<think>``, drafting a wrong goal (a mug in a fridge), then answers."""

    WRONG = "(:goal (exists (?m - mug ?f - fridge) (inReceptacle ?m ?f)))"

    def goal(self, task: str, messages: list[dict[str, Any]], kind: str | None) -> str:
        right = super().goal(task, messages, kind)
        return f"<think>\nA first draft: {self.WRONG}\nNo: reread the task.\n</think>\n{right}"


def goal_json(text: str) -> str:
    """A PDDL goal as the JSON object of `language.constrain.goal_schema`."""
    from tests.support.alfred import parse_goal

    formula: Formula = parse_goal(text).formula
    variables: list[dict[str, str]] = []
    if isinstance(formula, Exists):
        variables = [{"var": v, "type": t} for v, t in formula.variables]
        formula = formula.body
    parts = formula.parts if isinstance(formula, And) else (formula,)
    facts = []
    for part in parts:
        negated = isinstance(part, Not)
        atom = part.arg if isinstance(part, Not) else part
        if isinstance(atom, Equals):
            facts.append({"predicate": "=", "args": [atom.left, atom.right], "negated": negated})
        elif isinstance(atom, Atom):
            facts.append({"predicate": atom.predicate, "args": list(atom.args),
                          "negated": negated})
    return json.dumps({"exists": variables, "facts": facts})
