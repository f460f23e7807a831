"""The shared tap water (`families.tap`): ``fill`` declared once in the merged domain, spelled
``activate sink``, its answers read into W (the water in the vessel, a broken sink), the facts
a family asks for (the water to come, the sinks, a placeholder sink)."""

from __future__ import annotations

from llmdp.envs.scienceworld.commands import to_command
from llmdp.envs.scienceworld.domain import DOMAIN, PARTS
from llmdp.envs.scienceworld.families import tap
from llmdp.envs.scienceworld.goals import translate
from llmdp.envs.scienceworld.problem import Builder
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.envs.scienceworld.world import ScienceWorldModel
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action

TASK = ("Your task is to boil water. For compounds without a boiling point, combusting the "
        "substance is also acceptable. First, focus on the substance. Then, take actions that "
        "will cause it to change its state of matter.")
KITCHEN = "\n".join((
    "This room is called the kitchen. In it, you see: ",
    "\tthe agent",
    "\ta substance called air",
    "\ta cupboard. The cupboard door is open. In the cupboard is: a metal pot (containing "
    "nothing), a tin cup (containing nothing).",
    "\ta sink, which is turned off. In the sink is: nothing.",
    "\ta table. On the table is: a glass cup (containing a substance called orange juice).",
    "You also see:",
    "\tA door to the bathroom (that is closed)",
    "\tA door to the hallway (that is open)"))
FILL = Action("fill", (tap.TAP, "metal_pot", "sink", "kitchen"))


def world(look: str = KITCHEN) -> ScienceWorldModel:
    w = ScienceWorldModel(parse_goal(translate(TASK), DOMAIN), read_task(TASK))
    w.observe(f"{TASK}\n\n{look}")
    return w


def test_fill_and_its_predicates_are_declared_by_one_part() -> None:
    names = [s.name for s in DOMAIN.schemas]
    assert names.count("fill") == 1
    for predicate in tap.SIGNATURES:
        assert sum(predicate in part.signatures for part in PARTS) == 1, predicate


def test_knowledge_names_sinks_vessels_and_the_tap_water() -> None:
    assert tap.is_sink("sink") and not tap.is_sink("bathtub")
    assert tap.is_vessel("metal pot") and tap.is_vessel("glass cup")
    assert not tap.is_vessel("cupboard")
    assert tap.from_tap("water") and not tap.from_tap("orange juice")


def test_fill_is_spelled_activate_sink_and_its_answer_puts_water_in_the_pot() -> None:
    w = world()
    w.update(Action("move-from", ("metal_pot", "cupboard", "sink", "kitchen")),
             "move metal pot to sink", "You move the metal pot to the sink.")
    assert to_command(w, FILL) == "activate sink"
    assert w.update(FILL, "activate sink", "The sink is now activated.")
    water = [i for i in w.items if i.name == "water"]
    assert len(water) == 1 and water[0].parent == "metal_pot" and water[0].substance
    assert w.items.get("sink").active
    assert tap.filled(w, FILL)  # a second call (another family's observe) adds no water
    assert len([i for i in w.items if i.name == "water"]) == 1


def test_a_broken_sink_runs_no_water() -> None:
    w = world()
    assert w.update(FILL, "activate sink",
                    "The sink appears broken, and can't be activated or deactivated.")
    assert "sink" in tap.state(w).broken
    b = Builder()
    b.objects.update({"sink": "thing", "metal_pot": "thing", "tin_cup": "thing",
                      "glass_cup": "thing"})
    assert not tap.sink_facts(b, w)
    assert ("runs-water", "sink") not in {(a.predicate, *a.args) for a in b.atoms}
    vessels = {a.args[0] for a in b.atoms if a.predicate == "vessel"}
    assert vessels == {"metal_pot", "tin_cup"}  # not the glass cup of orange juice


def test_the_water_to_come_and_a_placeholder_sink() -> None:
    w = world()
    b = Builder()
    assert tap.water_facts(b) == tap.TAP and b.objects[tap.TAP] == "thing"
    tap.hide_sink(b, w)
    atoms = {(a.predicate, *a.args) for a in b.atoms}
    assert ("tap-water", tap.TAP) in atoms and ("runs-water", tap.SINK) in atoms
    assert ("in-room", tap.SINK, "bathroom") in atoms  # the kitchen was looked at
    assert ("in-room", tap.SINK, "kitchen") not in atoms
