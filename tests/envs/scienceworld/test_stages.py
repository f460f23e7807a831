"""The stages family (8-1 an animal's life stages, 8-2 a plant's): goals from the recorded task
sentences, W from recorded text (train variations), the certainty of each stage focus, the
waiting protocol, the domain part through both planner paths, and one real variation end to
end."""

from __future__ import annotations

import json
from pathlib import Path

from llmdp.envs.scienceworld.commands import to_command
from llmdp.envs.scienceworld.domain import DOMAIN
from llmdp.envs.scienceworld.families.stages_observe import shown_animal_stage, state
from llmdp.envs.scienceworld.goals import translate
from llmdp.envs.scienceworld.house_map import shipped_doors
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.envs.scienceworld.world import ScienceWorldModel
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action

FIXTURES = Path(__file__).parent / "fixtures"
TURTLE = ("Your task is to focus on the 4 life stages of the turtle, starting from earliest to "
          "latest.")
APPLE = ("Your task is to focus on the life stages of the apple plant, starting from earliest to "
         "latest. The plants are located outside.")
HALLWAY = """This room is called the hallway. In it, you see: 
\tthe agent
\ta substance called air
\ta picture
You also see:
\tA door to the art studio (that is closed)
\tA door to the bedroom (that is closed)
\tA door to the greenhouse (that is closed)
\tA door to the kitchen (that is closed)
\tA door to the living room (that is closed)
\tA door to the workshop (that is closed)"""
#: 8-2 train variation 0, on arrival outside
OUTSIDE = """This outside location is called the outside. Here you see: 
\tthe agent
\ta substance called air
\ta adult blue jay
\ta blue jay egg
\ta self watering flower pot 4 (containing a apple seed, soil, a substance called water)
\ta self watering flower pot 5 (containing a dead apple tree, soil, a substance called water)
\ta self watering flower pot 6 (containing a apple tree in the seedling stage, soil, a substance \
called water)
\ta self watering flower pot 7 (containing a apple tree in the adult stage, soil)
\ta self watering flower pot 9 (containing a apple tree in the reproducing stage, soil)
You also see:
\tA door to the foundry (that is closed)
\tA door to the greenhouse (that is open)
\tA door to the kitchen (that is closed)"""
WAITED = "You decide to wait for 10 iterations."


def world(task: str, *texts: str, teleport: bool = False) -> ScienceWorldModel:
    goal = parse_goal(translate(task), DOMAIN)
    w = ScienceWorldModel(goal, read_task(task), teleport=teleport, house_map=shipped_doors())
    for text in texts:
        w.observe(text)
    return w


def step(w: ScienceWorldModel, name: str, args: tuple[str, ...], text: str) -> str:
    action = Action(name, args)
    command = to_command(w, action)
    w.update(action, command, text)
    return command


def test_the_goals_of_the_recorded_sentences_parse() -> None:
    rows = [json.loads(line) for line in (FIXTURES / "tasks.jsonl").read_text().splitlines()]
    tasks = [r["task"] for r in rows if r["game"].startswith(("8-1", "8-2"))]
    assert len(tasks) == 8
    for task in tasks:
        spec = read_task(task)
        goal = str(parse_goal(translate(task), DOMAIN).formula)
        wanted = int(spec.slots["stages"]) if spec.task_id == "8-1" else 4
        assert goal.count("stage-done-") == wanted, goal


def test_8_1_probes_focuses_waits_and_probes_again() -> None:
    """Train variation 0's answers: the egg is certain at the first probe (egg began every
    train animal's life), the hatchling after two waits (train animals went egg -> hatchling)."""
    w = world(TURTLE, HALLWAY)
    w.observe("You move to the outside.")
    w.house.here = "outside"
    args = ("stage_animal", "outside")
    assert step(w, "wait-stage-1", args, "a turtle egg") == "look at turtle"
    assert shown_animal_stage(w) == "turtle egg"
    assert step(w, "focus-stage-1", args, "You focus on the turtle egg.") == \
        "focus on turtle egg"
    assert shown_animal_stage(w) is None  # focused: the next stage is not shown yet
    assert step(w, "wait-stage-2", args, WAITED) == "wait"
    assert step(w, "wait-stage-2", args, WAITED) == "wait"
    assert step(w, "wait-stage-2", args, "a turtle egg") == "look at turtle"
    assert shown_animal_stage(w) is None  # still the egg: one wait1 at a time now
    assert step(w, "wait-stage-2", args, "You decide to wait for 1 iterations.") == "wait1"
    assert step(w, "wait-stage-2", args, "a hatchling turtle") == "look at turtle"
    assert shown_animal_stage(w) == "hatchling turtle"
    problem = w.to_problem(w.needs, {})
    atoms = {(a.predicate, a.args) for a in problem.init}
    assert ("shows-2", ("stage_animal",)) in atoms and ("stage-done-1", ()) in atoms


def test_an_unknown_stage_word_is_certain_only_by_time() -> None:
    """A name train animals never printed follows the focused one only when it was probed
    within less than a stage of the last probe that showed the focused name."""
    w = world(TURTLE, HALLWAY)
    w.house.here = "outside"
    args = ("stage_animal", "outside")
    step(w, "wait-stage-1", args, "a turtle egg")
    step(w, "focus-stage-1", args, "You focus on the turtle egg.")
    st = state(w)
    st.focused[-1] = st.probes[-1].name = "turtle spawn"  # a stage word no train animal had
    # no known successor: a shorter budget (wait, wait1), then the probe
    assert step(w, "wait-stage-2", args, WAITED) == "wait"
    assert step(w, "wait-stage-2", args, "You decide to wait for 1 iterations.") == "wait1"
    step(w, "wait-stage-2", args, "a hatchling turtle")
    assert shown_animal_stage(w) == "hatchling turtle"
    st.probes[-1].at += 5.0  # the same answer after a longer gap: a stage may have passed
    assert shown_animal_stage(w) is None


def test_a_late_first_probe_of_a_later_stage_word_is_never_focused() -> None:
    w = world(TURTLE, HALLWAY)
    w.house.here = "outside"
    step(w, "wait-stage-1", ("stage_animal", "outside"), "a juvenile turtle")
    assert shown_animal_stage(w) is None
    init = {a.predicate for a in w.to_problem(w.needs, {}).init}
    assert not any(p.startswith(("may-show", "shows")) for p in init)  # lost: the game ends


def test_8_2_plans_no_wait_for_a_seed_once_every_plant_is_past_it() -> None:
    sprouted = OUTSIDE.replace("a apple seed,", "a apple tree in the seedling stage,")
    w = world(APPLE, sprouted)
    atoms = {(a.predicate, a.args) for a in w.to_problem(w.needs, {}).init}
    assert not any(p in ("shows-1", "may-show-1") for p, _ in atoms)
    assert ("may-show-3", ("self_watering_flower_pot_4",)) in atoms


def test_both_paths_plan_8_1_from_the_hallway(planners) -> None:
    w = world(TURTLE, HALLWAY)
    problem = w.to_problem(w.needs, {})
    for plan in planners.both(problem):
        names = [a.name for a in plan]
        assert names[-1] == "focus-stage-4" and "wait-stage-1" in names
        assert not any(n == "focus" for n in names)


def test_8_2_reads_the_pots_and_spells_each_focus_with_stage_and_pot(planners) -> None:
    w = world(APPLE, OUTSIDE)
    problem = w.to_problem(w.needs, {})
    atoms = {(a.predicate, a.args) for a in problem.init}
    pot = "self_watering_flower_pot_{}".format
    assert ("shows-1", (pot(4),)) in atoms and ("shows-4", (pot(9),)) in atoms
    assert not any(a[1] == (pot(5),) for a in atoms if a[0].startswith("shows"))  # dead
    for plan in planners.both(problem):
        assert [a.name for a in plan] == [f"focus-stage-{k}" for k in range(1, 5)]
    first = plan[0]
    assert to_command(w, first) == ("focus on apple seed in the seed stage in self watering "
                                    "flower pot 4")


def test_8_2_looks_for_the_pots_outside_until_seen(planners) -> None:
    w = world(APPLE, HALLWAY)
    problem = w.to_problem(w.needs, {})
    atoms = {(a.predicate, a.args) for a in problem.init}
    assert ("hidden-in-room", ("apple_pot_h1", "outside")) in atoms
    fast, _ = planners.both(problem)
    assert fast[-1].name == "focus-stage-4"


def test_one_real_variation_end_to_end(play) -> None:
    """8-1 train variation 3 (a beaver, 3 stages, the agent starts outside) on the simulator:
    won in 10 commands (gold: 27)."""
    episode = play("8-1-identify-life-stages-1/var-3")
    assert episode.success and episode.steps <= 12, (episode.error, episode.steps)
