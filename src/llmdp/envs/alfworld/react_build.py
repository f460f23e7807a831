"""Build envs/alfworld/data/react_examples.json: ReAct's two worked examples per task type.

Only TRAIN games are used (json_2.1.1/train), never an evaluation split. Each example is a
real episode: the game's expert walkthrough replayed through the ALFWorld engine, with short
ReAct-style thoughts added. The walkthrough goes straight to the object (its author knew the
scene), while a ReAct agent has to search; so, as in ReAct's own examples, the episode first
visits up to two receptacles that do not hold the object (opening them if closed), chosen at
random from the scene with a fixed seed. Every observation in the file is the engine's text,
and every example is checked to end in a won game.

    llmdp data --env alfworld --rebuild react-examples [--seed 0] [--data DIR] [--out FILE]
"""

from __future__ import annotations

import json
import random
import re

from llmdp.baselines.react_format import THINK_REPLY
from llmdp.envs.alfworld.engine import AlfworldEnv
from llmdp.envs.alfworld.games import Game, list_games, read_game_file, resolve_data_dir
from llmdp.envs.alfworld.observe import NOTHING_HAPPENS, parse_scene
from llmdp.envs.alfworld.react_examples import EXAMPLES_PER_TYPE, TASK_TYPES
from llmdp.envs.alfworld.vocabulary import class_of, openable_types
from llmdp.envs.contract import Step
from llmdp.errors import DataError

#: The command that rebuilds the shipped file, as its "built_by" line says.
BUILT_BY = "llmdp data --env alfworld --rebuild react-examples"
MAX_RECEPTACLES = 30  # smaller scenes keep the two examples, sent with every call, short
MAX_DECOYS = 2
MAX_ATTEMPTS = 6  # resets per game while looking for receptacles that really lack the object

_TAKE = re.compile(r"^take (\w+ \d+) from (\w+ \d+)$")
_MOVE = re.compile(r"^(?:move|put) (\w+ \d+) (?:to|in/on|in|on) (\w+ \d+)$")
_TOOL = re.compile(r"^(clean|heat|cool) (\w+ \d+) with (\w+ \d+)$")
_USE = re.compile(r"^use (\w+ \d+)$")
_AT = re.compile(r"^(?:go to|open|close|examine) (\w+ \d+)$")


def article(word: str) -> str:
    return f"an {word}" if word[0] in "aeiou" else f"a {word}"


def number(name: str) -> str:
    return name.rsplit(" ", 1)[-1]


def acts_where_it_went(walkthrough: list[str]) -> bool:
    """True if every command acts on the receptacle last gone to (no shared-spot quirk)."""
    here = None
    for command in walkthrough:
        if command.startswith("go to "):
            here = command[len("go to "):]
            continue
        for pattern, group in ((_TAKE, 2), (_MOVE, 2), (_TOOL, 3), (_AT, 1)):
            match = pattern.match(command)
            if match and match.group(group) != here:
                return False
    return True


def ranges(receptacles: list[str], scene: tuple[str, ...]) -> str:
    """"cabinet (1-4), fridge (1)": each class once, with how many the scene has."""
    out = []
    for cls in dict.fromkeys(class_of(r) for r in receptacles):
        count = sum(1 for r in scene if class_of(r) == cls)
        out.append(f"{cls} (1)" if count == 1 else f"{cls} (1-{count})")
    return ", ".join(out)


class Thinker:
    """Writes the short thoughts of one example from its task type and the walkthrough."""

    def __init__(self, task_type: str, walkthrough: list[str]) -> None:
        self.task_type = task_type
        takes = [_TAKE.match(c) for c in walkthrough if _TAKE.match(c)]
        moves = [_MOVE.match(c) for c in walkthrough if _MOVE.match(c)]
        tools = [_TOOL.match(c) for c in walkthrough if _TOOL.match(c)]
        uses = [_USE.match(c) for c in walkthrough if _USE.match(c)]
        self.item = class_of(takes[0].group(1))
        self.source = takes[0].group(2)
        self.target = moves[-1].group(2) if moves else None
        self.tool = tools[0].group(3) if tools else None
        self.lamp = uses[0].group(1) if uses else None
        self.takes = 0
        self.moves = 0

    def plan(self) -> str:
        item = article(self.item)
        target = class_of(self.target) if self.target else None
        if self.task_type == "examine":
            return f"To solve the task, I need to find and take {item}, then find and use " \
                   f"{article(class_of(self.lamp))}."
        if self.task_type == "puttwo":
            return f"To solve the task, I need to find and take the first {self.item}, then " \
                   f"move it to {target}, then find and take the second {self.item}, then move " \
                   f"it to {target}."
        middle = ""
        if self.tool:
            middle = f", then {self.task_type} it with {class_of(self.tool)}"
        return f"To solve the task, I need to find and take {item}{middle}, then move it to " \
               f"{target}."

    def search(self, order: list[str], scene: tuple[str, ...]) -> str:
        item = article(self.item)
        return f"First I need to find {item}. {item.capitalize()} is more likely to appear in " \
               f"{ranges(order, scene)}. I can check one by one, starting with {order[0]}."

    def before(self, command: str) -> str | None:
        """A thought to say before sending `command`, if any."""
        take = _TAKE.match(command)
        if take:
            which = "the second " + self.item if self.takes == 1 else article(self.item)
            return f"Now I find {which} ({number(take.group(1))}). Next, I need to take it."
        use = _USE.match(command)
        if use:
            lamp = article(class_of(use.group(1)))
            return f"Now I find {lamp} ({number(use.group(1))}). Next, I need to use it."
        return None

    def after(self, command: str) -> str | None:
        """A thought to say after `command` succeeded, if the episode goes on."""
        take = _TAKE.match(command)
        if take:
            self.takes += 1
            held = f"{'the second ' + self.item if self.takes == 2 else article(self.item)}"
            held += f" ({number(take.group(1))})"
            if self.tool:
                return f"Now I take {held}. Next, I need to go to {self.tool} and " \
                       f"{self.task_type} it."
            if self.task_type == "examine":
                return f"Now I take {held}. Next, I need to find " \
                       f"{article(class_of(self.lamp))} and use it."
            return f"Now I take {held}. Next, I need to move it to {self.target}."
        tool = _TOOL.match(command)
        if tool:
            return f"Now I {tool.group(1)} {article(self.item)} " \
                   f"({number(tool.group(2))}). Next, I need to move it to {self.target}."
        if _MOVE.match(command):
            self.moves += 1
            if self.task_type == "puttwo" and self.moves == 1:
                return f"Now I put the first {self.item} in {self.target}. Next, I need to " \
                       f"find the second {self.item}."
        return None


def mentions(observation: str, cls: str) -> bool:
    return re.search(rf"\b{re.escape(cls)} \d+", observation) is not None


def replay(game: Game, decoys: list[str]) -> tuple[dict | None, str | None]:
    """Play decoys then the walkthrough: (example, None) if won, else (None, the bad decoy)."""
    walkthrough = list(read_game_file(game.path)["walkthrough"])
    thinker = Thinker(game.task_type, walkthrough)
    with AlfworldEnv(game, step_limit=100) as env:
        start = env.reset()
        turns: list[dict] = [{"think": thinker.plan()}]
        scene = parse_scene(start.info["scene"])
        turns.append({"think": thinker.search([*decoys, thinker.source], scene)})

        def act(command: str) -> Step:
            step = env.step(command)
            turns.append({"action": command, "observation": step.observation})
            return step

        for decoy in decoys:
            step = act(f"go to {decoy}")
            if step.observation == NOTHING_HAPPENS or step.done:
                return None, decoy
            if "is closed" in step.observation:
                step = act(f"open {decoy}")
            if mentions(step.observation, thinker.item):
                return None, decoy
        for index, command in enumerate(walkthrough):
            thought = thinker.before(command)
            if thought:
                turns.append({"think": thought})
            step = act(command)
            if step.observation == NOTHING_HAPPENS:
                return None, None
            if step.done:
                won = step.won and index == len(walkthrough) - 1
                break
            thought = thinker.after(command)
            if thought:
                turns.append({"think": thought})
        else:
            won = False
    if not won:
        return None, None
    return {"game": game.name, "scene": start.info["scene"], "task": start.task, "decoys": decoys,
            "turns": turns}, None


def decoy_candidates(game: Game, thinker: Thinker, scene: tuple[str, ...], rng: random.Random
                     ) -> list[str]:
    """Receptacles worth visiting first: not where the object is, nor the target or the tool."""
    avoid = {class_of(r) for r in (thinker.target, thinker.tool) if r}
    avoid.add(class_of(thinker.source))
    pool = [r for r in scene if class_of(r) not in avoid]
    rng.shuffle(pool)
    # One closed receptacle among the decoys shows the model that closed ones must be opened.
    openable = [r for r in pool if class_of(r) in openable_types()]
    others = [r for r in pool if class_of(r) not in openable_types()]
    ordered = []
    while openable or others:
        if openable:
            ordered.append(openable.pop(0))
        if others:
            ordered.append(others.pop(0))
    return ordered


def build_one(game: Game, rng: random.Random) -> dict | None:
    walkthrough = list(read_game_file(game.path)["walkthrough"])
    if not walkthrough or not acts_where_it_went(walkthrough):
        return None
    if not any(_TAKE.match(c) for c in walkthrough):
        return None
    thinker = Thinker(game.task_type, walkthrough)
    with AlfworldEnv(game) as env:
        scene = parse_scene(env.reset().info["scene"])
    if len(scene) > MAX_RECEPTACLES:
        return None
    candidates = decoy_candidates(game, thinker, scene, rng)
    bad: set[str] = set()
    for _ in range(MAX_ATTEMPTS):
        decoys = [c for c in candidates if c not in bad][:MAX_DECOYS]
        example, culprit = replay(game, decoys)
        if example is not None:
            return example
        if culprit is None:
            break
        bad.add(culprit)
    example, _ = replay(game, [])
    return example


def build(data: str | None = None, seed: int = 0) -> tuple[dict, list[str]]:
    """The examples file's content, from the train games of ``data``, and what was chosen."""
    games = list_games("train", data)
    examples: dict[str, list[dict]] = {}
    log: list[str] = []
    for task_type in TASK_TYPES:
        chosen = choose(games, task_type, random.Random(f"{seed}:{task_type}"), log)
        if len(chosen) < EXAMPLES_PER_TYPE:
            raise DataError(f"only {len(chosen)} examples for {task_type} in the train games "
                            f"of {resolve_data_dir(data)}: not enough to rebuild the file")
        examples[task_type] = chosen
    payload = {
        "version": 1,
        "built_by": BUILT_BY,
        "seed": seed,
        "split": "train",
        "think_reply": THINK_REPLY,
        "examples": examples,
    }
    return payload, log


def choose(games: list[Game], task_type: str, rng: random.Random, log: list[str]) -> list[dict]:
    """Up to `EXAMPLES_PER_TYPE` examples of one task type, each in another room and with
    another object class."""
    pool = [g for g in games if g.task_type == task_type]
    rng.shuffle(pool)
    if task_type == "examine":
        # Prefer walkthroughs that take the object before using the lamp: the usual order.
        pool.sort(key=lambda g: _uses_before_take(g))
    chosen: list[dict] = []
    for game in pool:
        if game.split != "train":
            raise DataError(f"{game.name} is no train game: examples come from train only")
        if any(scene_of_name(game.name) == scene_of_name(c["game"]) for c in chosen):
            continue
        if any(game.name.split("-")[1] == c["game"].split("-")[1] for c in chosen):
            continue  # another object class
        example = build_one(game, rng)
        if example is None:
            continue
        chosen.append(example)
        log.append(f"{task_type}: {game.name} ({len(example['turns'])} turns, decoys "
                   f"{example['decoys']})")
        if len(chosen) == EXAMPLES_PER_TYPE:
            break
    return chosen


def to_json(payload: dict) -> str:
    """The file's text, as shipped."""
    return json.dumps(payload, indent=1, ensure_ascii=False) + "\n"


def scene_of_name(name: str) -> str:
    """The room number at the end of the task folder's name."""
    return name.split("/")[1].rsplit("-", 1)[-1]


def _uses_before_take(game: Game) -> bool:
    walkthrough = list(read_game_file(game.path)["walkthrough"])
    uses = [i for i, c in enumerate(walkthrough) if c.startswith("use ")]
    takes = [i for i, c in enumerate(walkthrough) if c.startswith("take ")]
    return bool(uses and takes and uses[0] < takes[0])

