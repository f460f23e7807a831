"""The lifespan family (7-1 longest-lived, 7-2 shortest-lived, 7-3 longest then shortest): the
goals of the recorded sentences, the learned tiers (`data/lifespan.json`), W from the outside
looks train variations 0 and 2 printed, the schemas through both planner paths (7-3's order),
no decision (and no focus) with an animal the table does not know, the focus commands, the
learner's file from recorded answers, and one real variation end to end."""

from __future__ import annotations

import json
from pathlib import Path

from llmdp.envs.scienceworld.commands import to_command
from llmdp.envs.scienceworld.domain import DOMAIN
from llmdp.envs.scienceworld.families import lifespan, lifespan_learn
from llmdp.envs.scienceworld.goals import translate
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.envs.scienceworld.world import ScienceWorldModel
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action

FIXTURES = Path(__file__).parent / "fixtures"
LONGEST = ("Your task is to find the animal with the longest life span.  The animals are in the "
           "'outside' location.  Focus on the animal with the longest life span.")
SHORTEST = LONGEST.replace("longest", "shortest")
BOTH = ("Your task is to find the animal with the longest life span, then the shortest life "
        "span. First, focus on the animal with the longest life span.  Then, focus on the "
        "animal with the shortest life span. The animals are in the 'outside' location.")
HALLWAY = """This room is called the hallway. In it, you see: 
\tthe agent
\ta substance called air
\ta picture
You also see:
\tA door to the art studio (that is closed)
\tA door to the greenhouse (that is closed)
\tA door to the kitchen (that is closed)"""
OUTSIDE = """This outside location is called the outside. Here you see: 
\tthe agent
\ta substance called air
\tan axe
{animals}\ta fire pit (containing nothing)
\ta fountain (containing a substance called water)
\tthe ground
\ta shovel
\ta substance called wood
You also see:
\tA door to the foundry (that is closed)
\tA door to the greenhouse (that is open)
\tA door to the kitchen (that is closed)"""
VAR_0 = ("brown bear", "mouse", "wolf")  # 7-x train variation 0: baby brown bear, ...
VAR_2 = ("a chameleon egg", "a baby chipmunk", "a giant tortoise egg")


def outside(*animals: str) -> str:
    return OUTSIDE.format(animals="".join(
        f"\t{a if a.startswith('a ') else 'a baby ' + a}\n" for a in animals))


def world(task: str, *looks: str) -> ScienceWorldModel:
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task))
    for look in (HALLWAY, *looks):
        w.observe(look)
    return w


def test_the_goals_of_the_recorded_sentences_parse() -> None:
    rows = [json.loads(line) for line in (FIXTURES / "tasks.jsonl").read_text().splitlines()]
    tasks = [r["task"] for r in rows if r["game"].startswith("7-")]
    assert len(tasks) == 12
    for task in tasks:
        task_id = read_task(task).task_id
        goal = translate(task)
        parse_goal(goal, DOMAIN)
        assert goal == {"7-1": "(:goal (and (focused longest_animal)))",
                        "7-2": "(:goal (and (focused shortest_animal)))",
                        "7-3": "(:goal (and (focused longest_animal) (focused shortest_animal)))"
                        }[task_id]


def test_the_learned_tiers_and_where_they_came_from() -> None:
    data = json.loads(lifespan_learn.default_path().read_text())
    assert data["format"] == lifespan_learn.FORMAT and data["source"]["split"] == "train"
    assert data["source"]["variations"]["7-1"] == list(range(62))
    tiers = lifespan.tiers()
    assert len(tiers) == 15 and sorted(tiers.values()).count("mid") == 5
    assert tiers["giant tortoise"] == "long" and tiers["wolf"] == "mid" and tiers["ant"] == "short"
    bear = data["animals"]["brown bear"]["evidence"]
    assert bear["7-1"]["wrong"] == [] and 0 in bear["7-1"]["right"] and 0 in bear["7-2"]["wrong"]


def test_w_decides_from_the_outside_look_by_base_name() -> None:
    w = world(BOTH, outside(*VAR_0))
    assert lifespan.decide(w) == {"longest_animal": "baby_brown_bear",
                                  "shortest_animal": "baby_mouse"}
    assert w.goal_name("longest_animal") == "baby_brown_bear" and not w.placeholders()
    w = world(BOTH, outside(*VAR_2))
    assert lifespan.decide(w) == {"longest_animal": "giant_tortoise_egg",
                                  "shortest_animal": "chameleon_egg"}
    adult = world(LONGEST, outside("a adult giant tortoise", "a adult chipmunk",
                                   "a adult chameleon"))  # var 2 after 60 ticks
    assert lifespan.decide(adult)["longest_animal"] == "adult_giant_tortoise"


def test_an_unknown_animal_decides_nothing_and_no_plan_focuses(planners) -> None:
    w = world(LONGEST, outside("brown bear", "mouse", "platypus"))
    assert lifespan.decide(w) == {}
    assert w.beliefs() == {"longest_animal_h1": frozenset()}  # nowhere left to look
    assert not planners.fast.solve(w.to_problem(w.needs, {}), 10.0).solved  # the agent stops
    two_long = world(LONGEST, outside("brown bear", "elephant", "mouse"))
    assert lifespan.decide(two_long) == {"shortest_animal": "baby_mouse"}


def test_before_the_look_the_animals_are_hidden_where_the_sentence_says(planners) -> None:
    w = world(LONGEST)
    assert w.beliefs()["longest_animal_h1"]  # the outside is beyond: any unlooked room
    w = world(LONGEST, outside(*VAR_0))
    problem = w.to_problem(w.needs, {})
    for plan in planners.both(problem):
        assert [str(a) for a in plan] == ["(focus-first baby_brown_bear outside)"]


def test_7_3_focuses_the_longest_first_on_both_paths(planners) -> None:
    w = world(BOTH, outside(*VAR_0))
    init = {(a.predicate, a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("focus-in-hand", ()) in init and ("movable", ("baby_mouse",)) not in init
    for plan in planners.both(w.to_problem(w.needs, {})):
        assert [a.name for a in plan] == ["focus-first", "focus-then"]
        assert plan[0].args[0] == "baby_brown_bear" and plan[1].args[0] == "baby_mouse"
    step = Action("focus-first", ("baby_brown_bear", "outside"))
    assert to_command(w, step) == "focus on brown bear"
    w.update(step, "focus on brown bear", "You focus on the baby brown bear.")
    assert w.focused == {"baby_brown_bear"}
    assert w.state["lifespan"].focused == {"brown bear"}
    for plan in planners.both(w.to_problem(w.needs, {})):
        assert [str(a) for a in plan] == ["(focus-then baby_mouse baby_brown_bear outside)"]
    w.observe(outside("a adult brown bear", "mouse", "wolf"))  # grown up: a new name
    assert w.goal_name("longest_animal") == "adult_brown_bear"
    for plan in planners.both(w.to_problem(w.needs, {})):  # still focused: never again
        assert [str(a) for a in plan] == ["(focus-then baby_mouse adult_brown_bear outside)"]


def test_the_placeholders_plan_a_walk_and_a_look(planners) -> None:
    w = world(BOTH)
    problem = w.to_problem(w.needs, {"longest_animal_h1": "kitchen",
                                     "shortest_animal_h1": "kitchen"})
    for plan in planners.both(problem):
        names = [a.name for a in plan]
        assert names[:3] == ["open-door", "go", "look-around"] and names[-1] == "focus-then"
        assert names.count("focus-first") == 1 and names.count("find") == 2


def test_the_learner_builds_tiers_from_focus_answers() -> None:
    rows = [{"task": "7-1", "variation": 0, "names": ["baby brown bear", "baby mouse", "baby wolf"],
             "focus": {"baby brown bear": [50, 100, ""], "baby mouse": [50, -100, ""],
                       "baby wolf": [50, -100, ""]}},
            {"task": "7-2", "variation": 0, "names": ["baby brown bear", "baby mouse", "baby wolf"],
             "focus": {"baby brown bear": [50, -100, ""], "baby mouse": [50, 100, ""],
                       "baby wolf": [50, -100, ""]}}]
    payload = lifespan_learn.build(rows)
    assert {n: a["tier"] for n, a in payload["animals"].items()} == {
        "brown bear": "long", "mouse": "short", "wolf": "mid"}
    assert payload["source"]["one_of_each_tier"] == "2 of 2 variations"
    def is_animal(name: str) -> bool | None:
        return None if "baby" in name else False  # the fixtures are known non-animals

    assert lifespan_learn.candidates(outside(*VAR_0), is_animal) == [
        "baby brown bear", "baby mouse", "baby wolf"]


def test_one_real_variation_end_to_end(play) -> None:
    """7-3 train variation 2 played by the agent: won with walk, look and the two focuses."""
    episode = play("7-3-lifespan-longest-lived-then-shortest-lived/var-2")
    assert episode.success and episode.steps <= 5, (episode.error, episode.steps)
