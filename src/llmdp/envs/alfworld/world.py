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

from llmdp.envs.alfworld import vocabulary
from llmdp.envs.alfworld.commands import MOVE_TEMPLATE
from llmdp.envs.alfworld.domain import receptacle_facts
from llmdp.envs.alfworld.looking import LookRules
from llmdp.envs.alfworld.names import to_pddl
from llmdp.envs.alfworld.observe import Kind, Observation, parse_observation, parse_scene
from llmdp.envs.alfworld.world_updates import WorldUpdates
from llmdp.errors import BeliefError
from llmdp.pddl.model import Action, Atom, Problem
from llmdp.world.base import PLACEHOLDER_MARK

NOTHING_SEEN = "(nothing seen yet)"


class GoalLike(Protocol):
    """What the world state needs of a goal (``llmdp.pddl.goal.Goal``)."""

    formula: object

    def required_items(self) -> dict[str, int]: ...


def _parsed(observation: str | Observation) -> Observation:
    return observation if isinstance(observation, Observation) else parse_observation(observation)


class WorldState(WorldUpdates, LookRules):
    """W and B for one episode (a `llmdp.world.WorldModel`); `update` follows each step."""

    location_predicate = "inReceptacle"
    put_template = MOVE_TEMPLATE  # the game's PutObject spelling (set from the first observation)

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
        for r in self.receptacles:
            atoms |= receptacle_facts(r, self.types[r], r in self.openable)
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

    def update(self, action: Action, command: str, observation: str) -> bool:
        """After a plan step went to the game as ``command``; True if facts are new.

        ALFWorld's one quirk: a step sent as "examine R" (a "go to" where the agent already
        stands, see `commands.to_command`) is no domain action, only a look at R.
        """
        if command.startswith("examine "):
            return self.observe_examine(action.args[-1], observation)
        return self.apply(action, observation)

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

    def take_pending_task(self) -> str | None:
        """ALFWorld states its whole task at the start: nothing is revealed later."""
        return None

    def set_goal(self, goal: GoalLike) -> None:
        """A new goal: the items it needs (the scene stays what it is)."""
        receptacle_classes = {vocabulary.class_of(r) for r in self.receptacles}
        receptacle_classes |= vocabulary.receptacle_types()
        self.needs = {c: int(n) for c, n in goal.required_items().items()
                      if n > 0 and c not in receptacle_classes}
        self._update_placeholders()

    # ----- for samplers -----

    def class_of(self, name: str) -> str:
        """The class of an object, receptacle or placeholder (``mug_h1`` -> ``mug``)."""
        return vocabulary.class_of(name)

    def known_facts(self) -> str:
        """W in a few PDDL facts: where the agent is, what it holds, where seen objects are.

        The receptacles themselves are an LLM question's options, and those already looked in
        are left out of them, so neither is repeated here.
        """
        lines = []
        if self.location is not None:
            lines.append(f"(atReceptacleLocation {self.location})")
        if self.held is not None:
            lines.append(f"(holds {self.held})")
        lines += [f"(inReceptacle {o} {r})" for o, r in sorted(self.at.items())]
        return "\n".join(lines) or NOTHING_SEEN

    def fingerprint(self) -> tuple:
        """What W knows, to tell a replan that learned something from one that did not."""
        return (
            self.location,
            self.held,
            tuple(sorted(self.at.items())),
            frozenset(self.opened),
            frozenset(self.contents_seen),
            frozenset(self.cleaned),
            frozenset(self.heated),
            frozenset(self.cooled),
            frozenset(self.examined),
            frozenset(self.here()),
            tuple(self.placeholders),
        )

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
