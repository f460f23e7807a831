"""The real ALFWorld text engine (TextWorld + alfworld's wrappers) behind a small contract.

Games load with TextWorld directly (no traj_data.json needed), through alfworld's
`AlfredDemangler` (readable names such as "cabinet 3") and `AlfredInfos`. Like Gymnasium, the
episode ends with `done`; `won` says whether it was won, and the step limit lives here, not
in any agent.
"""

from __future__ import annotations

import io
import re
from contextlib import redirect_stdout
from dataclasses import dataclass
from pathlib import Path

from llmdp.envs import textgen_cache, translate_cache
from llmdp.envs.games import Game, read_game_file, task_type_of
from llmdp.errors import DataError

DEFAULT_STEP_LIMIT = 50
NOTHING_HAPPENS = "Nothing happens."
_SCENE_PREFIX = "You are in the middle of a room."
_TASK_RE = re.compile(r"Your task is to: (.*)")
_RECEPTACLE_RE = re.compile(r"\ban? ([a-z]+ \d+)")


@dataclass(frozen=True)
class Reset:
    """The start of an episode: the full text and its parts."""

    text: str
    scene: str
    task: str
    receptacles: tuple[str, ...]
    admissible: tuple[str, ...]


@dataclass(frozen=True)
class Step:
    """What one command brought: the observation, and whether the episode is won or over."""

    observation: str
    won: bool
    done: bool
    admissible: tuple[str, ...]
    steps: int


def split_intro(text: str) -> tuple[str, str]:
    """The scene sentence and the task sentence of the first observation."""
    scene = next((line.strip() for line in text.splitlines() if line.startswith(_SCENE_PREFIX)), "")
    match = _TASK_RE.search(text)
    return scene, (match.group(1).strip() if match else "")


def scene_receptacles(scene: str) -> tuple[str, ...]:
    """Receptacles listed in the scene sentence, in order: ("cabinet 6", "countertop 1", ...)."""
    listing = scene.split("you see", 1)[-1]
    return tuple(_RECEPTACLE_RE.findall(listing))


class AlfworldEnv:
    """One ALFWorld game: `reset()`, then `step(command)` until `done`."""

    def __init__(self, game: Game | Path | str, step_limit: int = DEFAULT_STEP_LIMIT,
                 fast_engine: bool = True) -> None:
        if not isinstance(game, Game):
            path = Path(game)
            if path.is_dir():
                path = path / "game.tw-pddl"
            game = Game(str(path.parent), path, task_type_of(path.parent.parent.name))
        if step_limit < 1:
            raise ValueError("step_limit must be at least 1")
        self.game = game
        self.step_limit = step_limit
        # memoise TextWorld's PDDL translation (translate_cache) and its text-grammar parsing
        # (textgen_cache); False runs TextWorld exactly as shipped
        self.fast_engine = fast_engine
        self.walkthrough: tuple[str, ...] = tuple(read_game_file(game.path).get("walkthrough", ()))
        self._env = None
        self._steps = 0
        self._done = True
        self.put_template = "move {o} to {r}"

    def _start(self):
        import textworld
        from alfworld.agents.environment.alfred_tw_env import AlfredDemangler, AlfredInfos

        if self.fast_engine:
            translate_cache.install()
            textgen_cache.install()

        infos = textworld.EnvInfos(won=True, admissible_commands=True, command_templates=True)
        try:
            with redirect_stdout(io.StringIO()):
                return textworld.start(
                    str(self.game.path), request_infos=infos,
                    wrappers=[AlfredDemangler(), AlfredInfos],
                )
        except Exception as exc:  # TextWorld raises many kinds on a broken game file
            raise DataError(
                f"game file {self.game.path} failed to load in TextWorld "
                f"({type(exc).__name__}: {exc}); restore it from the ALFWorld data"
            ) from exc

    def reset(self) -> Reset:
        """Start (or restart) the episode."""
        if self._env is None:
            self._env = self._start()
        with redirect_stdout(io.StringIO()):
            state = self._env.reset()
        self._steps = 0
        self._done = False
        self.put_template = _put_template(state.get("command_templates") or ())
        text = state["feedback"]
        scene, task = split_intro(text)
        return Reset(text, scene, task, scene_receptacles(scene),
                     tuple(state.get("admissible_commands") or ()))

    def step(self, command: str) -> Step:
        """Send one command; after the step limit the episode is `done` without being won."""
        if self._env is None or self._done:
            raise RuntimeError("step() called before reset() or after the episode ended")
        with redirect_stdout(io.StringIO()):
            state, _score, done = self._env.step(command)
        self._steps += 1
        won = bool(state.get("won"))
        self._done = bool(done) or won or self._steps >= self.step_limit
        return Step(state["feedback"].strip(), won, self._done,
                    tuple(state.get("admissible_commands") or ()), self._steps)

    def put_command(self, obj: str, receptacle: str) -> str:
        """The game's own spelling of PutObject: "move O to R" here, "put O in/on R" in old data."""
        return self.put_template.format(o=obj, r=receptacle)

    @property
    def steps(self) -> int:
        return self._steps

    def close(self) -> None:
        """Release the engine; safe to call twice."""
        if self._env is not None:
            self._env.close()
            self._env = None
        self._done = True

    def __enter__(self) -> AlfworldEnv:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _put_template(templates) -> str:
    """Pick the PutObject template among the game's command templates."""
    for template in templates:
        if template.startswith("move {o} to {r}"):
            return "move {o} to {r}"
    for template in templates:
        if template.startswith("put {o} in") and "{r}" in template:
            return template
    return "put {o} in/on {r}"
