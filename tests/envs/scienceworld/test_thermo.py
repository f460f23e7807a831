"""The thermometer family (2-1, 2-2, 2-3): its goals on the recorded task sentences, W from
recorded readings (a decision only when certain), its schemas through both planner paths, and
one real variation played to the win."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from llmdp.envs.scienceworld import jvm
from llmdp.envs.scienceworld.domain import DOMAIN
from llmdp.envs.scienceworld.families.thermo import FAMILY
from llmdp.envs.scienceworld.families.thermo_w import Thermo
from llmdp.envs.scienceworld.goals import translate
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.envs.scienceworld.world import ScienceWorldModel
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action

FIXTURES = Path(__file__).parent / "fixtures"


def sentences() -> dict[str, str]:
    rows = [json.loads(line) for line in (FIXTURES / "tasks.jsonl").read_text().splitlines()]
    return {r["game"]: r["task"] for r in rows if r["game"].startswith(("2-1", "2-2", "2-3"))}


TASKS = sentences()
T23 = TASKS["2-3-measure-melting-point-unknown-substance/var-0"]  # solid C, 150, orange/yellow
T22 = TASKS["2-2-measure-melting-point-known-substance/var-1"]  # lead, 50, red/green
T21 = TASKS["2-1-use-thermometer/var-0"]  # unknown substance B, 100, red/green, bathroom
KITCHEN = """This room is called the kitchen. In it, you see: 
\tthe agent
\ta substance called air
\ta cupboard. The cupboard door is open. In the cupboard is: a metal pot (containing nothing).
\ta freezer. The freezer door is closed. 
\ta orange box (containing nothing)
\ta oven, which is turned off. The oven door is closed. 
\ta plastic cup (containing a substance called solid unknown substance C)
\ta stove, which is turned off. On the stove is: nothing.
\ta thermometer, currently reading a temperature of 10 degrees celsius
\ta yellow box (containing nothing)
You also see:
\tA door to the hallway (that is open)"""


def world(task: str = T23, room: str = KITCHEN) -> ScienceWorldModel:
    goal = parse_goal(translate(task), DOMAIN)
    w = ScienceWorldModel(goal, read_task(task))
    w.observe(f"{task}\n\n{room}")
    return w


@pytest.mark.parametrize("game", sorted(TASKS))
def test_every_recorded_sentence_has_a_goal_naming_thermometer_thing_and_boxes(game) -> None:
    task = TASKS[game]
    spec = read_task(task)
    goal = parse_goal(translate(task), DOMAIN)
    text = translate(task)
    assert "(focused thermometer)" in text and "(answered " in text
    for slot in ("above", "below"):
        assert f"(answer-box {spec.slots[slot]}_box)" in text
    assert goal.formula is not None


def measure(w: ScienceWorldModel, command: str, answer: str) -> bool:
    return FAMILY.observe(w, Action("measure", ("thermometer", "x", "kitchen")), command, answer)


def test_w_decides_above_only_on_a_solid_reading_above_the_threshold() -> None:
    w = world()
    state: Thermo = w.state["thermo"].setup(w)
    assert (state.subject, state.base, state.default) == (
        "solid_unknown_substance_c", "unknown substance C", "solid")
    said = "the thermometer measures a temperature of {} degrees celsius"
    assert measure(w, "use thermometer on solid unknown substance C", said.format(10))
    assert state.decision is None and state.phase == "heat"
    assert measure(w, "use thermometer on solid unknown substance C", said.format(149))
    assert state.decision is None
    # melted: the solid name no longer matches; the liquid name reads it
    assert measure(w, "use thermometer on solid unknown substance C",
                   "No known action matches that input.")
    assert state.measure_name() == "use thermometer on liquid unknown substance C"[19:]
    assert measure(w, "use thermometer on liquid unknown substance C", said.format(160))
    assert state.decision is None and state.stuck  # melted between 149 and 160: straddles 150


def test_w_decides_below_on_a_melt_seen_below_the_threshold_and_above_on_a_hot_solid() -> None:
    said = "the thermometer measures a temperature of {} degrees celsius"
    w = world()
    state = w.state["thermo"].setup(w)
    measure(w, "use thermometer on solid unknown substance C", said.format(10))
    measure(w, "use thermometer on liquid unknown substance C", said.format(90))
    assert state.decision == "below"
    w = world(T23.replace("150.0", "-10.0"))
    state = w.state["thermo"].setup(w)
    measure(w, "use thermometer on solid unknown substance C", said.format(10))
    assert state.decision == "above"


def test_the_liquid_trap_a_cooled_liquid_decides_nothing_in_2_3() -> None:
    said = "the thermometer measures a temperature of {} degrees celsius"
    task = TASKS["2-3-measure-melting-point-unknown-substance/var-1"]  # liquid J, -10
    w = world(task, KITCHEN.replace("solid unknown substance C", "liquid unknown substance J"))
    state = w.state["thermo"].setup(w)
    measure(w, "use thermometer on liquid unknown substance J", said.format(10))
    assert state.phase == "cool" and state.decision is None
    for t in (-13, -18, -18, -18):
        measure(w, "use thermometer on liquid unknown substance J", said.format(t))
    assert state.decision is None and "liquid trap" in state.stuck and state.exhausted()


def test_2_2_probes_the_state_with_the_other_states_name() -> None:
    said = "the thermometer measures a temperature of {} degrees celsius"
    w = world(T22, KITCHEN.replace("solid unknown substance C", "lead"))
    state = w.state["thermo"].setup(w)
    assert state.measure_name() == "liquid lead"  # the first reading probes
    measure(w, "use thermometer on liquid lead", "No known action matches that input.")
    assert state.measure_name() == "lead" and state.probed == "solid"
    measure(w, "use thermometer on lead", said.format(60))
    assert state.decision == "above"



def _plans(planners, w: ScienceWorldModel):
    problem = w.to_problem(w.needs, {})
    return [[a.name for a in plan] for plan in planners.both(problem)]


def test_both_paths_plan_a_reading_before_any_box_then_the_heating(planners) -> None:
    w = world()
    for names in _plans(planners, w):
        assert names.index("measure") < names.index("focus-answer")
        assert names.index("focus-second") < names.index("focus-answer")
    measure(w, "use thermometer on solid unknown substance C",
            "the thermometer measures a temperature of 10 degrees celsius")
    for names in _plans(planners, w):  # the oven (T = 150), the pot, then heated readings
        assert "measure-heated" in names and "activate" in names
        assert names.index("measure-heated") < names.index("focus-answer")


def test_once_decided_only_the_right_box_can_be_focused(planners) -> None:
    w = world(T23.replace("150.0", "-10.0"))
    w.focused |= {"thermometer", "solid_unknown_substance_c"}
    w.items.move("thermometer", None, None)
    measure(w, "use thermometer on solid unknown substance C",
            "the thermometer measures a temperature of 10 degrees celsius")
    problem = w.to_problem(w.needs, {})
    assert ("box-for", ("solid_unknown_substance_c", "yellow_box")) not in {
        (a.predicate, a.args) for a in problem.init}
    for names in _plans(planners, w):
        assert names == ["focus-answer"]


def test_2_1_boxes_the_thing_after_its_reading(planners) -> None:
    room = KITCHEN.replace("a plastic cup (containing a substance called solid unknown "
                           "substance C)", "a unknown substance B").replace(
        "orange box", "red box").replace("yellow box", "green box")
    # the sentence puts the thing and the boxes in the one room this test prints
    w = world(T21.replace("living room", "kitchen").replace("bathroom", "kitchen"), room)
    names = _plans(planners, w)[0]
    assert names.index("focus-second") < names.index("measure-at-box") < names.index("put-right")
    assert names[-2:] == ["measure-at-box", "put-right"]  # read right before boxing


def test_a_real_2_3_variation_is_won(deadline: jvm.Simulator, tmp_path: Path) -> None:
    from llmdp.cli import main

    code = main(["eval", "--env", "scienceworld", "--split",
                 "variations:2-3:2", "--sampler", "random", "--workers", "1", "--no-progress",
                 "--out", str(tmp_path / "run")])
    assert code == 0
    result = json.loads((tmp_path / "run" / "results.jsonl").read_text().splitlines()[0])
    assert result["success"] and result["score"] == 100.0 and result["steps"] <= 8


def test_2_1_a_reading_near_the_threshold_waits_for_the_drift() -> None:
    said = "the thermometer measures a temperature of {} degrees celsius"
    w = world(TASKS["2-1-use-thermometer/var-1"], KITCHEN)  # threshold 50
    state = w.state["thermo"].setup(w)
    measure(w, "use thermometer on unknown substance B", said.format(49))
    assert state.decision is None  # one tick of drift may carry it over 50
    measure(w, "use thermometer on unknown substance B", said.format(48))
    assert state.decision == "below"  # cooling: it stays below
    FAMILY.observe(w, Action("go", ("kitchen", "hallway")), "go to hallway",
                   "You move to the hallway.")
    assert state.decision is None  # a step later the reading is stale


def test_knowledge_puts_the_thermometer_in_the_kitchen_once_its_door_is_seen() -> None:
    hallway = ("This room is called the hallway. In it, you see: \n\tthe agent\n\ta substance "
               "called air\nYou also see:\n\tA door to the kitchen (that is closed)\n"
               "\tA door to the bedroom (that is closed)")
    w = world(T21, hallway)
    assert w.beliefs()["thermometer_h1"] == frozenset({"kitchen"})


def test_a_teleport_answer_moves_the_agent() -> None:  # core: easy 2-1 re-teleported forever
    from llmdp.envs.scienceworld.house import House

    house = House()
    house.observe("teleport to kitchen", "You teleport to the kitchen.")
    assert house.here == "kitchen"


def test_2_1_a_thing_the_game_does_not_know_by_name_is_a_decoy() -> None:
    room = KITCHEN.replace("solid unknown substance C", "sodium chloride")
    task = T21.replace("unknown substance B", "sodium chloride")
    w = world(task, room)
    # the sentence says the living room: the kitchen's jar is not the task's, from the start
    assert w.placeholders()["sodium_chloride_h1"] == "sodium_chloride"
    FAMILY.observe(w, Action("focus-second", ("sodium_chloride", "thermometer", "kitchen")),
                   "focus on sodium chloride", "No known action matches that input.")
    assert w.placeholders()["sodium_chloride_h1"] == "sodium_chloride"
    w.observe(room)  # looked at again, the jar's sodium chloride stays the decoy
    assert "sodium_chloride_h1" in w.placeholders()
