"""The incline family (9-1 angle, 9-2 / 9-3 friction): goals from the recorded task sentences,
W from recorded game text (train variations 0 of 9-1, 9-2 var 9, 9-3 var 0), the plans through
both planner paths, the decision only on different readings, and one real variation end to
end."""

from __future__ import annotations

import json
from pathlib import Path

from llmdp.envs.scienceworld.commands import to_command
from llmdp.envs.scienceworld.domain import DOMAIN
from llmdp.envs.scienceworld.families.incline import finer_protocol, reading, state
from llmdp.envs.scienceworld.goals import translate
from llmdp.envs.scienceworld.items import slug
from llmdp.envs.scienceworld.problem import problem_for
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.envs.scienceworld.world import ScienceWorldModel
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action

FIXTURES = Path(__file__).parent / "fixtures"
ANGLE = ("Your task is to determine which of the two inclined planes (C, B) has the shallowest "
         "angle. After completing your experiment, focus on the inclined plane with the "
         "shallowest angle.")
UNNAMED = ("Your task is to determine which of the two inclined planes (unknown material C, "
           "unknown material H) has the most friction. After completing your experiment, focus "
           "on the inclined plane with the most friction.")
HALLWAY = """This room is called the hallway. In it, you see: 
\tthe agent
\ta substance called air
\ta picture
You also see:
\tA door to the art studio (that is closed)
\tA door to the greenhouse (that is closed)
\tA door to the workshop (that is closed)"""
WORKSHOP = """This room is called the workshop. In it, you see: 
\tthe agent
\ta substance called air
\tan inclined plane {a}
\tan inclined plane {b}
\ta stopwatch, which is deactivated. 
\ta table. On the table is: a battery, a black wire, a switch, which is off.
\ta ultra low temperature freezer. The ultra low temperature freezer door is closed. 
\ta wood block
You also see:
\tA door to the hallway (that is open)"""
C_SURFACE = "with a unknown material C surface"
H_SURFACE = "with a unknown material H surface"
MOVED = "You move the wood block to the inclined plane."
WAITED = "You decide to wait for 10 iterations."


def world(task: str, *texts: str) -> ScienceWorldModel:
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task))
    for text in texts:
        w.observe(text)
    return w


def measure(w: ScienceWorldModel, plane: str, answer: str) -> None:
    """One measurement as the game answered it: the move, the protocol's waits, the look."""
    place, roll = Action("place-block", (plane, "workshop")), Action("roll", (plane, "workshop"))
    w.update(place, to_command(w, place), MOVED)
    while state(w).rolled < len(state(w).protocol):
        command = to_command(w, roll)
        more = w.update(roll, command, WAITED if command == "wait" else "You decide to wait "
                        "for 1 iteration.")
        assert more == (state(w).rolled < len(state(w).protocol))  # replan for the next one
    read = Action("read", (plane, "workshop"))
    w.update(read, to_command(w, read), answer)


def test_the_goals_of_the_recorded_sentences_parse() -> None:
    rows = [json.loads(line) for line in (FIXTURES / "tasks.jsonl").read_text().splitlines()]
    rows = [r for r in rows if r["game"].startswith("9-")]
    assert len(rows) == 12
    for row in rows:
        goal = translate(row["task"])
        parse_goal(goal, DOMAIN)
        assert goal.count("(ip-plane inclined_plane_") == 2, goal
    assert "(ip-plane inclined_plane_with_a_unknown_material_h_surface)" in translate(UNNAMED)
    assert "(ip-plane inclined_plane_b)" in translate(ANGLE)


def test_readings_of_the_printed_positions() -> None:
    assert reading("an inclined plane B, with: a wood block approximately 56% down the "
                   "plane") == 56
    assert reading("an inclined plane with a rubber surface, with: a wood block at the top "
                   "of the plane") == 0
    assert reading("an inclined plane B, with: a wood block at the bottom of the plane") == 100
    assert reading("an inclined plane C") is None


def test_before_the_workshop_the_planes_are_there_and_both_paths_plan(planners) -> None:
    w = world(ANGLE, HALLWAY)
    assert w.needs.room_hint("inclined_plane_b_h1", w) == "workshop"
    problem = problem_for(w, {"inclined_plane_c_h1": "workshop",
                              "inclined_plane_b_h1": "workshop"})
    for plan in planners.both(problem):
        names = [a.name for a in plan]
        assert names[:2] == ["open-door", "go"] and names[-1] == "focus-plane"
        assert names.count("place-block") == names.count("read") == 2


def test_the_answer_is_focused_only_after_both_readings_differ(planners) -> None:
    w = world(ANGLE, HALLWAY, WORKSHOP.format(a="C", b="B"))
    assert state(w).block == "wood block"
    plan, _ = planners.both(problem_for(w, {}))
    assert to_command(w, plan[0]) in ("move wood block to inclined plane B",
                                      "move wood block to inclined plane C")
    measure(w, "inclined_plane_b", "an inclined plane B, with: a wood block approximately 56% "
            "down the plane")
    measure(w, "inclined_plane_c", "an inclined plane C, with: a wood block approximately 59% "
            "down the plane")
    assert state(w).answer == "inclined_plane_b"  # the shallowest: further up
    plan, _ = planners.both(problem_for(w, {}))
    assert [a.name for a in plan] == ["focus-plane"] and plan[0].args[0] == "inclined_plane_b"
    assert to_command(w, plan[0]) == "focus on inclined plane B"


def test_equal_readings_measure_again_longer_then_give_no_answer(planners) -> None:
    c, h = (slug(f"inclined plane {s}") for s in (C_SURFACE, H_SURFACE))
    w = world(UNNAMED, WORKSHOP.format(a=C_SURFACE, b=H_SURFACE))
    at = "... with: a wood block approximately {}% down the plane"
    measure(w, c, at.format(8))
    measure(w, h, at.format(8))
    st = state(w)
    assert st.answer is None and st.level == 1 and st.protocol == ["wait", "wait"]
    plan, _ = planners.both(problem_for(w, {}))
    assert [a.name for a in plan][:3] == ["place-block", "roll", "read"]
    measure(w, c, at.format(15))
    measure(w, h, at.format(15))
    assert st.stuck and st.answer is None
    result = planners.fast.solve(problem_for(w, {}), 30.0)
    assert not result.solved  # no plane is the answer: nothing is focused


def test_finer_protocols_stay_off_the_bottom() -> None:
    assert finer_protocol(30) == ["wait", "wait"]
    assert finer_protocol(59) == ["wait"] + ["wait1"] * 7
    assert finer_protocol(100) == ["wait1"] * 5


def test_one_real_variation_end_to_end(play) -> None:
    """9-3 train variation 0 played by the agent on the simulator: won in under 16 commands
    (gold 178)."""
    episode = play("9-3-inclined-plane-friction-unnamed-surfaces/var-0")
    assert episode.success and episode.steps < 16, (episode.error, episode.steps)
