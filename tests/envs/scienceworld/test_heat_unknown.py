"""The heat family with a substance knowledge does not know (the knowledge ablated in the test,
so the recorded train/dev text meets it as unknown): its state is found by trying to carry it,
what holds it pours it, sinks only for the tap's water, the workshop looked at on entering."""

from __future__ import annotations

import pytest

from llmdp.envs.scienceworld.commands import to_command
from llmdp.envs.scienceworld.domain import DOMAIN
from llmdp.envs.scienceworld.families import heat_knowledge as kn
from llmdp.envs.scienceworld.goals import translate
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.envs.scienceworld.world import ScienceWorldModel
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action
from llmdp.pddl.simulate import validate_plan

MELT = ("Your task is to melt orange juice. First, focus on the substance. Then, take actions "
        "that will cause it to change its state of matter.")
MELT_LEAD = MELT.replace("orange juice", "lead")
#: 1-2 train variation 6, after opening the cupboard, the freezer and the fridge
KITCHEN = "\n".join((
    "This room is called the kitchen. In it, you see: ",
    "\tthe agent",
    "\ta substance called air",
    "\ta cupboard. The cupboard door is open. In the cupboard is: a ceramic cup (containing "
    "nothing), a drawer, a metal pot (containing nothing), a tin cup (containing nothing).",
    "\ta freezer. The freezer door is open. In the freezer is: nothing.",
    "\ta fridge. The fridge door is open. In the fridge is: a wood cup (containing orange juice).",
    "\ta oven, which is turned off. The oven door is closed. ",
    "\ta sink, which is turned off. In the sink is: nothing.",
    "\ta stove, which is turned off. On the stove is: nothing.",
    "\ta table. On the table is: a glass cup (containing nothing).",
    "You also see:",
    "\tA door to the bathroom (that is closed)",
    "\tA door to the hallway (that is open)",
    "\tA door to the outside (that is closed)"))
#: 1-2 dev variation 20
WORKSHOP = ("This room is called the workshop. In it, you see: \n\tthe agent\n\ta substance called "
            "air\n\ta table. On the table is: a battery, a blue wire, a paper cup (containing a "
            "substance called lead), a switch, which is off.\nYou also see:\n\tA door to the "
            "hallway (that is open)")
REFUSED = ("You can't pick up a liquid directly. Try pouring it from one container to another, "
           "or dunking empty containers into containers filled with the liquid.")


@pytest.fixture(autouse=True)
def ablated(monkeypatch):
    """The knowledge without orange juice (the agent meets it as it would mercury)."""
    k = kn.knowledge()
    table = {key: value for key, value in k["room_temperature"].items() if key != "orange juice"}
    monkeypatch.setattr(kn, "knowledge", lambda: {**k, "room_temperature": table})


def world(task: str, look: str) -> ScienceWorldModel:
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task))
    w.observe(f"{task}\n\n{look}")
    return w


def init(w: ScienceWorldModel) -> set[tuple[str, ...]]:
    return {(a.predicate, *a.args) for a in w.to_problem(w.needs, {}).init}



def plan(planners, w: ScienceWorldModel):
    """Both planner paths solve W's problem, their plans validate and are as long."""
    problem = w.to_problem(w.needs, {})
    ours, theirs = planners[0].solve(problem, 30.0), planners[1].solve(problem, 120.0)
    assert ours.solved and theirs.solved, (ours.message, theirs.message)
    for found in (ours.plan, theirs.plan):
        assert validate_plan(problem, found, DOMAIN)
    assert len(ours.plan) == len(theirs.plan)
    return ours.plan


def test_an_unknown_bare_name_is_tried_before_it_is_heated(planners) -> None:
    assert not kn.known("orange juice") and kn.known("chocolate")
    w = world(MELT, KITCHEN)
    facts = init(w)
    assert ("untested", "orange_juice") in facts and ("movable", "orange_juice") not in facts
    first = plan(planners, w)[0]
    assert first.name.endswith("-test-from"), first
    assert to_command(w, first) in ("move orange juice to metal pot", "pick up orange juice")


def test_a_refusal_as_a_liquid_makes_it_liquid_and_its_cup_pours_it(planners) -> None:
    w = world(MELT, KITCHEN)
    test = Action("move-test-from", ("orange_juice", "wood_cup", "metal_pot", "kitchen"))
    assert w.update(test, "move orange juice to metal pot", REFUSED)
    facts = init(w)
    assert ("liquid", "orange_juice") in facts and ("untested", "orange_juice") not in facts
    assert ("vessel", "wood_cup") in facts
    steps = [a.name for a in plan(planners, w)]
    assert steps[0].startswith("pour") and "wait-freeze" in steps  # frozen first, then melted


def test_a_carried_unknown_is_solid_and_a_paper_cup_is_its_vessel() -> None:
    w = world(MELT_LEAD, WORKSHOP)
    facts = init(w)
    assert ("untested", "lead") in facts and ("vessel", "paper_cup") in facts
    assert ("runs-water", "sink") not in facts  # no sink: the substance is not the tap's
    test = Action("pick-up-test-from", ("lead", "paper_cup", "workshop"))
    assert to_command(w, test) == "pick up lead"
    assert w.update(test, "pick up lead", "You move the lead to the inventory.")
    facts = init(w)
    assert ("untested", "lead") not in facts and ("held", "lead") in facts
    assert ("solid", "lead") in facts and ("movable", "lead") in facts


def test_a_room_where_the_substance_may_be_is_looked_at_on_entering() -> None:
    w = world(MELT_LEAD, KITCHEN)  # the kitchen looked at: no lead
    w.update(Action("go", ("kitchen", "hallway")), "go to hallway", "You move to the hallway.")
    assert w.stale and to_command(w, Action("go", ("hallway", "workshop"))) == "look around"
