"""The circuit family (3-1..3-4): goals from the recorded task sentences, W from recorded text
(the connects, the bulb seen after the test), the domain part through both planner paths (the
test is planned before the subject goes in a box), and one real variation end to end."""

from __future__ import annotations

import json
from pathlib import Path

from llmdp.envs.scienceworld.commands import to_command
from llmdp.envs.scienceworld.domain import DOMAIN
from llmdp.envs.scienceworld.families.circuit import knowledge
from llmdp.envs.scienceworld.goals import translate
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.envs.scienceworld.world import ScienceWorldModel
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action, Atom

FIXTURES = Path(__file__).parent / "fixtures"
TEST_TASK = ("Your task is to determine if aluminum foil is electrically conductive. The aluminum "
             "foil is located around the workshop. First, focus on the aluminum foil. If it is "
             "electrically conductive, place it in the red box. If it is electrically "
             "nonconductive, place it in the green box.")
POWER_TASK = ("Your task is to turn on the red light bulb by powering it using a renewable power "
              "source. First, focus on the red light bulb. Then, create an electrical circuit "
              "that powers it on.")
HALLWAY = """This room is called the hallway. In it, you see: 
\tthe agent
\ta substance called air
\ta picture
You also see:
\tA door to the art studio (that is closed)
\tA door to the greenhouse (that is closed)
\tA door to the workshop (that is closed)"""
TABLE = ("\ta table. On the table is: a battery, a black wire, a green light bulb, which is {}, "
         "a switch, which is off.\n")
WORKSHOP = ("This room is called the workshop. In it, you see: \n\tthe agent\n\ta substance "
            "called air\n\tA aluminum foil\n\ta green box (containing nothing)\n\ta red box "
            "(containing nothing)\n" + TABLE + "You also see:\n\tA door to the hallway (that is "
            "open)")
SOURCES = ("This room is called the workshop. In it, you see: \n\tthe agent\n\ta substance called "
           "air\n\ta gas generator, which is off\n\ta red light bulb, which is off\n\ta solar "
           "panel, which is off\n" + TABLE.format("off") + "You also see:\n\tA door to the "
           "hallway (that is open)")
GREENHOUSE = ("This room is called the greenhouse. In it, you see: \n\tthe agent\n\ta substance "
              "called air\n\ta shovel\nYou also see:\n\tA door to the hallway (that is open)\n\t"
              "A door to the outside (that is closed)")


def world(task: str, *texts: str) -> ScienceWorldModel:
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task))
    w.observe(f"{task}\n\n{HALLWAY}")
    for text in texts:
        w.update(Action("look-around", ("x",)), "look around", text)
    return w


def test_goals_of_the_recorded_sentences_parse_and_name_the_boxes() -> None:
    lines = [json.loads(line) for line in (FIXTURES / "tasks.jsonl").read_text().splitlines()]
    sentences = [r["task"] for r in lines if r["game"].startswith("3-")]
    assert len(sentences) == 16
    for sentence in sentences:
        goal = translate(sentence)
        parse_goal(goal, DOMAIN)
        assert "(focused " in goal and ("powered-by" in goal or "right-box" in goal)
    assert "(box-if-conductive aluminum_foil red_box)" in translate(TEST_TASK)
    assert "(renewable ?s)" in translate(POWER_TASK) and "battery" not in translate(POWER_TASK)
    apricot = TEST_TASK.replace("aluminum foil", "apricot")
    assert "(focused orange_apricot)" in translate(apricot)  # printed "a orange apricot"


def test_the_knowledge_ships_its_evidence() -> None:
    table = knowledge()
    assert {n for n, s in table["sources"].items() if s["class"] == "renewable"} == {
        "solar panel", "wind generator"}
    assert all(s["evidence"] for s in table["sources"].values())


def test_before_the_workshop_the_kit_waits_with_the_boxes() -> None:
    w = world(TEST_TASK)
    assert w.beliefs() == {"aluminum_foil_h1": frozenset({"workshop"}),
                           "red_box_h1": frozenset({"workshop"}),
                           "green_box_h1": frozenset({"workshop"})}
    p = w.to_problem(w.needs, {k: "workshop" for k in w.beliefs()})
    assert Atom("hidden-in-room", ("light_bulb_h1", "workshop")) in p.init
    assert Atom("hidden-in-room", ("battery_source_h1", "workshop")) in p.init
    assert Atom("answer-box", ("red_box_h1",)) not in p.init  # no box before the test


def test_w_reads_the_connects_and_the_bulb_after_the_test() -> None:
    w = world(TEST_TASK, WORKSHOP.format("off"))
    steps = [(("wire-bulb", ("aluminum_foil", "battery", "green_light_bulb", "workshop")),
              "anode on battery is now connected to cathode on green light bulb"),
             (("wire-subject", ("aluminum_foil", "battery", "green_light_bulb", "workshop")),
              "anode on green light bulb is now connected to terminal 1 on aluminum foil"),
             (("close-circuit", ("aluminum_foil", "battery", "green_light_bulb", "workshop")),
              "terminal 2 on aluminum foil is now connected to cathode on battery")]
    for (name, args), answer in steps:
        action = Action(name, args)
        assert to_command(w, action).startswith("connect ")
        assert not w.update(action, to_command(w, action), answer)
    assert to_command(w, Action(*steps[1][0])) == "connect green light bulb anode to aluminum foil"
    test = Action("test-nonconductive",
                  ("aluminum_foil", "battery", "green_light_bulb", "green_box", "workshop"))
    assert w.update(test, "look around", WORKSHOP.format("on"))  # the outcome is news
    p = w.to_problem(w.needs, {})
    assert Atom("right-box", ("aluminum_foil", "red_box")) in p.init
    assert Atom("answer-box", ("red_box",)) in p.init
    assert Atom("answer-box", ("green_box",)) not in p.init
    moved = Action("move-answer", ("aluminum_foil", "red_box", "workshop"))
    w.update(moved, "move aluminum foil to red box",
             "(disconnecting aluminum foil)You move the aluminum foil to the red box.")
    assert not w.state["circuit"].links



def _both(planners, problem) -> list[list[str]]:
    return [[a.name for a in plan] for plan in planners.both(problem)]


def test_both_paths_plan_the_test_before_the_box(planners) -> None:
    w = world(TEST_TASK, WORKSHOP.format("off"))
    for names in _both(planners, w.to_problem(w.needs, {})):
        test = next(i for i, n in enumerate(names) if n.startswith("test-"))
        assert names.index("focus") < names.index("wire-bulb") < test
        assert names[test + 1:] == ["move-answer"]


def test_both_paths_carry_a_renewable_source_outdoors(planners) -> None:
    w = world(POWER_TASK, GREENHOUSE, SOURCES)
    assert w.location == "workshop"
    for names in _both(planners, w.to_problem(w.needs, {})):
        assert names.index("pick-up") < names.index("pick-up-source") < names.index(
            "drop-outdoors")
        assert names[-2:] == ["wire-first-held", "wire-second-held"]
        assert "activate-generator" not in names  # the gas generator is nonrenewable


def test_a_real_variation_is_won_end_to_end(tmp_path) -> None:
    from llmdp.cli import main

    out = tmp_path / "run"
    code = main(["eval", "--env", "scienceworld", "--split", "variations:3-3:0", "--out",
                 str(out), "--sampler", "random", "--workers", "1", "--no-progress"])
    result = json.loads((out / "results.jsonl").read_text().splitlines()[0])
    assert code == 0 and result["success"] and result["score"] == 100.0
    assert result["steps"] <= 12


def test_a_book_is_named_as_the_game_takes_it() -> None:
    from llmdp.envs.scienceworld.observe import parse_entry

    line = ("A book (The Foundations of the Origin of Species) titled The Foundations of the "
            "Origin of Species by Charles Darwin")
    thing = parse_entry(line)
    assert thing is not None and thing.name == "book (The Foundations of the Origin of Species)"
