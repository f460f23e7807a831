"""The ReAct baseline (the paper's appendix): a chat model acting in a text game from examples.

The chat: the paper's short system message, the environment's worked examples of the episode's
task type as user/assistant turns (ALFWorld: two per type), then the episode. The model answers
"> think: ..." (answered "OK.", no game step) or "> action" (sent to the game after the
environment's light normalising, e.g. ALFWorld's put-spelling fix). `steps` counts actions
only. The episode stops when the game is won or lost or hits its step limit, when the model
keeps answering off the action format (apologies, chatter) or keeps thinking without acting, or
when the conversation would overflow the context; each stop has its reason in `error`.
"""

from __future__ import annotations

import random
import re
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

from llmdp.baselines.react_format import THINK_PREFIX, THINK_REPLY
from llmdp.config import RunConfig
from llmdp.envs.contract import Environment, GameEnv, Reset
from llmdp.episode import Episode, EpisodeStart, LLMCall, Pending, ReactStep
from llmdp.errors import ConfigError, DataError, LLMError
from llmdp.llm.answers import trace_reasoning
from llmdp.llm.client import ChatModel, Completion
from llmdp.llm.usage import count_message_tokens

if TYPE_CHECKING:
    from llmdp.parts import Parts

# The paper's Table (sys-react): a chat model's conversational habits steered away.
SYSTEM_PROMPT = (
    "Interact with a household to solve a task.\n"
    "Only reply with > followed by the action to take or 'think'.\n"
    "Do not apologize.\n"
    "Follow the format of the two examples below."
)
ADMISSIBLE_NOTE = "Each observation ends with the commands the game accepts now."
ADMISSIBLE_PREFIX = "Admissible commands: "
# Said instead of a game step when an answer is neither an action nor a thought.
FORMAT_REMINDER = (
    "Invalid answer. Reply with > followed by one action (for example: > go to cabinet 1), "
    "or with > think: followed by a short thought."
)

DEFAULT_MAX_CONTEXT_TOKENS = RunConfig.react_max_context  # `--react-max-context`
# Off-format answers in a row before the episode is given up; only an action breaks a streak
# (a model that apologises, thinks, then apologises again is still stuck).
DEFAULT_MAX_INVALID = 3
DEFAULT_MAX_THOUGHTS = 5  # thoughts in a row without an action before it is given up
DEFAULT_MAX_ANSWER_TOKENS = 150  # a thought in the examples is under 60 tokens

_THINK = re.compile(r"think\b\s*:?\s*(.*)$", re.IGNORECASE | re.DOTALL)
_APOLOGY = re.compile(r"\b(?:sorry|apologi[sz]e|apologies|my mistake)\b", re.IGNORECASE)
_CONTEXT_ERROR = re.compile(
    r"context.length|context window|maximum context|too many tokens|prompt is too long|"
    r"exceeds? the (?:model'?s? )?(?:maximum|max|context)",
    re.IGNORECASE,
)


@dataclass(frozen=True)
class Answer:
    """One model answer, read: an action to send, a thought, or an invalid answer and why."""

    kind: str  # "act" | "think" | "invalid"
    text: str  # the command, the thought, or the raw answer
    reason: str | None = None  # for "invalid": "empty", "apology" or "off-format"


class WorkedExample(Protocol):
    """One solved episode of an environment's ReAct examples."""

    game: str

    def messages(self) -> list[dict[str, str]]: ...


ReadCommand = Callable[[str], "str | None"]


def parse_answer(text: str, read_command: ReadCommand) -> Answer:
    """Read "> think: ..." or "> command" (the ">" optional) from the model's first answer line."""
    lines = [line.strip() for line in text.strip().splitlines() if line.strip()]
    if not lines:
        return Answer("invalid", text, "empty")
    marked = next((line for line in lines if ">" in line), None)
    line = marked.split(">", 1)[1].strip() if marked is not None else lines[0]
    think = _THINK.match(line)
    if think:
        thought = think.group(1).strip()
        return Answer("think", thought) if thought else Answer("invalid", text, "empty")
    command = read_command(line)
    if command is not None:
        return Answer("act", command)
    return Answer("invalid", text, "apology" if _APOLOGY.search(text) else "off-format")


def with_admissible(observation: str, admissible: Sequence[str]) -> str:
    """The observation followed by the commands the game accepts now."""
    return f"{observation}\n{ADMISSIBLE_PREFIX}{', '.join(admissible)}"


class ReactAgent:
    """ReAct on any OpenAI-compatible chat model; `run(env, rng)` plays one episode."""

    def __init__(
        self,
        client: ChatModel,
        environment: Environment,
        examples: Mapping[str, Sequence[WorkedExample]] | None = None,
        show_admissible: bool = False,
        max_context_tokens: int = DEFAULT_MAX_CONTEXT_TOKENS,
        max_invalid: int = DEFAULT_MAX_INVALID,
        max_thoughts: int = DEFAULT_MAX_THOUGHTS,
        max_answer_tokens: int = DEFAULT_MAX_ANSWER_TOKENS,
    ) -> None:
        if max_invalid < 1 or max_thoughts < 1:
            raise ConfigError("ReAct's max_invalid and max_thoughts must be at least 1")
        self.client = client
        self.environment = environment
        self.examples = dict(examples if examples is not None else environment.react_examples())
        self.show_admissible = show_admissible
        self.max_context_tokens = max_context_tokens
        self.max_invalid = max_invalid
        self.max_thoughts = max_thoughts
        self.max_answer_tokens = max_answer_tokens

    def system_prompt(self) -> str:
        """The paper's system message (plus one line when admissible commands are shown)."""
        return f"{SYSTEM_PROMPT}\n{ADMISSIBLE_NOTE}" if self.show_admissible else SYSTEM_PROMPT

    def examples_for(self, task_type: str) -> Sequence[WorkedExample]:
        """The worked examples of this task type."""
        try:
            return self.examples[task_type]
        except KeyError:
            raise DataError(
                f"no ReAct examples for task type {task_type!r}: rebuild them with "
                "`llmdp data --env ENV --rebuild react-examples`"
            ) from None

    def prompt(self, task_type: str, reset: Reset) -> list[dict[str, str]]:
        """System message, the examples of `task_type`, then the episode's opening."""
        messages = [{"role": "system", "content": self.system_prompt()}]
        for example in self.examples_for(task_type):
            messages.extend(example.messages())
        first = self.environment.react_opening(reset)
        if self.show_admissible:
            first = with_admissible(first, reset.admissible)
        messages.append({"role": "user", "content": first})
        return messages

    def run(self, env: GameEnv, rng: random.Random | None = None) -> Episode:
        """Play one episode to its end; the reason for any stop short of winning is in `error`."""
        return _Episode(self, env).play()


class _Episode:
    """The state of one ReAct episode: the conversation, its token count and the trace."""

    def __init__(self, agent: ReactAgent, env: GameEnv) -> None:
        self.agent = agent
        self.env = env
        self.episode = Episode()
        self.messages: list[dict[str, str]] = []
        self.context_tokens = 0
        self.thoughts: list[str] = []  # since the last action
        self.invalid: list[str] = []  # since the last action
        self.calls: list[LLMCall] = []  # since the last action
        self.invalid_streak = 0
        self.thought_streak = 0
        self.totals = {"think_steps": 0, "invalid_answers": 0, "apologies": 0}
        self.start: Reset | None = None

    def play(self) -> Episode:
        start = self.start = self.env.reset()
        self.episode.record_start(start)
        task_type = self.env.game.task_type or self.agent.environment.task_type_of(start.task)
        examples = self.agent.examples_for(task_type)
        self.episode.trace.append(EpisodeStart(
            task=start.task, scene=start.info.get("scene"),
            extra={"react_examples": [e.game for e in examples]},
        ))
        self._extend(self.agent.prompt(task_type, start))
        try:
            self._loop()
        finally:
            self._close()
        return self.episode

    def _loop(self) -> None:
        agent, episode = self.agent, self.episode
        while True:
            needed = self.context_tokens + agent.max_answer_tokens
            if needed > agent.max_context_tokens:
                episode.error = (
                    f"context overflow: the conversation would need {needed} tokens "
                    f"({self.context_tokens} sent + {agent.max_answer_tokens} for the answer), "
                    f"over the limit of {agent.max_context_tokens}; raise it "
                    "(--react-max-context) for a model with a longer context"
                )
                return
            completion = self._ask()
            if completion is None:
                return
            answer = parse_answer(completion.text, self._read_command)
            self._count(completion, answer)
            if answer.kind == "think":
                if self._think(answer):
                    return
            elif answer.kind == "invalid":
                if self._invalid(answer):
                    return
            elif self._act(answer, completion.text):
                return

    def _read_command(self, text: str) -> str | None:
        assert self.start is not None
        return self.agent.environment.read_command(text, self.start)

    def _ask(self) -> Completion | None:
        try:
            return self.agent.client.complete(self.messages,
                                              max_tokens=self.agent.max_answer_tokens)
        except LLMError as exc:
            message = " ".join(str(exc).split())
            if _CONTEXT_ERROR.search(message):
                self.episode.error = f"context overflow (refused by the server): {message}"
            else:
                self.episode.error = f"llm: {message}"
            return None

    def _count(self, completion: Completion, answer: Answer) -> None:
        detail: dict[str, object] = {"estimated": True} if completion.estimated else {}
        if completion.reasoning:
            detail["reasoning"] = trace_reasoning(completion.reasoning)
        if completion.cut:
            detail["cut"] = completion.cut_message()
        call = LLMCall(answer.kind, completion.prompt_tokens, completion.completion_tokens,
                       completion.cached, detail, reasoning_tokens=completion.reasoning_tokens)
        self.episode.count([call])
        self.calls.append(call)

    def _think(self, answer: Answer) -> bool:
        self.thoughts.append(answer.text)
        self.totals["think_steps"] += 1
        self.thought_streak += 1
        self._extend([{"role": "assistant", "content": f"> {THINK_PREFIX}{answer.text}"},
                      {"role": "user", "content": THINK_REPLY}])
        if self.thought_streak >= self.agent.max_thoughts:
            self.episode.error = (
                f"the model thought {self.thought_streak} times in a row without acting "
                f"(last: {answer.text[:120]!r}); use a stronger --model"
            )
            return True
        return False

    def _invalid(self, answer: Answer) -> bool:
        self.invalid.append(answer.text[:300])
        self.totals["invalid_answers"] += 1
        self.totals["apologies"] += answer.reason == "apology"
        self.invalid_streak += 1
        self._extend([{"role": "assistant", "content": answer.text},
                      {"role": "user", "content": FORMAT_REMINDER}])
        if self.invalid_streak >= self.agent.max_invalid:
            what = "apologised" if answer.reason == "apology" else "answered off the action format"
            last = " ".join(answer.text.split())[:120]
            self.episode.error = (
                f"the model {what}: {self.invalid_streak} answers in a row were neither an "
                f"action nor a thought ({self.totals['invalid_answers']} in the episode; last: "
                f"{last!r}); use a stronger --model or one that follows instructions"
            )
            return True
        return False

    def _act(self, answer: Answer, raw: str) -> bool:
        step = self.env.step(answer.text)
        self.episode.record_step(step)
        self.episode.trace.append(ReactStep(
            step=step.steps, action=answer.text, observation=step.observation,
            thought="\n".join(self.thoughts) or None, llm_calls=self.calls,
            invalid=self.invalid or None,
            answer=raw if raw.strip() != f"> {answer.text}" else None,
        ))
        self.thoughts, self.invalid, self.calls = [], [], []
        self.invalid_streak = self.thought_streak = 0
        if step.won:
            self.episode.success = True
            return True
        if step.done:
            self.episode.error = (f"step limit ({self.env.step_limit}) reached" if step.truncated
                                  else f"lost: {step.observation.strip()[:200]}")
            return True
        observation = step.observation
        if self.agent.show_admissible:
            observation = with_admissible(observation, step.admissible)
        self._extend([{"role": "assistant", "content": f"> {answer.text}"},
                      {"role": "user", "content": observation}])
        return False

    def _extend(self, messages: list[dict[str, str]]) -> None:
        # A running count: recounting the whole conversation every call would be quadratic.
        self.messages.extend(messages)
        self.context_tokens += count_message_tokens(messages)

    def _close(self) -> None:
        """The episode's counts go in its first trace record; calls after the last action last."""
        start = self.episode.trace[0]
        assert isinstance(start, EpisodeStart)
        start.extra.update(self.totals)
        if self.calls:
            self.episode.trace.append(Pending(llm_calls=self.calls,
                                              thought="\n".join(self.thoughts) or None,
                                              invalid=self.invalid or None))


@contextmanager
def react_agent(parts: Parts) -> Iterator[ReactAgent]:
    """`--agent react`: the configured endpoint behind the cache, and the environment's
    examples; ConfigError when no endpoint is set (ReAct has no offline mode)."""
    from llmdp.llm.factory import NO_ENDPOINT

    try:
        chat = parts.chat("agent: ReAct" + (", admissible commands shown"
                                             if parts.config.react_show_admissible else ""))
    except ConfigError as exc:
        if str(exc) != NO_ENDPOINT:
            raise
        raise ConfigError(
            "--agent react needs an LLM endpoint: set OPENAI_API_KEY (OpenAI), or "
            "OPENAI_BASE_URL / --base-url for a local OpenAI-compatible server (e.g. "
            "http://localhost:8000/v1 for vLLM); ReAct has no offline mode (use --agent llmdp)"
        ) from None
    yield ReactAgent(
        chat, parts.environment,
        show_admissible=parts.config.react_show_admissible,
        max_context_tokens=parts.config.react_max_context,
    )
