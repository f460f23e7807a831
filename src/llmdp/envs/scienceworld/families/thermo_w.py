"""W of the thermometer family (2-1, 2-2, 2-3): the readings the game printed, the state each
showed, and the decision they allow, if any.

A reading is ``use thermometer on X``'s answer. In 2-3 the name carries the state (``solid
unknown substance C`` stops matching once it melts: "No known action matches", no tick), so a
reading gives the temperature and the state at once. In 2-2 the bare name (``chocolate``) may
match every state, so the state is probed with the other state's name (``liquid chocolate``):
a failed probe says "still the start state" at that tick, and the bare reading follows; a
substance the game names anew in each state (water, ice: knowledge) needs no probe.

Decisions (only certain ones): solid at t > T: the melting point is above T. Liquid at t < T
when first read (before any cooling) or after melting while heated: below T. A liquid cooled
below T decides only where the knowledge says the game freezes its substances (2-2; not 2-3:
the liquid trap). Anything else: keep experimenting (heat a solid, cool a liquid).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache
from typing import TYPE_CHECKING

from llmdp.envs.scienceworld.families.base import shipped_json
from llmdp.envs.scienceworld.items import slug

if TYPE_CHECKING:
    from llmdp.envs.scienceworld.world import ScienceWorldModel

STATES = ("solid", "liquid")
MELT_TASKS = ("2-2", "2-3")


@cache
def knowledge() -> dict:
    """The family's knowledge (data/thermo_knowledge.json: learned from train answers)."""
    return shipped_json("thermo_knowledge.json")


@dataclass
class Reading:
    t: float
    state: str | None  # None: not known at that tick (2-2 bare reading without a probe)
    phase: str


@dataclass
class Thermo:
    """The family's W for one episode."""

    task: str = ""
    subject: str = ""  # the goal constant of the thing / substance
    base: str = ""  # its name without a state word
    default: str = "solid"  # the state it starts in
    threshold: float = 0.0
    state_now: str = "solid"  # the state its current name says
    probed: str | None = None  # the state a failed probe showed at this tick
    readings: list[Reading] = field(default_factory=list)
    phase: str = "first"  # first | heat | cool
    decision: str | None = None  # above | below
    near: bool = False  # waited since the last cooled reading
    since_probe: int = 0
    stuck: str = ""  # why no experiment decides (reported, never guessed)
    ready: bool = False
    fresh: bool = False  # the last step was a reading
    fresh_pair: bool = False  # ... and the one before it too
    noted: bool = False  # the game confirmed the focus on it (renamed since or not)
    vessel: str | None = None  # 2-2 tap water: the vessel it was filled into

    def setup(self, world: ScienceWorldModel) -> Thermo:
        if self.ready:
            return self
        spec = world.task
        self.task, self.ready = spec.task_id, True
        slots = spec.slots
        self.threshold = float(slots.get("threshold", 0))
        name = slots.get("substance") or slots.get("thing", "")
        self.subject = slug(name)
        first, _, rest = name.partition(" ")
        if spec.task_id == "2-3" and first in STATES:
            self.base, self.default = rest, first
        else:
            self.base = name
            self.default = knowledge()["start_state"].get(name, "solid")
        self.state_now = self.default
        return self

    # ----- names -----

    def names(self) -> dict[str, str]:
        """State -> the game's own name of the substance in it, where each state has one
        (water, ice): the name alone then says the state, no probe is needed."""
        return dict(knowledge().get("names", {}).get(self.base, {})) if self.task == "2-2" \
            else {}

    def name_in(self, state: str) -> str:
        if self.task == "2-3":
            return f"{state} {self.base}"
        named = self.names()
        if state in named:
            return named[state]
        return self.base if state == self.default else f"{state} {self.base}"

    def measure_name(self) -> str:
        """The name the next reading is spelled with (a probe in 2-2 when one is due)."""
        if self.task == "2-2" and self.probed is None and not self.names() and self.probe_due():
            return self.name_in(other(self.state_now))
        return self.name_in(self.state_now)

    def probe_due(self) -> bool:
        if not self.readings or self.phase == "cool":
            return True
        last = self.readings[-1].t
        rate = self.rate()
        gap = self.threshold - last if self.phase == "heat" else last - self.threshold
        return gap <= 2.5 * rate or self.since_probe >= 2

    def rate(self) -> float:
        if len(self.readings) < 2:
            return 15.0
        return max(abs(self.readings[-1].t - self.readings[-2].t), 1.0)

    # ----- answers -----

    def no_match(self, command: str) -> None:
        """The game knew no thing of that name: if it was the current name, the state
        changed; if it was a probe of the other state, the state is still the current one."""
        spelled = command.removeprefix("use thermometer on ").strip()
        if spelled == self.name_in(self.state_now):
            self.state_now = other(self.state_now)
        else:
            self.probed = self.state_now

    def reading(self, command: str, t: float) -> None:
        self.fresh_pair, self.fresh = self.fresh, True
        spelled = command.removeprefix("use thermometer on ").strip()
        state = self._state_of(spelled)
        if state is not None:
            self.state_now = state
            self.since_probe = 0
        else:
            self.since_probe += 1
        self.probed = None
        self.near = False
        self.readings.append(Reading(t, state, self.phase))
        self._decide()

    def _state_of(self, spelled: str) -> str | None:
        if self.task == "2-1":
            return None
        for state in STATES:
            if spelled == f"{state} {self.base}" or self.names().get(state) == spelled:
                return state
        return self.probed  # 2-2's bare name: known only after a failed probe this tick

    def _decide(self) -> None:
        last = self.readings[-1]
        t, state, threshold = last.t, last.state, self.threshold
        if self.task == "2-1":
            self.decision = self._side_2_1(t)
            return
        if state is None:
            return
        cooled_ok = knowledge()["cooled_liquid_decides"].get(self.task, False)
        if state == "solid" and t > threshold:
            self.decision = "above"
        elif state == "liquid" and t < threshold and (last.phase != "cool" or cooled_ok):
            self.decision = "below"
        elif self.phase == "first":
            self.phase = "heat" if state == "solid" else "cool"
        elif state == "liquid" and t < threshold:
            self.stuck = f"liquid cooled to {t} < {threshold}: no certain rule (liquid trap)"
        elif state != self._first_state():
            self.stuck = f"{self._first_state()} first, {state} at {t}: the change straddles T"

    def _side_2_1(self, t: float) -> str | None:
        """The side of the reading just taken, if the drift cannot carry it over T by the
        next tick (near T, two readings in a row give the drift)."""
        side = "above" if t > self.threshold else "below" if t < self.threshold else None
        if side is None or abs(t - self.threshold) >= 3:
            return side
        if len(self.readings) < 2 or not self.fresh_pair:
            return None
        drift = t - self.readings[-2].t
        ahead = t + 2 * drift
        return side if (ahead > self.threshold) == (side == "above") and ahead != \
            self.threshold else None

    def exhausted(self) -> bool:
        """Stuck, and the last three readings the same: the experiment levelled off."""
        temps = [r.t for r in self.readings[-3:]]
        return bool(self.stuck) and len(temps) == 3 and len(set(temps)) == 1

    def _first_state(self) -> str | None:
        return next((r.state for r in self.readings if r.state is not None), None)

    def box_slot(self) -> str | None:
        return self.decision


def other(state: str) -> str:
    return "liquid" if state == "solid" else "solid"
