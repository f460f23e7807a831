"""The mix family (`families.mix`, 6-1/6-2/6-3): goals from the recorded task sentences, W from
the game's recorded answers (a pour, a mix and the name it prints, a recipe read, a shut glass
jar, a part printed with one word more), its schemas through both planner paths, and one train
variation on the simulator."""

from __future__ import annotations

import json
from pathlib import Path

from llmdp.envs.scienceworld.commands import to_command
from llmdp.envs.scienceworld.domain import DOMAIN
from llmdp.envs.scienceworld.families import mix
from llmdp.envs.scienceworld.goals import translate
from llmdp.envs.scienceworld.tasks import read_task
from llmdp.envs.scienceworld.world import ScienceWorldModel
from llmdp.pddl.goal import parse_goal
from llmdp.pddl.model import Action

FIXTURES = Path(__file__).parent / "fixtures"
PAINT2 = "Your task is to use chemistry to create green paint. When you are done, focus on the " \
         "green paint."
PAINT3 = ("Your task is to use chemistry to create green-blue paint. When you are part-way "
          "done, focus on the intermediate (secondary color) paint you created.  When you are "
          "completely done, focus on the green paint.")
SALT = ("Your task is to use chemistry to create the substance 'salt water'. A recipe and some "
        "of the ingredients might be found near the kitchen. When you are done, focus on the "
        "salt water.")
SMORES = SALT.replace("salt water", "smores")
STUDIO = "\n".join((  # 6-2 train var 0, the art studio
    "This room is called the art studio. In it, you see: ", "\tthe agent",
    "\ta substance called air", "\ta large cupboard. The large cupboard door is closed. ",
    "\ta paint cupboard. The paint cupboard door is closed. ",
    "\ta table. On the table is: a jug (containing nothing).",
    "\ta wood cup (containing yellow paint)", "\ta wood cup (containing blue paint)",
    "\ta wood cup (containing red paint)", "You also see:",
    "\tA door to the hallway (that is closed)"))
KITCHEN = "\n".join((  # 6-1 train var 0, the kitchen (shortened)
    "This room is called the kitchen. In it, you see: ", "\tthe agent",
    "\ta substance called air", "\ta cupboard. The cupboard door is closed. ",
    "\ta glass jar (containing a substance called sodium chloride)",
    "\tA recipe titled instructions to make salt water",
    "\ta sink, which is turned off. In the sink is: nothing.",
    "\ta table. On the table is: a glass cup (containing nothing).", "You also see:",
    "\tA door to the hallway (that is open)"))


def world(task: str, look: str) -> ScienceWorldModel:
    w = ScienceWorldModel(parse_goal(translate(task), DOMAIN), read_task(task))
    w.observe(f"{task}\n\n{look}")
    return w


def init(w: ScienceWorldModel) -> set[tuple[str, tuple[str, ...]]]:
    return {(a.predicate, a.args) for a in w.to_problem(w.needs, {}).init}


def test_goals_of_the_recorded_sentences_focus_what_is_made_in_order() -> None:
    rows = [json.loads(line) for line in (FIXTURES / "tasks.jsonl").read_text().splitlines()]
    goals = {r["game"]: translate(r["task"]) for r in rows if r["game"].startswith("6-")}
    assert goals["6-1-chemistry-mix/var-0"] == "(:goal (and (focused salt_water)))"
    assert translate(PAINT2) == "(:goal (and (focused green_paint)))"
    # 6-3's sentence names the secondary as the final paint: secondary first, then tertiary
    assert translate(PAINT3) == "(:goal (and (focused green_paint) (focused green_blue_paint)))"
    assert len(goals) >= 4


def test_the_art_studio_gives_the_jug_as_mixer_and_the_paints_as_poured_parts() -> None:
    facts = init(world(PAINT2, STUDIO))
    assert ("mixer", ("jug",)) in facts
    assert not any(p == "mixer" and a[0].startswith("wood_cup") for p, a in facts)
    assert ("part-a", ("green_paint", "blue_paint")) in facts
    assert ("part-b", ("green_paint", "yellow_paint")) in facts
    assert ("pourable", ("blue_paint",)) in facts and ("unmade", ("green_paint",)) in facts
    assert not any(p == "movable" and a == ("blue_paint",) for p, a in facts)


def test_pour_mix_and_the_printed_name_of_what_was_made() -> None:
    w = world(PAINT3, STUDIO)
    pour = Action("pour", ("blue_paint", "jug", "wood_cup_2", "art_studio"))
    assert to_command(w, pour) == "pour blue paint in jug"
    w.update(pour, "pour blue paint in jug", "You pour the blue paint into the jug.")
    assert w.items.get("blue_paint").parent == "jug"
    w.update(Action("pour", ("yellow_paint", "jug", "wood_cup", "art_studio")),
             "pour yellow paint in jug", "You pour the yellow paint into the jug.")
    made = Action("mix2", ("jug", "blue_paint", "yellow_paint", "green_paint", "art_studio"))
    assert to_command(w, made) == "mix jug"
    assert w.update(made, "mix jug", "Blue and yellow paint mix to produce green paint.")
    assert [i.name for i in w.items.descendants("jug")] == ["green paint"]
    # the game's "blue green paint" is the "green-blue paint" a look shows
    assert mix.canonical(w, "blue green paint") == "green-blue paint"
    assert w.update(made, "mix jug", "The paints mix to produce brown paint.")
    assert "jug" in mix.state(w).spoiled


def test_a_consumed_secondary_stays_focused_and_the_tertiary_waits_for_its_focus() -> None:
    w = world(PAINT3, STUDIO)
    facts = init(w)
    assert ("after-focus", ("green_blue_paint",)) in facts
    # blue paint is needed twice (secondary and tertiary): a second one is looked for
    assert any(p == "hidden-in" and a[0] == "blue_paint_h1" for p, a in facts)
    w.focused.add("green_paint")
    assert ("focused", ("green_paint",)) in init(w)


def test_a_recipe_read_replaces_knowledge_and_a_shut_jar_is_opened_first() -> None:
    w = world(SMORES, KITCHEN)
    facts = init(w)
    recipe = "recipe_titled_instructions_to_make_salt_water"
    assert ("recipe-of", (recipe, "smores")) in facts and ("unread", ("smores",)) in facts
    read = Action("read-recipe", (recipe, "smores", "kitchen"))
    assert to_command(w, read) == "read recipe"
    assert w.update(read, "read recipe", "The recipe reads:\nTo make smores, you need to mix "
                    "chocolate, marshmallow, cracker.")
    assert mix.recipe(w, "smores") == ("chocolate", "marshmallow", "cracker")
    salt = world(SALT, KITCHEN)
    jar = salt.items.get("glass_jar")
    assert jar.openable and not jar.is_open
    salt.update(Action("open", ("glass_jar", "kitchen")), "open glass jar",
                "The glass jar is now open.")
    salt.observe(KITCHEN)
    assert salt.items.get("glass_jar").is_open


def test_a_part_printed_with_one_word_more_is_called_by_the_recipes_word() -> None:
    look = KITCHEN.replace("You also see:", "\tA blank paper\nYou also see:")
    w = world(SALT.replace("salt water", "blue paper"), look)
    assert [i.name for i in w.items if i.const == "blank_paper"] == ["paper"]
    assert not mix.is_part(w, "recipe titled instructions to make blue paper", "paper")
    assert not mix.is_part(w, "blue paper", "paper")


def test_both_paths_plan_the_tertiary_paint_and_the_salt_water(planners) -> None:
    studio = world(PAINT3, STUDIO.replace("The large cupboard door is closed. ",
                                          "The large cupboard door is open. In the large "
                                          "cupboard is: a wood cup (containing blue paint)."))
    ours, _ = planners.both(studio.to_problem(studio.needs, {}))
    names = [a.name for a in ours]
    assert names.index("focus") < names.index("mix2-after") and names.count("pour") == 3
    salt = world(SALT, KITCHEN)
    ours, _ = planners.both(salt.to_problem(salt.needs, {}))
    names = [a.name for a in ours]  # the shut jar is opened before its salt is taken
    assert names[-2:] == ["mix2", "focus"] and "fill" in names
    assert names.index("open") < min(i for i, a in enumerate(ours)
                                     if "sodium_chloride" in a.args)


def test_one_real_variation_end_to_end(play) -> None:
    """6-2 train variation 1 played by the agent on the simulator: won in under 10 commands."""
    episode = play("6-2-chemistry-mix-paint-secondary-color/var-1")
    assert episode.success and episode.steps < 10, (episode.error, episode.steps)


def test_a_thing_the_game_twice_did_not_understand_is_no_part_any_more() -> None:
    w = world(SALT, KITCHEN.replace("a glass jar (containing a substance called sodium "
                                    "chloride)", "a substance called sodium chloride"))
    move = Action("move", ("sodium_chloride", "glass_cup", "kitchen"))
    answer = "No known action matches that input."
    assert not w.update(move, "move sodium chloride to glass cup", answer)
    assert ("part-a", ("salt_water", "sodium_chloride")) in init(w)
    assert w.update(move, "move sodium chloride to glass cup", answer)
    assert ("part-a", ("salt_water", "sodium_chloride")) not in init(w)


def test_a_part_the_game_calls_a_liquid_is_poured_from_its_cup() -> None:
    look = KITCHEN.replace("a glass cup (containing nothing)", "a jug (containing nothing), "
                           "a glass cup (containing a substance called soap)")
    w = world(SALT.replace("salt water", "soapy water"), look)
    move = Action("move-from", ("soap", "glass_cup", "jug", "kitchen"))
    w.update(move, "move soap to jug", "You can't pick up a liquid directly. Try pouring it "
             "from one container to another, or dunking empty containers into liquids.")
    assert ("pourable", ("soap",)) in init(w)
