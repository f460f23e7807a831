"""Build envs/scienceworld/data/react_examples.json: ReAct's worked examples for ScienceWorld.

One example per topic: a short TRAIN variation of one of its tasks, played by the simulator's
gold path through the real game (default protocol, no simplifications) until it is won, every
observation the game's text, with a few thoughts where a player would think. As ReAct's
ALFWorld prompts come from train expert trajectories, the gold path is used only here, never by
an agent and never on dev or test variations. Each example serves its topic's tasks; topic 10
(Mendelian genetics, gold paths of ~145 steps that cannot win within 100 commands) gets topic
5's grow-fruit example (planting, watering, pollinating with bees). 1-x's heat transfer varies
between JVMs, so a rebuild may differ by a few steps; each thought is placed before the first
command that starts with its anchor, and a thought that finds none is an error.

    llmdp data --env scienceworld --rebuild react-examples [--out FILE]
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass

from llmdp.envs.scienceworld import ENVIRONMENT
from llmdp.envs.scienceworld.games import BY_ID, TASKS, Variation, to_game
from llmdp.errors import ConfigError, DataError

#: The command that rebuilds the shipped file, as its "built_by" line says.
BUILT_BY = "llmdp data --env scienceworld --rebuild react-examples"


@dataclass(frozen=True)
class Spec:
    """One example: a train variation, the tasks it serves, and its thoughts as (anchor,
    thought): before the first command starting with the anchor ("" = before the first one)."""

    task: str
    variation: int
    serves: tuple[str, ...]
    thoughts: tuple[tuple[str, str], ...]


def _topic(*topics: str) -> tuple[str, ...]:
    return tuple(t.id for t in TASKS if t.topic in topics)


SPECS = (
    Spec("1-2", 4, _topic("1"), (
        ("", "To melt the ice I must find it first. Ice is kept cold, so I look in the "
             "kitchen's freezer. A metal pot and the stove can heat it, and a thermometer "
             "tells me how warm it is."),
        ("focus on", "Here is the ice, in the freezer. It is the substance the task names, so "
                     "I focus on it, then heat it in the metal pot on the stove."),
        ("activate stove", "The ice is in the metal pot on the stove. I turn the stove on and "
                           "watch the ice until it changes state."))),
    Spec("2-2", 4, _topic("2"), (
        ("", "I need the thermometer and the gallium, both around the kitchen. I focus on the "
             "thermometer first, then on the gallium; then I heat the gallium and measure it "
             "until it melts."),
        ("move gallium", "To find where it melts I heat the gallium: in the metal pot from "
                         "the cupboard, on the stove."),
        ("focus on purple box", "The gallium is liquid now, at a temperature far below 200.0 "
                                "degrees celsius: it melts below 200.0, so the answer is the "
                                "purple box."))),
    Spec("3-3", 5, _topic("3"), (
        ("", "I focus on the aluminum foil first. Then I test it in a circuit: the battery, "
             "wires, a light bulb and the foil in one loop. If the bulb lights, the foil "
             "conducts electricity."),
        ("move aluminum foil", "The green light bulb is on: the current flows through the "
                               "aluminum foil, so it is electrically conductive and goes in "
                               "the red box."))),
    Spec("4-1", 3, _topic("4"), (
        ("", "I need a living thing: an animal, a plant, or their eggs. First I look around."),
        ("focus on", "An egg hatches into an animal, so each egg here is a living thing. I "
                     "focus on one, then take it to the orange box in the kitchen."))),
    Spec("5-2", 0, (*_topic("5"), *_topic("10")), (
        ("", "Apples grow on apple trees, and their flowers must be pollinated, so I plant "
             "several apple seeds. The seeds are in the kitchen; the flower pots are in the "
             "greenhouse."),
        ("activate sink", "The seeds are in the pots. Plants need water: I fill the jug at "
                          "the sink, water every pot, and wait for them to grow, watering "
                          "again now and then."),
        ("close door", "The trees are grown. Bees pollinate flowers: I close the doors so "
                       "the bees stay in the greenhouse, and open the bee hive."),
        ("focus on", "Apples have grown on the trees: I focus on one."))),
    Spec("6-1", 2, _topic("6"), (
        ("", "To make mixed nuts I need its recipe and a container to mix in. I take the "
             "metal pot from the cupboard and read the recipe."),
        ("pick up peanut", "The recipe wants peanut, almond and cashew mixed. I put each in "
                           "the metal pot, then mix the pot."))),
    Spec("7-3", 3, _topic("7"), (
        ("", "The animals here are a baby beaver, a baby mouse and a parrot egg. A parrot "
             "lives for decades, a beaver for about twenty years, a mouse for a year or two. "
             "So I focus on the parrot egg first, then on the baby mouse."),)),
    Spec("8-2", 3, _topic("8"), (
        ("", "The banana plants are outside. A plant grows from seed to seedling to adult to "
             "reproducing: I focus on one plant in each stage, the earliest first."),)),
    Spec("9-1", 0, _topic("9"), (
        ("", "I time the wood block sliding down each inclined plane with the stopwatch. On "
             "the shallower plane it slides slower, so it takes longer."),
        ("focus on", "The block took longer on plane B than on plane C, so plane B has the "
                     "shallowest angle."))),
)


def build(spec: Spec) -> dict:
    """One example: the variation played by its gold path until won, with the thoughts."""
    task = BY_ID[spec.task]
    if spec.variation not in task.fold("train"):
        raise ConfigError(f"the {task.id} example must come from a train variation "
                          f"({task.fold('train').start}-{task.fold('train').stop - 1}), not "
                          f"{spec.variation}")
    game = to_game(Variation(task, spec.variation))
    env = ENVIRONMENT.make(game)
    try:
        gold = env.walkthrough
        start = env.reset()
        turns = _play(env, gold, list(spec.thoughts), game.name)
    finally:
        env.close()
    return {"game": f"train/{game.name}", "tasks": list(spec.serves),
            "opening": ENVIRONMENT.react_opening(start), "turns": turns}


def _play(env, gold: Sequence[str], thoughts: list[tuple[str, str]], name: str) -> list:
    turns: list[tuple[str, str, str]] = []
    won = False
    for command in gold:
        while thoughts and command.startswith(thoughts[0][0]):
            turns.append(("think", thoughts.pop(0)[1], ""))
        step = env.step(command)
        turns.append(("act", command, step.observation))
        if step.done:
            won = step.won
            break
    if not won:
        raise DataError(f"the gold path of {name} did not win: not an example")
    if thoughts:
        raise DataError(f"the gold path of {name} has no command starting with "
                        f"{thoughts[0][0]!r} before it won: its thought has no place")
    return turns


def build_file(specs: Sequence[Spec] = SPECS) -> dict:
    """The examples file's content: one example per spec; every task served."""
    served = {task for spec in specs for task in spec.serves}
    missing = [t.id for t in TASKS if t.id not in served]
    if missing:
        raise ConfigError(f"no ReAct example serves task {', '.join(missing)}")
    return {"built_by": BUILT_BY, "examples": [build(spec) for spec in specs]}


def to_json(payload: dict) -> str:
    """The file's text, as shipped."""
    return json.dumps(payload, indent=1) + "\n"
