"""Topic 9, inclined planes: which of two planes is steepest / shallowest (9-1), has the most /
least friction (9-2 named surfaces, 9-3 unknown materials). No stopwatch: the block is moved to
a plane, the same fixed wait follows (``wait``), and ``look at <plane>`` prints how far down it
slid ("approximately 56% down the plane", "at the top" 0, "at the bottom" 100). Each plane is
measured the same way; the one further down is faster: steeper, or less friction (a block
slides at a constant speed on every train plane, so equal elapsed ticks compare speeds).

The plan: put the block on one plane (``place-block``), wait (``roll``), read it (``read``),
the same on the other, then focus the answer (``focus-plane``). A reading is optimistic in the
plan: before the decision both planes may be the answer (the plan walks to either: they stand
in the same room), and only W's readings (`Incline`) make one the answer: the focus rule. Two
equal readings decide nothing: both are measured again with a longer (or, near the bottom, a
finer) protocol; equal again, no plane is the answer and no plan focuses anything (the
episode ends unanswered: a guess could be -100).

Knowledge (``data/incline.json``, from train answers): the planes and the block stand in the
workshop; the block is a wood block, a steel block or a brick.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.domain_core import DomainPart
from llmdp.envs.scienceworld.families.base import Family, shipped_json
from llmdp.envs.scienceworld.items import slug
from llmdp.envs.scienceworld.observe import Kind, kind_of
from llmdp.pddl.strips import Schema, lits

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.problem import Builder
    from llmdp.envs.scienceworld.world import ScienceWorldModel
    from llmdp.pddl.model import Action

NAME = "incline"
TASKS = ("9-1", "9-2", "9-3")
T, R = "thing", "room"
#: the faster plane (further down) is the answer of these words; the slower of the others
FAST_WORDS = ("steepest", "least")
_DOWN = re.compile(r"approximately (?P<pct>\d+)% down the plane|at the (?P<end>top|bottom) "
                   r"of the plane")
MAX_LEVEL = 1  # measurements after the first: one more (longer or finer), then no answer

SIGNATURES = {
    "ip-plane": (T,), "ip-other": (T, T), "ip-block-in": (R,), "ip-holding": (),
    "ip-on": (T,), "ip-rolled": (T,), "ip-measured": (T,), "ip-answer": (T,), "ip-done": (),
}


def _schemas() -> tuple[Schema, ...]:
    here = ("at ?r", "in-room ?p ?r")
    p, r = ("?p", T), ("?r", R)
    return (
        # the block onto a plane: from the floor or from the other plane (it starts at the top)
        Schema("place-block", (p, r),
               lits(*here, "ip-plane ?p", "ip-block-in ?r", "not ip-holding",
                    "not ip-measured ?p"), add=lits("ip-on ?p", "ip-holding")),
        Schema("roll", (p, r), lits(*here, "ip-on ?p", "not ip-rolled ?p"),
               add=lits("ip-rolled ?p")),
        Schema("read", (p, r), lits(*here, "ip-on ?p", "ip-rolled ?p"),
               add=lits("ip-measured ?p"), delete=lits("ip-on ?p", "ip-rolled ?p",
                                                        "ip-holding")),
        Schema("focus-plane", (p, ("?q", T), r),
               lits(*here, "ip-answer ?p", "ip-other ?p ?q", "ip-measured ?p",
                    "ip-measured ?q"), add=lits("ip-done", "focused ?p")),
    )


PART = DomainPart(SIGNATURES, _schemas(), goal_predicates=("ip-plane", "ip-done"))


def knowledge() -> dict:
    return shipped_json("incline.json", "llmdp-scienceworld-incline-knowledge")


def plane_name(task_id: str, surface: str) -> str:
    """The game's name of a plane the task sentence names by its letter or surface."""
    if task_id == "9-1":
        return f"inclined plane {surface}"
    return f"inclined plane with a {surface} surface"


def planes(world: ScienceWorldModel) -> tuple[str, str]:
    slots = world.task.slots
    return tuple(slug(plane_name(world.task.task_id, slots[s]))  # type: ignore[return-value]
                 for s in ("plane_a", "plane_b"))


def _writer(task_id: str):
    def write(slots: dict[str, str]) -> str:
        a, b = (slug(plane_name(task_id, slots[s])) for s in ("plane_a", "plane_b"))
        return f"(:goal (and (ip-plane {a}) (ip-plane {b}) (ip-done)))"
    return write


@dataclass
class Incline:
    """W of one episode: the block, where it is, the readings of the current protocol."""

    block: str | None = None  # the block's name ("wood block", "brick")
    block_room: str | None = None
    on: str | None = None  # the plane (goal constant) the block was last put on
    rolled: int = 0  # protocol commands sent since it was put there
    holding: bool = False  # put on a plane and not read yet
    level: int = 0
    protocol: list[str] = field(default_factory=lambda: ["wait"])
    readings: dict[str, int] = field(default_factory=dict)  # plane -> % at this protocol
    history: list[tuple[int, dict[str, int]]] = field(default_factory=list)
    answer: str | None = None
    stuck: bool = False  # equal readings at every protocol: no answer

    def decide(self, which: str) -> None:
        """Both planes read at the same protocol: the answer, or a new protocol."""
        (a, ra), (b, rb) = self.readings.items()
        if ra != rb:
            fast, slow = (a, b) if ra > rb else (b, a)
            self.answer = fast if which in FAST_WORDS else slow
            return
        self.history.append((self.level, dict(self.readings)))
        self.readings = {}
        self.level += 1
        if self.level > MAX_LEVEL:
            self.stuck = True
            return
        self.protocol = finer_protocol(ra)


def finer_protocol(pct: int) -> list[str]:
    """The commands after the move of a second measurement, when both planes read ``pct``
    after one ``wait`` (12 ticks with the move and the read): twice as long while that stays
    off the bottom, else ``wait1`` ticks up to about 93% of the way (both at the bottom: 6)."""
    if pct < 45:
        return ["wait", "wait"]
    if pct >= 100:
        return ["wait1"] * 5
    return ["wait"] + ["wait1"] * max(1, round(12 * 93 / pct) - 12)


def state(world: ScienceWorldModel) -> Incline:
    return world.state[NAME]


def active(world: ScienceWorldModel) -> bool:
    return world.task.task_id in TASKS


def _spell(world: ScienceWorldModel, const: str) -> str:
    item = world.items.get(const)
    return item.name if item is not None else const.replace("_", " ")


def _plane_const(world: ScienceWorldModel, const: str) -> str:
    """The goal constant of a plane a plan step names."""
    return next((p for p in planes(world) if world.goal_name(p) == const or p == const), const)


def facts(b: Builder, world: ScienceWorldModel) -> None:
    if not active(world):
        return
    w = state(world)
    a, c = (world.goal_name(p) for p in planes(world))
    for p, q in ((a, c), (c, a)):
        b.add("ip-plane", p)
        b.add("ip-other", p, q)
    _block_rooms(b, world, w, (a, c))
    names = dict(zip(planes(world), (a, c), strict=True))
    if w.holding and w.on in names:
        b.add("ip-holding")
        b.add("ip-on", names[w.on])
        if w.rolled >= len(w.protocol):
            b.add("ip-rolled", names[w.on])
    if w.answer is not None:
        b.add("ip-measured", a)
        b.add("ip-measured", c)
        b.add("ip-answer", names[w.answer])
        return
    for plane in w.readings:
        b.add("ip-measured", names[plane])
    if not w.stuck:
        b.add("ip-answer", a)
        b.add("ip-answer", c)


def _block_rooms(b: Builder, world: ScienceWorldModel, w: Incline,
                 shown: tuple[str, str]) -> None:
    """The block's room: where it was seen; before, where the planes are (seen or sampled):
    it stood beside them in every train variation."""
    if w.block_room is not None:
        b.add("ip-block-in", slug(w.block_room))
        return
    for atom in list(b.atoms):
        if atom.predicate in ("in-room", "hidden-in-room") and atom.args[0] in shown:
            b.add("ip-block-in", atom.args[1])


def told(world: ScienceWorldModel) -> None:
    """The block, as soon as a look shows it (a look no longer lists it once it is on a
    plane: W keeps it)."""
    if not active(world):
        return
    w = state(world)
    names = set(knowledge()["blocks"])
    for item in world.items:
        if item.name in names and item.room is not None:
            w.block, w.block_room = item.name, item.room


def reading(text: str) -> int | None:
    """How far down its plane the block is, in percent, from a look at the plane."""
    match = _DOWN.search(text)
    if match is None:
        return None
    if match["end"]:
        return 0 if match["end"] == "top" else 100
    return int(match["pct"])


def observe(world: ScienceWorldModel, action: Action, command: str, text: str) -> bool:
    if not active(world):
        return False
    w = state(world)
    kind = kind_of(text.strip())
    if action.name == "place-block":
        if kind is not Kind.MOVED:
            return False
        w.on, w.rolled, w.holding = _plane_const(world, action.args[0]), 0, True
        return False
    if action.name == "roll" and kind is Kind.WAITED and w.holding:
        w.rolled += 1
        return w.rolled < len(w.protocol)  # more of the protocol: replan to send it
    if action.name == "read" and w.holding:
        value = reading(text)
        plane = _plane_const(world, action.args[0])
        w.holding = False
        if value is not None and plane == w.on and w.rolled >= len(w.protocol):
            w.readings[plane] = value
            if len(w.readings) == 2:
                w.decide(world.task.slots.get("which", ""))
        return True
    return False


def _place(world: ScienceWorldModel, action: Action) -> str:
    block = state(world).block or "block"
    return f"move {block} to {_spell(world, action.args[0])}"


def _roll(world: ScienceWorldModel, action: Action) -> str:
    w = state(world)
    return w.protocol[min(w.rolled, len(w.protocol) - 1)]


SPELLINGS = {
    "place-block": _place,
    "roll": _roll,
    "read": lambda world, action: f"look at {_spell(world, action.args[0])}",
    "focus-plane": lambda world, action: f"focus on {_spell(world, action.args[0])}",
}


def room_hints(world: ScienceWorldModel) -> dict[str, str]:
    if not active(world):
        return {}
    room = slug(knowledge()["room"])
    return {p: room for p in planes(world)}


def known_slots(task_id: str, slots: Mapping[str, str]) -> dict[str, str]:
    """The room of the planes, which the sentence leaves unsaid (a teleport reaches it
    before any door to it is seen)."""
    return {"room": knowledge()["room"]} if task_id in TASKS else {}


FAMILY = Family(NAME, part=PART, goals={task: _writer(task) for task in TASKS}, facts=facts,
                observe=observe, spellings=SPELLINGS, room_hints=room_hints, told=told,
                known_slots=known_slots, start_state=Incline)
