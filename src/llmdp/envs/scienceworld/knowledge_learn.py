"""Learn what the find tasks (4-1 ... 4-4) need to know offline, from the game's answers only.

For one train variation of a find task the learner walks the house as a player would (every
room, every door opened, every closed container opened) and notes each thing a ``look around``
printed, with the commands that lead back to where it was seen. Then, for each thing whose
category is not known yet, it loads the variation afresh, replays those commands and sends
``focus on <thing>``: the score going up says the thing is of the task's category (4-1 living,
4-2 non-living, 4-3 plant, 4-4 animal), the score dropping to -100 says it is not, an unchanged
score says the game ignores that focus (the agent). Nothing else is read: no object tree, no
gold path, no goal-progress text.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass

from llmdp.envs.scienceworld.knowledge import base_name
from llmdp.envs.scienceworld.observe import ambiguity_options, parse_room

#: The find tasks: id -> (simulator name, the category a right focus proves).
FIND_TASKS = {"4-1": ("find-living-thing", "living"), "4-2": ("find-non-living-thing",
              "non-living"), "4-3": ("find-plant", "plant"), "4-4": ("find-animal", "animal")}
MAX_EXPLORE_STEPS = 400  # a variation's walk never needs this many commands
MAX_REFERENTS = 12  # the game's own referents tried for a name it does not take
_STAGE_TAIL = re.compile(r"^(?P<name>.+?) in the (?P<stage>[\w -]+?) stage\b.*$")
_OPTION = re.compile(r"^(?P<verb>\w+(?: \w+)?) (?P<name>.+?)(?: \((?:in|on) .+\))?$")


@dataclass(frozen=True)
class Sighting:
    """One thing a room description printed, and how to get back to it after a fresh load."""

    name: str  # as printed, the life stage clause cut off ("pea plant", "baby wolf")
    stage: str | None  # "adult" for "apple tree in the adult stage"
    room: str
    depth: int  # 0: in the room; 1: in or on something there; ...
    route: tuple[str, ...]  # the commands from the start that make it visible
    moves: int = 0  # the game's move count when it was seen (things age: eggs hatch)


@dataclass(frozen=True)
class Probe:
    """The game's answer to one ``focus on`` after a fresh load."""

    name: str
    task_id: str
    variation: int
    before: int  # the score (0-100) just before the focus
    after: int  # the score just after it
    answer: str  # what the game printed
    command: str = ""  # the focus sent, when not ``focus on <name>``

    @property
    def outcome(self) -> str:
        """right (score up), wrong (score below zero), ignored (unchanged) or unmatched."""
        if self.after < 0:
            return "wrong"
        if self.after > self.before:
            return "right"
        return "ignored" if self.answer.startswith("You focus on") else "unmatched"


def printed_name(name: str, stage: str | None) -> tuple[str, str | None]:
    """A parsed name with any ``in the X stage ...`` tail cut off (the parser keeps it when
    more follows, as in ``pea plant in the adult stage with a tall height``)."""
    match = _STAGE_TAIL.match(name)
    if match:
        return match["name"].strip(), stage or match["stage"]
    return name, stage


class Player:
    """One variation in the simulator: commands sent, answers and scores read."""

    def __init__(self, sim: object, task_id: str, variation: int) -> None:
        self.sim = sim
        self.task = FIND_TASKS[task_id][0]
        self.task_id, self.variation = task_id, variation
        self.steps = 0

    def load(self) -> None:
        self.sim.load(self.task, self.variation, "", False)  # type: ignore[attr-defined]

    def step(self, command: str) -> str:
        self.steps += 1
        return str(self.sim.call("step", command)).strip()  # type: ignore[attr-defined]

    def score(self) -> int:
        return round(100 * float(self.sim.call("getScore")))  # type: ignore[attr-defined]

    def moves(self) -> int:
        return int(self.sim.call("getNumMoves"))  # type: ignore[attr-defined]

    def look(self) -> str:
        return str(self.sim.call("freeActionLook")).strip()  # type: ignore[attr-defined]


def _open_all(player: Player, route: list[str]) -> None:
    """Open every closed thing the room shows (each instance, through the prompt)."""
    tried: set[str] = set()
    for _ in range(30):
        room = parse_room(player.look())
        closed = [t.name for t, _ in room.walk() if t.is_open is False] if room else []
        todo = [name for name in closed if name not in tried]
        if not todo:
            return
        name = todo[0]
        tried.add(name)
        answer = player.step(f"open {name}")
        route.append(f"open {name}")
        options = ambiguity_options(answer)
        if options:  # several of that name: open each, asking again for every one
            player.step("0")
            route.append("0")
            for number in sorted(options)[1:]:
                for command in (f"open {name}", str(number)):
                    player.step(command)
                    route.append(command)


def explore(player: Player) -> list[Sighting]:
    """Every thing seen in every room reachable from the start, depth first."""
    player.load()
    sightings: list[Sighting] = []
    visited: set[str] = set()

    def visit(route: list[str]) -> None:
        room = parse_room(player.look())
        if room is None or room.name in visited or player.steps > MAX_EXPLORE_STEPS:
            return
        visited.add(room.name)
        here = list(route)
        _open_all(player, here)
        seen = parse_room(player.look()) or room
        for thing, depth in seen.walk():
            name, stage = printed_name(thing.name, thing.stage)
            sightings.append(Sighting(name, stage, seen.name, depth, tuple(here),
                                      player.moves()))
        for door, is_open in seen.doors.items():
            if door in visited:
                continue
            if not is_open:
                player.step(f"open door to {door}")
            player.step(f"go to {door}")
            # the route opens the door even if it was open here: a fresh load has it closed
            visit([*route, f"open door to {door}", f"go to {door}"])
            now = parse_room(player.look())
            if now is not None and now.name != seen.name:
                player.step(f"go to {seen.name}")

    visit([])
    return sightings


def _choose(options: dict[int, str], name: str) -> int | None:
    """The prompt's first option that names exactly ``name`` (all alike), else None."""
    for number in sorted(options):
        match = _OPTION.match(options[number])
        if match and match["name"] == name:
            return number
    return None


def _replay(player: Player, sighting: Sighting, same_time: bool) -> int:
    """Load afresh, walk the route (then wait until as many moves passed as when the thing
    was seen, if ``same_time``); the score then."""
    player.load()
    for command in sighting.route:
        player.step(command)
    while same_time and sighting.moves - player.moves() >= 2:  # wait: 11 moves, wait1: 2
        player.step("wait" if sighting.moves - player.moves() >= 11 else "wait1")
    player.step("look around")  # free; a load leaves the last game's score until a step
    return player.score()


def _focus(player: Player, name: str) -> str:
    answer = player.step(f"focus on {name}")
    options = ambiguity_options(answer)
    if options:
        number = _choose(options, name)
        answer = player.step(str(number)) if number is not None else player.step("")
    return answer.splitlines()[0][:120] if answer else ""


def _referents(player: Player, printed: set[str]) -> list[str]:
    """The game's own focus referents here that are no printed name (``dove`` for a
    ``hatchling dove``): the valid commands the game lists."""
    found = []
    for command in player.sim.valid_actions():  # type: ignore[attr-defined]
        name = command[len("focus on "):] if command.startswith("focus on ") else ""
        if name and name not in printed and not any(
                word in f" {name} " for word in (" in ", " door ", " containing ")):
            found.append(name)
    return found[:MAX_REFERENTS]


def probe(player: Player, sighting: Sighting, printed: set[str] = frozenset()) -> Probe:
    """``focus on`` the thing after a fresh load and the replayed route; the game's answer.
    A name the game does not take is asked again at the same move count, then through the
    base name and the game's own referents, taking the one whose answer names the thing."""
    before = _replay(player, sighting, False)
    answer = _focus(player, sighting.name)
    result = Probe(sighting.name, player.task_id, player.variation, before, player.score(),
                   answer)
    if result.outcome != "unmatched":
        return result
    before = _replay(player, sighting, True)
    loose = _referents(player, printed) if sighting.depth == 0 else []
    candidates = [sighting.name, base_name(sighting.name), *loose]
    for command in dict.fromkeys(candidates):
        before = _replay(player, sighting, True)
        answer = _focus(player, command)
        said = answer.startswith(f"You focus on the {sighting.name}.")
        if said or (command == sighting.name and answer.startswith("You focus on")):
            return Probe(sighting.name, player.task_id, player.variation, before,
                         player.score(), answer, "" if command == sighting.name else command)
    return result


def learn(sim: object, plan: Iterable[tuple[str, int]], *, repeats: int = 1,
          log: Callable[[str], None] = lambda line: None
          ) -> tuple[list[Probe], list[tuple[str, int, Sighting]]]:
    """Play each (task id, variation) of ``plan``: explore, then probe each thing seen whose
    category for that task was asked fewer than ``repeats`` times. Returns the probes and
    every sighting (task id, variation, sighting)."""
    probes: list[Probe] = []
    sightings: list[tuple[str, int, Sighting]] = []
    decided: dict[tuple[str, str], int] = {}
    for task_id, variation in plan:
        player = Player(sim, task_id, variation)
        seen = explore(player)
        sightings.extend((task_id, variation, s) for s in seen)
        tried: set[str] = set()
        for sighting in seen:
            key = (task_id, sighting.name)
            if sighting.name in tried or decided.get(key, 0) >= repeats:
                continue
            tried.add(sighting.name)
            probes.append(probe(player, sighting, {s.name for s in seen}))
            decided[key] = decided.get(key, 0) + 1  # unmatched too: its spelling will not do
        log(f"{task_id} var {variation}: {len(seen)} things seen, {len(tried)} probed, "
            f"{player.steps} commands")
    return probes, sightings
