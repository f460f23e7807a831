"""2-2 with water (no train/dev variation has it): the tap's water stands for the task's until a
fill makes it, then the water in the vessel is it; the texts are what the game printed on train
2-2 var 0 (kitchen, the sink, ``use thermometer on water``/``ice`` before and after the
freezer, the bathroom's ambiguity prompt; /work/explore/tap/exp1.py)."""

from __future__ import annotations

from llmdp.envs.scienceworld.commands import to_command
from llmdp.envs.scienceworld.domain import DOMAIN
from llmdp.envs.scienceworld.families import tap
from llmdp.envs.scienceworld.families.thermo import FAMILY
from llmdp.envs.scienceworld.goals import translate
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.envs.scienceworld.world import ScienceWorldModel
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action

TASK = ("Your task is to measure the melting point of water, which is located around the "
        "kitchen. First, focus on the thermometer. Next, focus on the water. If the melting "
        "point of water is above {T} degrees celsius, focus on the blue box. If the melting "
        "point of water is below {T} degrees celsius, focus on the orange box. The boxes are "
        "located around the kitchen.")
KITCHEN = """This room is called the kitchen. In it, you see: 
\tthe agent
\ta substance called air
\ta blue box (containing nothing)
\ta chair. On the chair is: nothing.
\ta counter. On the counter is: a bowl (containing a red apple, a banana), a drawer.
\ta cupboard. The cupboard door is closed. 
\ta freezer. The freezer door is closed. 
\ta fridge. The fridge door is closed. 
\ta glass jar (containing a substance called sodium chloride)
\ta orange box (containing nothing)
\ta oven, which is turned off. The oven door is closed. 
\ta sink, which is turned off. In the sink is: nothing.
\ta stove, which is turned off. On the stove is: nothing.
\ta table. On the table is: a glass cup (containing a substance called orange juice).
\ta thermometer, currently reading a temperature of 10 degrees celsius
You also see:
\tA door to the bathroom (that is closed)
\tA door to the hallway (that is open)
\tA door to the outside (that is closed)"""
CUPBOARD = ("The cupboard is now open.", "a cupboard. The cupboard door is open. In the cupboard "
            "is: a ceramic cup (containing nothing), a drawer, a metal pot (containing nothing), "
            "a tin cup (containing nothing).")
SAID = "the thermometer measures a temperature of {} degrees celsius"
NO = "No known action matches that input."


def world(threshold: str = "150.0") -> ScienceWorldModel:
    task = TASK.format(T=threshold)
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task))
    w.observe(f"{task}\n\n{KITCHEN}")
    return w



def plans(planners, w: ScienceWorldModel):
    sample = {ph: "cupboard" for ph in w.placeholders()}  # the pot where a world puts it
    problem = w.to_problem(w.needs, sample)
    return planners.both(problem)


def filled(w: ScienceWorldModel) -> str:
    """Thermometer held and focused, the pot moved to the sink, the sink run: the water."""
    w.update(Action("pick-up", ("thermometer", "kitchen")), "pick up thermometer",
             "You move the thermometer to the inventory.")
    w.update(Action("focus-held", ("thermometer",)), "focus on thermometer",
             "You focus on the thermometer.")
    w.update(Action("open", ("cupboard", "kitchen")), "open cupboard", CUPBOARD[0])
    w.observe(KITCHEN.replace("a cupboard. The cupboard door is closed. ", CUPBOARD[1][2:]))
    w.update(Action("move-from", ("metal_pot", "cupboard", "sink", "kitchen")),
             "move metal pot to sink", "You move the metal pot to the sink.")
    fill = Action("fill", (tap.TAP, "metal_pot", "sink", "kitchen"))
    assert to_command(w, fill) == "activate sink"
    assert w.update(fill, "activate sink", "The sink is now activated.")
    return w.goal_name("water")


def test_unseen_water_is_the_taps_not_a_placeholder() -> None:
    w = world()
    assert w.goal_name("water") == tap.TAP
    assert "water_h1" not in w.placeholders()
    init = {(a.predicate, *a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("tap-water", tap.TAP) in init and ("runs-water", "sink") in init
    assert ("vessel", "glass_cup") not in init  # it holds orange juice


def test_the_plan_fills_a_vessel_at_the_sink_before_any_focus_on_water(planners) -> None:
    w = world()
    for plan in plans(planners, w):
        names = [a.name for a in plan]
        assert "fill" in names and names.index("fill") < names.index("focus-second")
        assert names.index("measure") < names.index("focus-answer")


def test_a_fill_binds_the_task_water_and_a_warm_reading_decides_below(planners) -> None:
    w = world("150.0")
    water = filled(w)
    item = w.items.get(water)
    assert item is not None and item.name == "water" and item.parent == "metal_pot"
    for plan in plans(planners, w):
        assert plan[0].name == "focus-second" and plan[0].args[0] == water
        assert to_command(w, plan[0]) == "focus on water"
    w.update(Action("focus-second", (water, "thermometer", "kitchen")), "focus on water",
             "You focus on the water.")
    state = w.state["thermo"]
    # water and ice are names of one state each: the name says the state, no probe
    assert state.default == "liquid" and state.measure_name() == "water"
    measure = Action("measure", ("thermometer", water, "kitchen"))
    FAMILY.observe(w, measure, "use thermometer on water", SAID.format(10))
    assert state.decision == "below"
    for plan in plans(planners, w):
        assert [a.name for a in plan] == ["focus-answer"] and plan[0].args[0] == "orange_box"


def test_a_threshold_below_room_temperature_cools_the_water_and_ice_decides_above() -> None:
    w = world("-10.0")
    water = filled(w)
    state = w.state["thermo"]
    measure = Action("measure", ("thermometer", water, "kitchen"))
    FAMILY.observe(w, measure, "use thermometer on water", SAID.format(10))
    assert state.decision is None and state.phase == "cool"
    cooled = Action("measure-cooled", ("thermometer", water, "metal_pot", "freezer", "kitchen"))
    FAMILY.observe(w, cooled, "use thermometer on water", SAID.format(5))
    assert state.decision is None
    FAMILY.observe(w, cooled, "use thermometer on water", NO)  # it froze: named ice now
    assert state.state_now == "solid" and state.measure_name() == "ice"
    FAMILY.observe(w, cooled, "use thermometer on ice", SAID.format(-2))
    assert state.state_now == "solid" and state.decision == "above"


def test_a_threshold_just_below_room_temperature_decides_below_once_cooled() -> None:
    w = world("5.0")  # 2-2: a cooled liquid below T decides (knowledge)
    water = filled(w)
    state = w.state["thermo"]
    cooled = Action("measure-cooled", ("thermometer", water, "metal_pot", "freezer", "kitchen"))
    for spelled, said in (("water", SAID.format(10)), ("water", SAID.format(3))):
        FAMILY.observe(w, cooled, f"use thermometer on {spelled}", said)
    assert state.decision == "below"


def test_in_the_bathroom_the_prompt_picks_the_water_in_the_pot_not_the_toilets() -> None:
    w = world()
    water = filled(w)
    prompt = ("Ambiguous request: Please enter the number for the action you intended (or blank "
              "to cancel):\n0:\tuse thermometer (in inventory, in agent, in bathroom) on water "
              "(in toilet, in bathroom)\n1:\tuse thermometer (in inventory, in agent, in "
              "bathroom) on water (in metal pot, in sink, in bathroom)")
    w.items.move("metal_pot", "bathroom", "sink")  # as if filled at the bathroom's sink
    measure = Action("measure", ("thermometer", water, "bathroom"))
    w.update(measure, "use thermometer on water", prompt)
    assert to_command(w, measure) == "1"


def test_frozen_to_ice_and_printed_anew_it_is_still_the_task_water_and_stays_noted() -> None:
    w = world("-10.0")
    water = filled(w)
    w.update(Action("focus-second", (water, "thermometer", "kitchen")), "focus on water",
             "You focus on the water.")
    w.update(Action("pick-up-from", ("metal_pot", "sink", "kitchen")), "pick up metal pot",
             "You move the metal pot to the inventory.")
    w.update(Action("open", ("freezer", "kitchen")), "open freezer", "The freezer is now open.")
    w.update(Action("put", ("metal_pot", "freezer", "kitchen")), "move metal pot to freezer",
             "You move the metal pot to the freezer.")
    frozen = KITCHEN.replace("a freezer. The freezer door is closed. ", "a freezer. The freezer "
                             "door is open. In the freezer is: a metal pot (containing a "
                             "substance called ice).")
    w.observe(frozen)  # a look around: the water's item is printed as ice
    ice = w.goal_name("water")
    assert ice != tap.TAP and w.items.get(ice).name == "ice"
    init = {(a.predicate, *a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("noted", ice) in init and ("tap-water", tap.TAP) not in init


BATHROOM = """This room is called the bathroom. In it, you see: 
\tthe agent
\ta substance called air
\ta bathtub, which is turned off. In the bathtub is: nothing.
\ta drawing
\ta glass cup (containing nothing)
\ta sink, which is turned off. In the sink is: nothing.
\ta toilet. In the toilet is: A drain, which is closed, a substance called water.
You also see:
\tA door to the kitchen (that is open)"""


def test_a_broken_kitchen_sink_sends_the_vessel_to_the_bathrooms(planners) -> None:
    w = world()
    w.update(Action("move-from", ("glass_cup", "table", "sink", "kitchen")),
             "move glass cup to sink", "You move the glass cup to the sink.")
    fill = Action("fill", (tap.TAP, "glass_cup", "sink", "kitchen"))
    assert w.update(fill, "activate sink",
                    "The sink appears broken, and can't be activated or deactivated.")
    for plan in plans(planners, w):
        fills = [a for a in plan if a.name == "fill"]
        assert fills and fills[0].args[2] == tap.SINK and fills[0].args[3] == "bathroom"
    w.update(Action("open-door", ("kitchen", "bathroom")), "open door to bathroom",
             "The door is now open.")
    w.update(Action("pick-up-from", ("glass_cup", "sink", "kitchen")), "pick up glass cup",
             "You move the glass cup to the inventory.")
    w.update(Action("go", ("kitchen", "bathroom")), "go to bathroom", "You move to the bathroom.")
    w.update(Action("look-around", ("bathroom",)), "look around", BATHROOM)
    assert w.goal_name("water") == tap.TAP  # the toilet's water is no vessel's
    for plan in plans(planners, w):  # a glass cup (the one carried, or the bathroom's) in
        names = [a.name for a in plan]  # the bathroom's sink, then the fill there
        assert names[0] in ("put", "move") and plan[0].args[1] == "sink_2", plan
        assert names[1] == "fill" and plan[1].args[2] == "sink_2", plan
    w.update(Action("put", ("glass_cup", "sink_2", "bathroom")), "move glass cup to sink",
             "You move the glass cup to the sink.")
    bathroom_fill = Action("fill", (tap.TAP, "glass_cup", "sink_2", "bathroom"))
    assert w.update(bathroom_fill, "activate sink", "The sink is now activated.")
    water = w.goal_name("water")
    assert water != tap.TAP and w.items.get(water).parent == "glass_cup"
    focus = Action("focus-second", (water, "thermometer", "bathroom"))
    prompt = ("Ambiguous request: Please enter the number for the action you intended (or blank "
              "to cancel):\n0:\tfocus on water (in toilet, in bathroom)\n1:\tfocus on water (in "
              "glass cup, in sink, in bathroom)")
    w.update(focus, "focus on water", prompt)
    assert to_command(w, focus) == "1"
