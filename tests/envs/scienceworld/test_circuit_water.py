"""Water as the thing a conductivity test asks about (3-3's test variations; train and dev
never ask): the goal names no constant for it, W follows the tap's water from the recorded text
(fixtures/circuit_water.jsonl: train variation 0 played with the tap's water in the circuit),
both planner paths fetch it in a vessel before anything else, and a train variation whose task
sentence is told as water is played end to end on the real simulator."""

from __future__ import annotations

import json
import random
import re
from pathlib import Path

from llmdp.envs.scienceworld.commands import to_command
from llmdp.envs.scienceworld.domain import DOMAIN
from llmdp.envs.scienceworld.families.tap import TAP
from llmdp.envs.scienceworld.goals import translate
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.envs.scienceworld.world import ScienceWorldModel
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action, Atom
from tests.envs.scienceworld.test_circuit import _both

FIXTURES = Path(__file__).parent / "fixtures"
WATER_TASK = ("Your task is to determine if water is electrically conductive. The water is "
              "located around the kitchen. First, focus on the water. If it is electrically "
              "conductive, place it in the red box. If it is electrically nonconductive, place "
              "it in the green box.")
ROWS = [json.loads(line) for line in (FIXTURES / "circuit_water.jsonl").read_text().splitlines()]
WATER = [r for r in ROWS if r["script"] == "water"]
#: the recorded commands of the ``water`` script, as the plan steps that send them
STEPS = {
    "open door to kitchen": Action("open-door", ("hallway", "kitchen")),
    "go to kitchen": Action("go", ("hallway", "kitchen")),
    "move glass cup to sink": Action("move-from", ("glass_cup", "table", "sink", "kitchen")),
    "activate sink": Action("fill", (TAP, "glass_cup", "sink", "kitchen")),
    "pick up glass cup": Action("take-subject-from", ("glass_cup", "water", "sink", "kitchen")),
    "focus on water": Action("focus-carried", ("water",)),
    "go to hallway": Action("go", ("kitchen", "hallway")),
    "open door to workshop": Action("open-door", ("hallway", "workshop")),
    "go to workshop": Action("go", ("hallway", "workshop")),
    "connect battery anode to red light bulb cathode":
        Action("wire-bulb", ("water", "battery", "red_light_bulb", "workshop")),
    "connect red light bulb anode to water":
        Action("wire-subject-carried", ("water", "battery", "red_light_bulb", "workshop")),
    "connect water to battery cathode":
        Action("close-circuit-carried", ("water", "battery", "red_light_bulb", "workshop")),
    "move glass cup to green box":
        Action("put-carrier-answer", ("water", "glass_cup", "green_box", "workshop")),
}


def _world() -> ScienceWorldModel:
    w = ScienceWorldModel(parse_goal(translate(WATER_TASK), DOMAIN), read_task(WATER_TASK))
    w.observe(WATER[0]["observation"].replace(WATER[0]["observation"].split("\n\n")[0],
                                              WATER_TASK))
    return w


def _play(w: ScienceWorldModel, until: str) -> None:
    """The recorded answers up to (and with) the command ``until``; the plan steps' commands
    are the recorded ones."""
    tested = Action("test-nonconductive",
                    ("water", "battery", "red_light_bulb", "green_box", "workshop"))
    looks = 0
    for row in WATER[1:]:
        command = row["command"]
        if command == "look around":
            looks += 1
            action = tested if looks == 3 else Action("look-around", (w.location or "x",))
        elif command in STEPS:
            action = STEPS[command]
            assert to_command(w, action) == command
        else:
            continue  # a look at one thing, the inventory, a wait: not plan steps
        w.update(action, command, row["observation"])
        if command == until:
            return


def test_the_goal_names_no_water_constant() -> None:
    assert read_task(WATER_TASK).slots["thing"] == "water"
    goal = translate(WATER_TASK)
    parse_goal(goal, DOMAIN)
    assert "(test-subject ?x)" in goal and "(box-if-conductive ?x red_box)" in goal
    assert "water" not in goal.split("(:goal", 1)[1]
    w = _world()
    assert set(w.beliefs()) == {"red_box_h1", "green_box_h1"}  # no loose water is looked for


def test_before_the_kitchen_the_tap_water_is_the_subject() -> None:
    p = _world().to_problem(_world().needs, {"red_box_h1": "workshop", "green_box_h1": "workshop"})
    for atom in (Atom("test-subject", (TAP,)), Atom("tap-water", (TAP,)),
                 Atom("runs-water", ("sink_h1",)), Atom("hidden-in-room", ("vessel_h1", "kitchen")),
                 Atom("focus-in-hand", ())):
        assert atom in p.init


def test_w_follows_the_water_from_the_sink_to_the_box() -> None:
    w = _world()
    _play(w, "activate sink")
    water = w.items.get("water")
    assert water is not None and water.parent == "glass_cup"
    p = w.to_problem(w.needs, {})
    assert Atom("test-subject", ("water",)) in p.init and Atom("test-subject", (TAP,)) not in p.init
    assert not any(a.predicate == "in-room" and a.args[0] == "water" for a in p.init)
    _play(w, "pick up glass cup")
    p = w.to_problem(w.needs, {})
    assert Atom("subject-carried", ("water",)) in p.init
    assert Atom("held", ("water",)) not in p.init  # no step moves the liquid itself
    assert Atom("carried-by", ("water", "glass_cup")) in p.init
    _play(w, "move glass cup to green box")
    assert w.state["circuit"].conductive is False  # the bulb stayed off
    assert "water" in w.focused
    p = w.to_problem(w.needs, {})
    assert Atom("right-box", ("water", "green_box")) in p.init
    assert Atom("boxed", ("water", "green_box")) in p.init


def test_both_paths_fetch_the_water_before_leaving_the_kitchen(planners) -> None:
    w = _world()
    _play(w, "look around")  # the kitchen
    for names in _both(planners, w.to_problem(w.needs, {"red_box_h1": "workshop",
                                                        "green_box_h1": "workshop"})):
        assert names[:5] == ["move-from", "fill", "take-subject-from", "focus-carried", "go"]
        assert names[-1] == "put-carrier-answer" and "put-answer" not in names


def test_a_train_variation_told_as_water_is_played_end_to_end(simulator) -> None:
    """Train variation 0 (its game scores the foil, so the harness ends at the box): the
    agent fetches the tap's water, tests it, and boxes it where the bulb said."""
    from llmdp.build import build_agent
    from llmdp.config import RunConfig
    from llmdp.envs.contract import Reset, Step
    from llmdp.envs.scienceworld.observe import NO_EFFECT, Kind, kind_of
    from llmdp.registry import ENVIRONMENTS

    environment = ENVIRONMENTS.get("scienceworld")
    inner = environment.make(environment.find_game("3-3-test-conductivity/var-0"))

    class Told:  # the variation with the water sentence; the game's score is not the water's
        box: str | None = None
        commands: list[str] = []

        def reset(self) -> Reset:
            start = inner.reset()
            return Reset(start.text.replace(start.task, WATER_TASK), WATER_TASK, (), start.info)

        def step(self, command: str) -> Step:
            text = str(simulator.call("step", command)).strip()
            self.commands.append(command)
            moved = re.search(r"You move the .+? to the (\w+) box", text)
            self.box = moved[1] if moved else None
            kind = kind_of(text)
            info = {"won": False, "no_effect": kind in NO_EFFECT, "kind": str(kind),
                    "ambiguous": kind is Kind.AMBIGUOUS, "score": 0, "max_score": 100}
            return Step(text, bool(moved), len(self.commands) >= 40, (), len(self.commands),
                        info)

        def close(self) -> None:
            inner.close()

    told = Told()
    with build_agent(RunConfig(env="scienceworld", sampler="random")) as agent:
        agent.run(told, random.Random(1))
    assert told.box == "green"  # the bulb stayed off: nonconductive
    assert told.commands[-1] == "move glass cup to green box"
    assert "activate sink" in told.commands and "focus on water" in told.commands
    assert len(told.commands) <= 18


def test_the_knowledge_records_the_water_evidence() -> None:
    from llmdp.envs.scienceworld.families.circuit import knowledge

    assert "circuit_water.jsonl" in knowledge()["water"]["evidence"]


def test_the_focus_prompt_is_answered_with_the_water_in_the_cup() -> None:
    """In the bathroom ``focus on water`` also lists the toilet's water, never the subject."""
    rows = [r for r in ROWS if r["script"] == "bathroom"]
    w = _world()
    by_command = {"open door to kitchen": Action("open-door", ("hallway", "kitchen")),
                  "go to kitchen": Action("go", ("hallway", "kitchen")),
                  "open door to bathroom": Action("open-door", ("kitchen", "bathroom")),
                  "go to bathroom": Action("go", ("kitchen", "bathroom")),
                  "look around": Action("look-around", ("bathroom",)),
                  "move glass cup to sink": Action("move", ("glass_cup", "sink", "bathroom")),
                  "activate sink": Action("fill", (TAP, "glass_cup", "sink", "bathroom"))}
    for row in rows[1:8]:
        w.update(by_command[row["command"]], row["command"], row["observation"])
    toilet = next(i for i in w.items if i.name == "toilet")
    ours = [i.const for i in w.items if i.name == "water" and i.parent == "glass_cup"]
    theirs = [i.const for i in w.items if i.name == "water" and i.parent == toilet.const]
    assert len(ours) == 1 and len(theirs) == 1
    p = w.to_problem(w.needs, {"red_box_h1": "workshop", "green_box_h1": "workshop"})
    assert Atom("test-subject", (ours[0],)) in p.init
    assert Atom("test-subject", (theirs[0],)) not in p.init
    take = Action("take-subject-from", ("glass_cup", ours[0], "sink", "bathroom"))
    assert to_command(w, take) == rows[8]["command"]
    w.update(take, rows[8]["command"], rows[8]["observation"])
    focus = Action("focus-carried", (ours[0],))
    assert to_command(w, focus) == "focus on water"
    w.update(focus, "focus on water", rows[9]["observation"])
    assert to_command(w, focus) == rows[10]["command"]  # the cup's option
    w.update(focus, rows[10]["command"], rows[10]["observation"])
    assert w.focused == {ours[0]}
