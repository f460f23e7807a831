"""The real ALFWorld text engine (TextWorld + alfworld's wrappers) behind a small contract.

Games load with TextWorld directly (no traj_data.json needed), through alfworld's
`AlfredDemangler` (readable names such as "cabinet 3") and `AlfredInfos`. Results follow the
environment contract (`llmdp.envs.contract`): a won game is terminated, the step limit (which
lives here, not in any agent) truncates, and ``info`` says won and no_effect.
"""

from __future__ import annotations

import io
from contextlib import redirect_stdout
from pathlib import Path

from llmdp.envs.alfworld import STEP_LIMIT, textgen_cache, translate_cache
from llmdp.envs.alfworld.commands import MOVE_TEMPLATE, put_template
from llmdp.envs.alfworld.games import Game, find_game, read_game_file
from llmdp.envs.alfworld.observe import NOTHING_HAPPENS, split_intro
from llmdp.envs.contract import Reset, Step
from llmdp.envs.engine_base import EngineBase
from llmdp.errors import DataError
from llmdp.printable import clip

DEFAULT_STEP_LIMIT = STEP_LIMIT


class AlfworldEnv(EngineBase):
    """One ALFWorld game (a `GameEnv`): `reset()`, then `step(command)` until it is done.

    `Reset.info` holds the scene sentence (``scene``) and `put_template`, the game's own
    spelling of PutObject ("move {o} to {r}" here, "put {o} in/on {r}" in older data).
    """

    def __init__(self, game: Game | Path | str, step_limit: int = DEFAULT_STEP_LIMIT,
                 fast_engine: bool = True) -> None:
        super().__init__(game if isinstance(game, Game) else find_game(game), step_limit)
        # memoise TextWorld's PDDL translation (translate_cache) and its text-grammar parsing
        # (textgen_cache); False runs TextWorld exactly as shipped
        self.fast_engine = fast_engine
        self.walkthrough: tuple[str, ...] = tuple(
            read_game_file(self.game.path).get("walkthrough", ()))
        self.put_template = MOVE_TEMPLATE

    def _start(self):
        import textworld
        from alfworld.agents.environment.alfred_tw_env import AlfredDemangler, AlfredInfos

        if self.fast_engine:
            translate_cache.install()
            textgen_cache.install()

        infos = textworld.EnvInfos(won=True, admissible_commands=True, command_templates=True)
        return self._loading(lambda: textworld.start(
            str(self.game.path), request_infos=infos, wrappers=[AlfredDemangler(), AlfredInfos]))

    def _loading(self, load):
        """``load()`` with TextWorld's output hidden and any failure one DataError line: a
        broken game file raises many kinds, and Fast Downward's translator even exits."""
        try:
            with redirect_stdout(io.StringIO()):
                return load()
        except (Exception, SystemExit) as exc:
            detail = clip(" ".join(f"{type(exc).__name__}: {exc}".split()))
            raise DataError(f"game file {self.game.path} failed to load in TextWorld "
                            f"({detail}); restore it from the ALFWorld data") from None

    def reset(self) -> Reset:
        """Start (or restart) the episode."""
        if self._env is None:
            self._env = self._start()
        state = self._loading(self._env.reset)
        self._started()
        self.put_template = put_template(state.get("command_templates") or ())
        text = state["feedback"]
        scene, task = split_intro(text)
        return Reset(text, task, tuple(state.get("admissible_commands") or ()),
                     {"scene": scene, "put_template": self.put_template})

    def step(self, command: str) -> Step:
        """Send one command; after the step limit the episode is `done` without being won."""
        self._check_playing()
        with redirect_stdout(io.StringIO()):
            state, _score, done = self._env.step(command)
        won = bool(state.get("won"))
        terminated = bool(done) or won
        truncated = self._counted(terminated)
        observation = state["feedback"].strip()
        return Step(observation, terminated, truncated,
                    tuple(state.get("admissible_commands") or ()), self._steps,
                    {"won": won, "no_effect": observation == NOTHING_HAPPENS})
