"""`LLMDPAgent`: Algorithm 1 of the paper, one episode at a time; the loop only.

goal <- language(task); W, B <- the environment's world model; until won: sample N worlds from
B, plan each with BFS(f), select an action, act, update W and B, replan when something new was
seen or the action failed. Each stage is its own package (language, sampling, planners,
selection); the environment (`envs.contract.Environment`) translates actions into commands.
"""

from __future__ import annotations

import random
import time
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from llmdp.envs.contract import Environment, GameEnv
from llmdp.episode import Episode, EpisodeStart, LLMCall, Pending, PlanRecord, StepRecord
from llmdp.errors import GoalError, LLMDPError
from llmdp.language.base import GoalAnswer, LanguageModel
from llmdp.pddl.goal import Goal, parse_goal
from llmdp.pddl.model import Action, Problem
from llmdp.planners.base import PlanResult, PlanStatus
from llmdp.printable import clip
from llmdp.sampling.base import BeliefSampler
from llmdp.sampling.uniform import RandomSampler
from llmdp.selection.base import ActionSelector, Choice, SelectionContext
from llmdp.selection.looks import uses_placeholder
from llmdp.selection.next_step import Selection
from llmdp.world.base import Sample, WorldModel

MAX_REPLANS_WITHOUT_PROGRESS = 8  # consecutive failed actions before giving up on an episode
#: results a problem always gets again (a timeout or an error might not happen twice)
_FINAL = (PlanStatus.SOLVED, PlanStatus.UNSOLVABLE)

SolveAll = Callable[[Sequence[Problem]], list[PlanResult]]


@dataclass
class Position:
    """Where an episode stands: W and B, the goal, and the commands the game accepts now."""

    world: WorldModel
    goal: Goal
    admissible: tuple[str, ...]


class LLMDPAgent:
    """Plans with N sampled worlds and acts on the selected plan's first step."""

    def __init__(
        self,
        environment: Environment,
        language: LanguageModel,
        sampler: BeliefSampler,
        selector: ActionSelector,
        solve_all: SolveAll,
        n: int = 3,
        fallback: bool = True,
    ) -> None:
        self.environment = environment
        self.language = language
        self.sampler = sampler
        self.selector = selector
        self.solve_all = solve_all
        self.n = n
        self.fallback = fallback
        self._random = RandomSampler()
        self.selection = Selection(selector, environment.domain, environment.spell)
        #: this episode's problems and their results: a world sampled twice in a replan, or
        #: a replan whose news changed no problem, is planned once
        self._solved: dict[Problem, PlanResult] = {}

    def run(self, env: GameEnv, rng: random.Random) -> Episode:
        """Play one episode to its end (won, step limit, or an error recorded in `error`)."""
        episode = Episode()
        self._solved = {}
        start = env.reset()
        episode.record_start(start)
        episode.trace.append(EpisodeStart(task=start.task, scene=start.info.get("scene")))
        try:
            goal = self._goal(start.task, episode)
        except LLMDPError as exc:
            _count_failed_goal(exc, episode)
            episode.error = f"goal: {exc}"
            return episode
        position = Position(self.environment.new_world(start, goal), goal, start.admissible)
        self.sampler.start_episode(position.world, goal)
        try:
            self._loop(env, position, rng, episode)
        except LLMDPError as exc:  # e.g. the LLM sampler's endpoint gave up: keep what was spent
            pending = Pending()
            episode.add_calls(pending, self.sampler.drain_calls())
            if pending.llm_calls:
                episode.trace.append(pending)
            episode.error = clip(f"{type(exc).__name__}: {exc}".splitlines()[0])
        return episode

    def _loop(self, env: GameEnv, position: Position, rng: random.Random,
              episode: Episode) -> None:
        world = position.world
        plan: list[Action] = []
        failures = 0
        while True:
            record = StepRecord(step=episode.steps + 1)
            if not plan or uses_placeholder(plan[0]):
                plan = self._next_plan(position, rng, episode, record)
                if not plan:
                    episode.error = episode.error or _no_plan_reason(record)
                    episode.trace.append(record)
                    return
            action = plan.pop(0)
            command = self.environment.to_command(action, world, position.admissible)
            step = env.step(command)
            episode.record_step(step)
            position.admissible = step.admissible
            record.action, record.pddl_action = command, str(action)
            record.observation = step.observation
            episode.trace.append(record)
            if step.won:
                episode.success = True
                return
            if step.done:
                episode.error = _end_reason(step, env)
                return
            new_facts = world.update(action, command, step.observation)
            task = world.take_pending_task()
            if task is not None:  # the game revealed the real task (e.g. a recipe read)
                if not self._refine(task, position, episode, record):
                    return
                new_facts = True
            if step.no_effect or new_facts:
                plan = []  # replan on new information or a broken plan
            failures = failures + 1 if step.no_effect else 0
            if failures >= MAX_REPLANS_WITHOUT_PROGRESS:
                episode.error = f"{failures} actions in a row did nothing (last: {command})"
                return

    def _next_plan(self, position: Position, rng: random.Random, episode: Episode,
                   record: StepRecord) -> list[Action]:
        """Replan; a plan that starts on an unseen object becomes the look where its world
        puts it (e.g. a lamp assumed in a closed drawer here). Empty: no plan."""
        choice = self._replan(position.world, position.goal, rng, episode, record)
        return [] if choice is None else list(choice.plan)

    def suggest(self, world: WorldModel, goal: Goal, admissible: Sequence[str],
                rng: random.Random) -> str | None:
        """The command the agent would send next from this W and B (for `llmdp play`'s hint),
        or None when no sampled world gives a plan."""
        position = Position(world, goal, tuple(admissible))
        plan = self._next_plan(position, rng, Episode(), StepRecord())
        if not plan:
            return None
        return self.environment.to_command(plan[0], world, position.admissible)

    def _refine(self, task: str, position: Position, episode: Episode,
                record: StepRecord) -> bool:
        """The goal of a task the game revealed mid-episode; False (with the reason in
        ``episode.error``) when the language module gives no valid goal for it."""
        try:
            answer = self.language.goal(task)
        except LLMDPError as exc:
            episode.error = f"goal: {exc}"
            return False
        episode.add_calls(record, goal_calls(answer))
        episode.goal = record.goal = answer.goal_text
        try:
            goal = parse_goal(answer.goal_text, self.environment.domain)
        except GoalError as exc:
            episode.error = f"goal: {exc} (goal text: {answer.goal_text!r})"
            return False
        position.goal = goal
        position.world.set_goal(goal)
        self.sampler.start_episode(position.world, goal)
        return True

    def _goal(self, task: str, episode: Episode) -> Goal:
        answer = self.language.goal(task)
        episode.goal = answer.goal_text
        start = episode.trace[0]
        assert isinstance(start, EpisodeStart)
        episode.add_calls(start, goal_calls(answer))
        start.goal = answer.goal_text
        try:
            return parse_goal(answer.goal_text, self.environment.domain)
        except GoalError as exc:
            raise GoalError(f"{exc} (goal text: {answer.goal_text!r})") from None

    def _replan(self, world: WorldModel, goal: Goal, rng: random.Random, episode: Episode,
                record: StepRecord) -> Choice | None:
        beliefs = world.beliefs()
        record.replanned = True
        record.beliefs = {obj: len(cands) for obj, cands in beliefs.items()}
        worlds = self.sampler.sample(beliefs, self.n, rng)
        episode.add_calls(record, self.sampler.drain_calls())
        choice = self._plan_worlds(world, goal, worlds, episode, record)
        if choice is None and self.fallback and beliefs:  # the paper's random fallback, once
            worlds = self._random.sample(beliefs, self.n, rng)
            record.fallback = True
            choice = self._plan_worlds(world, goal, worlds, episode, record)
        return choice

    def _plan_worlds(self, world: WorldModel, goal: Goal, worlds: list[Sample], episode: Episode,
                     record: StepRecord) -> Choice | None:
        problems = [world.to_problem(goal, sample) for sample in worlds]
        results = self._solve(problems, episode)
        context = SelectionContext(world, self.sampler)
        step = self.selection.next_step(problems, results, worlds, context)
        offset = len(record.worlds or [])
        record.worlds = [*(record.worlds or []), *worlds]
        record.plans = [*(record.plans or []), *(_plan_record(r) for r in step.results)]
        if step.choice is not None:
            record.chosen = {"world": offset + step.choice.world_index,
                             "reason": step.choice.reason}
        return step.choice


    def _solve(self, problems: list[Problem], episode: Episode) -> list[PlanResult]:
        """The results of ``problems``, in order. The planner gets only the distinct problems
        this episode has not planned yet (a world sampled twice, a replan on news that changed
        no problem: BFS(f) would search the same task again), and only those count as planner
        calls; a timeout or an error is not kept, so that problem is planned again."""
        fresh = [p for p in dict.fromkeys(problems) if p not in self._solved]
        answers: dict[Problem, PlanResult] = {}
        if fresh:
            start = time.perf_counter()
            results = self.solve_all(fresh)
            episode.planner_s += time.perf_counter() - start
            episode.planner_calls += len(fresh)
            answers = dict(zip(fresh, results, strict=True))
            self._solved.update((p, r) for p, r in answers.items() if r.status in _FINAL)
        return [self._solved.get(p) or answers[p] for p in problems]


def _count_failed_goal(exc: LLMDPError, episode: Episode) -> None:
    """The tokens of goals the LLM gave but the validator refused still count."""
    prompt = getattr(exc, "prompt_tokens", 0)
    completion = getattr(exc, "completion_tokens", 0)
    if not (prompt or completion):
        return
    call = LLMCall("goal", prompt, completion,
                   reasoning_tokens=getattr(exc, "reasoning_tokens", 0))
    start = episode.trace[0]
    assert isinstance(start, EpisodeStart)
    episode.add_calls(start, [call])


def goal_calls(answer: GoalAnswer) -> list[LLMCall]:
    """The goal's LLM calls as the trace records them (none for a goal that cost nothing);
    the model's reasoning, if any, kept beside them."""
    if not (answer.prompt_tokens or answer.completion_tokens):
        return []
    detail: dict[str, object] = {"reasoning": answer.reasoning} if answer.reasoning else {}
    if answer.repairs:
        detail["repairs"] = answer.repairs
    return [LLMCall("goal", answer.prompt_tokens, answer.completion_tokens,
                    detail=detail, reasoning_tokens=answer.reasoning_tokens)]


def _plan_record(result: PlanResult) -> PlanRecord:
    status = result.status.value if hasattr(result.status, "value") else str(result.status)
    return PlanRecord(status, len(result.plan), [str(a) for a in result.plan],
                      round(1000 * result.wall_s, 2), result.message or None)


def _end_reason(step, env: GameEnv) -> str:
    """Why an episode that is over was not won: the step limit, or how it was lost."""
    if step.truncated:
        return f"step limit ({env.step_limit}) reached"
    return f"lost: {step.info.get('lost_reason') or step.observation.strip()[:200]}"


def _no_plan_reason(record: StepRecord) -> str:
    """'no plan: ...' with the planner's statuses, so a failed episode says why."""
    plans = record.plans or []
    counts = Counter(p.status for p in plans)
    detail = ", ".join(f"{n} {status}" for status, n in sorted(counts.items()))
    message = next((p.message for p in plans if p.message), "")
    return (f"no plan: none of {len(plans)} sampled worlds gave a plan ({detail})"
            + (f": {message}" if message else ""))
