"""A CookingWorld game in TextWorld's Inform engine, behind the environment contract.

The ``.z8`` is played (only Inform makes the text); TextWorld reads the ``.json`` beside it
for won, lost, the score and the admissible commands. Observations are the game's text with
the status line that ends each of them (``>  -= Kitchen =-2/20``: room, score, moves) cut off;
its room goes to ``info["room"]``. The reset text also drops the ASCII-art banner.
The game ends (terminated) when it is won or lost; the step limit truncates it.
"""

from __future__ import annotations

import re
import warnings
from pathlib import Path

from llmdp.envs.contract import Game, Reset, Step
from llmdp.envs.tw_cooking.games import find_game, read_game_json
from llmdp.errors import DataError

STEP_LIMIT = 100  # the anchor's
OBJECTIVE = ("You are hungry! Let's cook a delicious meal. Check the cookbook in the kitchen "
             "for the recipe. Once done, enjoy your meal!")
_STATUS = re.compile(r"\s*>\s*-= (?P<room>.+?) =-(?P<score>-?\d+)/(?P<moves>\d+)\s*$")

# Refusals: the command changed nothing. A stopgap until envs/tw_cooking/observe.py reads
# every message kind.
_REFUSALS = (
    "You can't go that way.",
    "That's not a verb I recognise.",
    "You can't see any such thing.",
    "You're carrying too many things already.",
    "That's already open.",
    "That's already closed.",
    "You already have that.",
    "You haven't got that.",
    "That's fixed in place.",
    "That's plainly inedible.",
    "Cooking requires a source of heat.",
    "Can only cook food.",
    "Can only cut cuttable food.",
    "Cutting something requires a knife.",
    "Can only prepare meal in the",
    "You still miss something.",
    "Something still needs to be",
    "I only understood you as far as",
    "Please give one of the answers above.",
)
_REFUSAL_PATTERNS = re.compile(
    r"^(You need to take the .+ first\.|You have to open the .+ first\.|"
    r"The .+ is already (sliced|diced|chopped)\.|The .+ is closed\.|You should cook the .+ first\.|"
    r"What do you want to .+\?|"
    r"Which do you mean, .+\?)$"
)


def split_status(text: str) -> tuple[str, str | None]:
    """The text without its trailing status line, and the status line's room (or None)."""
    match = _STATUS.search(text)
    if not match:
        return text.strip(), None
    return text[: match.start()].strip(), match["room"]


def is_refusal(observation: str) -> bool:
    """Whether the game refused the command (nothing changed)."""
    text = observation.strip()
    return text.startswith(_REFUSALS) or bool(_REFUSAL_PATTERNS.match(text))


def strip_banner(text: str) -> str:
    """The intro from the objective on (the banner before it is ASCII art)."""
    at = text.find(OBJECTIVE)
    return text[at:] if at >= 0 else text


class CookingEnv:
    """One CookingWorld game (a `GameEnv`): `reset()`, then `step(command)` until done.

    ``Step.info`` holds won, lost, no_effect, score, max_score and the status line's room.
    """

    def __init__(self, game: Game | Path | str, step_limit: int = STEP_LIMIT,
                 fast_engine: bool = True) -> None:
        if not isinstance(game, Game):
            game = find_game(game)
        if step_limit < 1:
            raise ValueError("step_limit must be at least 1")
        self.game = game
        self.step_limit = step_limit
        self.fast_engine = fast_engine  # accepted for the contract; nothing to memoise here
        data = read_game_json(game.path.with_suffix(".json"))
        self.walkthrough: tuple[str, ...] = tuple(data["metadata"]["walkthrough"])
        self.task = data.get("objective") or OBJECTIVE
        self._env = None
        self._steps = 0
        self._done = True

    def _start(self):
        import textworld

        infos = textworld.EnvInfos(admissible_commands=True, won=True, lost=True, score=True,
                                   max_score=True)
        try:
            with warnings.catch_warnings():  # Jericho does not know TextWorld's games: moot,
                # TextWorld tracks the score and the state itself
                warnings.filterwarnings("ignore", message=".*is not fully supported")
                return textworld.start(str(self.game.path), request_infos=infos)
        except Exception as exc:  # TextWorld raises many kinds on a broken game
            raise DataError(
                f"tw-cooking game {self.game.path} failed to load in TextWorld "
                f"({type(exc).__name__}: {exc}); delete its folder {self.game.path.parent} and "
                "it is generated again on next use"
            ) from exc

    def reset(self) -> Reset:
        """Start (or restart) the episode."""
        if self._env is None:
            self._env = self._start()
        state = self._env.reset()
        self._steps = 0
        self._done = False
        text, room = split_status(state.feedback)
        return Reset(strip_banner(text), self.task, tuple(state.admissible_commands or ()),
                     {"room": room, "score": state.score, "max_score": state.max_score})

    def step(self, command: str) -> Step:
        """Send one command; won or lost terminates, the step limit truncates."""
        if self._env is None or self._done:
            raise RuntimeError("step() called before reset() or after the episode ended")
        state, _score, done = self._env.step(command)
        self._steps += 1
        won, lost = bool(state.won), bool(state.lost)
        terminated = bool(done) or won or lost
        truncated = not terminated and self._steps >= self.step_limit
        self._done = terminated or truncated
        observation, room = split_status(state.feedback)
        info = {"won": won, "lost": lost, "no_effect": is_refusal(observation),
                "score": state.score, "max_score": state.max_score, "room": room}
        return Step(observation, terminated, truncated,
                    tuple(state.admissible_commands or ()), self._steps, info)

    @property
    def steps(self) -> int:
        return self._steps

    def close(self) -> None:
        """Release the engine; safe to call twice."""
        if self._env is not None:
            self._env.close()
            self._env = None
        self._done = True

    def __enter__(self) -> CookingEnv:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
