"""Goal generation by an LLM with the paper's prompt design, checked by the PDDL goal validator.

The prompt: the domain's predicates as the system message, the environment's fixed few-shot
examples as user/assistant turns (`GoalPrompt`; ALFWorld's three are in `envs.alfworld.goals`),
then the task. An answer the validator rejects is sent back once with
the validator's message; a second invalid answer is a GoalError that carries the reason.
The model's reasoning (think blocks, ``reasoning_content``) is set aside by the client and
never read as the goal; an answer cut at the token limit is said to be, not repaired. When the
endpoint constrains decoding (``--constrain``), goals are asked for under the domain's grammar
or JSON schema (`language.constrain`); a JSON answer is written back as PDDL first.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from llmdp.errors import GoalError
from llmdp.language.base import GoalAnswer, GoalPrompt
from llmdp.language.constrain import JSON_HINT, goal_constraint, json_goal_text
from llmdp.llm.answers import trace_reasoning
from llmdp.llm.client import ChatModel, Completion
from llmdp.llm.shaping import Constraint
from llmdp.pddl.domain import PlanningDomain

if TYPE_CHECKING:
    from llmdp.parts import Parts

REPAIR = (
    "That goal is invalid: {reason}\n"
    "Reply with a corrected (:goal ...) expression only, using the domain's predicates."
)


def domain_predicates(domain: PlanningDomain) -> str:
    """The ``(:predicates ...)`` block of the domain's PDDL, minus internal predicates.

    Internal predicates (ALFWorld's ``handEmpty``) are derived on the planner side and never
    belong in a goal. If the text has no such block, it is rebuilt from the domain's table.
    """
    text = domain.pddl_text()
    start = text.find("(:predicates")
    end = _matching_paren(text, start) if start >= 0 else -1
    if end < 0:
        return _predicates_from_table(domain)
    lines = [line.strip() for line in text[start : end + 1].splitlines()]
    internal = {f"({name}" for name in domain.internal_predicates}
    body = [f"  {line}" for line in lines[1:-1]
            if line and line.split(" ", 1)[0].split(")", 1)[0] not in internal]
    return "\n".join(["(:predicates", *body, ")"])


def _predicates_from_table(domain: PlanningDomain) -> str:
    lines = []
    for predicate, types in domain.predicates.items():
        variables = domain.param_names(predicate)
        args = " ".join(f"{v} - {t}" for v, t in zip(variables, types, strict=True))
        lines.append(f"  ({predicate} {args})" if args else f"  ({predicate})")
    return "\n".join(["(:predicates", *lines, ")"])


def system_prompt(prompt: GoalPrompt, domain: PlanningDomain, predicates: str | None = None) -> str:
    """The system message: what to do, then the domain's predicates."""
    block = predicates if predicates is not None else domain_predicates(domain)
    return f"{prompt.instructions}\n\n(define (domain {domain.name})\n{block})"


def goal_messages(task: str, prompt: GoalPrompt, domain: PlanningDomain,
                  predicates: str | None = None) -> list[dict[str, str]]:
    """System message, the few-shot turns, and the task as the last user message."""
    messages = [{"role": "system", "content": system_prompt(prompt, domain, predicates)}]
    for question, answer in prompt.few_shot:
        messages.append({"role": "user", "content": task_line(question, prompt.task_prefix)})
        messages.append({"role": "assistant", "content": answer})
    messages.append({"role": "user", "content": task_line(task, prompt.task_prefix)})
    return messages


def task_line(task: str, prefix: str = "") -> str:
    """The task as the few-shot turns phrase it: ``<prefix><sentence>``, spaces collapsed and
    blank lines dropped, but its lines kept (a recipe's ingredients and directions are lines)."""
    lines = (" ".join(line.split()) for line in task.splitlines())
    sentence = "\n".join(line for line in lines if line)
    head = prefix.strip().lower()
    if head and sentence.lower().startswith(head):
        sentence = sentence[len(head) :].strip()
    return prefix + sentence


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


class LLMLanguage:
    """`LanguageModel` on an OpenAI-compatible chat model (``--language llm``)."""

    name = "llm"

    def __init__(
        self,
        client: ChatModel,
        prompt: GoalPrompt,
        domain: PlanningDomain,
        *,
        validate: Callable[[str], Any] | None = None,
        predicates: str | None = None,
        max_tokens: int = 200,
    ) -> None:
        self.client = client
        self.prompt = prompt
        self.domain = domain
        self.validate = validate or self._parse
        self.predicates = predicates
        self.max_tokens = max_tokens
        self.last_completions: tuple[Completion, ...] = ()
        self._constraint: Constraint | None = None

    @classmethod
    def build(cls, parts: Parts) -> LLMLanguage:
        """``--language llm``: the configured endpoint behind the cache; ConfigError if none."""
        chat = parts.chat("language: LLM")
        environment = parts.environment
        return cls(chat, environment.goal_prompt(), environment.domain)

    def _parse(self, text: str) -> Any:
        from llmdp.pddl.goal import parse_goal

        return parse_goal(text, self.domain)

    @property
    def constrain(self) -> str:
        """``grammar``, ``json`` or ``off``: how the client's endpoint constrains answers."""
        shape = getattr(self.client, "shape", None)
        return getattr(shape, "mode", "off")

    def _ask(self, messages: list[dict[str, str]]) -> Completion:
        mode = self.constrain
        if mode == "off":
            return self.client.complete(messages, max_tokens=self.max_tokens)
        if self._constraint is None:
            self._constraint = goal_constraint(self.domain)
        if mode == "json":
            messages = [*messages[:-1], {"role": "user",
                                         "content": f"{messages[-1]['content']}\n{JSON_HINT}"}]
        return self.client.complete(messages, max_tokens=self.max_tokens,
                                    constraint=self._constraint)

    def _goal_text(self, answer: Completion) -> str:
        if self.constrain == "json":
            written = json_goal_text(answer.text)
            if written is not None:
                return written
        return extract_goal(answer.text)

    def goal(self, task: str) -> GoalAnswer:
        """A validated PDDL goal for ``task``; one corrected retry, then GoalError."""
        messages = goal_messages(task, self.prompt, self.domain, self.predicates)
        first = self._ask(messages)
        completions = [first]
        self.last_completions = tuple(completions)
        goal_text = self._goal_text(first)
        try:
            self.validate(goal_text)
        except GoalError as exc:
            if first.cut:
                raise self._failure(task, first.cut_message(), completions) from None
            repair = [
                *messages,
                {"role": "assistant", "content": first.text},
                {"role": "user", "content": REPAIR.format(reason=_one_line(exc))},
            ]
            second = self._ask(repair)
            completions.append(second)
            self.last_completions = tuple(completions)
            goal_text = self._goal_text(second)
            try:
                self.validate(goal_text)
            except GoalError as again:
                why = (second.cut_message() if second.cut else
                       f"even after one correction: {_one_line(again)} "
                       f"(answer: {_one_line(goal_text)[:160]!r}). Fix: use a stronger "
                       "--model, or --language offline")
                raise self._failure(task, why, completions) from None
        thoughts = [c.reasoning for c in completions if c.reasoning]
        return GoalAnswer(
            goal_text=goal_text,
            prompt_tokens=sum(c.prompt_tokens for c in completions),
            completion_tokens=sum(c.completion_tokens for c in completions),
            reasoning_tokens=sum(c.reasoning_tokens for c in completions),
            reasoning=trace_reasoning("\n".join(thoughts)),
            repairs=len(completions) - 1,
        )

    def _failure(self, task: str, why: str, completions: list[Completion]) -> GoalError:
        return GoalError(
            f"the LLM ({self.client.model}) gave no valid goal for "
            f"{task_line(task, self.prompt.task_prefix)!r}: {why}",
            prompt_tokens=sum(c.prompt_tokens for c in completions),
            completion_tokens=sum(c.completion_tokens for c in completions),
            reasoning_tokens=sum(c.reasoning_tokens for c in completions),
        )


def _one_line(value: object) -> str:
    return " ".join(str(value).split())
