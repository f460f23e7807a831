"""The heat family (1-1..1-4): goals from the recorded task sentences, W from recorded text (the
state read from printed names, the sink's water, a broken stove, the waits), the domain part
through both planner paths, and one real variation played by the agent."""

from __future__ import annotations

import json
import random
import time
from pathlib import Path

import pytest

from llmdp.envs.scienceworld.commands import to_command
from llmdp.envs.scienceworld.domain import DOMAIN
from llmdp.envs.scienceworld.families import heat_knowledge as kn
from llmdp.envs.scienceworld.goals import translate
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.envs.scienceworld.world import ScienceWorldModel
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action

FIXTURES = Path(__file__).parent / "fixtures"
MELT = ("Your task is to melt chocolate. First, focus on the substance. Then, take actions that "
        "will cause it to change its state of matter.")
BOIL = ("Your task is to boil water. For compounds without a boiling point, combusting the "
        "substance is also acceptable. First, focus on the substance. Then, take actions that "
        "will cause it to change its state of matter.")
FREEZE = MELT.replace("melt", "freeze")
KITCHEN = "\n".join((
    "This room is called the kitchen. In it, you see: ",
    "\tthe agent",
    "\ta substance called air",
    "\ta chair. On the chair is: nothing.",
    "\ta counter. On the counter is: a bowl (containing a red apple, a banana), a drawer.",
    "\ta cupboard. The cupboard door is open. In the cupboard is: a ceramic cup (containing "
    "nothing), a metal pot (containing nothing), a tin cup (containing nothing).",
    "\ta freezer. The freezer door is closed. ",
    "\ta fridge. The fridge door is open. In the fridge is: a substance called chocolate, a wood "
    "cup (containing a substance called orange juice).",
    "\ta oven, which is turned off. The oven door is closed. ",
    "\ta sink, which is turned off. In the sink is: nothing.",
    "\ta stove, which is turned off. On the stove is: nothing.",
    "\ta table. On the table is: a glass cup (containing nothing).",
    "You also see:",
    "\tA door to the bathroom (that is closed)",
    "\tA door to the hallway (that is open)",
    "\tA door to the outside (that is closed)"))


def world(task: str, look: str = KITCHEN) -> ScienceWorldModel:
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task))
    w.observe(f"{task}\n\n{look}")
    return w


def test_the_goal_writers_read_every_recorded_heat_sentence() -> None:
    events = {"1-1": "boiled", "1-2": "melted", "1-3": "frozen", "1-4": "changed"}
    rows = [json.loads(line) for line in (FIXTURES / "tasks.jsonl").read_text().splitlines()]
    heat = [r for r in rows if r["game"].split("-")[0] == "1"]
    assert len(heat) == 16
    for row in heat:
        task = read_task(row["task"]).task_id
        goal = parse_goal(translate(row["task"]), DOMAIN)
        text = translate(row["task"])
        assert f"({events[task]} ?s)" in text and "(focused ?s)" in text, text
        assert goal is not None


def test_knowledge_reads_states_from_printed_names() -> None:
    assert kn.state_of("water", "ice") == "solid" and kn.state_of("ice", "steam") == "gas"
    assert kn.state_of("chocolate", "liquid chocolate") == "liquid"
    assert kn.state_of("chocolate", "chocolate") == "solid"
    assert kn.state_of("orange juice", "orange juice") == "liquid"
    assert kn.state_of("orange juice", "solid orange juice") == "solid"
    assert kn.state_of("lead", "lead") == "solid"  # no train answer: the default
    assert kn.state_of("chocolate", "banana") is None
    assert kn.devices("boil", "water") == ["blast furnace"]


def test_w_asserts_the_substance_and_the_devices() -> None:
    w = world(MELT)
    problem = w.to_problem(w.needs, {})
    init = {(a.predicate, *a.args) for a in problem.init}
    assert ("task-substance", "chocolate") in init and ("solid", "chocolate") in init
    assert ("heater", "stove") in init and ("scalds", "oven") in init
    assert ("melts-in", "chocolate", "stove") in init and ("heat-safe", "metal_pot") in init
    assert ("task-substance", "orange_juice") not in init
    assert not any(p == "focused" for p, *_ in init)  # nothing focused yet


def test_a_broken_stove_is_no_heater_and_its_switch_is_gone() -> None:
    w = world(MELT)
    assert w.update(Action("activate", ("stove", "kitchen")), "activate stove",
                    "The stove appears broken, and can't be activated or deactivated.")
    init = {(a.predicate, *a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("heater", "stove") not in init and ("switch", "stove") not in init
    assert ("heater", "oven") in init


def test_the_sinks_water_is_the_substance_and_its_focus_answers_the_prompt() -> None:
    w = world(BOIL)
    init = {(a.predicate, *a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("tap-water", "tap_water") in init  # no water seen: the tap's
    w.update(Action("move-from", ("metal_pot", "cupboard", "sink", "kitchen")),
             "move metal pot to sink", "You move the metal pot to the sink.")
    assert w.update(Action("fill", ("tap_water", "metal_pot", "sink", "kitchen")),
                    "activate sink", "The sink is now activated.")
    water = next(i for i in w.items if i.name == "water")
    assert water.parent == "metal_pot"
    prompt = ("Ambiguous request: Please enter the number for the action you intended (or blank "
              "to cancel):\n0:\tfocus on water (in toilet, in bathroom)\n1:\tfocus on water (in "
              "metal pot, in sink, in kitchen)")
    focus = Action("focus", (water.const, "kitchen"))
    w.update(focus, "focus on water", prompt)
    assert to_command(w, focus) == "1"
    w.update(focus, "1", "You focus on the water.")
    init = {(a.predicate, *a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("focused", water.const) in init and ("liquid", water.const) in init


def test_a_wait_then_a_look_at_the_pot_sees_the_change() -> None:
    w = world(FREEZE)
    w.state["heat"].focused, w.state["heat"].focus_at = True, ("kitchen", "fridge")
    w.update(Action("move-from", ("chocolate", "fridge", "metal_pot", "kitchen")),
             "move chocolate to metal pot", "You move the chocolate to the metal pot.")
    w.update(Action("move-from", ("metal_pot", "cupboard", "stove", "kitchen")),
             "move metal pot to stove", "You move the metal pot to the stove.")
    melt = Action("wait-melt", ("metal_pot", "chocolate", "stove"))
    assert to_command(w, melt) == "wait"  # melting is not the goal: wait, then look
    assert w.update(melt, "wait", "You decide to wait for 10 iterations.")
    assert to_command(w, melt) == "look at stove"
    assert w.update(melt, "look at stove", "a stove, which is turned on. On the stove is: a "
                    "metal pot (containing liquid chocolate).")
    st = w.state["heat"]
    assert st.events == {"melted", "changed"} and st.last == "liquid"
    assert to_command(w, Action("wait-freeze", ("metal_pot", "chocolate", "freezer"))) == "wait"



@pytest.mark.parametrize("task", [MELT, FREEZE, BOIL])
def test_both_paths_plan_and_the_plans_validate(planners, task) -> None:
    w = world(task)
    problem = w.to_problem(w.needs, {})
    ours, theirs = planners.both(problem, 120.0)
    for plan in (ours, theirs):
        names = [a.name for a in plan]
        assert any(n.startswith("focus") for n in names)
        assert names[-1].startswith("wait-")
    assert len(ours) == len(theirs)


def test_one_real_variation_is_won_by_the_agent() -> None:
    from llmdp.agent import LLMDPAgent
    from llmdp.envs.scienceworld import ENVIRONMENT
    from llmdp.language.offline import OfflineLanguage
    from llmdp.planners.pool import PlannerPool
    from llmdp.sampling.uniform import RandomSampler
    from llmdp.selection.shortest import ShortestPlanSelector

    began = time.perf_counter()
    game = ENVIRONMENT.find_game("1-2-melt/var-12")  # marshmallow, train
    with PlannerPool(1, "bfsf", domain=DOMAIN.name) as pool:
        agent = LLMDPAgent(ENVIRONMENT, OfflineLanguage(ENVIRONMENT), RandomSampler(),
                           ShortestPlanSelector(), solve_all=pool.solve_all, n=1)
        env = ENVIRONMENT.make(game)
        episode = agent.run(env, random.Random(1))
    assert episode.success, episode.error
    assert episode.steps < 30
    assert time.perf_counter() - began < 60


def test_a_prompt_is_answered_for_the_step_that_asked_even_after_a_replan() -> None:
    w = world(MELT)
    pot = Action("move-heat-from", ("metal_pot", "chocolate", "cupboard", "stove", "kitchen"))
    prompt = ("Ambiguous request: Please enter the number for the action you intended (or blank "
              "to cancel):\n0:\tmove metal pot (in fridge, in kitchen) to stove (in kitchen)\n1:\t"
              "move metal pot (in cupboard, in kitchen) to stove (in kitchen)")
    w.update(pot, "move metal pot to stove", prompt)
    other = Action("activate", ("stove", "kitchen"))  # a replan put another step first
    assert to_command(w, other) == "1"
    assert w.update(other, "1", "You move the metal pot to the stove.")  # news: replan
    assert w.items.get("metal_pot").parent == "stove" and not w.items.get("stove").active


def test_before_a_look_into_one_container_the_others_here_are_opened() -> None:
    w = world(MELT, KITCHEN.replace("The fridge door is open. In the fridge is: a substance "
                                    "called chocolate, a wood cup (containing a substance "
                                    "called orange juice).", "The fridge door is closed. "))
    look = Action("look-in", ("fridge", "kitchen"))
    assert to_command(w, look) == "open freezer"  # not the oven: a heater
    assert not w.update(look, "open freezer", "The freezer is now open.")
    assert w.items.get("freezer").is_open and to_command(w, look) == "look around"


def test_a_teleport_moves_the_agent() -> None:
    w = world(MELT)
    w.update(Action("teleport", ("kitchen", "foundry")), "teleport to foundry",
             "You teleport to the foundry.")
    assert w.location == "foundry"


WORKSHOP = ("This room is called the workshop. In it, you see: \n\tthe agent\n\ta substance called "
            "air\n\ta table. On the table is: a battery, a switch, which is off.\n\ta ultra low "
            "temperature freezer. The ultra low temperature freezer door is closed. \n"
            "You also see:\n\tA door to the hallway (that is closed)")
ULTRA = "ultra_low_temperature_freezer"


def test_the_colder_freezer_joins_only_once_the_kitchen_one_proved_too_weak(planners) -> None:
    w = world(FREEZE)
    w.state["heat"].focused, w.state["heat"].focus_at = True, ("kitchen", "fridge")
    init = {(a.predicate, a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("cooler", ("freezer",)) in init and not any(ULTRA in a for _, a in init)
    freeze = Action("wait-freeze", ("metal_pot", "chocolate", "freezer"))
    for _ in range(kn.knowledge()["cool_wait_limit"] - 1):
        w.update(freeze, "wait", "You decide to wait for 10 iterations.")
    assert "freezer" not in w.state["heat"].too_weak  # a hot pot takes longer than a heater
    w.update(freeze, "wait", "You decide to wait for 10 iterations.")  # the last, unchanged
    assert "freezer" in w.state["heat"].too_weak
    problem = w.to_problem(w.needs, {})
    init = {(a.predicate, a.args) for a in problem.init}
    assert ("cooler", ("freezer",)) not in init
    assert ("cooler", (f"{ULTRA}_h1",)) in init  # looked for in the rooms not seen yet
    assert {a[1] for p, a in init if p == "in-room" and a[0] == f"{ULTRA}_h1"} == {
        "bathroom", "hallway", "outside"}
    for plan in planners.both(problem):
        assert any(a.name.startswith("wait-freeze") and a.args[2] == f"{ULTRA}_h1"
                   for a in plan)
    w.update(Action("look-around", ("workshop",)), "look around", WORKSHOP)
    init = {(a.predicate, a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("cooler", (ULTRA,)) in init and ("cooler", (f"{ULTRA}_h1",)) not in init


def test_the_colder_freezer_is_never_given_up_as_too_weak() -> None:
    w = world(FREEZE)
    w.observe(WORKSHOP)
    w.state["heat"].too_weak.add("freezer")
    freeze = Action("wait-freeze", ("metal_pot", "chocolate", ULTRA))
    for _ in range(2 * kn.knowledge()["cool_wait_limit"]):
        w.update(freeze, "wait", "You decide to wait for 10 iterations.")
    assert ULTRA not in w.state["heat"].too_weak


def test_a_cup_that_holds_the_substance_pours_it_and_a_fridge_never_does() -> None:
    w = world(FREEZE)  # the chocolate lies in the fridge (train 1-3 vars 10, 11)
    init = {(a.predicate, a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("vessel", ("fridge",)) not in init
    juice = world(FREEZE.replace("chocolate", "orange juice"))  # in a wood cup in the fridge
    init = {(a.predicate, a.args) for a in juice.to_problem(juice.needs, {}).init}
    assert ("vessel", ("wood_cup",)) in init and ("vessel", ("fridge",)) not in init


def test_a_refused_pour_marks_its_source_unmovable() -> None:
    w = world(FREEZE)
    pour = Action("pour-in-room-in-room", ("fridge", "metal_pot", "chocolate", "kitchen"))
    assert w.update(pour, "pour fridge into metal pot", "The fridge is not moveable.")
    assert "fridge" in w.unmovable
