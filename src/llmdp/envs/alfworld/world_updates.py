"""How ALFWorld's answers change W: an accepted action's effects and what each observation shows.

A mixin of `world.WorldState` (it owns the state; this is only the update logic, kept apart so
that each part reads on its own). All names are PDDL constants; ALFWorld's spelling is
converted on the way in.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from llmdp.envs.alfworld.domain import ACTION_NAMES
from llmdp.envs.alfworld.names import to_pddl
from llmdp.envs.alfworld.observe import Kind, Observation
from llmdp.envs.alfworld.vocabulary import class_of
from llmdp.errors import BeliefError
from llmdp.pddl.model import Action
from llmdp.world.base import is_placeholder


class WorldUpdates:
    """The update half of `WorldState` (which defines the attributes used here)."""

    location: str | None
    held: str | None
    at: dict[str, str]
    types: dict[str, str]
    opened: set[str]
    openable: set[str]
    contents_seen: set[str]
    cleaned: set[str]
    heated: set[str]
    cooled: set[str]
    examined: set[tuple[str, str]]
    _spot: dict[str, frozenset[str]]

    if TYPE_CHECKING:  # defined by WorldState

        def here(self) -> frozenset[str]: ...

        def _update_placeholders(self) -> None: ...

    def _failed(self, action: Action) -> bool:
        if action.name != "GotoReceptacle" or self.location is None:
            return False
        target = action.args[0]
        if target in self.here() or target not in self._spot:
            return False
        self._join(self.location, target)
        self.location = target
        return True

    def _effects(self, action: Action) -> None:
        """The domain's effects of a ground action that the game accepted."""
        name, args = action.name, action.args
        if any(is_placeholder(a) for a in args):
            return  # the game knows no such object: nothing it answered can be about it
        if name == "GotoReceptacle":
            self.location = args[0]
        elif name == "OpenReceptacle":
            self.opened.add(args[0])
        elif name == "CloseReceptacle":
            self.opened.discard(args[0])
        elif name == "PickupObjectFromReceptacle":
            self._hold(args[0])
        elif name == "PutObject":
            self._place(args[0], args[1])
        elif name == "CleanObject":
            self.cleaned.add(args[0])
        elif name == "HeatObject":
            self.heated.add(args[0])
            self.cooled.discard(args[0])
        elif name == "CoolObject":
            self.cooled.add(args[0])
            self.heated.discard(args[0])
        elif name == "examineObjectInLight":
            self.examined.add((args[0], args[1]))
        else:
            known = ", ".join(ACTION_NAMES)
            raise BeliefError(f"unknown action {name!r}; plans use the domain's actions: {known}")

    def _observe(self, obs: Observation) -> None:
        kind = obs.kind
        r = to_pddl(obs.receptacle) if obs.receptacle else None
        o = to_pddl(obs.obj) if obs.obj else None
        if r is not None and r not in self._spot:
            # Not a receptacle of the scene (or a receptacle object, "put the apple 1 in the
            # bowl 1"): nothing to anchor a place to.
            r = None
        if kind in (Kind.ARRIVE, Kind.OPEN, Kind.EXAMINE_RECEPTACLE, Kind.CLOSE) and r:
            self._view(obs, r)
        elif kind is Kind.PICKUP and o:
            if r:
                self._arrive_near(r)
            self._register(o)
            self._hold(o)
        elif kind is Kind.PUT and o and r:
            self._arrive_near(r)
            self._register(o)
            self._place(o, r)
        elif kind in (Kind.CLEAN, Kind.HEAT, Kind.COOL) and o:
            self._used_device(kind, o, r)
        elif kind is Kind.INVENTORY and obs.inventory is not None:
            self._inventory(obs.inventory)
        elif kind is Kind.EXAMINE_OBJECT and o and o in self.types:
            # The object's own state is reliable; the listing of a receptacle object
            # ("This is a normal pot 2. In it, you see a pot 1.") is stale game data, so unused.
            if "hot" in obs.states:
                self.heated.add(o)
            if "cool" in obs.states:
                self.cooled.add(o)
            if "clean" in obs.states:
                self.cleaned.add(o)
        elif kind is Kind.LOOK and obs.receptacles:
            spot = [to_pddl(x) for x in obs.receptacles if to_pddl(x) in self._spot]
            for x in spot[1:]:
                self._join(spot[0], x)
            if spot and self.location not in spot:
                self.location = spot[0]
        self._update_placeholders()

    def _view(self, obs: Observation, r: str) -> None:
        """Arriving at, opening, examining or closing receptacle ``r``: where the agent is, the
        door (or its absence), and the full contents when shown."""
        if obs.kind is Kind.ARRIVE:
            self.location = r
        else:
            self._arrive_near(r)
        if obs.opened is True:
            self.opened.add(r)
        elif obs.opened is False:
            self.opened.discard(r)
        if obs.kind is not Kind.CLOSE:
            if obs.opened is None:
                self.openable.discard(r)  # "On the R, ...": R has no door
                self.opened.discard(r)
            else:
                self.openable.add(r)
        if obs.contents is not None:
            self._see(r, tuple(to_pddl(x) for x in obs.contents))

    def _used_device(self, kind: Kind, o: str, r: str | None) -> None:
        """Cleaned, heated or cooled ``o`` (at ``r``, when the game names it)."""
        if r:
            self._arrive_near(r)
        self._register(o)
        if kind is Kind.CLEAN:
            self.cleaned.add(o)
        elif kind is Kind.HEAT:
            self.heated.add(o)
            self.cooled.discard(o)
        else:
            self.cooled.add(o)
            self.heated.discard(o)

    def _inventory(self, names: tuple[str, ...]) -> None:
        held = [to_pddl(x) for x in names]
        for x in held:
            self._register(x)
        if held:
            self._hold(held[0])
        else:
            self.held = None

    def _arrive_near(self, r: str) -> None:
        """An action on ``r`` worked, so ``r`` is at the agent's spot (the game allows no other)."""
        if r not in self._spot:
            return
        if self.location is None:
            self.location = r
        elif r not in self.here():
            self._join(self.location, r)

    def _join(self, a: str, b: str) -> None:
        group = self._spot[a] | self._spot[b]
        for r in group:
            self._spot[r] = group

    def _register(self, o: str) -> None:
        self.types.setdefault(o, class_of(o))

    def _hold(self, o: str) -> None:
        self._register(o)
        self.at.pop(o, None)
        self.held = o

    def _place(self, o: str, r: str) -> None:
        self._register(o)
        if self.held == o:
            self.held = None
        self.at[o] = r

    def _see(self, r: str, contents: tuple[str, ...]) -> None:
        """The full contents of ``r``: those objects are there and nowhere else; no other is."""
        self.contents_seen.add(r)
        for o, where in list(self.at.items()):
            if where == r and o not in contents:
                del self.at[o]  # only the agent moves things; keep W consistent with what is seen
        for o in contents:
            self._register(o)
            if self.held == o:
                self.held = None
            self.at[o] = r

