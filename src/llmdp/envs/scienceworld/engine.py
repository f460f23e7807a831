"""One ScienceWorld variation behind the environment contract, on this process's simulator.

The protocol is TALES's: every command counts toward the step limit, the free ones too (``look
around``, ``inventory``, ``task`` take no simulated time, so the simulator's own move count,
``info["moves"]``, skips them). The game ends (terminated) when the task is completed (score
100, won) or failed (a wrong ``focus on`` scores -100, lost). ``info["score"]`` is the game's
score (0-100, -100 when failed) with ``info["max_score"]`` 100, and ``info["best_score"]`` the
highest it reached in the episode (TALES reports that one). The valid commands are costly
(0.1-0.3 s), so `Step.admissible` is empty and `valid_actions` computes them on demand.
``info["kind"]`` is the answer's kind (`observe.Kind`); ``no_effect`` holds for an unknown or
refused command, one already done, and the ambiguity prompt (``info["ambiguous"]``: the game
now waits for a number).
The first observation is the task sentence, then what ``look around`` prints.
"""

from __future__ import annotations

from llmdp.envs.contract import Game, Reset, Step
from llmdp.envs.engine_base import EngineBase
from llmdp.envs.scienceworld import STEP_LIMIT, jvm
from llmdp.envs.scienceworld.games import Variation, parse_name
from llmdp.envs.scienceworld.observe import NO_EFFECT, Kind, kind_of

MAX_SCORE = 100


class ScienceWorldEnv(EngineBase):
    """One (task, variation) game: `reset()`, then `step(command)` until done."""

    def __init__(self, game: Game, step_limit: int = STEP_LIMIT) -> None:
        super().__init__(game, step_limit)
        self.variation: Variation = parse_name(game.name)
        self._walkthrough: tuple[str, ...] | None = None
        self._best = 0

    def _load(self, gold: bool = False) -> jvm.Simulator:
        sim = jvm.shared()
        v = self.variation
        sim.load(v.task.name, v.index, v.simplifications, gold)
        self._env = sim
        sim.owner = self
        return sim

    @property
    def walkthrough(self) -> tuple[str, ...]:  # type: ignore[override]
        """The simulator's gold path (for replay and tests only; never for acting). Made on
        first use (0.2-27 s); it reloads the game, so ask for it before the first step."""
        if self._walkthrough is None:
            if self._steps:
                raise RuntimeError("ask for the walkthrough before the episode's first step")
            sim = self._load(gold=True)
            self._walkthrough = tuple(sim.strings("getGoldActionSequence"))
            sim.call("reset")
        return self._walkthrough

    def reset(self) -> Reset:
        """Start (or restart) the episode: the variation loaded afresh."""
        sim = self._load()
        self._started()
        self._best = 0
        task = str(sim.call("getTaskDescription")).strip()
        look = str(sim.call("freeActionLook")).strip()
        info = {"score": 0, "max_score": MAX_SCORE, "moves": 0,
                "simplifications": self.variation.simplifications}
        return Reset(f"{task}\n\n{look}", task, (), info)

    def step(self, command: str) -> Step:
        """Send one command; completion or failure terminates, the step limit truncates."""
        self._check_playing()
        sim = self._env
        if sim.owner is not self:
            raise RuntimeError("another ScienceWorld game was loaded in this process's "
                               "simulator since reset(): play one game at a time per process")
        observation = str(sim.call("step", command)).strip()
        score = round(MAX_SCORE * float(sim.call("getScore")))
        completed = bool(sim.call("getCompleted"))
        won = completed and score >= MAX_SCORE
        lost = score < 0 or (completed and not won)
        terminated = won or lost
        truncated = self._counted(terminated)
        self._best = max(self._best, score)
        kind = kind_of(observation)
        info = {"won": won, "lost": lost, "no_effect": kind in NO_EFFECT, "kind": str(kind),
                "ambiguous": kind is Kind.AMBIGUOUS, "score": score,
                "max_score": MAX_SCORE, "best_score": self._best,
                "moves": int(sim.call("getNumMoves"))}
        if lost:
            info["lost_reason"] = observation[:200] or "the task failed (score -100)"
        return Step(observation, terminated, truncated, (), self._steps, info)

    def valid_actions(self) -> tuple[str, ...]:
        """Every command valid now (slow; for grounding and hints, not every step)."""
        if self._env is None:
            raise RuntimeError("valid_actions() called before reset()")
        return tuple(self._env.valid_actions())

    def close(self) -> None:
        """End the episode; the simulator stays up for the process's next one."""
        self._env = None
        self._done = True
