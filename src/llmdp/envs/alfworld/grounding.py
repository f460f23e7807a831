"""Our own grounding of the ALFWorld domain: the reachable actions of a problem, in Python.

We know the domain, so instead of parsing PDDL and asking clingo for the reachable action
parameters we enumerate them directly, and keep only what can matter for the goal:

- items whose class no goal variable (or constant) mentions are dropped, except one already in
  hand, which may need putting down to free the hand;
- CloseReceptacle only when the goal talks about ``opened``; Clean/Heat/Cool/examine only when
  the goal needs what they produce (no precondition uses their effects);
- static facts (openable, isSink, lamp locations, ...) are resolved here, so the C++ side sees
  only fluents;
- the negative preconditions ``(not (atReceptacleLocation ?r))`` of GotoReceptacle and
  ``(not (opened ?r))`` of OpenReceptacle are left out: where they are false the action changes
  nothing, so a search that never revisits states never puts such a step in a plan, and
  dropping them spares LAPKT the negated copies of those fluents that slow its novelty tables.

The result is plain data (`planners.ground_task.GroundTask`); `lapkt_direct` hands it to LAPKT's
instantiator.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass

from llmdp.envs.alfworld.domain import derived_facts, is_receptacle_class, is_subtype
from llmdp.errors import GoalTooHard
from llmdp.pddl.model import Atom, Equals, Problem
from llmdp.planners.compile import GOAL_ACTION, GOAL_PREDICATE, Disjunct, Literal, goal_disjuncts
from llmdp.planners.ground_task import Cond, Effect, GroundTask, Schema, Unreachable, fluent_name

_AT, _IN, _HOLDS, _HAND = "atReceptacleLocation", "inReceptacle", "holds", "handEmpty"
_DEVICES = (("CleanObject", "isSink", ("isClean",), ()),
            ("HeatObject", "isMicrowave", ("isHot",), ("isCool",)),
            ("CoolObject", "isFridge", ("isCool",), ("isHot",)))


def _move_schemas(movers: list[str], holdable: list[str], openable: set[str],
                  receptacles: list[str]) -> list[Schema]:
    """Pickup and put, split on the static ``openable`` so neither needs a disjunction."""
    at, inside = Cond(_AT, ("?r",)), Cond(_IN, ("?o", "?r"))
    pickup_eff = (Effect(_IN, ("?o", "?r"), True), Effect(_HOLDS, ("?o",)),
                  Effect(_HAND, (), True))
    put_eff = (Effect(_IN, ("?o", "?r")), Effect(_HOLDS, ("?o",), True), Effect(_HAND, ()))
    opened = Cond("opened", ("?r",))
    fixed = [r for r in receptacles if r not in openable]
    closed = [r for r in receptacles if r in openable]
    out = []
    for name, pre, eff, items in (
        ("PickupObjectFromReceptacle", (at, inside, Cond(_HAND, ())), pickup_eff, holdable),
        ("PutObject", (at, Cond(_HOLDS, ("?o",))), put_eff, movers),
    ):
        out.append(Schema(name, ("?o", "?r"), pre, eff, [(o, r) for o in items for r in fixed]))
        out.append(Schema(name, ("?o", "?r"), (*pre, opened), eff,
                          [(o, r) for o in items for r in closed]))
    return out


MAX_GOAL_TRIES = 200_000  # candidate bindings of one goal disjunct (ALFWorld's: hundreds)


def _goal_bindings(d: Disjunct, objects: Mapping[str, str], possible) -> Iterator[tuple]:
    """Bindings of the disjunct's variables under which no literal is impossible."""
    variables = list(d.variables)
    ready: list[list[Literal]] = []
    bound: set[str] = set()
    done: set[int] = set()
    for name, _ in variables:
        bound.add(name)
        now = [i for i, lit in enumerate(d.literals)
               if i not in done and all(not t.startswith("?") or t in bound for t in lit.terms())]
        done.update(now)
        ready.append([d.literals[i] for i in now])
    ground_lits = [lit for i, lit in enumerate(d.literals) if i not in done]
    env: dict[str, str] = {}
    if not all(possible(lit, env) for lit in ground_lits):
        return
    domains = [[o for o, t in objects.items() if is_subtype(t, type_)] for _, type_ in variables]
    budget = [MAX_GOAL_TRIES]

    def extend(i: int) -> Iterator[tuple]:
        if i == len(variables):
            yield tuple(env[n] for n, _ in variables)
            return
        for value in domains[i]:
            budget[0] -= 1
            if budget[0] < 0:
                raise GoalTooHard(f"grounding the goal would try over {MAX_GOAL_TRIES} bindings "
                                  "of its variables; a goal needs few variables, each tied to "
                                  "a fact it asks for")
            env[variables[i][0]] = value
            if all(possible(lit, env) for lit in ready[i]):
                yield from extend(i + 1)
        env.pop(variables[i][0], None)

    yield from extend(0)


@dataclass
class _Relevant:
    """What grounding needs to know about a problem, relevance already decided."""

    objects: dict[str, str]
    init: frozenset[Atom]
    receptacles: list[str]
    holdable: list[str]  # goal items that can be picked up
    movers: list[str]  # holdable plus whatever is in hand
    lights: set[str]
    openable: list[str]
    disjuncts: list[Disjunct]
    goal_predicates: set[str]


def _relevant(problem: Problem) -> _Relevant:
    objects = dict(problem.objects)
    init = derived_facts(problem.init)
    disjuncts = goal_disjuncts(problem.goal, objects, is_subtype)
    if not disjuncts:
        raise Unreachable("the goal is contradictory or needs objects the problem lacks")
    goal_types = {t for d in disjuncts for _, t in d.variables if not is_receptacle_class(t)}
    goal_constants = {t for d in disjuncts for lit in d.literals for t in lit.terms()
                      if not t.startswith("?")}
    held = {a.args[0] for a in init if a.predicate == _HOLDS}
    placed = {a.args[0] for a in init if a.predicate == _IN}
    lights = {a.args[0] for a in init if a.predicate == "isLight"}

    def wanted(o: str) -> bool:
        return o in goal_constants or any(is_subtype(objects[o], t) for t in goal_types)

    items = sorted(o for o, t in objects.items() if not is_receptacle_class(t))
    holdable = [o for o in items if wanted(o) and o not in lights and (o in placed or o in held)]
    receptacles = sorted(o for o, t in objects.items() if is_receptacle_class(t))
    return _Relevant(
        objects, init, receptacles, holdable, sorted(set(holdable) | held), lights,
        [r for r in receptacles if Atom("openable", (r,)) in init], disjuncts,
        {lit.atom.predicate for d in disjuncts for lit in d.literals
         if isinstance(lit.atom, Atom)})


def _action_schemas(rel: _Relevant) -> tuple[list[Schema], set[str], set[str]]:
    """The domain's actions for this problem, and the fluents they can add and delete."""
    schemas = [Schema("GotoReceptacle", ("?r",), (),
                      (Effect(_AT, ("?r",)),
                       *(Effect(_AT, (x,), True, (x, "?r")) for x in rel.receptacles)),
                      [(r,) for r in rel.receptacles]),
               Schema("OpenReceptacle", ("?r",), (Cond(_AT, ("?r",)),),
                      (Effect("opened", ("?r",)),), [(r,) for r in rel.openable])]
    at = {fluent_name(_AT, (r,)) for r in rel.receptacles}
    addable = at | {fluent_name("opened", (r,)) for r in rel.openable}
    deletable = set(at)
    if "opened" in rel.goal_predicates:
        schemas.append(Schema("CloseReceptacle", ("?r",),
                              (Cond(_AT, ("?r",)), Cond("opened", ("?r",))),
                              (Effect("opened", ("?r",), True),), [(r,) for r in rel.openable]))
        deletable |= {fluent_name("opened", (r,)) for r in rel.openable}
    schemas += _move_schemas(rel.movers, rel.holdable, set(rel.openable), rel.receptacles)
    for o in rel.movers:
        inside = {fluent_name(_IN, (o, r)) for r in rel.receptacles}
        addable |= inside
        deletable.add(fluent_name(_HOLDS, (o,)))
        if o in rel.holdable:
            addable.add(fluent_name(_HOLDS, (o,)))
            deletable |= inside
    if rel.movers:
        addable.add(fluent_name(_HAND, ()))
    if rel.holdable:
        deletable.add(fluent_name(_HAND, ()))
    for name, device, adds, deletes in _DEVICES:
        if not rel.goal_predicates & {*adds, *deletes}:
            continue
        places = [r for r in rel.receptacles if Atom(device, (r,)) in rel.init]
        effects = (*(Effect(p, ("?o",)) for p in adds),
                   *(Effect(p, ("?o",), True) for p in deletes))
        schemas.append(Schema(name, ("?o", "?r"), (Cond(_AT, ("?r",)), Cond(_HOLDS, ("?o",))),
                              effects, [(o, r) for o in rel.holdable for r in places]))
        if places:
            addable |= {fluent_name(p, (o,)) for p in adds for o in rel.holdable}
            deletable |= {fluent_name(p, (o,)) for p in deletes for o in rel.holdable}
    if "examined" in rel.goal_predicates:
        lamp_places = sorted((a.args[0], a.args[1]) for a in rel.init
                             if a.predicate == _IN and a.args[0] in rel.lights)
        bindings = [(o, lamp, r) for o in rel.holdable for lamp, r in lamp_places]
        pre = (Cond(_HOLDS, ("?o",)), Cond(_AT, ("?r",)))
        for extra, behind_door in (((), False), ((Cond("opened", ("?r",)),), True)):
            schemas.append(Schema("examineObjectInLight", ("?o", "?l", "?r"), (*pre, *extra),
                                  (Effect("examined", ("?o", "?l")),),
                                  [b for b in bindings if (b[2] in rel.openable) == behind_door]))
        addable |= {fluent_name("examined", (o, lamp)) for o, lamp, _ in bindings}
    return schemas, addable, deletable


def ground(problem: Problem) -> GroundTask:
    """The reachable, relevant part of ``problem``; `Unreachable` if the goal is out of reach.

    Call only when the goal does not already hold in the initial state.
    """
    rel = _relevant(problem)
    schemas, addable, deletable = _action_schemas(rel)
    init_names = {fluent_name(a.predicate, a.args) for a in rel.init}

    def possible(lit: Literal, env: Mapping[str, str]) -> bool:
        """Relaxed: can the literal hold once some actions have run?"""
        a = lit.atom
        if isinstance(a, Equals):
            return (env.get(a.left, a.left) == env.get(a.right, a.right)) == lit.positive
        name = fluent_name(a.predicate, tuple(env.get(t, t) for t in a.args))
        if lit.positive:
            return name in init_names or name in addable
        return name not in init_names or name in deletable

    found = False
    for k, d in enumerate(rel.disjuncts):
        bindings = list(_goal_bindings(d, rel.objects, possible))  # bounded by MAX_GOAL_TRIES
        found = found or bool(bindings)
        pre = tuple(Cond(lit.atom.predicate, lit.atom.args, lit.positive) for lit in d.literals
                    if isinstance(lit.atom, Atom))
        schemas.append(Schema(f"{GOAL_ACTION}-{k}", tuple(n for n, _ in d.variables), pre,
                              (Effect(GOAL_PREDICATE, ()),), bindings))
    if not found:
        raise Unreachable("no objects can satisfy the goal even ignoring deletes (are the "
                          "goal's objects placed somewhere, and do the needed receptacles exist?)")
    fluents = addable | deletable | {fluent_name(GOAL_PREDICATE, ())}
    return GroundTask(sorted(fluents), sorted(init_names), [s for s in schemas if s.bindings])
