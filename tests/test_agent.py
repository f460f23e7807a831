"""The agent loop (Algorithm 1) on a real ALFWorld game and its safeguards, each on its own:
the random fallback when no sampled world gives a plan, the stop after actions that keep doing
nothing, and the look where the sampled worlds say the goal already holds; and, on a real
CookingWorld game, the task the game reveals mid-episode (the recipe read in the cookbook).

Everything is real (the game engine, the offline language module, the prior sampler, the
selector, LAPKT in planner processes); where a safeguard needs a failure, the failure is put in
front of the real part (a planner that refuses its first problems, a game that refuses some
commands), as a broken planner or a stuck game would.
"""

from __future__ import annotations

import random
import re
import time
from collections.abc import Iterator
from dataclasses import dataclass, field

import pytest

from llmdp.agent import MAX_REPLANS_WITHOUT_PROGRESS, LLMDPAgent
from llmdp.envs.alfworld import ENVIRONMENT
from llmdp.envs.alfworld.games import list_games
from llmdp.envs.tw_cooking import ENVIRONMENT as COOKING
from llmdp.episode import EpisodeStart, LLMCall, StepRecord
from llmdp.errors import LLMError
from llmdp.language.base import GoalAnswer
from llmdp.language.offline import OfflineLanguage
from llmdp.pddl.goal import parse_goal
from llmdp.planners.base import PlanResult, PlanStatus
from llmdp.printable import clip
from llmdp.sampling.prior import PriorSampler
from llmdp.selection.expected import ExpectedStepsSelector
from llmdp.selection.shortest import ShortestPlanSelector

N = 3
REFUSED = "fly to the moon"  # a command the game answers with "Nothing happens."


@pytest.fixture(scope="module")
def pool() -> Iterator[object]:
    from llmdp.planners.pool import PlannerPool

    with PlannerPool(workers=2, domain="alfred") as p:
        yield p


@pytest.fixture(scope="module")
def game():
    """A put task of the train split: the object is to be found, then placed."""
    return next(g for g in list_games("valid_train") if g.task_type == "put")


@dataclass
class Planner:
    """The pool's solve_all, but the first ``refuse`` problems come back as planner errors."""

    pool: object
    refuse: int = 0
    calls: list[int] = field(default_factory=list)

    seconds: list[float] = field(default_factory=list)
    results: list[PlanResult] = field(default_factory=list)

    def __call__(self, problems):
        self.calls.append(len(problems))
        began = time.perf_counter()
        results = self.pool.solve_all(problems, timeout=10.0)
        self.seconds.append(time.perf_counter() - began)
        self.results.extend(results)
        out = []
        for result in results:
            if self.refuse > 0:
                self.refuse -= 1
                result = PlanResult(PlanStatus.ERROR, message="refused by the test")
            out.append(result)
        return out


def agent(solve_all, fallback: bool = True) -> LLMDPAgent:
    return LLMDPAgent(ENVIRONMENT, OfflineLanguage(ENVIRONMENT),
                      PriorSampler(ENVIRONMENT.location_prior()), ExpectedStepsSelector(),
                      solve_all=solve_all, n=N, fallback=fallback)


class Refusing:
    """The real game, but the commands numbered in ``refused`` (1-based) are replaced by one
    it refuses, as a stuck game would answer them."""

    def __init__(self, env, refused) -> None:
        self.env, self.refused, self.sent = env, refused, 0

    def __getattr__(self, name):
        return getattr(self.env, name)

    def step(self, command: str):
        self.sent += 1
        return self.env.step(REFUSED if self.refused(self.sent) else command)


def steps(episode) -> list[StepRecord]:
    return [r for r in episode.trace if isinstance(r, StepRecord)]


def test_the_loop_plays_a_game_to_the_win(pool, game) -> None:
    planner = Planner(pool)
    with ENVIRONMENT.make(game) as env:
        began = time.perf_counter()
        episode = agent(planner).run(env, random.Random(1))
        wall = time.perf_counter() - began
    assert episode.success and episode.error is None
    start, records = episode.trace[0], steps(episode)
    assert isinstance(start, EpisodeStart) and start.task and start.goal == episode.goal
    assert [r.step for r in records] == list(range(1, episode.steps + 1))  # one per action
    assert all(r.action and r.observation for r in records)
    replans = [r for r in records if r.replanned]
    assert records[0].replanned and len(replans) < len(records)  # plans are followed too
    # every replan asked the planner once, for one problem per sampled world (at most N)
    assert planner.calls == [len(r.worlds) for r in replans] and planner.calls[0] == N
    assert episode.planner_calls == sum(planner.calls)
    assert all(len(r.plans) == len(r.worlds) and r.chosen for r in replans)
    assert not any(r.fallback for r in records)
    assert wall > episode.planner_s >= sum(planner.seconds) > 0  # every replan's planner time
    # each step records the domain action behind its command
    goes = [r for r in records if r.action.startswith("go to ")]
    assert goes and all(r.pddl_action == f"(GotoReceptacle {r.action[6:].replace(' ', '_')})"
                        for r in goes)
    assert start.scene and start.scene.startswith("You are in the middle of a room.")
    assert all(r.chosen["reason"].startswith("expected ") for r in replans)  # with its context
    assert records[0].beliefs and all(
        isinstance(n, int) and n > 0 and p.endswith("_h1") for p, n in records[0].beliefs.items())


def test_no_plan_from_the_sampled_worlds_falls_back_to_random_worlds(pool, game) -> None:
    planner = Planner(pool, refuse=N)  # the sampler's worlds of the first replan: no plan
    with ENVIRONMENT.make(game) as env:
        episode = agent(planner).run(env, random.Random(1))
    first = steps(episode)[0]
    assert first.fallback and first.chosen  # a random world's plan was taken
    assert planner.calls[0] == N and planner.calls[1] >= 1  # then the random worlds, planned
    assert len(first.worlds) == len(first.plans) == N + planner.calls[1]
    assert [p.status for p in first.plans[:N]] == ["error"] * N
    assert episode.success and episode.error is None
    assert episode.planner_calls == sum(planner.calls)


def test_without_the_fallback_no_plan_ends_the_episode(pool, game) -> None:
    planner = Planner(pool, refuse=N)
    with ENVIRONMENT.make(game) as env:
        episode = agent(planner, fallback=False).run(env, random.Random(1))
    assert not episode.success and episode.steps == 0
    assert episode.error == ("no plan: none of 3 sampled worlds gave a plan (3 error): "
                             "refused by the test")
    assert planner.calls == [N]
    (record,) = steps(episode)
    assert not record.fallback and record.chosen is None and len(record.plans) == N


def test_actions_that_keep_doing_nothing_stop_the_episode(pool, game) -> None:
    with ENVIRONMENT.make(game) as raw:
        env = Refusing(raw, lambda sent: True)
        episode = agent(Planner(pool)).run(env, random.Random(1))
    assert episode.steps == MAX_REPLANS_WITHOUT_PROGRESS
    assert episode.error == (f"{MAX_REPLANS_WITHOUT_PROGRESS} actions in a row did nothing "
                             f"(last: {steps(episode)[-1].action})")
    records = steps(episode)
    assert all(r.observation == "Nothing happens." for r in records)
    assert all(r.replanned for r in records)  # a broken plan is replanned after every refusal


def test_one_action_that_works_starts_the_count_again(pool, game) -> None:
    stuck = MAX_REPLANS_WITHOUT_PROGRESS - 1
    with ENVIRONMENT.make(game) as raw:  # refused but for action `stuck + 1`
        env = Refusing(raw, lambda sent: sent != stuck + 1)
        episode = agent(Planner(pool)).run(env, random.Random(1))
    assert episode.steps == stuck + 1 + MAX_REPLANS_WITHOUT_PROGRESS
    assert episode.error.startswith(f"{MAX_REPLANS_WITHOUT_PROGRESS} actions in a row did")


def test_worlds_that_already_hold_the_goal_make_the_agent_look_there(pool, game) -> None:
    # Every sampled world puts the object where the goal wants it: the plans are empty and the
    # agent goes to look at that place (it must see the object before it can act on it).
    class GoalHolds(PriorSampler):
        def sample(self, beliefs, n, rng):
            return [{obj: self.target for obj in beliefs} for _ in range(n)]

    with ENVIRONMENT.make(game) as env:
        start = env.reset()
        goal = ENVIRONMENT.offline_goal(start.task)
        target = next(r for r in ENVIRONMENT.new_world(start, _parse(goal)).receptacles
                      if r.split("_")[0] in goal)
        sampler = GoalHolds(ENVIRONMENT.location_prior())
        sampler.target = target
        look = LLMDPAgent(ENVIRONMENT, OfflineLanguage(ENVIRONMENT), sampler,
                          ExpectedStepsSelector(), solve_all=Planner(pool), n=N)
        episode = look.run(env, random.Random(1))
    first = steps(episode)[0]
    assert [p.length for p in first.plans] == [0] * N and [p.status for p in first.plans] == [
        "solved"] * N
    assert first.chosen["world"] == 0
    assert first.chosen["reason"].startswith("look for ") and first.chosen["reason"].endswith(
        f"at {ENVIRONMENT.spell(target)}")
    assert first.action == f"go to {ENVIRONMENT.spell(target)}"


def _parse(goal_text: str):
    from llmdp.pddl.goal import parse_goal

    return parse_goal(goal_text, ENVIRONMENT.domain)


class Answering:
    """The offline language module, but it answers ``text`` with the given token counts, as an
    LLM writing the goal would (a goal the validator refuses, or one that costs tokens)."""

    name = "answering"

    def __init__(self, text: str | None = None, prompt: int = 0, completion: int = 0) -> None:
        self.inner, self.text = OfflineLanguage(ENVIRONMENT), text
        self.prompt, self.completion = prompt, completion

    def goal(self, task: str):
        from llmdp.language.base import GoalAnswer

        text = self.text if self.text is not None else self.inner.goal(task).goal_text
        return GoalAnswer(text, self.prompt, self.completion)


def test_a_goal_the_validator_refuses_ends_the_episode_before_any_step(pool, game) -> None:
    bad = "(:goal (flies mug_1))"
    planner = Planner(pool)
    player = LLMDPAgent(ENVIRONMENT, Answering(bad, 11, 4),
                        PriorSampler(ENVIRONMENT.location_prior()), ExpectedStepsSelector(),
                        solve_all=planner, n=N)
    with ENVIRONMENT.make(game) as env:
        episode = player.run(env, random.Random(1))
    assert not episode.success and episode.steps == 0 and planner.calls == []
    assert episode.error.startswith("goal: ") and episode.error.endswith(f"(goal text: {bad!r})")
    assert "flies" in episode.error
    (start,) = episode.trace
    assert start.goal == episode.goal == bad
    assert (episode.prompt_tokens, episode.completion_tokens) == (11, 4)
    assert [(c.purpose, c.prompt_tokens, c.completion_tokens) for c in start.llm_calls] == [
        ("goal", 11, 4)]


def test_the_goals_tokens_are_counted_and_an_offline_goal_records_no_call(pool, game) -> None:
    for prompt, completion, calls in ((5, 2, [("goal", 5, 2)]), (0, 3, [("goal", 0, 3)]),
                                      (0, 0, None)):
        player = LLMDPAgent(ENVIRONMENT, Answering(None, prompt, completion),
                            PriorSampler(ENVIRONMENT.location_prior()), ExpectedStepsSelector(),
                            solve_all=Planner(pool), n=N)
        with ENVIRONMENT.make(game, step_limit=1) as env:
            episode = player.run(env, random.Random(1))
        start = episode.trace[0]
        assert (episode.prompt_tokens, episode.completion_tokens) == (prompt, completion)
        got = start.llm_calls and [(c.purpose, c.prompt_tokens, c.completion_tokens)
                                   for c in start.llm_calls]
        assert got == calls


def test_the_step_limit_ends_the_episode_with_its_reason(pool, game) -> None:
    with ENVIRONMENT.make(game, step_limit=2) as env:
        episode = agent(Planner(pool)).run(env, random.Random(1))
    assert not episode.success and episode.steps == 2
    assert episode.error == "step limit (2) reached"
    assert [r.step for r in steps(episode)] == [1, 2]


def test_a_sampler_that_gives_up_ends_the_episode_keeping_its_calls(pool, game) -> None:
    """An LLM sampler whose endpoint gave up: the error's first line is the episode's, and the
    calls it made before are counted and recorded after the last action."""
    from llmdp.episode import LLMCall, Pending
    from llmdp.errors import LLMDPError

    class GivesUp(PriorSampler):
        replans = 0

        def sample(self, beliefs, n, rng):
            self.replans += 1
            if self.replans == 1:
                self.spent = [LLMCall("sample", 5, 1)]
            if self.replans == 2:
                self.spent = [LLMCall("sample", 30, 2)]
                raise LLMDPError("the endpoint gave up\nafter 3 attempts")
            return super().sample(beliefs, n, rng)

        def drain_calls(self):
            calls, self.spent = getattr(self, "spent", []), []
            return calls

    player = LLMDPAgent(ENVIRONMENT, OfflineLanguage(ENVIRONMENT),
                        GivesUp(ENVIRONMENT.location_prior()), ExpectedStepsSelector(),
                        solve_all=Planner(pool), n=N)
    with ENVIRONMENT.make(game) as env:
        episode = player.run(env, random.Random(1))
    assert not episode.success and episode.steps >= 1
    assert episode.error == "LLMDPError: the endpoint gave up"
    assert isinstance(episode.trace[-1], Pending)
    assert [(c.purpose, c.prompt_tokens) for c in episode.trace[-1].llm_calls] == [("sample", 30)]
    assert steps(episode)[0].llm_calls == [LLMCall("sample", 5, 1)]  # the replan's own calls
    assert (episode.prompt_tokens, episode.completion_tokens) == (35, 3)


def test_the_suggestion_is_the_command_the_agent_sends_first(pool, game) -> None:
    with ENVIRONMENT.make(game) as env:
        start = env.reset()
    goal = _parse(ENVIRONMENT.offline_goal(start.task))
    world = ENVIRONMENT.new_world(start, goal)
    player = agent(Planner(pool))
    player.sampler.start_episode(world, goal)
    hint = player.suggest(world, goal, start.admissible, random.Random(1))
    with ENVIRONMENT.make(game) as env:
        episode = agent(Planner(pool)).run(env, random.Random(1))
    assert hint is not None and hint in start.admissible
    assert hint == steps(episode)[0].action


def test_each_sampled_worlds_plan_is_recorded(pool, game) -> None:
    planner = Planner(pool, refuse=1)
    with ENVIRONMENT.make(game, step_limit=1) as env:
        episode = agent(planner).run(env, random.Random(1))
    (first,) = steps(episode)
    refused, *rest = first.plans
    assert (refused.status, refused.length, refused.plan, refused.message) == (
        "error", 0, [], "refused by the test")
    assert rest and all(p.status == "solved" and p.length == len(p.plan) > 0 and p.ms > 0
                        and p.message is None for p in rest)
    # the planner's own time, in milliseconds to the hundredth
    assert [p.ms for p in rest] == [round(1000 * r.wall_s, 2) for r in planner.results[1:]]


def test_by_default_three_worlds_are_planned_and_the_fallback_is_on(pool, game) -> None:
    planner = Planner(pool, refuse=3)
    player = LLMDPAgent(ENVIRONMENT, OfflineLanguage(ENVIRONMENT),
                        PriorSampler(ENVIRONMENT.location_prior()), ExpectedStepsSelector(),
                        solve_all=planner)
    with ENVIRONMENT.make(game, step_limit=1) as env:
        episode = player.run(env, random.Random(1))
    (first,) = steps(episode)
    assert planner.calls[0] == 3 and first.fallback and first.chosen


def test_a_planners_detour_is_removed_before_a_plan_is_chosen(pool, game) -> None:
    """BFS(f) plans are satisficing: a step that the plan does not need (here a walk put in front
    of every plan) is taken out, and the record shows the shorter plan."""
    from dataclasses import replace

    from llmdp.pddl.model import Action

    class Detour(Planner):
        def __call__(self, problems):
            results = super().__call__(problems)
            out = []
            for problem, result in zip(problems, results, strict=True):
                if result.plan:
                    place = next(o for o, t in problem.objects if t == "countertop" or
                                 o.startswith(("countertop", "cabinet", "drawer", "shelf")))
                    detour = Action("GotoReceptacle", (place,))
                    self.detours.append((detour, result.plan))
                    result = replace(result, plan=(detour, *result.plan))
                out.append(result)
            return out

    planner = Detour(pool)
    planner.detours = []
    with ENVIRONMENT.make(game, step_limit=1) as env:
        episode = agent(planner).run(env, random.Random(1))
    (first,) = steps(episode)
    assert planner.detours
    originals = [[str(a) for a in plan] for _, plan in planner.detours]
    assert [p.plan for p in first.plans if p.plan] == originals


def test_a_planner_that_answers_fewer_problems_than_asked_is_an_error(pool, game) -> None:
    class Short(Planner):
        def __call__(self, problems):
            return super().__call__(problems)[:-1]

    with ENVIRONMENT.make(game, step_limit=1) as env, pytest.raises(ValueError):
        agent(Short(pool)).run(env, random.Random(1))


class Refuses:
    """A language module that gives up on the goal, as the LLM one does after its correction
    (with the tokens the refused answers cost, or none)."""

    name = "refuses"

    def __init__(self, prompt: int, completion: int) -> None:
        self.prompt, self.completion = prompt, completion

    def goal(self, task: str):
        from llmdp.errors import GoalError

        raise GoalError("no valid goal", prompt_tokens=self.prompt,
                        completion_tokens=self.completion)


def test_a_goal_the_language_module_gives_up_on_still_costs_its_tokens(pool, game) -> None:
    for prompt, completion, calls in ((12, 5, [("goal", 12, 5)]), (0, 4, [("goal", 0, 4)]),
                                      (9, 0, [("goal", 9, 0)]), (0, 0, None)):
        player = LLMDPAgent(ENVIRONMENT, Refuses(prompt, completion),
                            PriorSampler(ENVIRONMENT.location_prior()), ExpectedStepsSelector(),
                            solve_all=Planner(pool), n=N)
        with ENVIRONMENT.make(game) as env:
            episode = player.run(env, random.Random(1))
        (start,) = episode.trace
        assert episode.error == "goal: no valid goal" and episode.steps == 0
        assert (episode.prompt_tokens, episode.completion_tokens) == (prompt, completion)
        got = start.llm_calls and [(c.purpose, c.prompt_tokens, c.completion_tokens)
                                   for c in start.llm_calls]
        assert got == calls


def test_no_plan_says_how_each_world_failed(pool, game) -> None:
    class Failing(Planner):
        def __call__(self, problems):
            super().__call__(problems)
            return [PlanResult(PlanStatus.UNSOLVABLE), PlanResult(PlanStatus.TIMEOUT),
                    PlanResult(PlanStatus.UNSOLVABLE)][:len(problems)]

    with ENVIRONMENT.make(game) as env:
        episode = agent(Failing(pool), fallback=False).run(env, random.Random(1))
    assert episode.error == ("no plan: none of 3 sampled worlds gave a plan "
                             "(1 timeout, 2 unsolvable)")


def test_a_lost_game_ends_the_episode_with_how_it_was_lost(pool, game) -> None:
    from dataclasses import replace

    class Loses:
        def __init__(self, env, info) -> None:
            self.env, self.info = env, info

        def __getattr__(self, name):
            return getattr(self.env, name)

        def step(self, command):
            step = self.env.step(command)
            return replace(step, terminated=True, info=self.info,
                           observation="  You eat the raw chicken. *** You lost! ***  " + "x" * 300)

    for info, error in (({"lost_reason": "ate it raw"}, "lost: ate it raw"),
                        ({}, "lost: " + ("You eat the raw chicken. *** You lost! ***  "
                                         + "x" * 300)[:200])):
        with ENVIRONMENT.make(game) as raw:
            episode = agent(Planner(pool)).run(Loses(raw, info), random.Random(1))
        assert not episode.success and episode.steps == 1 and episode.error == error


def test_a_plan_that_starts_on_an_unseen_object_becomes_a_look_where_its_world_puts_it(
        pool, game) -> None:
    """A plan step on a placeholder is never sent (the game knows no `mug_h1`): the agent goes
    to look where the chosen world puts the object. Here every plan's walk to the object is cut
    off, as a planner would give when its world already had the agent standing there."""
    from dataclasses import replace

    from llmdp.selection.looks import uses_placeholder

    class NoWalk(Planner):
        def __call__(self, problems):
            out = []
            for result in super().__call__(problems):
                plan = result.plan
                if len(plan) > 1 and plan[0].name == "GotoReceptacle" and uses_placeholder(plan[1]):
                    result = replace(result, plan=plan[1:])
                out.append(result)
            return out

    with ENVIRONMENT.make(game, step_limit=1) as env:
        # the shortest-plan selector takes the plan as the planner gave it (the expected-steps
        # selector already puts a look in front of a step on an unseen object)
        player = LLMDPAgent(ENVIRONMENT, OfflineLanguage(ENVIRONMENT),
                            PriorSampler(ENVIRONMENT.location_prior()), ShortestPlanSelector(),
                            solve_all=NoWalk(pool), n=N)
        episode = player.run(env, random.Random(1))
    (first,) = steps(episode)
    chosen = first.plans[first.chosen["world"]].plan
    placeholder = next(a for a in chosen[0].strip("()").split()[1:] if "_h" in a)
    place = first.worlds[first.chosen["world"]][placeholder]
    assert chosen[0].startswith("(PickupObjectFromReceptacle ")  # what the plan said to do first
    assert first.pddl_action == f"(GotoReceptacle {place})"  # what the agent did instead
    assert first.action == f"go to {ENVIRONMENT.spell(place)}"


class OldSpelling:
    """The real game spoken as older ALFWorld releases speak: "put X in/on R" where this one
    says "move X to R" (in its templates and its admissible commands); "move" is refused."""

    MOVE = re.compile(r"^move (.+) to (.+)$")
    PUT = re.compile(r"^put (.+) in/on (.+)$")

    def __init__(self, env) -> None:
        self.env, self.admissible = env, []

    def __getattr__(self, name):
        return getattr(self.env, name)

    def _old(self, answer):
        from dataclasses import replace

        admissible = tuple(self.MOVE.sub(r"put \1 in/on \2", c) for c in answer.admissible)
        self.admissible.append(admissible)
        return replace(answer, admissible=admissible)

    def reset(self):
        from dataclasses import replace

        from llmdp.envs.alfworld.commands import OLD_PUT_TEMPLATE

        start = self._old(self.env.reset())
        return replace(start, info={**start.info, "put_template": OLD_PUT_TEMPLATE})

    def step(self, command: str):
        put = self.PUT.match(command)
        sent = f"move {put[1]} to {put[2]}" if put else (
            REFUSED if self.MOVE.match(command) else command)
        return self._old(self.env.step(sent))


def test_the_put_and_its_hint_are_spelled_as_the_game_spells_them(pool, game) -> None:
    with ENVIRONMENT.make(game) as raw:
        env = OldSpelling(raw)
        start = env.reset()
        env.admissible.clear()
        episode = agent(Planner(pool)).run(env, random.Random(1))
    records = steps(episode)
    assert episode.success and records[-1].action.startswith("put ")
    assert " in/on " in records[-1].action
    # the hint from the position before the last step is that step, in the same spelling
    goal = _parse(ENVIRONMENT.offline_goal(start.task))
    world = ENVIRONMENT.new_world(start, goal)
    for record in records[:-1]:
        world.update(ENVIRONMENT.to_action(record.action, world), record.action,
                     record.observation)
    player = agent(Planner(pool))
    player.sampler.start_episode(world, goal)
    assert player.suggest(world, goal, env.admissible[-2], random.Random(1)) == records[-1].action


class Starts(PriorSampler):
    """The prior sampler, keeping the (world, goal) of every episode start."""

    def start_episode(self, world, goal) -> None:
        self.starts = [*getattr(self, "starts", []), (world, goal)]
        super().start_episode(world, goal)


class Watching:
    """An environment whose worlds are kept, with the goal of every problem each is asked for
    and whether each step's answer was news."""

    def __init__(self, environment) -> None:
        self.environment, self.worlds, self.goals, self.news = environment, [], [], []

    def __getattr__(self, name):
        return getattr(self.environment, name)

    def new_world(self, reset, goal):
        world = self.environment.new_world(reset, goal)
        self.worlds.append(world)
        update, to_problem = world.update, world.to_problem

        def watched_update(action, command, observation):
            news = update(action, command, observation)
            self.news.append((command, news))
            return news

        def watched_to_problem(goal, sample):
            self.goals.append(goal)
            return to_problem(goal, sample)

        world.update, world.to_problem = watched_update, watched_to_problem
        return world


def test_the_sampler_and_the_selector_see_the_agents_world(pool, game) -> None:
    """The sampler starts on the world the agent updates, and the selector weighs plans with
    that world and the agent's own sampler (the prior's beliefs, not uniform ones)."""
    contexts = []

    class Seeing(ExpectedStepsSelector):
        def choose(self, results, worlds, context=None):
            contexts.append(context)
            return super().choose(results, worlds, context=context)

    sampler, watching = Starts(ENVIRONMENT.location_prior()), Watching(ENVIRONMENT)
    player = LLMDPAgent(watching, OfflineLanguage(ENVIRONMENT), sampler, Seeing(),
                        solve_all=Planner(pool), n=N)
    with ENVIRONMENT.make(game, step_limit=2) as env:
        episode = player.run(env, random.Random(1))
    (world,) = watching.worlds
    assert episode.steps == 2 and sampler.starts == [(world, _parse(episode.goal))]
    assert sampler.starts[0][0] is world
    assert contexts and all(c.state is world and c.sampler is sampler for c in contexts)


def test_a_long_error_is_cut_to_one_line_of_300_characters(pool, game) -> None:
    from llmdp.errors import LLMDPError

    class Fails(PriorSampler):
        def sample(self, beliefs, n, rng):
            raise LLMDPError("x" * 1000 + "y\nsecond line")

    player = LLMDPAgent(ENVIRONMENT, OfflineLanguage(ENVIRONMENT),
                        Fails(ENVIRONMENT.location_prior()), ExpectedStepsSelector(),
                        solve_all=Planner(pool), n=N)
    with ENVIRONMENT.make(game) as env:
        episode = player.run(env, random.Random(1))
    assert episode.error == clip("LLMDPError: " + "x" * 1000 + "y")
    assert len(episode.error) == 600 and episode.error.endswith("xy")


def test_a_language_error_without_token_counts_costs_nothing(pool, game) -> None:
    """An error that carries no token counts (the endpoint never answered) adds no tokens and
    records no call."""
    from llmdp.errors import LLMError

    class Unreachable:
        name = "unreachable"

        def goal(self, task):
            raise LLMError("endpoint unreachable")

    player = LLMDPAgent(ENVIRONMENT, Unreachable(), PriorSampler(ENVIRONMENT.location_prior()),
                        ExpectedStepsSelector(), solve_all=Planner(pool), n=N)
    with ENVIRONMENT.make(game) as env:
        episode = player.run(env, random.Random(1))
    (start,) = episode.trace
    assert episode.error == "goal: endpoint unreachable"
    assert (episode.prompt_tokens, episode.completion_tokens) == (0, 0)
    assert start.llm_calls is None


# ----- a task the game reveals mid-episode: CookingWorld's recipe, read in the cookbook -----
# It becomes the goal, the sampler starts again on it and the agent replans; a recipe the
# language module gives no valid goal for ends the episode there, saying why. In-process on a
# real generated game (the "small" preset, the train seed the other tw-cooking tests share).

READ = "examine cookbook"


@pytest.fixture(scope="module")
def cooking_pool() -> Iterator[object]:
    from llmdp.planners.pool import PlannerPool

    with PlannerPool(workers=2, domain=COOKING.domain.name) as p:
        yield p


@pytest.fixture(scope="module")
def cooking_game():
    from tests.envs.tw_cooking.small_games import small_games

    return small_games()[0]


class Recipe:
    """The offline language module for the opening task; for the recipe (any later task) it
    answers as ``answer`` says: the offline goal at a token cost, a bad goal, or an error."""

    name = "recipe"

    def __init__(self, answer: str = "goal", prompt: int = 0, completion: int = 0,
                 opening: tuple[int, int] = (0, 0)) -> None:
        self.inner, self.answer = OfflineLanguage(COOKING), answer
        self.prompt, self.completion, self.tasks = prompt, completion, []
        self.opening = opening  # the tokens the opening task's goal costs

    def goal(self, task: str) -> GoalAnswer:
        self.tasks.append(task)
        if len(self.tasks) == 1:
            return GoalAnswer(self.inner.goal(task).goal_text, *self.opening)
        if self.answer == "error":
            raise LLMError("the endpoint gave up after 3 attempts")
        text = "(:goal (meal-eaten cookbook_1))" if self.answer == "bad" else \
            self.inner.goal(task).goal_text
        return GoalAnswer(text, self.prompt, self.completion)


def cook(pool, game, language, step_limit: int | None = None, environment=COOKING):
    sampler = Starts(COOKING.location_prior())
    agent = LLMDPAgent(environment, language, sampler, ExpectedStepsSelector(),
                       solve_all=lambda problems: pool.solve_all(problems, timeout=10.0), n=3)
    with COOKING.make(game, step_limit=step_limit) as env:
        episode = agent.run(env, random.Random(1))
    return episode, sampler


def test_the_recipe_read_becomes_the_goal_and_the_agent_replans_on_it(
        cooking_pool, cooking_game) -> None:
    language = Recipe(prompt=40, completion=9, opening=(12, 3))
    watching = Watching(COOKING)
    episode, sampler = cook(cooking_pool, cooking_game, language, environment=watching)
    assert episode.success and episode.error is None
    records = steps(episode)
    (read,) = [i for i, r in enumerate(records) if r.action == READ]
    recipe_goal = COOKING.offline_goal(language.tasks[1])
    opening = episode.trace[0]
    assert isinstance(opening, EpisodeStart) and opening.goal != recipe_goal
    assert len(language.tasks) == 2 and "recipe" in language.tasks[1].lower()
    # the reading step records the new goal and what writing it cost; the episode keeps both
    assert records[read].goal == episode.goal == recipe_goal
    assert records[read].llm_calls == [LLMCall("goal", 40, 9)]
    assert (episode.prompt_tokens, episode.completion_tokens) == (12 + 40, 3 + 9)  # both goals
    assert all(r.goal is None for i, r in enumerate(records) if i != read)
    # the sampler starts again, on the same world, with the recipe's goal; then a replan
    (first, second) = sampler.starts
    assert first[1] == parse_goal(opening.goal, COOKING.domain)
    assert second[0] is first[0] and second[1] == parse_goal(recipe_goal, COOKING.domain)
    assert records[read + 1].replanned
    # every problem after the reading is made for the recipe's goal
    replans = [r for r in records if r.replanned]
    after = sum(len(r.worlds) for r in replans if r.step > read + 1)
    assert after and watching.goals[-after:] == [second[1]] * after
    # news is replanned on at once; a plan is followed only while nothing new is seen
    for (command, news), record in zip(watching.news, records[1:], strict=False):
        assert record.replanned or not news, (command, record.step)
    assert [r.action for r in records[-2:]] == ["prepare meal", "eat meal"]


@pytest.mark.parametrize(("prompt", "completion"), [(7, 0), (0, 5)])
def test_a_recipe_goal_that_cost_any_tokens_records_its_call(cooking_pool, cooking_game,
                                                             prompt, completion) -> None:
    episode, _ = cook(cooking_pool, cooking_game, Recipe(prompt=prompt, completion=completion),
                      step_limit=12)
    (read,) = [r for r in steps(episode) if r.action == READ]
    assert read.llm_calls == [LLMCall("goal", prompt, completion)]


def test_an_offline_recipe_goal_records_no_llm_call(cooking_pool, cooking_game) -> None:
    episode, _ = cook(cooking_pool, cooking_game, Recipe(), step_limit=12)
    (read,) = [r for r in steps(episode) if r.action == READ]
    assert read.goal and read.llm_calls is None
    assert (episode.prompt_tokens, episode.completion_tokens) == (0, 0)


def test_a_recipe_the_language_module_gives_up_on_ends_the_episode_there(
        cooking_pool, cooking_game) -> None:
    episode, sampler = cook(cooking_pool, cooking_game, Recipe("error"))
    records = steps(episode)
    assert not episode.success and records[-1].action == READ
    assert episode.steps == len(records)
    assert episode.error == "goal: the endpoint gave up after 3 attempts"
    assert len(sampler.starts) == 1


def test_a_recipe_goal_the_validator_refuses_ends_the_episode_with_the_text(
        cooking_pool, cooking_game) -> None:
    bad = "(:goal (meal-eaten cookbook_1))"
    episode, sampler = cook(cooking_pool, cooking_game, Recipe("bad", prompt=30, completion=6))
    records = steps(episode)
    assert not episode.success and records[-1].action == READ
    assert episode.error.startswith("goal: ") and episode.error.endswith(f"(goal text: {bad!r})")
    assert "meal-eaten" in episode.error
    # what the refused goal cost is counted, and the step shows the goal that was refused
    assert records[-1].goal == episode.goal == bad
    assert records[-1].llm_calls == [LLMCall("goal", 30, 6)]
    assert (episode.prompt_tokens, episode.completion_tokens) == (30, 6)
    assert len(sampler.starts) == 1


def test_each_distinct_problem_of_an_episode_is_planned_once() -> None:
    """Worlds sampled twice in a replan, and replans whose problems did not change, reuse the
    result; a timeout is planned again; only problems the planner got count as calls."""
    from llmdp.episode import Episode
    from llmdp.pddl.model import Atom, Problem

    def problem(room: str) -> Problem:
        return Problem("p", (("kitchen", "room"),), frozenset({Atom("at", (room,))}),
                       Atom("at", ("kitchen",)))

    asked: list[list[Problem]] = []
    answer = {"hall": PlanResult(PlanStatus.SOLVED), "yard": PlanResult(PlanStatus.TIMEOUT),
              "barn": PlanResult(PlanStatus.UNSOLVABLE)}

    def solve_all(problems):
        asked.append(list(problems))
        return [answer[next(iter(p.init)).args[0]] for p in problems]

    player, episode = agent(solve_all), Episode()
    hall, yard, barn = problem("hall"), problem("yard"), problem("barn")
    first = player._solve([hall, yard, hall], episode)
    assert [r.status for r in first] == [PlanStatus.SOLVED, PlanStatus.TIMEOUT, PlanStatus.SOLVED]
    assert player._solve([problem("hall"), yard, barn], episode)[0] is first[0]
    assert player._solve([barn, hall], episode) == [answer["barn"], answer["hall"]]
    assert asked == [[hall, yard], [yard, barn]] and episode.planner_calls == 4
