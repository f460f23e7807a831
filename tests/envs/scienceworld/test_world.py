"""W and B from recorded ScienceWorld text, the core domain through both planner paths, and the
commands plan steps become (no JVM: the text is what the game printed)."""

from __future__ import annotations

import pytest

from llmdp.envs.scienceworld.commands import to_command
from llmdp.envs.scienceworld.domain import DOMAIN
from llmdp.envs.scienceworld.goals import translate
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.envs.scienceworld.world import ScienceWorldModel
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action, Atom

TASK = ("Your task is to find a(n) living thing. First, focus on the thing. Then, move it to the "
        "orange box in the kitchen.")
OUTSIDE = """This outside location is called the outside. Here you see: 
\tthe agent
\ta substance called air
\tan axe
\ta blue jay egg
\ta fire pit (containing nothing)
\tthe ground
You also see:
\tA door to the foundry (that is closed)
\tA door to the kitchen (that is closed)"""
KITCHEN = """This room is called the kitchen. In it, you see: 
\tthe agent
\ta substance called air
\ta cupboard. The cupboard door is closed. 
\ta orange box (containing nothing)
\ta table. On the table is: a glass cup (containing nothing).
You also see:
\tA door to the outside (that is open)
\tA door to the hallway (that is closed)"""


def living(name: str) -> frozenset[str]:
    return frozenset({"living"}) if name.endswith("egg") else frozenset()


def world() -> ScienceWorldModel:
    goal = parse_goal(translate(TASK), DOMAIN)
    w = ScienceWorldModel(goal, read_task(TASK), categories=living)
    w.observe(f"{TASK}\n\n{OUTSIDE}")
    return w


def test_w_reads_the_room_and_the_task_sentence_puts_the_box_in_its_room() -> None:
    w = world()
    assert w.location == "outside" and w.looked == {"outside"}
    assert w.items.get("blue_jay_egg") is not None and "agent" not in w.items.by_const
    # the egg is a known living one; the box is where the sentence says, before any look
    box = w.items.get("orange_box")
    assert box is not None and box.room == "kitchen" and box.container
    assert w.placeholders() == {} and "kitchen" not in w.looked
    problem = w.to_problem(w.needs, {})
    assert Atom("answer-box", ("orange_box",)) in problem.init
    assert Atom("in-room", ("orange_box", "kitchen")) in problem.init


def test_a_hinted_room_not_known_yet_is_beyond_the_rooms_never_looked_at() -> None:
    task = TASK.replace("kitchen", "bathroom")
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task),
                          categories=living)
    w.observe(f"{task}\n\n{OUTSIDE}")
    assert w.beliefs() == {"orange_box_h1": frozenset({"foundry", "kitchen"})}


def test_a_look_in_the_hinted_room_settles_the_box() -> None:
    w = world()
    w.update(Action("go", ("outside", "kitchen")), "go to kitchen", "You move to the kitchen.")
    news = w.update(Action("look-around", ("kitchen",)), "look around", KITCHEN)
    assert news and w.placeholders() == {}
    problem = w.to_problem(w.needs, {})
    assert ("orange_box", "thing") in problem.objects
    assert ("glass_cup", "thing") not in problem.objects  # only what the goal needs


def test_a_step_as_planned_is_no_news_but_a_refusal_is() -> None:
    w = world()
    assert not w.update(Action("open-door", ("outside", "kitchen")), "open door to kitchen",
                        "The door is now open.")
    assert w.house.doors[frozenset({"outside", "kitchen"})]
    refused = w.update(Action("pick-up", ("fire_pit", "outside")), "pick up fire pit",
                       "The fire pit is not moveable.")
    assert refused and "fire pit" in w.unmovable



def test_both_paths_plan_the_find_task_and_the_plan_validates(planners) -> None:
    w = world()
    problem = w.to_problem(w.needs, {"orange_box_h1": "kitchen"})
    ours, theirs = planners.both(problem)
    for plan in (ours, theirs):
        names = [a.name for a in plan]
        # in hand first, then the one focus: never spent on a thing the game won't let go of
        assert names.index("pick-up") < names.index("focus-held") and "focus" not in names
    assert len(ours) == len(theirs)


def test_commands_name_things_and_answer_the_ambiguity_prompt() -> None:
    w = world()
    assert to_command(w, Action("focus", ("blue_jay_egg", "outside"))) == "focus on blue jay egg"
    assert to_command(w, Action("open-door", ("outside", "kitchen"))) == "open door to kitchen"
    prompt = ("Ambiguous request: Please enter the number for the action you intended (or blank "
              "to cancel):\n0:\tfocus on blue jay egg (in inventory)\n1:\tfocus on blue jay egg "
              "(in outside)")
    w.update(Action("focus", ("blue_jay_egg", "outside")), "focus on blue jay egg", prompt)
    assert to_command(w, Action("focus", ("blue_jay_egg", "outside"))) == "1"


def test_a_pick_up_answered_by_a_generic_name_keeps_the_things_name() -> None:
    w = world()
    w.update(Action("pick-up", ("blue_jay_egg", "outside")), "pick up blue jay egg",
             "You move the plant to the inventory.")  # 4-1 var 152's first-step answer
    egg = w.items.get("blue_jay_egg")
    assert egg is not None and egg.room is None and egg.name == "blue jay egg"


def test_the_answer_box_is_never_the_thing_it_takes() -> None:
    task = TASK.replace("living", "non-living")
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task),
                          categories=lambda name: frozenset({"nonliving"}))
    w.observe(f"{task}\n\n{KITCHEN}")
    problem = w.to_problem(w.needs, {})
    assert Atom("nonliving", ("glass_cup",)) in problem.init
    assert Atom("nonliving", ("orange_box",)) not in problem.init  # 4-2 var 8 boxed the box


def test_an_animal_is_looked_for_outside_and_a_substance_is_never_the_thing() -> None:
    task = TASK.replace("living thing", "animal")
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task),
                          categories=living)
    w.observe(f"{task}\n\n{KITCHEN}")  # doors to the outside and the hallway
    assert w.beliefs() == {"animal_h1": frozenset({"outside"})}  # not the hallway on the way
    assert "air" in w.unmovable  # poured, not carried
    w.update(Action("go", ("kitchen", "outside")), "go to outside", "You move to the outside.")
    w.update(Action("look-around", ("outside",)), "look around",
             OUTSIDE.replace("\ta blue jay egg\n", ""))
    assert w.beliefs() == {"animal_h1": frozenset({"cupboard", "foundry", "hallway"})}  # anywhere


ART_STUDIO = """This room is called the art studio. In it, you see: 
\tthe agent
\ta substance called air
\ta large cupboard. The large cupboard door is closed. 
\ta table. On the table is: a bowl (containing nothing).
\ta wood cup (containing blue paint)
You also see:
\tA door to the hallway (that is closed)"""  # 4-2 var 1 (train)


def test_a_mass_printed_without_an_article_is_never_the_non_living_thing() -> None:
    task = TASK.replace("living", "non-living")
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task),
                          categories=lambda name: frozenset({"nonliving"}))
    w.observe(f"{task}\n\n{ART_STUDIO}")
    assert {"air", "blue paint"} <= w.unmovable and "bowl" not in w.unmovable


def test_a_non_living_thing_is_looked_for_in_the_box_room_first() -> None:
    task = TASK.replace("living", "non-living")
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task),
                          categories=lambda name: frozenset({"nonliving"} if name == "glass cup"
                                                            else ()))
    w.observe(f"{task}\n\n{OUTSIDE}")
    assert w.beliefs() == {"nonliving_h1": frozenset({"kitchen"})}  # not the foundry


def test_in_the_4_2_box_room_the_thing_is_focused_where_it_is() -> None:
    task = TASK.replace("living", "non-living")
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task),
                          categories=lambda name: frozenset({"nonliving"}))
    w.observe(f"{task}\n\n{KITCHEN}")
    assert Atom("focus-in-hand", ()) not in w.to_problem(w.needs, {}).init
    w.observe(f"{task}\n\n{OUTSIDE}")  # elsewhere: in hand first
    assert Atom("focus-in-hand", ()) in w.to_problem(w.needs, {}).init


TWO_CUPS = ("In your inventory, you see:\n\ta glass cup (containing a substance called water)\n"
            "\ta glass cup (containing nothing)\n")
TWIN_PROMPT = ("Ambiguous request: Please enter the number for the action you intended (or blank "
               "to cancel):\n0:\tmove glass cup (in inventory, in agent, in kitchen) to orange "
               "box (in kitchen)\n1:\tmove glass cup (in inventory, in agent, in kitchen) to "
               "orange box (in kitchen)")  # 3-3 var 769's answer, with this test's box


@pytest.mark.parametrize("step", ["move", "put-carrier-answer"])
def test_an_answer_to_two_options_that_read_the_same_is_checked_with_a_look(step) -> None:
    w = world()
    w.update(Action("go", ("outside", "kitchen")), "go to kitchen", "You move to the kitchen.")
    w.update(Action("look-around", ("kitchen",)), "look around", KITCHEN)
    w.update(Action("inventory", ()), "inventory", TWO_CUPS)
    full = next(i for i in w.items.named("glass cup")
                if i.room is None and w.items.descendants(i.const))
    # the core's move names the cup; 3-3's answer step names the water first, then its cup
    args = (full.const, "orange_box", "kitchen") if step == "move" else (
        "water", full.const, "orange_box", "kitchen")
    move = Action(step, args)
    w.update(move, "move glass cup to orange box", TWIN_PROMPT)
    answer = to_command(w, move)
    assert answer in ("0", "1")
    # which cup went is unknown: W moves neither, replans, and looks in the inventory first
    assert w.update(move, answer, "You move the glass cup to the orange box.") is True
    assert full.room is None and full.parent is None
    assert to_command(w, move) == "inventory"
    w.update(move, "inventory", "In your inventory, you see:\n\ta glass cup (containing a "
             "substance called water)\n")
    assert not w.stale
    (held,) = [i for i in w.items.named("glass cup") if i.room is None]
    assert [i.name for i in w.items.descendants(held.const)] == ["water"]


def test_options_that_read_the_same_for_things_w_cannot_tell_apart_are_answered() -> None:
    w = world()
    w.update(Action("inventory", ()), "inventory", "In your inventory, you see:\n\ta glass cup "
             "(containing nothing)\n\ta glass cup (containing nothing)\n")
    cup = next(i for i in w.items.named("glass cup") if i.room is None)
    move = Action("move", (cup.const, "orange_box", "kitchen"))
    w.update(move, "move glass cup to orange box", TWIN_PROMPT)
    w.update(move, to_command(w, move), "You move the glass cup to the orange box.")
    assert cup.parent == "orange_box" and not w.stale  # either one will do
