"""The paper's LLM belief sampling, made cheap: the model ranks where an unseen object may be.

Given the known world as PDDL facts, an unknown such as ``(inReceptacle mug ?x)`` and its
options, the model answers with a list of its likeliest values. The answer is parsed leniently
(JSON, a Python literal, quoted names or a plain comma list); values that are not among the
options are hallucinations and are replaced by random options, as in the paper, and counted.

`LLMSampler` (``--sampler llm``) asks once per object class and episode for a ranking and
reuses it as candidates are ruled out; the paper asked again at every replan, which is most of
its 4.7k tokens per episode (``--resample-every-replan`` restores that behaviour).
"""

from __future__ import annotations

import ast
import json
import random
import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from llmdp.episode import LLMCall
from llmdp.llm.answers import trace_reasoning
from llmdp.llm.client import ChatModel
from llmdp.llm.shaping import choice_constraint
from llmdp.sampling.base import Beliefs, BeliefSampler, Sample, dedupe
from llmdp.world.base import PLACEHOLDER_MARK

if TYPE_CHECKING:
    from llmdp.parts import Parts
    from llmdp.world.base import WorldModel

SYSTEM = "You guess where unseen objects are in a household. Known facts (PDDL):\n{facts}"
# Options space-separated as in PDDL: a third fewer tokens than a JSON list of the same names.
QUESTION = (
    "Unknown: ({predicate} {obj} ?x)\n"
    "Options for ?x: {options}\n"
    "Reply with a JSON list of the {n} likeliest options, most likely first."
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
    reasoning_tokens: int = 0  # part of completion_tokens
    reasoning: str = ""  # what the model thought first, for the trace
    cut: str = ""  # why the answer stopped short (the token limit), if it did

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
                predicate=predicate, obj=obj, options=" ".join(options), n=n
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
    named = {by_norm[_norm(i)] for i in items if _norm(i) in by_norm}
    values: list[str] = []
    hallucinated = 0

    def unused() -> list[str]:
        # Not one the model names further on either, so a stand-in never takes its place.
        free = [o for o in options if o not in values]
        return [o for o in free if o not in named] or free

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
    params: dict[str, object] = {"max_tokens": max_tokens or 16 + 12 * n}
    if getattr(getattr(client, "shape", None), "mode", "off") != "off":
        params["constraint"] = choice_constraint(options, n)  # only options, exactly n
    answer = client.complete(messages, **params)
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
        reasoning_tokens=answer.reasoning_tokens,
        reasoning=trace_reasoning(answer.reasoning),
        cut=answer.cut_message() if answer.cut else "",
    )


# ----- the sampler -----

PREDICATE = "inReceptacle"  # without a world model to ask (its `location_predicate`)
RANKING_SIZE = 6  # values asked for once per object: two replans' worth at the default n=3
NOTHING_KNOWN = "(nothing seen yet)"


def known_facts(world: WorldModel | None) -> str:
    """W in a few PDDL facts (the world model's own summary), or that nothing is known."""
    return NOTHING_KNOWN if world is None else world.known_facts()


class LLMSampler(BeliefSampler):
    """``--sampler llm``: worlds from the model's ranking of each unseen object's candidates.

    By default each object class is asked about once per episode (copies of a class, as in
    "put two pens", share the answer: the model cannot tell them apart), for a ranking of
    ``ranking_size`` candidates. As receptacles are looked in, they drop out of the ranking and
    the next ones move up; when it runs out, the remaining candidates follow in random order.
    World i places every placeholder at its i-th remaining choice. With
    ``resample_every_replan`` the model is asked again, for the top n, at every replan, with
    the facts known by then (the paper's behaviour, and its token cost).

    Unlike random draws, these worlds do not change while nothing is learned, so a plan that
    learns nothing would be chosen again and again: a step that did nothing (the domain lets
    "use desklamp" assume a lamp in a closed drawer), or walks between closed receptacles where
    the sampled worlds already satisfy the goal. A replan in a state of W already seen at an
    earlier replan of the episode therefore moves the receptacles that state's worlds used at
    the agent's spot (else all of them) to the end of every order for the rest of the episode.
    """

    name = "llm"

    def __init__(
        self,
        client: ChatModel,
        *,
        resample_every_replan: bool = False,
        ranking_size: int = RANKING_SIZE,
    ) -> None:
        self.client = client
        self.resample_every_replan = resample_every_replan
        self.ranking_size = ranking_size
        self._world: WorldModel | None = None
        self._rankings: dict[str, tuple[str, ...]] = {}
        self._calls: list[LLMCall] = []
        self._demoted: list[str] = []
        self._offered: dict[tuple, list[Sample]] = {}  # W's fingerprint -> the worlds offered

    @classmethod
    def build(cls, parts: Parts) -> LLMSampler:
        """``--sampler llm``: the run's chat model; ConfigError naming the settings if none."""
        chat = parts.chat("sampler: LLM")
        return cls(chat, resample_every_replan=parts.config.resample_every_replan)

    def start_episode(self, world: WorldModel, goal: object = None) -> None:
        """Forget the last episode's rankings; read the facts from this episode's W."""
        self._world = world
        self._rankings = {}
        self._calls = []
        self._demoted = []
        self._offered = {}

    def drain_calls(self) -> list[LLMCall]:
        """The LLM calls made since the last drain (for the episode's tokens and trace)."""
        calls, self._calls = self._calls, []
        return calls

    def sample(self, beliefs: Beliefs, n: int, rng: random.Random) -> list[Sample]:
        live = {obj: sorted(cands) for obj, cands in sorted(beliefs.items()) if cands}
        if not live:
            return [{}]
        fingerprint = self._world.fingerprint() if self._world is not None else ()
        if self._world is not None and fingerprint in self._offered:
            self._demote(self._offered[fingerprint])
        if self.resample_every_replan:
            self._rankings = {}  # this replan's answers; copies of a class still share one
        orders = {}
        for obj, candidates in live.items():
            ranking = self._ranking(self._class_of(obj), candidates, n, rng)
            ranked = [r for r in ranking if r in candidates and r not in self._demoted]
            rest = [r for r in candidates if r not in ranked and r not in self._demoted]
            rng.shuffle(rest)
            orders[obj] = ranked + rest + [r for r in self._demoted if r in candidates]
        worlds = dedupe([
            {obj: order[i % len(order)] for obj, order in orders.items()} for i in range(n)
        ])
        self._offered[fingerprint] = worlds
        return worlds

    def _demote(self, worlds: list[Sample]) -> None:
        """Back here with nothing learned: what these worlds assumed led nowhere."""
        used = list(dict.fromkeys(r for world in worlds for r in world.values()))
        here = self._world.here() if self._world is not None else frozenset()
        stale = [r for r in used if r in here] or used
        self._demoted += [r for r in stale if r not in self._demoted]

    def _ranking(
        self, cls: str, candidates: list[str], n: int, rng: random.Random
    ) -> tuple[str, ...]:
        if cls in self._rankings:
            return self._rankings[cls]
        size = n if self.resample_every_replan else max(n, self.ranking_size)
        ranking = rank_candidates(
            self.client, known_facts(self._world), self._predicate(), cls, candidates, size, rng=rng
        )
        self._rankings[cls] = ranking.values
        detail: dict[str, object] = {
            "object": cls, "options": len(candidates), "values": list(ranking.values),
            "hallucinated": ranking.hallucinated, "filled": ranking.filled}
        if ranking.reasoning:
            detail["reasoning"] = ranking.reasoning
        if ranking.cut:
            detail["cut"] = ranking.cut
        self._calls.append(LLMCall(
            "belief", ranking.prompt_tokens, ranking.completion_tokens, ranking.cached,
            detail, reasoning_tokens=ranking.reasoning_tokens,
        ))
        return ranking.values

    def _predicate(self) -> str:
        return self._world.location_predicate if self._world is not None else PREDICATE

    def _class_of(self, name: str) -> str:
        if self._world is not None:
            return self._world.class_of(name)
        return name.rpartition(PLACEHOLDER_MARK)[0] or name
