"""W and B of the paper (section 4.6): what the agent knows, and where unseen objects may still be.

W: the receptacles of the scene with their intrinsic attributes (openable by class until a view
shows whether the receptacle has a door: some cabinets and drawers have none), where the agent is
(and which receptacles share that spot), what it holds, what was cleaned/heated/cooled/examined,
what is open, every object seen and where, and which receptacles had their full contents seen.
B: for each item the goal needs that has not been seen in enough copies, a placeholder object
(``mug_h1``) with the receptacles where it may still be. Only hard facts narrow B: a receptacle
whose full contents were seen cannot hide an unseen object, since the game lists everything in
or on it (objects inside a receptacle object are listed too) and only the agent changes the
world.

All names here are PDDL constants (``cabinet_2``); ALFWorld's spelling is converted on the way in.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Protocol

from llmdp.errors import LLMDPError
from llmdp.pddl import vocabulary
from llmdp.pddl.domain import ACTION_NAMES
from llmdp.pddl.model import Action, Atom, Problem
from llmdp.world.names import to_pddl
from llmdp.world.observe import Kind, Observation, parse_observation, parse_scene

PLACEHOLDER_MARK = "_h"


class BeliefError(LLMDPError):
    """W or B was asked something that cannot fit them (a bad sample, an unknown action)."""


class GoalLike(Protocol):
    """What the world state needs of a goal (``llmdp.pddl.goal.Goal``)."""

    formula: object

    def required_items(self) -> dict[str, int]: ...


def _parsed(observation: str | Observation) -> Observation:
    return observation if isinstance(observation, Observation) else parse_observation(observation)


def is_placeholder(constant: str) -> bool:
    """Whether a PDDL constant names a hypothetical object (``mug_h1``), not a seen one."""
    head, sep, tail = constant.rpartition(PLACEHOLDER_MARK)
    return bool(head) and bool(sep) and tail.isdigit()


class WorldState:
    """W and B for one episode; `apply` updates them after each action and observation."""

    def __init__(self, receptacles: Iterable[str], needs: Mapping[str, int]) -> None:
        self.receptacles: tuple[str, ...] = tuple(dict.fromkeys(to_pddl(r) for r in receptacles))
        if not self.receptacles:
            raise BeliefError("a world state needs the scene's receptacles; none were given")
        receptacle_classes = {vocabulary.class_of(r) for r in self.receptacles}
        receptacle_classes |= vocabulary.receptacle_types()
        # Receptacle classes in a goal are places the scene already lists, not objects to find.
        self.needs: dict[str, int] = {
            c: int(n) for c, n in needs.items() if n > 0 and c not in receptacle_classes
        }
        self.types: dict[str, str] = {r: vocabulary.class_of(r) for r in self.receptacles}
        # Openable by class until a view tells: "On the R, ..." is how the game shows a receptacle
        # without a door (a fifth of cabinets and drawers), "The R is open/closed" one with.
        openable = vocabulary.openable_types()
        self.openable: set[str] = {r for r in self.receptacles if self.types[r] in openable}
        self.location: str | None = None
        self.held: str | None = None
        self.at: dict[str, str] = {}  # seen object -> the receptacle it is in or on
        self.opened: set[str] = set()
        self.contents_seen: set[str] = set()
        self.cleaned: set[str] = set()
        self.heated: set[str] = set()
        self.cooled: set[str] = set()
        self.examined: set[tuple[str, str]] = set()
        self._spot: dict[str, frozenset[str]] = {r: frozenset({r}) for r in self.receptacles}
        self.placeholders: dict[str, str] = {}  # placeholder -> class
        self._update_placeholders()

    @classmethod
    def from_scene(cls, scene: str | Iterable[str], goal: GoalLike) -> WorldState:
        """W and B at the start: the scene's receptacles (text or names) and the goal's items."""
        receptacles = parse_scene(scene) if isinstance(scene, str) else tuple(scene)
        return cls(receptacles, goal.required_items())

    # ----- queries -----

    def spot(self, receptacle: str) -> frozenset[str]:
        """The receptacles known to share ``receptacle``'s spot (itself included)."""
        return self._spot.get(receptacle, frozenset({receptacle}))

    def here(self) -> frozenset[str]:
        """The receptacles the agent can act on now (none before its first move)."""
        return self.spot(self.location) if self.location else frozenset()

    def candidates(self) -> frozenset[str]:
        """Receptacles that may hide an unseen object: those whose contents were never seen."""
        return frozenset(r for r in self.receptacles if r not in self.contents_seen)

    def should_examine(self, receptacle: str) -> bool:
        """Whether "examine R" would show something new: R is here, unseen, and not shut.

        The agent needs this after "go to R" answered "Nothing happens." (R shares the spot it
        stands at, so the game shows nothing on the way in): a plan cannot act on unseen contents.
        """
        r = to_pddl(receptacle)
        closed = r in self.openable and r not in self.opened
        return r in self.here() and r not in self.contents_seen and not closed

    def beliefs(self) -> dict[str, frozenset[str]]:
        """Placeholder -> receptacles where it may be (empty: it can be nowhere left to look)."""
        where = self.candidates()
        return {p: where for p in self.placeholders}

    def objects(self) -> tuple[tuple[str, str], ...]:
        """(constant, type) of what a plan may use: receptacles, goal items, held, placeholders.

        Seen objects of classes the goal does not name cannot help reach it, so they stay out of
        the problem (fewer ground actions for the planner); the held object stays in, since it
        fills the agent's hand.
        """
        items = [o for o in self.at if self.types[o] in self.needs]
        if self.held is not None:
            items.append(self.held)
        if self.candidates():
            # A placeholder with nowhere left to be cannot enter a problem (the goal then has no
            # plan, which is the truth: the needed object is nowhere the agent can look).
            items += list(self.placeholders)
        chosen = {o: self.types.get(o) or self.placeholders[o] for o in (*self.receptacles, *items)}
        return tuple(sorted(chosen.items()))

    def facts(self, sample: Mapping[str, str]) -> frozenset[Atom]:
        """Init atoms of W plus ``sample``'s receptacle for each placeholder (domain predicates).

        ``sample`` must place every placeholder that has candidates, each in one of them.
        """
        beliefs = {p: where for p, where in self.beliefs().items() if where}
        missing = [p for p in beliefs if p not in sample]
        extra = [p for p in sample if p not in beliefs]
        if missing or extra:
            raise BeliefError(
                f"a belief sample must place exactly the placeholders {sorted(beliefs)}; "
                f"missing {missing}, unknown {extra}"
            )
        for p, r in sample.items():
            if r not in beliefs[p]:
                raise BeliefError(
                    f"sample puts {p} in {r}, which is not among its candidates "
                    f"{sorted(beliefs[p])}; sample from WorldState.beliefs()"
                )
        objects = dict(self.objects())
        atoms: set[Atom] = set()
        special = {"sinkbasin": "isSink", "microwave": "isMicrowave", "fridge": "isFridge"}
        for r in self.receptacles:
            cls = self.types[r]
            atoms.add(Atom("isReceptacle", (r,)))
            if r in self.openable:
                atoms.add(Atom("openable", (r,)))
            if cls in special:
                atoms.add(Atom(special[cls], (r,)))
        atoms |= {Atom("opened", (r,)) for r in self.opened}
        atoms |= {Atom("atReceptacleLocation", (r,)) for r in self.here()}
        lights = vocabulary.light_types()
        for o, cls in objects.items():
            if o in self._spot:
                continue
            if cls in lights:
                atoms.add(Atom("isLight", (o,)))
            if o in self.at:
                atoms.add(Atom("inReceptacle", (o, self.at[o])))
            elif o in sample:
                atoms.add(Atom("inReceptacle", (o, sample[o])))
        if self.held is not None:
            atoms.add(Atom("holds", (self.held,)))
        for name, done in (
            ("isClean", self.cleaned),
            ("isHot", self.heated),
            ("isCool", self.cooled),
        ):
            atoms |= {Atom(name, (o,)) for o in done if o in objects}
        atoms |= {Atom("examined", e) for e in self.examined if e[0] in objects and e[1] in objects}
        return frozenset(atoms)

    def to_problem(
        self, goal: GoalLike, sample: Mapping[str, str], name: str = "alfworld"
    ) -> Problem:
        """One planning problem: W, one completion of B, and the goal."""
        return Problem(name, self.objects(), self.facts(sample), goal.formula)  # type: ignore[arg-type]

    # ----- updates -----

    def apply(self, action: Action, observation: str | Observation) -> bool:
        """The action's symbolic effects, then what the observation shows; True if facts are new.

        "Nothing happens." means the action did not apply: no effect. The one thing it still
        teaches is about "go to R": the game answers so when the agent already stands at R's spot,
        so R shares the spot of the receptacle the agent is at (the agent should then examine R).
        """
        obs = _parsed(observation)
        if obs.kind is Kind.NOTHING:
            return self._failed(action)
        self._effects(action)
        return self.observe(obs)

    def observe_examine(self, receptacle: str, observation: str | Observation) -> bool:
        """After the agent's own "examine R" (no PDDL action): what R holds, and that R is here.

        The game answers "examine R" only where the agent stands, so a view of R also places R
        at the agent's spot; "Nothing happens." (R is elsewhere) teaches nothing.
        """
        obs = _parsed(observation)
        if obs.kind is Kind.NOTHING or obs.receptacle is None:
            return False
        return self.observe(obs)

    def observe(self, observation: str | Observation) -> bool:
        """What one observation shows, without any action's effects; True if facts are new."""
        obs = _parsed(observation)
        before = self._snapshot()
        self._observe(obs)
        return before != self._snapshot()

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
            if kind is Kind.ARRIVE:
                self.location = r
            else:
                self._arrive_near(r)
            if obs.opened is True:
                self.opened.add(r)
            elif obs.opened is False:
                self.opened.discard(r)
            if kind is not Kind.CLOSE:
                if obs.opened is None:
                    self.openable.discard(r)  # "On the R, ...": R has no door
                    self.opened.discard(r)
                else:
                    self.openable.add(r)
            if obs.contents is not None:
                self._see(r, tuple(to_pddl(x) for x in obs.contents))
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
        elif kind is Kind.INVENTORY and obs.inventory is not None:
            held = [to_pddl(x) for x in obs.inventory]
            for x in held:
                self._register(x)
            if held:
                self._hold(held[0])
            else:
                self.held = None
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

    # ----- helpers -----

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
        self.types.setdefault(o, vocabulary.class_of(o))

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

    def _update_placeholders(self) -> None:
        """One placeholder per needed copy not seen; seeing a real one retires the last.

        Only objects with a known place (or in hand) count, so one that vanished from view
        (which only the agent's own moves should cause) is looked for again.
        """
        self.placeholders = {}
        for cls, need in sorted(self.needs.items()):
            real = sum(1 for o in (*self.at, self.held) if o and self.types[o] == cls)
            for i in range(1, need - real + 1):
                self.placeholders[f"{cls}{PLACEHOLDER_MARK}{i}"] = cls

    def _snapshot(self) -> tuple:
        return (
            self.location,
            self.held,
            tuple(sorted(self.at.items())),
            frozenset(self.opened),
            frozenset(self.openable),
            frozenset(self.contents_seen),
            frozenset(self.cleaned),
            frozenset(self.heated),
            frozenset(self.cooled),
            frozenset(self.examined),
            frozenset(self._spot.values()),
            tuple(self.placeholders),
            frozenset(self.types),
        )

    def __repr__(self) -> str:
        return (
            f"WorldState(at={self.location}, held={self.held}, seen={len(self.at)} objects, "
            f"looked in {len(self.contents_seen)}/{len(self.receptacles)}, "
            f"placeholders={sorted(self.placeholders)})"
        )
