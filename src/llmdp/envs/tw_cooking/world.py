"""W and B for CookingWorld: the house as seen so far, and where unseen things may be.

W: the map (`house_map`), furniture per room (containers open or shut, and whether their
contents were seen), where each seen item is (a room's floor, a holder, or the inventory), the
food's cut and cooked states, the inventory's capacity once known, the recipe once read. B: for
each thing the goal needs that was never seen (a recipe ingredient, the knife when something
must be cut, the BBQ when something must be grilled, the cookbook before the recipe is read),
a placeholder (``red_potato_h1``) with the places it may still be: containers never seen
inside, and frontiers (the unknown room behind an unexplored exit). Only what the game says
narrows B: a room's description lists everything on its floor and supporters.

All names are PDDL constants (``red_potato``, ``frontier_kitchen_north``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from llmdp.envs.tw_cooking.house_map import HouseMap, is_frontier
from llmdp.envs.tw_cooking.problem import problem_for
from llmdp.envs.tw_cooking.recipe_goal import RecipeGoal
from llmdp.envs.tw_cooking.world_looks import LookRules
from llmdp.envs.tw_cooking.world_updates import WorldUpdates
from llmdp.pddl.model import Action, Problem
from llmdp.world.base import PLACEHOLDER_MARK

HEAT = {"roasted": "oven", "fried": "stove", "grilled": "bbq"}
INVENTORY = "inventory"  # a place an unseen item may be while the inventory was never shown


class KitchenWorld(WorldUpdates, LookRules):
    """W and B for one CookingWorld episode (a `llmdp.world.WorldModel`)."""

    location_predicate = "located"

    def __init__(self, goal: object, capacity_rule: bool = True) -> None:
        self.map = HouseMap()
        self.location: str | None = None
        self.holders: dict[str, str] = {}  # holder -> the room it stands in
        self.kinds: dict[str, str] = {}  # holder -> container | supporter
        self.opened: set[str] = set()  # containers known open
        self.contents_seen: set[str] = set()  # holders whose full contents were seen
        self.where: dict[str, tuple[str, str]] = {}  # item -> ("floor", room) | ("in", holder)
        self.held: list[str] = []
        self.cut: dict[str, str] = {}  # food -> uncut | sliced | diced | chopped
        self.cooked: dict[str, str] = {}  # food -> raw | roasted | fried | grilled
        self.capacity: int | None = None
        self.inventory_known = False  # the start inventory is shown only by "inventory"
        self.read = False
        self.meal = False
        self.pending_task: str | None = None  # the recipe's text, once read (the new task)
        self.capacity_rule = capacity_rule
        self.set_goal(goal)

    # ----- the goal -----

    def set_goal(self, goal: object) -> None:
        """A new goal (the recipe's, once read): what must be found follows from it."""
        self.goal = RecipeGoal.of(goal)
        if self.goal.recipe and self.capacity is None and self.capacity_rule:
            # tw-cooking's inventory holds as many items as the recipe (+1 for a one-item one
            # that must be cut); a refusal ("too many things") corrects it.
            k = len(self.goal.recipe)
            self.capacity = k + int(k == 1 and any(c != "uncut" for _, c, _ in self.goal.recipe))

    def needed(self) -> list[str]:
        """Things the goal needs: recipe ingredients, the knife and heat sources it implies,
        the cookbook while the recipe is unread."""
        needs = [food for food, _, _ in self.goal.recipe]
        if any(cut != "uncut" for _, cut, _ in self.goal.recipe):
            needs.append("knife")
        needs += sorted({HEAT[c] for _, _, c in self.goal.recipe if c in HEAT})
        if self.goal.wants_reading and not self.read:
            needs.append("cookbook")
        return needs

    def known(self, name: str) -> bool:
        return name in self.where or name in self.held or name in self.holders

    # ----- B -----

    def placeholders(self) -> dict[str, str]:
        """Placeholder -> the thing it stands for, for each needed thing never seen."""
        return {f"{name}{PLACEHOLDER_MARK}1": name for name in self.needed()
                if not self.known(name)}

    def candidates(self, thing: str) -> frozenset[str]:
        """Where an unseen thing may be: unseen containers (items only), and frontiers."""
        frontiers = {f"frontier_{room}_{d}" for room, d in self.map.frontiers()}
        if thing in HEAT.values():
            return frozenset(frontiers)  # furniture stands in rooms: shown on arrival
        # the generator puts food and tools in containers and on supporters, never in a
        # heat source (the oven and BBQ are containers that start empty)
        containers = {h for h, kind in self.kinds.items()
                      if kind == "container" and h not in self.contents_seen
                      and h not in HEAT.values()}
        carried = set() if self.inventory_known else {INVENTORY}
        return frozenset(frontiers | containers | carried)

    def beliefs(self) -> dict[str, frozenset[str]]:
        return {p: self.candidates(thing) for p, thing in self.placeholders().items()}

    def class_of(self, name: str) -> str:
        if is_frontier(name):
            return "frontier"
        if name in self.holders or name == INVENTORY:
            return name
        head, mark, tail = name.rpartition(PLACEHOLDER_MARK)
        return head if mark and tail.isdigit() else name

    def to_problem(self, goal: object, sample: Mapping[str, str]) -> Problem:
        return problem_for(self, sample)

    def update(self, action: Action, command: str, observation: str) -> bool:
        return self.apply_step(action, command, observation)

    # ----- for the LLM sampler -----

    def known_facts(self) -> str:
        lines = [f"(at {self.location})"] if self.location else []
        lines += [f"(held {i})" for i in self.held]
        lines += [f"(located {i} {where[1]})" for i, where in sorted(self.where.items())]
        return "\n".join(lines) or "(nothing seen yet)"

    def fingerprint(self) -> tuple:
        return self._snapshot()

    def _snapshot(self) -> tuple:
        return (self.location, tuple(self.held), tuple(sorted(self.where.items())),
                frozenset(self.opened), frozenset(self.contents_seen), frozenset(self.holders),
                tuple(sorted(self.map.rooms)), tuple(sorted(self.map.door_open.items())),
                tuple(sorted(self.cut.items())), tuple(sorted(self.cooked.items())),
                self.capacity, self.read, self.meal, tuple(self.map.frontiers()),
                self.inventory_known)

    def take_pending_task(self) -> str | None:
        """The recipe's text, once, after the cookbook was read: the agent's new task."""
        task, self.pending_task = self.pending_task, None
        return task

    def relevant_items(self) -> Sequence[str]:
        """Items a problem includes: what the goal needs, and everything held (it fills slots)."""
        wanted = set(self.needed())
        return sorted({*self.held, *(i for i in self.where if i in wanted)})

    def __repr__(self) -> str:
        return (f"KitchenWorld(at={self.location}, held={self.held}, rooms={len(self.map.rooms)},"
                f" placeholders={sorted(self.placeholders())})")
