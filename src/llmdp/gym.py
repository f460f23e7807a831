"""Gymnasium environments over the environment contract: any RL or LLM agent can play llmdp's
games, and ours can be compared with theirs.

    import gymnasium
    import llmdp.gym  # registers each environment's gym_id: llmdp/ALFWorld-v0, ...

    env = gymnasium.make("llmdp/ALFWorld-v0", split="valid_train")
    obs, info = env.reset(seed=1)           # a game of the split, chosen by the seed
    obs, reward, terminated, truncated, info = env.step(info["admissible_commands"][0])

(``gymnasium.make("llmdp.gym:llmdp/ALFWorld-v0")`` imports this module itself; Gymnasium 1.x
has no plugin entry points of its own.) ``reset(options={"game": name})`` plays one game by the
name results.jsonl records (or its path). Observations and commands are `gymnasium.spaces.Text`:
an observation is the game's text with characters outside `CHARSET` replaced by ``?`` and cut
to `MAX_OBSERVATION`; a command is cut to `MAX_COMMAND`. The reward is 1.0 on the step that
wins, else 0.0; ``terminated`` is won or lost, ``truncated`` the environment's step limit (no
TimeLimit wrapper: the game counts its own steps). ``info`` holds the task, the game's name,
``won`` and, where the environment gives them, ``admissible_commands``.
"""

from __future__ import annotations

import string
from typing import Any

try:
    import gymnasium
    from gymnasium import spaces
except ModuleNotFoundError as exc:  # an optional part: say how to get it
    raise ModuleNotFoundError(f"llmdp.gym needs Gymnasium ({exc}): pip install 'llmdp[gym]'",
                              name=exc.name) from None

from llmdp.envs.contract import Environment, Game, GameEnv
from llmdp.errors import LLMDPError
from llmdp.registry import DEFAULT_ENVIRONMENT, ENVIRONMENTS

__all__ = ["CHARSET", "ENV_IDS", "MAX_COMMAND", "MAX_OBSERVATION", "TextGameEnv", "register"]

MAX_OBSERVATION = 16_384
MAX_COMMAND = 256
#: The characters of observations and commands: printable ASCII, tab and newline.
CHARSET = frozenset(string.digits + string.ascii_letters + string.punctuation + " \t\n")


def gym_ids() -> dict[str, str]:
    """Gymnasium id -> llmdp environment name, for each environment that states a
    `gym_id` (one that cannot be loaded is left out)."""
    ids: dict[str, str] = {}
    for name in ENVIRONMENTS:
        try:
            gym_id = ENVIRONMENTS.get(name).gym_id
        except (LLMDPError, AttributeError):
            continue
        if isinstance(gym_id, str) and gym_id:
            ids.setdefault(gym_id, name)
    return ids


#: Gymnasium id -> llmdp environment name.
ENV_IDS = gym_ids()


def to_text(text: str, limit: int) -> str:
    """``text`` inside the Text space: other characters as ``?``, at most ``limit`` long."""
    return "".join(c if c in CHARSET else "?" for c in text[:limit])


class TextGameEnv(gymnasium.Env[str, str]):
    """One llmdp environment's split as a Gymnasium environment; each reset starts a game."""

    metadata = {"render_modes": ["ansi"], "render_fps": 1}  # fps: a turn-based text game

    def __init__(self, env: str = DEFAULT_ENVIRONMENT, *, split: str | None = None,
                 data: str | None = None, settings: str = "", step_limit: int | None = None,
                 fast_engine: bool = True, render_mode: str | None = None) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            from llmdp.errors import ConfigError

            raise ConfigError(f"render_mode {render_mode!r} is not offered: choose 'ansi' "
                              "or None")
        self.environment: Environment = ENVIRONMENTS.get(env)
        self.split = split or self.environment.default_split
        self.data, self.settings = data, settings
        self.step_limit, self.fast_engine = step_limit, fast_engine
        self.render_mode = render_mode
        self.observation_space = spaces.Text(MAX_OBSERVATION, min_length=0, charset=CHARSET)
        self.action_space = spaces.Text(MAX_COMMAND, min_length=1, charset=CHARSET)
        self.game: Game | None = None
        self._names: list[str] | None = None
        self._games: list[Game] | None = None
        self._game_env: GameEnv | None = None
        self._text = ""

    def reset(self, *, seed: int | None = None,
              options: dict[str, Any] | None = None) -> tuple[str, dict[str, Any]]:
        super().reset(seed=seed)
        chosen = (options or {}).get("game")
        self.game = (self.environment.find_game(str(chosen), self.data) if chosen
                     else self._pick())
        self._close_game()
        self._game_env = self.environment.make(self.game, step_limit=self.step_limit,
                                               fast_engine=self.fast_engine)
        start = self._game_env.reset()
        self._text = start.text
        info = {**_plain(start.info), "game": self.game.name, "task": start.task,
                "won": False, "steps": 0}
        if start.admissible:
            info["admissible_commands"] = list(start.admissible)
        return to_text(start.text, MAX_OBSERVATION), info

    def step(self, action: str) -> tuple[str, float, bool, bool, dict[str, Any]]:
        if self._game_env is None:
            raise RuntimeError("step() called before reset()")
        step = self._game_env.step(str(action)[:MAX_COMMAND])
        self._text = step.observation
        info = {**_plain(step.info), "game": self.game.name if self.game else "",
                "won": step.won, "steps": step.steps}
        if step.admissible:
            info["admissible_commands"] = list(step.admissible)
        reward = 1.0 if step.won else 0.0
        return (to_text(step.observation, MAX_OBSERVATION), reward, bool(step.terminated),
                bool(step.truncated), info)

    def render(self) -> str | None:
        return self._text if self.render_mode == "ansi" else None

    def close(self) -> None:
        self._close_game()
        super().close()

    def _close_game(self) -> None:
        if self._game_env is not None:
            self._game_env.close()
            self._game_env = None

    def _pick(self) -> Game:
        """A game of the split drawn with the env's seeded generator; only that game is made
        (a CookingWorld split is not generated whole to play one of its games)."""
        if self._names is None and self._games is None:
            self._names = self.environment.game_names(self.split, self.data, self.settings)
            if self._names is None:
                self._games = self.environment.list_games(self.split, self.data, self.settings)
        if self._names is not None:
            name = self._names[int(self.np_random.integers(len(self._names)))]
            return self.environment.find_game(name, self.data)
        assert self._games is not None
        return self._games[int(self.np_random.integers(len(self._games)))]


def _plain(info: Any) -> dict[str, Any]:
    """The environment's info values that are plain data, copied (no value shared between
    two calls, as Gymnasium asks)."""
    if not isinstance(info, dict):
        info = dict(info or {})
    kept: dict[str, Any] = {}
    for key, value in info.items():
        if isinstance(value, str | int | float | bool) or value is None:
            kept[str(key)] = value
        elif isinstance(value, list | tuple) and all(isinstance(v, str) for v in value):
            kept[str(key)] = list(value)
    return kept


def register() -> None:
    """Register `ENV_IDS` with Gymnasium (again is harmless)."""
    for env_id, name in ENV_IDS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point="llmdp.gym:TextGameEnv",
                               kwargs={"env": name})


register()
