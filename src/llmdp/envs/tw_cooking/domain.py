"""CookingWorld's planning domain: rooms, doors, furniture, a limited inventory, knife and heat.

A STRIPS domain written as data (`llmdp.pddl.strips`), so that the PDDL text, the simulator and
the fast grounding all come from these schemas. The rules follow TextWorld's tw-cooking logic
(`textworld/challenges/tw_cooking`): moving needs an exit's door open; taking needs a free
inventory slot (counted by ``count`` objects n0..n9); cutting needs the food and a sharp item
held; cooking needs the food held and the heat source in the room (oven roasts, stove fries,
BBQ grills). Actions that lose the game are never planned: a food is cut only from uncut and
only the way the recipe wants it, cooked only from raw and only the recipe's way (a second
cooking burns it), ingredients are never eaten and the meal is never cooked. The recipe is
static facts of the problem (``recipe-item``, ``wants-cut``, ``wants-cooked``), written by the
world model from the goal; `prepare-meal-k` checks a k-ingredient recipe at once.
"""

from __future__ import annotations

from llmdp.pddl.model import Atom, Exists, Problem
from llmdp.pddl.strips import Lit, Schema, StripsDomain, lits

NAME = "tw-cooking"
MAX_RECIPE = 5  # the generator's largest recipe
MAX_COUNT = 9  # inventory counts n0..n9 (the start inventory may exceed the capacity)
CUTS = ("sliced", "diced", "chopped")
COOKS = ("roasted", "fried", "grilled")
UNCUT, RAW = "uncut", "raw"

TYPES = {
    "object": "",
    "room": "object", "dir": "object", "door": "object", "holder": "object", "item": "object",
    "count": "object", "pos": "object", "cutting": "object", "cooking": "object",
    "container": "holder", "supporter": "holder",
    "food": "item", "tool": "item", "book": "item",
}

SIGNATURES: dict[str, tuple[str, ...]] = {
    "at": ("room",),
    "connects": ("room", "dir", "room"),
    "no-door": ("room", "dir"),
    "doorway": ("room", "dir", "door"),
    "door-open": ("door",),
    "cooking-room": ("room",),
    "holder-in": ("holder", "room"),
    "container-open": ("container",),
    "heat-source": ("holder", "cooking"),
    "on-floor": ("item", "room"),
    "inside": ("item", "holder"),
    "held": ("item",),
    "sharp": ("item",),
    "spare": ("item",),
    "drop-room": ("room",),
    "holding": ("count",),
    "succ": ("count", "count"),
    "within-capacity": ("count",),
    "cutting-style": ("cutting",),
    "cut": ("food", "cutting"),
    "cooked": ("food", "cooking"),
    "wants-cut": ("food", "cutting"),
    "wants-cooked": ("food", "cooking"),
    "recipe-item": ("food", "pos"),
    "recipe-size": ("count",),
    "read": ("book",),
    "meal-held": (),
    "meal-eaten": (),
    "inventory-known": (),
}

#: What a goal may say: the cookbook read; each ingredient cut and cooked; the meal eaten.
GOAL_PREDICATES = ("read", "cut", "cooked", "meal-eaten", "held", "at")

_STEP = ("holding ?n",)  # a take or drop changes the count from ?n to ?m


def _takes() -> tuple[Schema, ...]:
    full = ("inventory-known", "holding ?n", "succ ?n ?m", "within-capacity ?m")
    move = dict(add=lits("held ?i", "holding ?m"))
    return (
        Schema("take-floor", (("?i", "item"), ("?r", "room"), ("?n", "count"), ("?m", "count")),
               lits("at ?r", "on-floor ?i ?r", *full),
               delete=lits("on-floor ?i ?r", *_STEP), **move),
        Schema("take-supporter", (("?i", "item"), ("?s", "supporter"), ("?r", "room"),
                                  ("?n", "count"), ("?m", "count")),
               lits("at ?r", "holder-in ?s ?r", "inside ?i ?s", *full),
               delete=lits("inside ?i ?s", *_STEP), **move),
        Schema("take-container", (("?i", "item"), ("?c", "container"), ("?r", "room"),
                                  ("?n", "count"), ("?m", "count")),
               lits("at ?r", "holder-in ?c ?r", "container-open ?c", "inside ?i ?c", *full),
               delete=lits("inside ?i ?c", *_STEP), **move),
        Schema("drop", (("?i", "item"), ("?r", "room"), ("?n", "count"), ("?m", "count")),
               lits("inventory-known", "at ?r", "drop-room ?r", "held ?i", "not spare ?i",
                    "holding ?n", "succ ?m ?n"),
               add=lits("on-floor ?i ?r", "holding ?m"), delete=lits("held ?i", *_STEP)),
        # A needed item is dropped only where the agent stands, in the kitchen, or where this
        # world puts something still to be found (to free a slot for it): elsewhere it would
        # have to be fetched again, and every room would multiply the take and drop actions.
        # One the goal never needs is dropped anywhere and forgotten.
        Schema("drop-spare", (("?i", "item"), ("?n", "count"), ("?m", "count")),
               lits("inventory-known", "held ?i", "spare ?i", "holding ?n", "succ ?m ?n"),
               add=lits("holding ?m"), delete=lits("held ?i", *_STEP)),
    )


def _moves() -> tuple[Schema, ...]:
    way = (("?from", "room"), ("?d", "dir"), ("?to", "room"))
    step = dict(add=lits("at ?to"), delete=lits("at ?from"))
    return (
        Schema("go", way, lits("at ?from", "connects ?from ?d ?to", "no-door ?from ?d"), **step),
        Schema("go-through", (*way, ("?dr", "door")),
               lits("at ?from", "connects ?from ?d ?to", "doorway ?from ?d ?dr",
                    "door-open ?dr"), **step),
        Schema("open-door", (("?r", "room"), ("?d", "dir"), ("?dr", "door")),
               lits("at ?r", "doorway ?r ?d ?dr", "not door-open ?dr"),
               add=lits("door-open ?dr")),
        Schema("open-container", (("?c", "container"), ("?r", "room")),
               lits("at ?r", "holder-in ?c ?r", "not container-open ?c"),
               add=lits("container-open ?c")),
    )


def _reading() -> tuple[Schema, ...]:
    return (
        Schema("read-held", (("?b", "book"),), lits("inventory-known", "held ?b"),
               add=lits("read ?b")),
        Schema("read-floor", (("?b", "book"), ("?r", "room")),
               lits("at ?r", "on-floor ?b ?r"), add=lits("read ?b")),
        Schema("read-supporter", (("?b", "book"), ("?s", "supporter"), ("?r", "room")),
               lits("at ?r", "holder-in ?s ?r", "inside ?b ?s"), add=lits("read ?b")),
    )


def _processing() -> tuple[Schema, ...]:
    return (
        Schema("cut", (("?f", "food"), ("?how", "cutting"), ("?k", "item")),
               lits("inventory-known", "held ?f", "held ?k", "sharp ?k", "cutting-style ?how",
                    f"cut ?f {UNCUT}", "wants-cut ?f ?how"),
               add=lits("cut ?f ?how"), delete=lits(f"cut ?f {UNCUT}")),
        Schema("cook", (("?f", "food"), ("?how", "cooking"), ("?h", "holder"), ("?r", "room")),
               lits("inventory-known", "held ?f", "wants-cooked ?f ?how", f"cooked ?f {RAW}",
                    "heat-source ?h ?how",
                    "holder-in ?h ?r", "at ?r"),
               add=lits("cooked ?f ?how"), delete=lits(f"cooked ?f {RAW}")),
    )


def _prepare(k: int) -> Schema:
    """The meal from a recipe of k ingredients, each held and prepared as the recipe says."""
    params: list[tuple[str, str]] = []
    pre: list[Lit] = []
    for j in range(1, k + 1):
        params += [(f"?f{j}", "food"), (f"?c{j}", "cutting"), (f"?k{j}", "cooking")]
        pre += lits(f"recipe-item ?f{j} p{j}", f"wants-cut ?f{j} ?c{j}",
                    f"wants-cooked ?f{j} ?k{j}", f"held ?f{j}", f"cut ?f{j} ?c{j}",
                    f"cooked ?f{j} ?k{j}")
    params.append(("?r", "room"))
    pre += lits(f"recipe-size n{k}", "cooking-room ?r", "at ?r", "not meal-held", "not meal-eaten")
    return Schema(f"prepare-meal-{k}", tuple(params), tuple(pre), add=lits("meal-held"),
                  delete=tuple(Lit("held", (f"?f{j}",)) for j in range(1, k + 1)))


SCHEMAS: tuple[Schema, ...] = (
    # the start inventory is not shown: what is held is known once "inventory" was asked
    Schema("check-inventory", (), lits("not inventory-known"), add=lits("inventory-known")),
    *_moves(), *_takes(), *_reading(), *_processing(),
    *(_prepare(k) for k in range(1, MAX_RECIPE + 1)),
    Schema("eat-meal", (), lits("meal-held"), add=lits("meal-eaten"), delete=lits("meal-held")),
)


class CookingDomain(StripsDomain):
    """tw-cooking at a planner's level of abstraction (see the module docstring)."""

    name = NAME
    type_parents = TYPES
    signatures = SIGNATURES
    predicates = {p: SIGNATURES[p] for p in GOAL_PREDICATES}
    static_predicates = frozenset(SIGNATURES) - {
        lit.predicate for s in SCHEMAS for lit in (*s.add, *s.delete)}
    schemas = SCHEMAS
    # the names the schemas use: the two start states, recipe positions and the counts
    constants = {UNCUT: "cutting", RAW: "cooking",
                 **{f"p{j}": "pos" for j in range(1, MAX_RECIPE + 1)},
                 **{f"n{k}": "count" for k in range(MAX_COUNT + 1)}}
    root_types = ("object",)
    type_examples = "a type such as food, book, room or cutting (or a food's name as a constant)"

    def constant_type(self, name: str, known: frozenset[str]) -> str | None:
        from llmdp.envs.tw_cooking.object_types import constant_type

        return constant_type(name)

    def is_findable(self, cls: str) -> bool:
        return self.is_subtype(cls, "item")

    def param_names(self, predicate: str) -> tuple[str, ...]:
        names = {"food": "?f", "book": "?b", "room": "?r", "cutting": "?how", "cooking": "?how",
                 "item": "?i"}
        return tuple(names.get(t, f"?{t[0]}") for t in self.signatures[predicate])

    def ground(self, problem: Problem) -> object:
        """The fast grounding every STRIPS domain gets (`llmdp.planners.strips_ground`)."""
        from llmdp.planners.strips_ground import ground

        return ground(self, problem)

    def warm_up_problem(self) -> Problem:
        objects = (("book_1", "book"), ("kitchen", "room"))
        init = frozenset({Atom("at", ("kitchen",)), Atom("on-floor", ("book_1", "kitchen"))})
        return Problem("warm-up", objects, init, Exists((("?b", "book"),), Atom("read", ("?b",))))


#: The one instance every part of llmdp uses for tw-cooking.
DOMAIN = CookingDomain()
