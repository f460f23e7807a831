"""Goal generation by an LLM with the paper's prompt design, checked by the PDDL goal validator.

The prompt: the domain's predicates as the system message, three fixed few-shot examples as
user/assistant turns, then the task. An answer the validator rejects is sent back once with
the validator's message; a second invalid answer is a GoalError that carries the reason.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from functools import cache
from importlib import resources
from typing import Any

from llmdp.errors import GoalError
from llmdp.language.base import GoalAnswer
from llmdp.llm.client import ChatModel, Completion

TASK_PREFIX = "Your task is to: "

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

REPAIR = (
    "That goal is invalid: {reason}\n"
    "Reply with a corrected (:goal ...) expression only, using the domain's predicates."
)


@cache
def domain_predicates() -> str:
    """The ``(:predicates ...)`` block of the package's domain file, minus internal predicates.

    Internal predicates (``handEmpty``) are derived on the planner side and never belong in a
    goal. If the file has no such block, it is rebuilt from ``llmdp.pddl.domain.PREDICATES``.
    """
    text = resources.files("llmdp.pddl").joinpath("domain.pddl").read_text()
    start = text.find("(:predicates")
    end = _matching_paren(text, start) if start >= 0 else -1
    if end < 0:
        return _predicates_from_table()
    lines = [line.strip() for line in text[start : end + 1].splitlines()]
    body = [f"  {line}" for line in lines[1:-1] if line and "; internal" not in line]
    return "\n".join(["(:predicates", *body, ")"])


def _predicates_from_table() -> str:
    from llmdp.pddl.domain import PREDICATES

    names = {"item": "?o", "receptacle": "?r"}
    lines = []
    for predicate, types in PREDICATES.items():
        variables = [names.get(t, "?x") for t in types]
        if len(set(variables)) < len(variables):  # examined ?o ?l: two items
            variables = [f"{v}{i + 1}" for i, v in enumerate(variables)]
        args = " ".join(f"{v} - {t}" for v, t in zip(variables, types, strict=True))
        lines.append(f"  ({predicate} {args})" if args else f"  ({predicate})")
    return "\n".join(["(:predicates", *lines, ")"])


def system_prompt(predicates: str | None = None) -> str:
    """The system message: what to do, then the domain's predicates."""
    block = predicates if predicates is not None else domain_predicates()
    return f"{INSTRUCTIONS}\n\n(define (domain alfred)\n{block})"


def goal_messages(task: str, predicates: str | None = None) -> list[dict[str, str]]:
    """System message, three few-shot turns, and the task as the last user message."""
    messages = [{"role": "system", "content": system_prompt(predicates)}]
    for question, answer in FEW_SHOT:
        messages.append({"role": "user", "content": question})
        messages.append({"role": "assistant", "content": answer})
    messages.append({"role": "user", "content": task_line(task)})
    return messages


def task_line(task: str) -> str:
    """The task as the few-shot turns phrase it: ``Your task is to: <sentence>``."""
    sentence = " ".join(task.split())
    if sentence.lower().startswith(TASK_PREFIX.strip().lower()):
        sentence = sentence[len(TASK_PREFIX.strip()) :].strip()
    return TASK_PREFIX + sentence


def extract_goal(answer: str) -> str:
    """The goal expression inside a model's answer (code fences and chatter removed).

    Starts at ``(:goal`` if present, else at the first parenthesis, and ends at its matching
    one; an unbalanced rest is returned whole so the validator can say what is wrong.
    """
    text = re.sub(r"```[a-zA-Z]*", "", answer)
    start = text.find("(:goal")
    if start < 0:
        start = text.find("(")
    if start < 0:
        return text.strip()
    end = _matching_paren(text, start)
    return text[start:].strip() if end < 0 else text[start : end + 1]


def _matching_paren(text: str, start: int) -> int:
    depth = 0
    for i in range(start, len(text)):
        if text[i] == "(":
            depth += 1
        elif text[i] == ")":
            depth -= 1
            if depth == 0:
                return i
    return -1


def _default_validator() -> Callable[[str], Any]:
    from llmdp.pddl.goal import parse_goal

    return parse_goal


class LLMLanguage:
    """`LanguageModel` on an OpenAI-compatible chat model (``--language llm``)."""

    name = "llm"

    def __init__(
        self,
        client: ChatModel,
        *,
        validate: Callable[[str], Any] | None = None,
        predicates: str | None = None,
        max_tokens: int = 200,
    ) -> None:
        self.client = client
        self.validate = validate or _default_validator()
        self.predicates = predicates
        self.max_tokens = max_tokens
        self.last_completions: tuple[Completion, ...] = ()

    def goal(self, task: str) -> GoalAnswer:
        """A validated PDDL goal for ``task``; one corrected retry, then GoalError."""
        messages = goal_messages(task, self.predicates)
        first = self.client.complete(messages, max_tokens=self.max_tokens)
        completions = [first]
        self.last_completions = tuple(completions)
        goal_text = extract_goal(first.text)
        try:
            self.validate(goal_text)
        except GoalError as exc:
            repair = [
                *messages,
                {"role": "assistant", "content": first.text},
                {"role": "user", "content": REPAIR.format(reason=_one_line(exc))},
            ]
            second = self.client.complete(repair, max_tokens=self.max_tokens)
            completions.append(second)
            self.last_completions = tuple(completions)
            goal_text = extract_goal(second.text)
            try:
                self.validate(goal_text)
            except GoalError as again:
                raise GoalError(
                    f"the LLM ({self.client.model}) gave no valid goal for "
                    f"{task_line(task)!r}, even after one correction: {_one_line(again)} "
                    f"(answer: {_one_line(goal_text)[:160]!r}). Fix: use a stronger --model, "
                    "or --language offline"
                ) from None
        return GoalAnswer(
            goal_text=goal_text,
            prompt_tokens=sum(c.prompt_tokens for c in completions),
            completion_tokens=sum(c.completion_tokens for c in completions),
        )


def _one_line(value: object) -> str:
    return " ".join(str(value).split())


def build_llm_language(config: Any, console: Any = None) -> LLMLanguage:
    """``--language llm``: the configured endpoint behind the cache; ConfigError if none is set."""
    from llmdp.llm.factory import build_chat, describe

    chat = build_chat(config)
    if console is not None:
        console.print(f"language: LLM, {describe(chat)}", style="dim")
    return LLMLanguage(chat)
