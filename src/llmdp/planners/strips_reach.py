"""The delete-relaxed reachable actions of a `StripsDomain` problem, by joins on what holds.

An action is reachable once every positive precondition can hold (statics from the start,
fluents once some reachable action adds them); negative fluent preconditions are ignored, as
relaxation does, and negative statics are checked. Instead of enumerating every binding the
static facts allow and then waiting on its fluents (most of them never fire: in ScienceWorld
tens of thousands of candidates for a few hundred actions), each schema's bindings are found by
joining its positive preconditions against the atoms that hold, semi-naively: in each round
only bindings that use an atom new in the previous round are looked for. The result is the
same least fixpoint; each schema's bindings come sorted as `strips_ground` has always handed
them to LAPKT (by name, in the schema's enumeration order), so the search sees the same task.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from functools import cache, lru_cache
from typing import TYPE_CHECKING

from llmdp.pddl.model import Atom

if TYPE_CHECKING:
    from llmdp.pddl.strips import Lit, StripsDomain

Template = tuple  # (predicate, slot, ...): a slot is a parameter's index or a constant


def template(lit: Lit, params: Sequence[str]) -> Template:
    """A literal as (predicate, slots): a slot is a parameter's index or a constant."""
    return (lit.predicate, *(params.index(a) if a in params else a for a in lit.args))


@dataclass(frozen=True)
class _Step:
    """One literal of a join, with what is bound before it: how its atoms are looked up
    (``key``: a position and a constant or a bound parameter; None: all of the predicate),
    the constants and bound parameters they must agree with, and the parameters they bind."""

    predicate: str
    key: tuple[int, bool, str | int] | None  # (position, is a parameter, constant or index)
    consts: tuple[tuple[int, str], ...]
    checks: tuple[tuple[int, int], ...]
    binds: tuple[tuple[int, int], ...]


def _steps(positive: Sequence[Template], order: Sequence[int]) -> tuple[_Step, ...]:
    bound: set[int] = set()
    out = []
    for k in order:
        tpl = positive[k]
        key, consts, checks, binds = None, [], [], []
        for j, slot in enumerate(tpl[1:]):
            if not isinstance(slot, int):
                consts.append((j, slot))
                key = key or (j, False, slot)
            elif slot in bound:
                checks.append((j, slot))
                key = key or (j, True, slot)
            else:
                binds.append((j, slot))
                bound.add(slot)
        out.append(_Step(tpl[0], key, tuple(consts), tuple(checks), tuple(binds)))
    return tuple(out)


@dataclass(frozen=True)
class _Rule:
    """One schema as a join: its positive preconditions and, per seed, the steps to join."""

    name: str
    types: tuple[str, ...]
    positive: tuple[Template, ...]  # positive preconditions, static and fluent
    fluent: tuple[int, ...]  # indices into `positive` of the fluent ones (the seeds)
    negative: tuple[Template, ...]  # negative static preconditions
    adds: tuple[Template, ...]
    seeded: tuple[tuple[_Step, ...] | None, ...]  # per literal, if a fluent: its step first
    free: tuple[int, ...]  # parameters no positive precondition names


def _greedy(positive: Sequence[Template], first: Sequence[int],
            rank: Callable[[int, int], tuple]) -> tuple[int, ...]:
    """``first``, then the other literals: next, the one ``rank(literal, slots already bound
    or constant)`` puts first."""
    bound = {s for k in first for s in positive[k][1:] if isinstance(s, int)}
    order = list(first)
    left = [k for k in range(len(positive)) if k not in order]
    while left:
        known = {k: sum(1 for s in positive[k][1:] if not isinstance(s, int) or s in bound)
                 for k in left}
        best = max(left, key=lambda k: rank(k, known[k]))
        order.append(best)
        left.remove(best)
        bound |= {s for s in positive[best][1:] if isinstance(s, int)}
    return tuple(order)


def _join_order(positive: Sequence[Template], seed: int, static: Sequence[bool]
                ) -> tuple[int, ...]:
    """The seed, then next the literal with the most slots already bound (statics first on
    ties): each literal is then looked up by a bound argument, not scanned."""
    def rank(k: int, known: int) -> tuple:
        return (known > 0 or len(positive[k]) == 1, known, static[k], 1 - len(positive[k]), -k)

    return _greedy(positive, (seed,), rank)


@cache
def _rules(domain: StripsDomain) -> tuple[_Rule, ...]:
    fluents = domain.fluent_predicates
    out = []
    for schema in domain.schemas:
        params = [v for v, _ in schema.params]
        positive = tuple(template(lit, params) for lit in schema.pre if lit.positive)
        static = [t[0] not in fluents for t in positive]
        fluent = tuple(k for k, s in enumerate(static) if not s)
        named = {s for t in positive for s in t[1:] if isinstance(s, int)}
        out.append(_Rule(
            schema.name, tuple(t for _, t in schema.params), positive, fluent,
            tuple(template(lit, params) for lit in schema.pre
                  if not lit.positive and lit.predicate not in fluents),
            tuple(template(lit, params) for lit in schema.add),
            tuple(_steps(positive, _join_order(positive, k, static)) if k in fluent else None
                  for k in range(len(positive))),
            tuple(i for i in range(len(params)) if i not in named)))
    return tuple(out)




class _Facts:
    """The atoms that hold, indexed by predicate and by (predicate, position, value)."""

    def __init__(self) -> None:
        self.atoms: set[tuple] = set()
        self.by_pred: dict[str, list[tuple]] = {}
        self.by_arg: dict[tuple, list[tuple]] = {}

    def add(self, atom: tuple) -> bool:
        if atom in self.atoms:
            return False
        self.atoms.add(atom)
        args = atom[1:]
        self.by_pred.setdefault(atom[0], []).append(args)
        for j, value in enumerate(args):
            self.by_arg.setdefault((atom[0], j, value), []).append(args)
        return True


def _sized_steps(rule: _Rule, facts: _Facts) -> tuple[_Step, ...]:
    """The steps of a full join on this problem's facts (`_sized_order`)."""
    sizes = [len(facts.by_pred.get(t[0], ())) for t in rule.positive]
    ranks = sorted(set(sizes))  # only comparisons matter: ranks are what the memo keys
    return _full_steps(rule.positive, tuple(ranks.index(n) for n in sizes))


@lru_cache(maxsize=4096)
def _full_steps(positive: tuple[Template, ...], sizes: tuple[int, ...]) -> tuple[_Step, ...]:
    """Next, a literal with a bound slot (a lookup), else the one whose predicate holds the
    fewest atoms (a scan)."""
    def rank(k: int, known: int) -> tuple:
        return (known > 0 or len(positive[k]) == 1, -sizes[k], known, -k)

    return _steps(positive, _greedy(positive, (), rank))


class _Join:
    """Joins of one problem: the facts, each rule's typed parameters, the bindings found."""

    def __init__(self, facts: _Facts, typed: Sequence[frozenset[str]]) -> None:
        self.facts, self.typed = facts, typed
        self.found: list[tuple] = []

    def run(self, steps: Sequence[_Step], k: int, binding: list) -> None:
        if k == len(steps):
            self.found.append(tuple(binding))
            return
        step = steps[k]
        key = step.key
        if key is None:
            atoms = self.facts.by_pred.get(step.predicate, ())
        else:
            j, is_param, ref = key
            value = binding[ref] if is_param else ref  # type: ignore[index]
            atoms = self.facts.by_arg.get((step.predicate, j, value), ())
        self.each(steps, k, binding, atoms)

    def each(self, steps: Sequence[_Step], k: int, binding: list, atoms) -> None:
        step, typed = steps[k], self.typed
        consts, checks, binds = step.consts, step.checks, step.binds
        for args in atoms:
            for j, c in consts:
                if args[j] != c:
                    break
            else:
                for j, p in checks:
                    if args[j] != binding[p]:
                        break
                else:
                    self._extend(steps, k, binding, args, binds, typed)

    def _extend(self, steps: Sequence[_Step], k: int, binding: list, args: tuple,
                binds: Sequence[tuple[int, int]], typed: Sequence[frozenset[str]]) -> None:
        for j, p in binds:
            if args[j] not in typed[p]:
                return
            binding[p] = args[j]
        self.run(steps, k + 1, binding)


def _complete(rule: _Rule, found: list[tuple], facts: _Facts,
              by_type: Mapping[str, list[str]]) -> list[tuple]:
    """The parameters no precondition names, over their types; then the negative statics."""
    for slot in rule.free:
        values = by_type.get(rule.types[slot], ())
        found = [(*b[:slot], v, *b[slot + 1:]) for b in found for v in values]
    if rule.negative:
        found = [b for b in found if not any(
            (tpl[0], *(b[s] if isinstance(s, int) else s for s in tpl[1:])) in facts.atoms
            for tpl in rule.negative)]
    return found


def reachable_actions(domain: StripsDomain, by_type: Mapping[str, list[str]],
                      init: frozenset[Atom]) -> tuple[dict[str, set[tuple]], set[Atom]]:
    """The delete-relaxed fixpoint: each schema's ground actions that can apply (as parameter
    tuples, unordered) and the atoms that can hold."""
    fluents = domain.fluent_predicates
    facts = _Facts()
    for a in init:
        facts.add((a.predicate, *a.args))
    rules = [r for r in _rules(domain)  # a static precondition no fact has: never applies
             if all(t[0] in facts.by_pred or t[0] in fluents for t in r.positive)]
    typed_of = {t: frozenset(v) for t, v in by_type.items()}
    joins = {r.name: _Join(facts, [typed_of.get(t, frozenset()) for t in r.types])
             for r in rules}
    fired: dict[str, set[tuple]] = {r.name: set() for r in _rules(domain)}
    seeded: dict[str, list[tuple[_Rule, int]]] = {}
    for rule in rules:
        for k in rule.fluent:
            seeded.setdefault(rule.positive[k][0], []).append((rule, k))
    for rule in rules:  # what the start state allows: one full join per schema
        joins[rule.name].run(_sized_steps(rule, facts), 0,
                             [None] * len(rule.types))
    delta: list[tuple] = []
    while True:
        for atom in delta:  # bindings that use an atom new since the last round
            for rule, k in seeded.get(atom[0], ()):
                steps = rule.seeded[k]
                assert steps is not None
                joins[rule.name].each(steps, 0, [None] * len(rule.types), (atom[1:],))
        delta = []
        for rule in rules:
            join = joins[rule.name]
            if not join.found:
                continue
            mine = fired[rule.name]
            for b in _complete(rule, join.found, facts, by_type):
                if b in mine:
                    continue
                mine.add(b)
                for tpl in rule.adds:
                    atom = (tpl[0], *(b[s] if isinstance(s, int) else s for s in tpl[1:]))
                    if facts.add(atom):
                        delta.append(atom)
            join.found = []
        if not delta:
            break
    return fired, {Atom(f[0], tuple(f[1:])) for f in facts.atoms}
