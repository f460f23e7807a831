"""The ReAct baseline (the paper's appendix): a chat model acting in ALFWorld from two examples.

The chat: the paper's short system message, the two worked examples of the episode's task
type as user/assistant turns, then the episode. The model answers "> think: ..." (answered
"OK.", no game step) or "> action" (sent to the game as written, after light normalising and
the paper's put-spelling fix). `steps` counts actions only. The episode stops when the game is
won or hits its step limit, when the model keeps answering off the action format (apologies,
chatter) or keeps thinking without acting, or when the conversation would overflow the
context; each stop has its reason in `error`.
"""

from __future__ import annotations

import random
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from llmdp.agent import Episode
from llmdp.baselines.examples import (
    THINK_PREFIX,
    THINK_REPLY,
    Example,
    example_messages,
    load_examples,
    opening,
    task_type_of_task,
)
from llmdp.envs.alfworld import AlfworldEnv
from llmdp.errors import ConfigError, DataError, LLMError
from llmdp.llm.client import ChatModel, Completion
from llmdp.llm.usage import count_message_tokens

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

DEFAULT_MAX_CONTEXT_TOKENS = 16_384
# Off-format answers in a row before the episode is given up; only an action breaks a streak
# (a model that apologises, thinks, then apologises again is still stuck).
DEFAULT_MAX_INVALID = 3
DEFAULT_MAX_THOUGHTS = 5  # thoughts in a row without an action before it is given up
DEFAULT_MAX_ANSWER_TOKENS = 150  # a thought in the examples is under 60 tokens

# First words of ALFWorld's commands; an answer starting otherwise is off the action format.
VERBS = frozenset({
    "go", "open", "close", "take", "move", "put", "clean", "heat", "cool", "slice", "use",
    "examine", "look", "inventory", "help", "toggle",
})
_NAME = r"[a-z]+ \d+"
# The paper's fix: chat models write "put X in R" or "on R" where the game wants its own
# spelling ("put X in/on R" then, "move X to R" in this data): rewrite any of them to it.
_PUT = re.compile(
    rf"^(?:put|move|place) ({_NAME}) (?:in/on|in|on|into|onto|inside|to|in to|on to|on top of) "
    rf"(?:the )?({_NAME})$"
)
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


def normalise_command(text: str, put_template: str = "move {o} to {r}") -> str:
    """Lower case, single spaces, no quotes or final period, and the game's put spelling."""
    command = " ".join(text.strip().strip("`'\"").split()).lower().rstrip(".").strip()
    match = _PUT.match(command)
    if match:
        return put_template.format(o=match.group(1), r=match.group(2))
    return command


def parse_answer(text: str, put_template: str = "move {o} to {r}") -> Answer:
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
    command = normalise_command(line, put_template)
    words = command.split()
    if words and words[0] in VERBS and (words[0] != "go" or words[1:2] == ["to"]):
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
        examples: Mapping[str, Sequence[Example]] | None = None,
        show_admissible: bool = False,
        max_context_tokens: int = DEFAULT_MAX_CONTEXT_TOKENS,
        max_invalid: int = DEFAULT_MAX_INVALID,
        max_thoughts: int = DEFAULT_MAX_THOUGHTS,
        max_answer_tokens: int = DEFAULT_MAX_ANSWER_TOKENS,
    ) -> None:
        if max_invalid < 1 or max_thoughts < 1:
            raise ConfigError("ReAct's max_invalid and max_thoughts must be at least 1")
        self.client = client
        self.examples = dict(examples) if examples is not None else load_examples()
        self.show_admissible = show_admissible
        self.max_context_tokens = max_context_tokens
        self.max_invalid = max_invalid
        self.max_thoughts = max_thoughts
        self.max_answer_tokens = max_answer_tokens

    def system_prompt(self) -> str:
        """The paper's system message (plus one line when admissible commands are shown)."""
        return f"{SYSTEM_PROMPT}\n{ADMISSIBLE_NOTE}" if self.show_admissible else SYSTEM_PROMPT

    def examples_for(self, task_type: str) -> Sequence[Example]:
        """The two worked examples of this task type."""
        try:
            return self.examples[task_type]
        except KeyError:
            raise DataError(
                f"no ReAct examples for task type {task_type!r}: rebuild them with "
                "`python scripts/build_react_examples.py`"
            ) from None

    def prompt(self, task_type: str, scene: str, task: str,
               admissible: Sequence[str] = ()) -> list[dict[str, str]]:
        """System message, the two examples of `task_type`, then the episode's opening."""
        messages = [{"role": "system", "content": self.system_prompt()}]
        for example in self.examples_for(task_type):
            messages.extend(example_messages(example))
        first = opening(scene, task)
        if self.show_admissible:
            first = with_admissible(first, admissible)
        messages.append({"role": "user", "content": first})
        return messages

    def run(self, env: AlfworldEnv, rng: random.Random | None = None) -> Episode:
        """Play one episode to its end; the reason for any stop short of winning is in `error`."""
        return _Episode(self, env).play()


class _Episode:
    """The state of one ReAct episode: the conversation, its token count and the trace."""

    def __init__(self, agent: ReactAgent, env: AlfworldEnv) -> None:
        self.agent = agent
        self.env = env
        self.episode = Episode()
        self.messages: list[dict[str, str]] = []
        self.context_tokens = 0
        self.thoughts: list[str] = []  # since the last action
        self.invalid: list[str] = []  # since the last action
        self.calls: list[dict[str, Any]] = []  # since the last action
        self.invalid_streak = 0
        self.thought_streak = 0
        self.totals = {"think_steps": 0, "invalid_answers": 0, "apologies": 0}

    def play(self) -> Episode:
        start = self.env.reset()
        game = getattr(self.env, "game", None)
        task_type = getattr(game, "task_type", None) or task_type_of_task(start.task)
        examples = self.agent.examples_for(task_type)
        self.episode.trace.append({
            "kind": "episode", "task": start.task, "scene": start.scene,
            "react_examples": [e.game for e in examples],
        })
        self._extend(self.agent.prompt(task_type, start.scene, start.task, start.admissible))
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
            answer = parse_answer(completion.text, self.env.put_template)
            self._count(completion, answer)
            if answer.kind == "think":
                if self._think(answer):
                    return
            elif answer.kind == "invalid":
                if self._invalid(answer):
                    return
            elif self._act(answer, completion.text):
                return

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
        self.episode.prompt_tokens += completion.prompt_tokens
        self.episode.completion_tokens += completion.completion_tokens
        call: dict[str, Any] = {
            "purpose": answer.kind,
            "prompt_tokens": completion.prompt_tokens,
            "completion_tokens": completion.completion_tokens,
            "cached": completion.cached,
        }
        if completion.estimated:
            call["estimated"] = True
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
        self.episode.steps = step.steps
        record: dict[str, Any] = {
            "kind": "step", "step": step.steps, "action": answer.text,
            "observation": step.observation,
            "thought": "\n".join(self.thoughts) or None,
            "llm_calls": self.calls,
        }
        if self.invalid:
            record["invalid"] = self.invalid
        if raw.strip() != f"> {answer.text}":
            record["answer"] = raw
        self.episode.trace.append(record)
        self.thoughts, self.invalid, self.calls = [], [], []
        self.invalid_streak = self.thought_streak = 0
        if step.won:
            self.episode.success = True
            return True
        if step.done:
            self.episode.error = f"step limit ({self.env.step_limit}) reached"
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
        self.episode.trace[0].update(self.totals)
        if self.calls:
            pending: dict[str, Any] = {"kind": "pending", "llm_calls": self.calls,
                                       "thought": "\n".join(self.thoughts) or None}
            if self.invalid:
                pending["invalid"] = self.invalid
            self.episode.trace.append(pending)


def build_react_agent(config: Any, console: Any = None) -> ReactAgent:
    """`--agent react`: the configured endpoint behind the cache, and the package's examples."""
    from llmdp.llm.factory import NO_ENDPOINT, build_chat, describe

    try:
        chat = build_chat(config)
    except ConfigError as exc:
        if str(exc) != NO_ENDPOINT:
            raise
        raise ConfigError(
            "--agent react needs an LLM endpoint: set OPENAI_API_KEY (OpenAI), or "
            "OPENAI_BASE_URL / --base-url for a local OpenAI-compatible server (e.g. "
            "http://localhost:8000/v1 for vLLM); ReAct has no offline mode (use --agent llmdp)"
        ) from None
    agent = ReactAgent(
        chat,
        load_examples(),
        show_admissible=bool(getattr(config, "react_show_admissible", False)),
        max_context_tokens=int(
            getattr(config, "react_max_context", None) or DEFAULT_MAX_CONTEXT_TOKENS),
    )
    if console is not None:
        shown = ", admissible commands shown" if agent.show_admissible else ""
        console.print(f"agent: ReAct{shown}; {describe(chat)}", style="dim")
    return agent
