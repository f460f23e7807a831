"""A scripted ReAct "model" that knows every game's expert walkthrough, for the scripted server.

For plumbing and end-to-end checks only: it is not a language model and its numbers say nothing
about ReAct. It reads the conversation the way a model would: the last user message holding
``Your task is to:`` opens the episode (the two worked examples come before it), and every
``> action`` after it, with the observation that answered it, is the history. The opening's
(task sentence, scene sentence) picks the games it can be; games of the same room and task
differ only in where the objects lie, so it follows the first candidate's walkthrough and
drops a candidate once the game says otherwise ("Nothing happens.", or an object to take is
not in sight), going on with the next one from the longest shared prefix. So steps equal the
walkthrough length whenever the first candidate is the right one.

It answers "> think: ..." once at the start (and once on each change of candidate), then
"> <next walkthrough command>". With ``apology_p`` / ``wrong_p`` it is imperfect: per turn it
apologises off the action format, or goes to a random receptacle of the scene (then goes
back before going on), drawn from a seed, the episode's opening and the turn, so the same
request always gets the same answer.

Intros (scene + task) come from resetting each game once, cached as JSON under /tmp, since the
scene sentence is rendered by the engine, not stored in the game file.
"""

from __future__ import annotations

import hashlib
import json
import random
import re
import tempfile
import threading
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from llmdp.envs.alfworld.engine import AlfworldEnv
from llmdp.envs.alfworld.games import Game, list_games
from llmdp.envs.alfworld.observe import parse_scene, split_intro

TASK_MARK = "Your task is to:"
NOTHING = "Nothing happens."
APOLOGY = "I apologize for the confusion. I will be more careful with the next action."
_TAKE = re.compile(r"^take (\S+ \d+) from (\S+ \d+)$")


def _cache_file(games: Sequence[Game]) -> Path:
    digest = hashlib.sha256("\n".join(str(g.path) for g in games).encode()).hexdigest()[:16]
    return Path(tempfile.gettempdir()) / f"llmdp-react-intros-{digest}.json"


def load_intros(games: Sequence[Game], cache: Path | None = None) -> dict[str, dict[str, Any]]:
    """game name -> scene, task and walkthrough; resets each game once, then reads the cache."""
    path = cache or _cache_file(games)
    if path.is_file():
        cached = json.loads(path.read_text(encoding="utf-8"))
        if set(cached) == {g.name for g in games}:
            return cached
    intros: dict[str, dict[str, Any]] = {}
    for game in games:
        with AlfworldEnv(game) as env:
            start = env.reset()
            scene, task = split_intro(start.text)
            intros[game.name] = {"scene": scene, "task": task,
                                 "walkthrough": list(env.walkthrough)}
    path.write_text(json.dumps(intros, sort_keys=True), encoding="utf-8")
    return intros


@dataclass
class _State:
    """Where the model is: which candidate, how far along it, what the game last said."""

    candidate: int = 0
    position: int = 0
    done: list[str] = field(default_factory=list)  # actions of the candidate that worked
    here: str = ""  # what the game said since the last go-to: what is in sight
    place: str = ""  # where the last go-to took us
    detour: bool = False  # a wrong action moved us: go back to the plan's last place first
    switched: bool = False  # the candidate changed since the last action


def _in_sight(name: str, observation: str) -> bool:
    return re.search(rf"\b{re.escape(name)}\b", observation) is not None


def _common_prefix(a: Sequence[str], b: Sequence[str]) -> int:
    n = 0
    while n < min(len(a), len(b)) and a[n] == b[n]:
        n += 1
    return n


class WalkthroughReactModel:
    """``handler(messages) -> str`` for ``ScriptedOpenAIServer``, playing ReAct by walkthrough."""

    def __init__(self, intros: dict[str, dict[str, Any]], seed: int = 0,
                 apology_p: float = 0.0, wrong_p: float = 0.0) -> None:
        self.seed = seed
        self.apology_p = apology_p
        self.wrong_p = wrong_p
        self.by_intro: dict[tuple[str, str], list[list[str]]] = {}
        for name in sorted(intros):
            intro = intros[name]
            self.by_intro.setdefault((intro["task"], intro["scene"]), []).append(
                list(intro["walkthrough"]))
        self.asked: Counter[str] = Counter()  # think / act / apology / wrong / unknown / stuck
        self._lock = threading.Lock()

    @classmethod
    def for_split(cls, split: str, limit: int | None = None,
                  **kwargs: Any) -> WalkthroughReactModel:
        """The model for the games `llmdp eval --split split --limit limit` plays."""
        from llmdp.envs.alfworld.games import TASK_TYPES
        from llmdp.run.game_selection import select_games

        games = select_games(list_games(split), TASK_TYPES, limit)
        return cls(load_intros(games), **kwargs)

    # -- reading the conversation ------------------------------------------------------------
    @staticmethod
    def _episode(messages: Sequence[dict[str, Any]]) -> tuple[str, list[dict[str, Any]]] | None:
        opening = max((i for i, m in enumerate(messages)
                       if m.get("role") == "user" and TASK_MARK in str(m.get("content", ""))),
                      default=None)
        if opening is None:
            return None
        return str(messages[opening]["content"]), list(messages[opening + 1:])

    @staticmethod
    def _actions(turns: Sequence[dict[str, Any]]) -> list[tuple[str, str]]:
        """(action, observation) pairs: assistant "> cmd" answered by the game (not thoughts)."""
        pairs = []
        for answer, reply in zip(turns[::2], turns[1::2], strict=False):
            text = str(answer.get("content", "")).strip()
            if not text.startswith(">") or text[1:].strip().startswith("think"):
                continue
            pairs.append((text[1:].strip(), str(reply.get("content", ""))))
        return pairs

    # -- following the candidates ------------------------------------------------------------
    def _settle(self, state: _State, candidates: Sequence[Sequence[str]]) -> None:
        """Drop candidates the game has contradicted, or that ran out without winning."""
        while state.candidate < len(candidates):
            plan = candidates[state.candidate]
            if state.position >= len(plan):
                self._switch(state, candidates)
                continue
            take = _TAKE.match(plan[state.position])
            # Only where we stand: ALFWorld takes from the countertop under a coffeemachine.
            if (take and not state.detour and state.place == take.group(2)
                    and not _in_sight(take.group(1), state.here)):
                self._switch(state, candidates)
                continue
            return

    @staticmethod
    def _switch(state: _State, candidates: Sequence[Sequence[str]]) -> None:
        state.candidate += 1
        state.switched = True
        if state.candidate >= len(candidates):
            return
        shared = _common_prefix(candidates[state.candidate], state.done)
        # Anything done after the shared part may have moved us: go back to where it left us.
        state.detour = any(a.startswith("go to ") for a in state.done[shared:])
        state.done = state.done[:shared]
        state.position = shared

    @staticmethod
    def _planned(state: _State, candidates: Sequence[Sequence[str]]) -> str | None:
        plan = candidates[state.candidate]
        if state.detour:
            back = next((a for a in reversed(plan[:state.position]) if a.startswith("go to ")),
                        None)
            if back is not None:
                return back
            state.detour = False
        return plan[state.position]

    def _replay(self, candidates: Sequence[Sequence[str]], opening: str,
                history: Sequence[tuple[str, str]]) -> _State:
        state = _State(here=opening)
        for action, observation in history:
            self._settle(state, candidates)
            if state.candidate >= len(candidates):
                break
            planned = self._planned(state, candidates)
            state.switched = False
            if action != planned:
                state.detour = True  # our own wrong action (or the agent's rewrite of it)
            elif state.detour:
                state.detour = False  # back where the plan left us
            elif observation.strip().startswith(NOTHING):
                self._switch(state, candidates)  # the thought comes with the next answer
            else:
                state.done.append(action)
                state.position += 1
            moved = action.startswith("go to ")
            if moved:
                state.place = action[len("go to "):]
            state.here = observation if moved else f"{state.here}\n{observation}"
        self._settle(state, candidates)
        return state

    # -- answering ---------------------------------------------------------------------------
    def __call__(self, messages: list[dict[str, Any]]) -> str:
        episode = self._episode(messages)
        if episode is None:
            return self._count("unknown", "I do not understand the question.")
        opening, turns = episode
        scene, task = split_intro(opening)
        candidates = self.by_intro.get((task, scene))
        if not candidates:
            return self._count("unknown", "> think: I do not know this game.")
        last_answer = str(turns[-2].get("content", "")) if len(turns) >= 2 else ""
        just_thought = last_answer.startswith("> think")
        if not turns:
            first = self._first_place(candidates[0])
            return self._count("think", f"> think: To solve the task, I need to "
                                        f"{task.rstrip('.')}. First I go to {first}.")
        state = self._replay(candidates, opening, self._actions(turns))
        if state.candidate >= len(candidates):
            return self._count("stuck", "> think: I have tried everything I know; I am stuck.")
        planned = self._planned(state, candidates)
        if state.switched and not just_thought:
            return self._count("think", f"> think: That is not how this room is laid out; "
                                        f"next I will {planned}.")
        rng = random.Random(hashlib.sha256(
            json.dumps([self.seed, opening, len(turns)]).encode()).digest())
        draw = rng.random()
        if draw < self.apology_p:
            return self._count("apology", APOLOGY)
        if draw < self.apology_p + self.wrong_p:
            places = [r for r in parse_scene(scene) if f"go to {r}" != planned]
            if places:
                return self._count("wrong", f"> go to {rng.choice(places)}")
        return self._count("act", f"> {planned}")

    @staticmethod
    def _first_place(plan: Iterable[str]) -> str:
        return next((a[len("go to "):] for a in plan if a.startswith("go to ")), "the first place")

    def _count(self, kind: str, text: str) -> str:
        with self._lock:
            self.asked[kind] += 1
        return text
