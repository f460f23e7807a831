"""The grow family (5-1 grow a plant, 5-2 grow a fruit): goals from the recorded task sentences,
W from recorded text (train variations 0 and 2), the domain part through both planner paths,
the commands and the ambiguity answers, and one real variation end to end."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from llmdp.envs.scienceworld.commands import to_command
from llmdp.envs.scienceworld.domain import DOMAIN
from llmdp.envs.scienceworld.families.grow_observe import is_task_fruit, stage_of, state
from llmdp.envs.scienceworld.goals import translate
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.envs.scienceworld.world import ScienceWorldModel
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action

FIXTURES = Path(__file__).parent / "fixtures"
PLANT = ("Your task is to grow a apple plant from seed. Seeds can be found in the kitchen. First, "
         "focus on a seed. Then, make changes to the environment that grow the plant until it "
         "reaches the reproduction life stage.")
FRUIT = ("Your task is to grow a apple. This will require growing several plants, and them being "
         "crosspollinated to produce fruit.  Seeds can be found in the kitchen. To complete the "
         "task, focus on the grown apple.")
KITCHEN = """This room is called the kitchen. In it, you see: 
\tthe agent
\ta substance called air
\ta counter. On the counter is: a bowl (containing a red apple, a banana), a drawer.
\ta seed jar (containing a apple seed, a apple seed, a apple seed, a apple seed, a apple seed)
\ta sink, which is turned off. In the sink is: nothing.
You also see:
\tA door to the bathroom (that is closed)
\tA door to the hallway (that is closed)
\tA door to the outside (that is closed)"""
GREENHOUSE = """This room is called the greenhouse. In it, you see: 
\tthe agent
\ta substance called air
\ta bee hive. The bee hive door is closed. 
\ta flower pot 1 (containing {soil})
\ta flower pot 2 (containing {soil})
\ta flower pot 3 (containing {soil})
\ta jug (containing nothing)
{extra}\ta sink, which is turned off. In the sink is: nothing.
You also see:
\tA door to the hallway (that is open)
\tA door to the outside (that is closed)"""
SINK = ("\ta sink, which is turned on. In the sink is: a flower pot 1 (containing a apple tree in "
        "the reproducing stage. On the apple tree you see: a red apple, a wilting flower. , soil), "
        "a flower pot 2 (containing a apple tree in the reproducing stage. On the apple tree you "
        "see: a flower. , soil).")
GROWN = """This room is called the greenhouse. In it, you see: 
\tthe agent
\ta substance called air
\ta adult bee
\ta bee hive. The bee hive door is open. In the bee hive is: nothing.
\ta flower pot 3 (containing soil)
{sink}
You also see:
\tA door to the hallway (that is closed)
\tA door to the outside (that is closed)""".replace("{sink}", SINK)


def world(task: str = PLANT, *texts: str, teleport: bool = False) -> ScienceWorldModel:
    goal = parse_goal(translate(task), DOMAIN)
    w = ScienceWorldModel(goal, read_task(task), teleport=teleport)
    for text in (KITCHEN, *texts):
        w.observe(text)
    return w


def greenhouse(case: int) -> str:
    """The greenhouse of each soil case (variation index mod 3)."""
    soil = "soil" if case == 0 else "nothing"
    return GREENHOUSE.format(soil=soil, extra="\tsoil\n" if case == 1 else "")


def test_the_goals_of_the_recorded_sentences_parse() -> None:
    rows = [json.loads(line) for line in (FIXTURES / "tasks.jsonl").read_text().splitlines()]
    tasks = [r["task"] for r in rows if r["game"].startswith(("5-1", "5-2"))]
    assert len(tasks) == 8
    for task in tasks:
        goal = parse_goal(translate(task), DOMAIN)
        wanted = "seed-focused" if read_task(task).task_id == "5-1" else "task-fruit"
        assert wanted in str(goal.formula)


def test_w_reads_pots_soil_stages_and_the_fruit_on_a_plant() -> None:
    w = world(FRUIT, GROWN)
    pots = {i.name: i for i in w.items if i.name.startswith("flower pot")}
    assert sorted(pots) == ["flower pot 1", "flower pot 2", "flower pot 3"]  # 2 in the sink
    assert stage_of(w, pots["flower pot 1"]) == 3 and stage_of(w, pots["flower pot 3"]) is None
    fruits = [i.name for i in w.items if is_task_fruit(w, i)]
    assert fruits == ["red apple"]  # on the tree; not the bowl's red apple, not a flower
    problem = w.to_problem(w.needs, {})
    atoms = {(a.predicate, a.args) for a in problem.init}
    assert ("watered", ("flower_pot_1",)) in atoms  # in the running sink
    assert ("st-reproducing", ("flower_pot_2",)) in atoms
    fruit = next(i.const for i in w.items if is_task_fruit(w, i))
    assert ("task-fruit", (fruit,)) in atoms and ("focused", (fruit,)) not in atoms
    assert ("focused", ("flower_pot_1",)) in atoms  # no stray focus can be planned on it


def test_placeholders_hide_where_knowledge_says_until_the_greenhouse_is_seen() -> None:
    w = world()
    init = {(a.predicate, a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("hidden-in-room", ("flower_pot_h1", "hallway")) in init  # the greenhouse is beyond
    assert ("task-seed", ("apple_seed",)) in init  # the jar is seen here
    w.observe(greenhouse(2))
    init = {(a.predicate, a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("undug", ("dug_soil_1",)) in init  # no soil: dig it
    assert {args[1] for p, args in init if p == "hidden-in-room" and args[0] == "shovel_h1"} \
        == {"outside"}



@pytest.mark.parametrize("case", [0, 1, 2])
def test_both_paths_plan_5_1_in_each_soil_case(planners, case: int) -> None:
    w = world(PLANT, greenhouse(case))
    problem = w.to_problem(w.needs, {})
    for plan in planners.both(problem):
        names = [a.name for a in plan]
        assert names.index("focus-seed") > names.index("plant-held")  # the seed in its pot
        assert names[-1] == "wait-reproducing" and ("dig" in names) == (case == 2)


def test_both_paths_plan_5_2_with_the_doors_closed_before_the_hive(planners) -> None:
    w = world(FRUIT, greenhouse(0))
    problem = w.to_problem(w.needs, {})
    for plan in planners.both(problem):
        names = [a.name for a in plan]
        assert names.index("shut-door") < names.index("open-hive-2")
        assert names[-2:] == ["find-fruit", "focus"]  # a look, then the fruit it shows
        assert "focus-seed" not in names


def test_commands_and_the_seed_prompt_take_the_jar_seed() -> None:
    w = world(FRUIT, greenhouse(0))
    w.update(Action("pick-up", ("seed_jar", "greenhouse")), "pick up seed jar",
             "You move the seed jar to the inventory.")
    plant = Action("plant-held", ("apple_seed", "flower_pot_2", "seed_jar", "greenhouse"))
    assert to_command(w, plant) == "move apple seed to flower pot 2"
    prompt = ("Ambiguous request: Please enter the number for the action you intended (or blank "
              "to cancel):\n0:\tmove apple seed (in flower pot 1, in greenhouse) to flower pot 2 "
              "(in greenhouse)\n1:\tmove apple seed (in seed jar, in inventory, in agent, in "
              "greenhouse) to flower pot 2 (in greenhouse)")
    w.update(plant, "move apple seed to flower pot 2", prompt)
    shut = Action("shut-door", ("flower_pot_1", "flower_pot_2", "greenhouse", "hallway"))
    assert to_command(w, shut) == "1"  # the prompt asked about the planting
    w.update(shut, "1",
             "You move the apple seed to the flower pot 2.")
    seed = w.items.get("apple_seed")
    assert seed is not None and seed.parent == "flower_pot_2"  # W moved what the game moved
    wait = Action("wait-seedling", ("flower_pot_2",))
    assert to_command(w, wait) == "wait"
    w.update(wait, "wait", "You decide to wait for 10 iterations.")
    assert to_command(w, Action("wait-adult", ("flower_pot_2",))) == "wait"
    assert to_command(w, wait) == "look around"  # planned again from the old look: look
    assert state(w).waits == 1


def test_the_second_soil_prompt_takes_the_soil_on_the_ground() -> None:
    w = world(PLANT, greenhouse(2))
    w.house.here = "outside"
    w.update(Action("dig", ("shovel", "dug_soil_1", "outside")),
             "use shovel in inventory on ground",
             "You dig a hole in the ground, and place the soil nearby.")
    soil = next(i for i in w.items if i.name == "soil")
    prompt = ("Ambiguous request: Please enter the number for the action you intended (or blank "
              "to cancel):\n0:\tpick up soil (in inventory, in agent, in outside)\n1:\tpick up "
              "soil (in outside)")
    w.update(Action("pick-up", (soil.const, "outside")), "pick up soil", prompt)
    assert to_command(w, Action("pick-up", (soil.const, "outside"))) == "1"


def test_one_real_variation_end_to_end(play) -> None:
    """5-1 train variation 0 played by the agent on the simulator: won in under 25 commands."""
    episode = play("5-1-grow-plant/var-0")
    assert episode.success and episode.steps < 25, (episode.error, episode.steps)


def test_a_teleport_moves_w_and_every_room_reaches_every_other() -> None:
    w = world(PLANT, teleport=True)
    w.update(Action("teleport", ("kitchen", "greenhouse")), "teleport to greenhouse",
             "You teleport to the greenhouse.")
    assert w.location == "greenhouse"
    w.observe(greenhouse(0).replace("that is closed", "that is open"))
    init = {(a.predicate, a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("door", ("outside", "kitchen")) in init and ("door", ("hallway", "outside")) in init
    assert ("watered", ("flower_pot_1",)) not in init  # no water printed in this pot


def test_the_planted_seed_is_the_one_5_1_focuses_on() -> None:
    w = world(PLANT, greenhouse(0))
    w.update(Action("pick-up", ("seed_jar", "greenhouse")), "pick up seed jar",
             "You move the seed jar to the inventory.")
    plant = Action("plant-held", ("apple_seed_2", "flower_pot_1", "seed_jar", "greenhouse"))
    w.update(plant, "move apple seed to flower pot 1",
             "You move the apple seed to the flower pot 1.")
    init = {(a.predicate, a.args) for a in w.to_problem(w.needs, {}).init}
    assert {("task-seed", ("apple_seed_2",)), ("inside", ("apple_seed_2", "flower_pot_1")),
            ("seeded", ("flower_pot_1",)), ("st-seed", ("flower_pot_1",))} <= init
    focus = Action("focus-seed", ("apple_seed_2", "flower_pot_1", "greenhouse"))
    assert to_command(w, focus) == "focus on apple seed in flower pot 1"
    w.update(focus, "focus on apple seed in flower pot 1", "You focus on the apple seed.")
    init = {(a.predicate, a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("seed-focused", ("flower_pot_1",)) in init and ("focus-spent", ()) in init
