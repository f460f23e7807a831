"""`LLMDPAgent`: Algorithm 1 of the paper, one episode at a time.

goal <- language(task); W, B <- observe(scene); until won: sample N worlds from B, plan each
with BFS(f), select an action, act, update W and B, replan when something new was seen or the
action failed. Nothing here is ALFWorld-specific beyond the env adapter's contract and the
command translation.
"""

from __future__ import annotations

import random
import time
from collections import Counter
from dataclasses import dataclass, field, replace

from llmdp.commands import to_command
from llmdp.envs.alfworld import NOTHING_HAPPENS, AlfworldEnv
from llmdp.errors import GoalError, LLMDPError
from llmdp.language.base import LanguageModel
from llmdp.pddl.goal import Goal, parse_goal
from llmdp.pddl.model import Action
from llmdp.plan_polish import eliminate_actions
from llmdp.planners.base import PlanResult
from llmdp.sampling import BeliefSampler, RandomSampler, World
from llmdp.selector import ActionSelector, Choice, SelectionContext
from llmdp.world.names import to_alfworld
from llmdp.world.state import WorldState, is_placeholder

MAX_REPLANS_WITHOUT_PROGRESS = 8  # consecutive failed actions before giving up on an episode


@dataclass
class Episode:
    """What the runner records of one episode (the result line and its trace)."""

    success: bool = False
    steps: int = 0
    error: str | None = None
    goal: str | None = None
    prompt_tokens: int = 0
    completion_tokens: int = 0
    planner_calls: int = 0
    planner_s: float = 0.0
    trace: list[dict] = field(default_factory=list)

    @property
    def llm_tokens(self) -> int:
        return self.prompt_tokens + self.completion_tokens


class LLMDPAgent:
    """Plans with N sampled worlds and acts on the selected plan's first step."""

    def __init__(
        self,
        language: LanguageModel,
        sampler: BeliefSampler,
        selector: ActionSelector,
        solve_all,  # Callable[[list[Problem]], list[PlanResult]]
        n: int = 3,
        fallback: bool = True,
    ) -> None:
        self.language = language
        self.sampler = sampler
        self.selector = selector
        self.solve_all = solve_all
        self.n = n
        self.fallback = fallback
        self._random = RandomSampler()

    def run(self, env: AlfworldEnv, rng: random.Random) -> Episode:
        """Play one episode to its end (won, step limit, or an error recorded in `error`)."""
        episode = Episode()
        start = env.reset()
        episode.trace.append({"kind": "episode", "task": start.task, "scene": start.scene})
        try:
            goal = self._goal(start.task, episode)
        except LLMDPError as exc:
            episode.error = f"goal: {exc}"
            return episode
        world = WorldState.from_scene(start.receptacles, goal)
        start_episode = getattr(self.sampler, "start_episode", None)
        if start_episode is not None:  # stateful samplers (the LLM's rankings) start afresh
            start_episode(world, goal)
        plan: list[Action] = []
        failures = 0
        admissible = start.admissible
        while True:
            record: dict = {"kind": "step", "step": episode.steps + 1, "replanned": False}
            if not plan or _uses_placeholder(plan[0], world):
                choice = self._replan(world, goal, rng, episode, record)
                if choice is None:
                    episode.error = episode.error or _no_plan_reason(record)
                    episode.trace.append(record)
                    return episode
                plan = list(choice.plan)
                worlds = record.get("worlds", [])
                if _uses_placeholder(plan[0], world) and choice.world < len(worlds):
                    # The plan acts on an object nobody has seen (e.g. a lamp assumed in a closed
                    # drawer here): look where that world puts it instead, then replan.
                    plan = [_look_for(plan[0], world, worlds[choice.world])]
            action = plan.pop(0)
            command = self._command(action, world, env, admissible)
            step = env.step(command)
            episode.steps = step.steps
            admissible = step.admissible
            record.update(action=command, pddl_action=str(action), observation=step.observation)
            episode.trace.append(record)
            if step.won:
                episode.success = True
                return episode
            if step.done:
                episode.error = f"step limit ({env.step_limit}) reached"
                return episode
            failed = step.observation == NOTHING_HAPPENS
            if command.startswith("examine "):
                new_facts = world.observe_examine(action.args[-1], step.observation)
            else:
                new_facts = world.apply(action, step.observation)
            if failed or new_facts:
                plan = []  # replan on new information or a broken plan
            failures = failures + 1 if failed else 0
            if failures >= MAX_REPLANS_WITHOUT_PROGRESS:
                episode.error = f"{failures} actions in a row did nothing (last: {command})"
                return episode

    def _goal(self, task: str, episode: Episode) -> Goal:
        answer = self.language.goal(task)
        episode.prompt_tokens += answer.prompt_tokens
        episode.completion_tokens += answer.completion_tokens
        episode.goal = answer.goal_text
        episode.trace[0]["goal"] = answer.goal_text
        if answer.prompt_tokens or answer.completion_tokens:
            episode.trace[0]["llm_calls"] = [{
                "purpose": "goal", "prompt_tokens": answer.prompt_tokens,
                "completion_tokens": answer.completion_tokens,
            }]
        try:
            return parse_goal(answer.goal_text)
        except GoalError as exc:
            raise GoalError(f"{exc} (goal text: {answer.goal_text!r})") from None

    def _replan(
        self, world: WorldState, goal: Goal, rng: random.Random, episode: Episode, record: dict
    ) -> Choice | None:
        beliefs = world.beliefs()
        record["replanned"] = True
        record["beliefs"] = {obj: len(cands) for obj, cands in beliefs.items()}
        worlds = self.sampler.sample(beliefs, self.n, rng)
        self._count_sampler_calls(episode, record)
        choice = self._plan_worlds(world, goal, worlds, episode, record)
        if choice is None and self.fallback and beliefs:  # the paper's random fallback, once
            worlds = self._random.sample(beliefs, self.n, rng)
            record["fallback"] = True
            choice = self._plan_worlds(world, goal, worlds, episode, record)
        return choice

    def _count_sampler_calls(self, episode: Episode, record: dict) -> None:
        """LLM calls a sampler made (``drain_calls``: dicts with purpose and token counts)."""
        drain = getattr(self.sampler, "drain_calls", None)
        for call in drain() if drain is not None else ():
            episode.prompt_tokens += call.get("prompt_tokens", 0)
            episode.completion_tokens += call.get("completion_tokens", 0)
            record.setdefault("llm_calls", []).append(call)

    def _plan_worlds(
        self, world: WorldState, goal: Goal, worlds: list[World], episode: Episode, record: dict
    ) -> Choice | None:
        problems = [world.to_problem(goal, sample) for sample in worlds]
        start = time.perf_counter()
        results: list[PlanResult] = [
            replace(r, plan=eliminate_actions(p, r.plan)) if r.plan else r
            for p, r in zip(problems, self.solve_all(problems), strict=True)
        ]
        episode.planner_s += time.perf_counter() - start
        episode.planner_calls += len(problems)
        record.setdefault("worlds", []).extend(worlds)
        record.setdefault("plans", []).extend(
            {
                "status": r.status.value if hasattr(r.status, "value") else str(r.status),
                "length": len(r.plan),
                "plan": [str(a) for a in r.plan],
                "ms": round(1000 * r.wall_s, 2),
                **({"message": r.message} if r.message else {}),
            }
            for r in results
        )
        context = SelectionContext(world, self.sampler)
        choice = self.selector.choose(results, worlds, context=context)
        if choice is None:
            choice = _verify_choice(world, results, worlds)
        if choice is not None:
            record["chosen"] = {"world": choice.world, "reason": choice.reason}
        return choice

    def _command(
        self, action: Action, world: WorldState, env: AlfworldEnv, admissible: tuple[str, ...]
    ) -> str:
        command = to_command(action, env.put_template)
        if command.startswith("go to ") and command not in admissible:
            # ALFWorld quirk: receptacles sharing the agent's spot can't be "gone to" (the game
            # answers "Nothing happens."); "examine" shows them from here, as the paper's code does.
            target = command[len("go to "):]
            if f"examine {target}" in admissible:
                return f"examine {target}"
        return command


def _no_plan_reason(record: dict) -> str:
    """'no plan: ...' with the planner's statuses, so a failed episode says why."""
    plans = record.get("plans", [])
    counts = Counter(p["status"] for p in plans)
    detail = ", ".join(f"{n} {status}" for status, n in sorted(counts.items()))
    message = next((p["message"] for p in plans if p.get("message")), "")
    return (f"no plan: none of {len(plans)} sampled worlds gave a plan ({detail})"
            + (f": {message}" if message else ""))


def _uses_placeholder(action: Action, world: WorldState) -> bool:
    """A plan step on an object nobody has seen yet can't be sent: look first, then replan."""
    return any(is_placeholder(arg) for arg in action.args)


def _verify_choice(
    world: WorldState, results: list[PlanResult], worlds: list[World]
) -> Choice | None:
    """When sampled worlds already satisfy the goal (empty plans), go and look where they say."""
    for index, (result, sample) in enumerate(zip(results, worlds, strict=True)):
        if result.plan or not sample:
            continue
        for obj, receptacle in sorted(sample.items()):
            step = _look_at(world, receptacle)
            return Choice(index, (step,), f"look for {obj} at {to_alfworld(receptacle)}")
    return None


def _look_at(world: WorldState, receptacle: str) -> Action:
    """The step that shows a receptacle's contents: go there; if there, open it or examine it
    (a "go to" where the agent stands is sent as "examine", see `_command`)."""
    if receptacle in world.here() and receptacle in world.openable \
            and receptacle not in world.opened:
        return Action("OpenReceptacle", (receptacle,))
    return Action("GotoReceptacle", (receptacle,))


def _look_for(action: Action, world: WorldState, sample: World) -> Action:
    """Look at the receptacle where the sampled world puts the first unseen object `action` uses."""
    obj = next(a for a in action.args if is_placeholder(a))
    return _look_at(world, sample.get(obj, action.args[-1]))
