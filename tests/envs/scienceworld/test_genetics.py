"""The genetics family (10-1, 10-2 Mendelian genetics): goals from the recorded task sentences,
W's decision from recorded looks (train 10-1 var 44, a seed trait; var 0, a plant trait), the
domain part through both planner paths, the focus guard, and one real variation end to end."""

from __future__ import annotations

import json
from pathlib import Path

from llmdp.envs.scienceworld.commands import to_command
from llmdp.envs.scienceworld.domain import DOMAIN
from llmdp.envs.scienceworld.families.genetics_observe import decide, state, words_before
from llmdp.envs.scienceworld.goals import translate
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.envs.scienceworld.world import ScienceWorldModel
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action

FIXTURES = Path(__file__).parent / "fixtures"
RUNS = json.loads((FIXTURES / "genetics.json").read_text())
MOVED = "You move the pea seed to the flower pot {}."


def world(run: str, task: str | None = None) -> ScienceWorldModel:
    task = task or RUNS[run]["task"]
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task))
    look(w, RUNS[run]["looks"][0])
    return w


def look(w: ScienceWorldModel, text: str) -> None:
    w.update(Action("look-around", ("greenhouse",)), "look around", text)


def plant(w: ScienceWorldModel, seed: str, pot: str) -> None:
    action = Action("plant-here", (seed, pot, "seed_jar", "greenhouse"))
    w.update(action, to_command(w, action), MOVED.format(pot.rsplit("_", 1)[1]))


def test_the_goals_of_the_recorded_sentences_parse() -> None:
    rows = [json.loads(line) for line in (FIXTURES / "tasks.jsonl").read_text().splitlines()]
    tasks = [r["task"] for r in rows if r["game"].startswith("10-")]
    assert len(tasks) >= 4
    for task in tasks:
        goal = str(parse_goal(translate(task), DOMAIN).formula)
        assert "gen-told" in goal and goal.count("answer-box") == 2


def test_a_seed_trait_is_decided_by_the_f1_seeds_on_the_parents() -> None:
    w = world("seed_44")  # round seed shape; parents round orange x wrinkly green
    assert state(w).jar_seeds == ["round orange pea seed", "wrinkly green pea seed"]
    plant(w, "round_orange_pea_seed", "flower_pot_4")
    plant(w, "wrinkly_green_pea_seed", "flower_pot_3")
    assert state(w).parent_pots == ["flower_pot_4", "flower_pot_3"]
    assert decide(w) is None  # no F1 yet: the parents' own seeds in their pots do not count
    look(w, RUNS["seed_44"]["looks"][1])  # F1: round orange x2 on a parent
    assert decide(w) == "dominant"
    init = {(a.predicate, a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("gen-box", ("blue_box",)) in init and ("gen-box", ("orange_box",)) not in init
    focus = Action("focus-trait-box", ("blue_box", "greenhouse"))
    assert to_command(w, focus) == "focus on blue box"
    assert to_command(w, Action("focus-trait-box", ("orange_box", "greenhouse"))) \
        == "look around"  # never the other box


def test_the_same_f1_make_the_other_value_recessive() -> None:
    task = RUNS["seed_44"]["task"].replace("round seed shape", "wrinkly seed shape")
    w = world("seed_44", task)
    plant(w, "round_orange_pea_seed", "flower_pot_4")
    plant(w, "wrinkly_green_pea_seed", "flower_pot_3")
    look(w, RUNS["seed_44"]["looks"][1])
    assert decide(w) == "recessive"


def _plant_trait_world(last: str) -> ScienceWorldModel:
    w = world("plant_0")  # tall plant height: parents tall (pot 1) x short (pot 4)
    plant(w, "round_green_pea_seed", "flower_pot_1")
    plant(w, "wrinkly_green_pea_seed", "flower_pot_4")
    look(w, RUNS["plant_0"]["looks"][1])
    assert decide(w) is None  # F1 seeds are no plant trait
    state(w).f1_pots.extend(["flower_pot_5", "flower_pot_3"])
    look(w, last)
    return w


def test_a_plant_trait_is_decided_by_two_grown_f1() -> None:
    w = _plant_trait_world(RUNS["plant_0"]["looks"][2])
    assert decide(w) == "dominant" and "short" in state(w).evidence


def test_mixed_or_unread_f1_decide_nothing() -> None:
    last = RUNS["plant_0"]["looks"][2]
    mixed = last.replace("flower pot 3 (containing a pea plant in the adult stage with a tall",
                         "flower pot 3 (containing a pea plant in the adult stage with a short")
    assert decide(_plant_trait_world(mixed)) is None
    seedling = last.replace("flower pot 3 (containing a pea plant in the adult stage with a "
                            "tall height", "flower pot 3 (containing a pea plant in the "
                            "seedling stage")
    assert decide(_plant_trait_world(seedling)) is None  # one F1 only: not enough


def test_both_paths_plan_each_trait_kind_up_to_the_box(planners) -> None:
    for run, reads in (("seed_44", "read-seeds"), ("plant_0", "read-plants")):
        w = world(run)
        for plan in planners.both(w.to_problem(w.needs, {})):
            names = [a.name for a in plan]
            assert names.index(reads) < names.index("focus-trait-box") == len(names) - 1
            assert names.index("shut-door") < names.index("open-hive-2")
            assert ("move-f1-seed" in names) == (run == "plant_0")


def test_one_real_variation_end_to_end(play) -> None:
    """10-1 train variation 44 (round seed shape) played by the agent: won in under 25."""
    episode = play("10-1-mendelian-genetics-known-plant/var-44")
    assert episode.success and episode.steps < 25, (episode.error, episode.steps)


def test_two_plant_traits_in_one_phrase_are_read_apart() -> None:
    """Dev 10-2 var 270 (unknown C): "with a short height and pointed leaves"."""
    w = world("leaves_270")  # pointed leaf shape; parents round (pot 3) x pointed (pot 5)
    state(w).parent_pots.extend(["flower_pot_3", "flower_pot_5"])
    state(w).f1_pots.extend(["flower_pot_4", "flower_pot_6"])
    look(w, RUNS["leaves_270"]["looks"][1])
    assert decide(w) == "dominant" and "round" in state(w).evidence


def test_easy_pots_water_themselves() -> None:
    """Train 10-1 var 0 with --settings easy: the pots print water before any planting, and
    the parents grew with it gone from the text: no sink is needed."""
    w = world("easy_0")
    state(w).parent_pots.append("flower_pot_1")
    look(w, RUNS["easy_0"]["looks"][0].replace("flower pot 1 (containing soil, a substance "
                                               "called water)", "flower pot 1 (containing "
                                               "a pea seed, soil)"))
    init = {(a.predicate, a.args) for a in w.to_problem(w.needs, {}).init}
    assert ("watered", ("flower_pot_1",)) in init


LEAF_SIZE = ("Your task is to determine whether medium leaf size is a dominant or recessive trait "
             "in the unknown D plant. If the trait is dominant, focus on the blue box. If the "
             "trait is recessive, focus on the orange box.")
POT = ("a flower pot {} (containing soil, a unknown D plant in the reproducing stage with {} "
       "leaves. On the unknown D plant you see: {}. )")
SIZES = ("This room is called the greenhouse. In it, you see: \n\tthe agent\n\ta substance called "
         "air\n\ta blue box (containing nothing)\n\ta orange box (containing nothing)\n\ta sink, "
         "which is turned on. In the sink is: " + ", ".join([
             POT.format(1, "large", "a wilting medium red flower, pollen"),
             POT.format(2, "medium", "pollen"),
             POT.format(3, "medium", "a wilting small red flower"),
             POT.format(4, "medium", "a wilting small red flower")]) + ".\nYou also see:\n\t"
         "A door to the hallway (that is closed)")


def test_a_leaf_trait_is_read_from_the_leaves_never_from_a_flower_of_the_same_size() -> None:
    """A leaf size (no train or dev variation asks one): parents large x medium leaves, both
    F1 medium leaves; their flowers say medium and small, which must not count."""
    w = ScienceWorldModel(parse_goal(translate(LEAF_SIZE), DOMAIN), read_task(LEAF_SIZE))
    state(w).parent_pots.extend(["flower_pot_1", "flower_pot_2"])
    state(w).f1_pots.extend(["flower_pot_3", "flower_pot_4"])
    look(w, SIZES)
    assert decide(w) == "dominant" and "large" in state(w).evidence


def test_a_trait_of_a_part_the_family_does_not_read_decides_nothing() -> None:
    task = LEAF_SIZE.replace("medium leaf size", "medium stem length")
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task))
    state(w).parent_pots.extend(["flower_pot_1", "flower_pot_2"])
    state(w).f1_pots.extend(["flower_pot_3", "flower_pot_4"])
    look(w, SIZES)
    assert decide(w) is None


def test_words_before_a_noun_stop_at_with_and_and() -> None:
    text = "a pea plant in the adult stage with a short height and pointed leaves"
    assert words_before(text, "leaves") == [["pointed"]]
    assert words_before(text, "height") == [["short"]]
