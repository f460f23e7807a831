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
from llmdp.envs.engine_base import EngineBase
from llmdp.envs.tw_cooking import STEP_LIMIT
from llmdp.envs.tw_cooking.games import find_game, read_game_json
from llmdp.envs.tw_cooking.observe import parse_observation
from llmdp.errors import DataError

OBJECTIVE = ("You are hungry! Let's cook a delicious meal. Check the cookbook in the kitchen "
             "for the recipe. Once done, enjoy your meal!")
_STATUS = re.compile(r"\s*>\s*-= (?P<room>.+?) =-(?P<score>-?\d+)/(?P<moves>\d+)\s*$")



def split_status(text: str) -> tuple[str, str | None]:
    """The text without its trailing status line, and the status line's room (or None)."""
    match = _STATUS.search(text)
    if not match:
        return text.strip(), None
    return text[: match.start()].strip(), match["room"]


def _settings(game_json: dict) -> dict:
    """The generator's settings recorded in a game's metadata ({} if missing or odd)."""
    settings = (game_json.get("metadata") or {}).get("settings")
    return settings if isinstance(settings, dict) else {}


def strip_banner(text: str) -> str:
    """The intro from the objective on (the banner before it is ASCII art)."""
    at = text.find(OBJECTIVE)
    return text[at:] if at >= 0 else text


MAX_COMMAND_BYTES = 197  # Jericho's limit: it cuts a longer command itself, with a warning


def engine_command(command: str) -> str:
    """``command`` as one line the Z-machine reads as a command: its interpreter (frotz) takes a
    backslash for one of its own hotkeys (``\\help`` prints frotz's help and then waits for
    input forever) and a line break for the end of the command; cut to the bytes Jericho
    takes."""
    line = " ".join(str(command).replace("\\", " ").split())
    return line.encode()[:MAX_COMMAND_BYTES].decode(errors="ignore")


class CookingEnv(EngineBase):
    """One CookingWorld game (a `GameEnv`): `reset()`, then `step(command)` until done.

    ``Step.info`` holds won, lost, no_effect, score, max_score and the status line's room.
    """

    def __init__(self, game: Game | Path | str, step_limit: int = STEP_LIMIT,
                 fast_engine: bool = True) -> None:
        super().__init__(game if isinstance(game, Game) else find_game(game), step_limit)
        self.fast_engine = fast_engine  # accepted for the contract; nothing to memoise here
        data = read_game_json(self.game.path.with_suffix(".json"))
        self.walkthrough: tuple[str, ...] = tuple(data["metadata"]["walkthrough"])
        # --drop: the inventory holds only what the recipe needs (a rule the player is not
        # told, but that the settings the game was made with say)
        self.limited_inventory = bool(_settings(data).get("drop", True))
        self.task = data.get("objective") or OBJECTIVE

    def _start(self):
        import textworld

        from llmdp.envs.tw_cooking.story import check_story

        check_story(self.game.path)  # a file the interpreter cannot run would end the process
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
        self._started()
        text, room = split_status(state.feedback)
        return Reset(strip_banner(text), self.task, tuple(state.admissible_commands or ()),
                     {"room": room, "score": state.score, "max_score": state.max_score,
                      "limited_inventory": self.limited_inventory})

    def step(self, command: str) -> Step:
        """Send one command; won or lost terminates, the step limit truncates."""
        self._check_playing()
        command = engine_command(command)
        state, _score, done = self._env.step(command)
        won, lost = bool(state.won), bool(state.lost)
        terminated = bool(done) or won or lost
        truncated = self._counted(terminated)
        observation, room = split_status(state.feedback)
        said = parse_observation(observation, command)
        info = {"won": won, "lost": lost, "no_effect": said.no_effect, "kind": str(said.kind),
                "score": state.score, "max_score": state.max_score, "room": room}
        if lost:
            info["lost_reason"] = said.lost_reason or "the game was lost"
        return Step(observation, terminated, truncated,
                    tuple(state.admissible_commands or ()), self._steps, info)
