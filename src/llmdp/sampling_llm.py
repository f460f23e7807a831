"""The paper's LLM belief sampling: the model ranks the likely values of one unknown predicate.

Given the known world as text, an unknown such as ``(inReceptacle mug_1 ?x)`` and its options,
the model answers with a list of its top-N values. The answer is parsed leniently (JSON, a
Python literal, quoted names or a plain comma list); values that are not among the options
are hallucinations and are replaced by random options, as in the paper, and counted.
"""

from __future__ import annotations

import ast
import json
import random
import re
from collections.abc import Sequence
from dataclasses import dataclass

from llmdp.llm.client import ChatModel

SYSTEM = "You help a household robot guess where things are. What it knows, as PDDL facts:\n{facts}"
QUESTION = (
    "Unknown: ({predicate} {obj} ?x)\n"
    "Possible values of ?x: {options}\n"
    "Reply with only a JSON list of the {n} most likely values of ?x, most likely first."
)


@dataclass(frozen=True)
class Ranking:
    """The values to sample, most likely first, and what it cost."""

    values: tuple[str, ...]
    hallucinated: int  # values the model named that are not options (each replaced)
    filled: int  # empty slots (a short or repetitive answer) filled with random options
    prompt_tokens: int
    completion_tokens: int
    cached: bool
    answer: str  # the model's raw text, for the trace

    @property
    def tokens(self) -> int:
        """Prompt plus completion tokens."""
        return self.prompt_tokens + self.completion_tokens


def belief_messages(
    known_facts_text: str, predicate: str, obj: str, options: Sequence[str], n: int
) -> list[dict[str, str]]:
    """The two messages of a belief query: known facts as system, the question as user."""
    return [
        {"role": "system", "content": SYSTEM.format(facts=known_facts_text.strip())},
        {
            "role": "user",
            "content": QUESTION.format(
                predicate=predicate, obj=obj, options=json.dumps(list(options)), n=n
            ),
        },
    ]


def parse_list(text: str, options: Sequence[str] = ()) -> list[str]:
    """The items of the list in a model's answer, however it was written.

    A bracketed list is read as JSON, as a Python literal, or as quoted or comma-separated
    names. Without brackets, the options mentioned in the text are taken in order of mention,
    else bare comma-separated names; prose with neither gives no items.
    """
    body = re.sub(r"```[a-zA-Z]*", "", text)
    match = re.search(r"\[.*?\]", body, flags=re.DOTALL)
    if match:
        for loader in (json.loads, ast.literal_eval):
            try:
                value = loader(match.group(0))
            except (ValueError, SyntaxError, TypeError, MemoryError, RecursionError):
                continue
            if isinstance(value, (list, tuple)):
                return [str(v) for v in value]
        return _loose_items(match.group(0)[1:-1])
    mentioned = _mentions(body, options)
    if mentioned:
        return mentioned
    # Bare names ("sofa_1, bed_2") still count; sentences are no list at all.
    items = _loose_items(body)
    return items if all(len(item.split()) == 1 for item in items) else []


def _loose_items(body: str) -> list[str]:
    quoted = re.findall(r"[\"']([^\"'\n]+)[\"']", body)
    if quoted:
        return quoted
    parts = re.split(r"[,\n;]", body)
    items = [re.sub(r"^\s*(?:[-*•]|\d+[.)])\s*", "", p).strip(" .`[]") for p in parts]
    return [item for item in items if item]


def _mentions(text: str, options: Sequence[str]) -> list[str]:
    found: list[tuple[int, str]] = []
    for option in options:
        words = [re.escape(w) for w in re.split(r"[\s_\-]+", option) if w]
        if not words:
            continue
        pattern = r"(?<![\w])" + r"[\s_\-]+".join(words) + r"(?![\w])"
        hit = re.search(pattern, text, flags=re.IGNORECASE)
        if hit:
            found.append((hit.start(), option))
    return [option for _, option in sorted(found)]


def _norm(name: str) -> str:
    # "Cabinet 1", "cabinet-1" and "cabinet_1" all name the PDDL constant cabinet_1.
    return re.sub(r"[\s\-]+", "_", name.strip().strip("()").lower())


def choose_values(
    items: Sequence[str], options: Sequence[str], n: int, rng: random.Random
) -> tuple[list[str], int, int]:
    """Map answer items onto ``n`` distinct options: (values, hallucinated, filled)."""
    by_norm = {_norm(o): o for o in options}
    values: list[str] = []
    hallucinated = 0

    def unused() -> list[str]:
        return [o for o in options if o not in values]

    for item in items:
        if len(values) >= n:
            break
        option = by_norm.get(_norm(item))
        if option is None:
            hallucinated += 1
            # The paper replaces a hallucination by a random option; we pick an unused one so
            # that the N sampled worlds stay distinct.
            values.append(rng.choice(unused()))
        elif option not in values:
            values.append(option)
    filled = 0
    while len(values) < n:
        values.append(rng.choice(unused()))
        filled += 1
    return values, hallucinated, filled


def rank_candidates(
    client: ChatModel,
    known_facts_text: str,
    predicate: str,
    obj: str,
    options: Sequence[str],
    top_n: int,
    *,
    rng: random.Random | None = None,
    max_tokens: int | None = None,
) -> Ranking:
    """Ask the model for the ``top_n`` likeliest options (fewer if there are fewer options)."""
    options = list(dict.fromkeys(options))
    n = min(top_n, len(options))
    if n <= 0:
        return Ranking((), 0, 0, 0, 0, False, "")
    messages = belief_messages(known_facts_text, predicate, obj, options, n)
    # A value is a few tokens, with quotes and commas around it.
    answer = client.complete(messages, max_tokens=max_tokens or 16 + 12 * n)
    values, hallucinated, filled = choose_values(
        parse_list(answer.text, options), options, n, rng or random.Random(0)
    )
    return Ranking(
        values=tuple(values),
        hallucinated=hallucinated,
        filled=filled,
        prompt_tokens=answer.prompt_tokens,
        completion_tokens=answer.completion_tokens,
        cached=answer.cached,
        answer=answer.text,
    )
