"""Parse and validate PDDL goals (from the LLM or the offline translator) against a domain.

Goals may use ``exists`` with typed variables, ``and``, ``not``, ``=`` and the domain's
predicates, nothing else; every error names what is wrong and how to write it instead. A goal
is also bounded (characters, nesting, parts, variables), so that no answer, however hostile,
costs more than a moment to read, print, pickle or plan for.
"""

from __future__ import annotations

import difflib
import re
from collections import Counter
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field

from llmdp.errors import GoalError
from llmdp.pddl.domain import PlanningDomain
from llmdp.pddl.model import And, Atom, Equals, Exists, Formula, Not
from llmdp.pddl.printer import goal_text
from llmdp.pddl.sexpr import Node, SExprError, SList, Sym, read_all, strip_comments, text_of

_ALLOWED = "exists, and, not, = and the domain's predicates"
_FORBIDDEN_CONNECTIVES = {
    "or": "disjunctions are not supported; state one conjunction of facts",
    "forall": "universal quantifiers are not supported; use exists",
    "imply": "implications are not supported; state the facts that must hold",
    "when": "conditional effects belong to actions, not goals",
    "either": "either-types are not supported; give each variable one type",
}
_FORMULA_HEADS = {"exists", "and", "not", "="} | set(_FORBIDDEN_CONNECTIVES)
_FENCE = re.compile(r"^[ \t]*```[^\n]*$", re.MULTILINE)
_EXAMPLE = "(:goal (exists (?t - plate ?r - microwave) (and (inReceptacle ?t ?r) (isClean ?t))))"
MAX_CHARS = 8_000  # an answer of 200 tokens is under 1,000 characters
MAX_DEPTH = 16  # nesting of parentheses, (:goal ...) included; ALFWorld's goals need 6
MAX_PARTS = 400  # symbols and lists in the goal
MAX_VARIABLES = 8  # ALFWorld's goals need at most 3


@dataclass(frozen=True)
class Goal:
    """A validated goal: its formula, its canonical ``(:goal ...)`` text and its domain."""

    formula: Formula
    text: str
    domain: PlanningDomain = field(compare=False, repr=False)

    def required_items(self) -> dict[str, int]:
        """How many things of each class the goal needs found (its findable variables)."""
        counts: Counter[str] = Counter()
        for type_, _ in _positive_terms(self.formula):
            if self.domain.is_findable(type_):
                counts[type_] += 1
        return dict(counts)

    def receptacle_types(self) -> set[str]:
        """The classes of the goal's other existential variables (places, in ALFWorld)."""
        return {t for t, _ in _positive_terms(self.formula) if not self.domain.is_findable(t)}


def _positive_terms(f: Formula, positive: bool = True) -> list[tuple[str, str]]:
    """(type, name) of variables bound by exists under an even number of negations."""
    if isinstance(f, Exists):
        own = list((t, v) for v, t in f.variables) if positive else []
        return own + _positive_terms(f.body, positive)
    if isinstance(f, And):
        return [x for p in f.parts for x in _positive_terms(p, positive)]
    if isinstance(f, Not):
        return _positive_terms(f.arg, not positive)
    return []


def _a(noun: str) -> str:
    return ("an " if noun[0] in "aeiou" else "a ") + noun


def _excerpt(node: Node, limit: int = 80) -> str:
    text = text_of(node)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _suggest(word: str, options: Iterable[str]) -> str:
    close = difflib.get_close_matches(word, list(options), n=3, cutoff=0.6)
    return f" (did you mean {' or '.join(close)}?)" if close else ""


def _looks_like_formula(node: SList, domain: PlanningDomain) -> bool:
    head = node.head()
    if head in _FORMULA_HEADS or domain.canonical_predicate(head):
        return True
    return any(isinstance(i, Sym) and i.text.startswith("?") for i in node.items[1:])


def extract_goal_form(text: str, domain: PlanningDomain) -> Node:
    """The one goal formula in ``text``: inside ``(:goal ...)`` or bare, prose and fences around."""
    if len(text) > MAX_CHARS:
        raise GoalError(f"the answer is {len(text)} characters long, over the {MAX_CHARS} a goal "
                        f"may take; answer with one short (:goal ...) such as {_EXAMPLE}")
    cleaned = strip_comments(_FENCE.sub(lambda m: " " * len(m.group()), text))
    try:
        nodes = read_all(cleaned)
    except SExprError as e:
        snippet = cleaned[max(0, e.pos - 30) : e.pos + 30].strip()
        raise GoalError(f"{e} near `{snippet}`; balance every '(' with a ')'") from None
    _check_size(nodes)
    lists = [n for n in nodes if isinstance(n, SList)]
    for node in lists:
        head = node.head()
        if head == "define" or (head.startswith(":") and head != ":goal"):
            raise GoalError(
                f"the answer contains `({head} ...)`; only a goal is accepted, "
                f"answer with exactly one (:goal ...) such as {_EXAMPLE}"
            )
    goals = [n for n in lists if n.head() == ":goal"]
    formulas = [n for n in lists if n.head() != ":goal" and _looks_like_formula(n, domain)]
    if len(goals) + len(formulas) > 1:
        raise GoalError(
            f"found {len(goals) + len(formulas)} top-level goal forms; answer with exactly one "
            f"(:goal ...) that combines every condition with (and ...)"
        )
    if goals:
        goal = goals[0]
        if len(goal.items) != 2:
            raise GoalError(
                f"(:goal ...) must hold exactly one formula, found {len(goal.items) - 1} in "
                f"`{_excerpt(goal)}`; combine conditions with (and ...)"
            )
        return goal.items[1]
    if formulas:
        return formulas[0]
    if len(lists) == 1 and not any(isinstance(n, Sym) for n in nodes):
        return lists[0]
    raise GoalError(f"no goal found in the answer; write one such as {_EXAMPLE}")


def _check_size(nodes: Iterable[Node]) -> None:
    """Refuse answers nested deeper than MAX_DEPTH or with more than MAX_PARTS parts
    (iteratively: a recursive walk is what a deep answer would break)."""
    stack = [(node, 1) for node in nodes if isinstance(node, SList)]  # prose around is free
    parts = 0
    while stack:
        node, depth = stack.pop()
        parts += 1
        if parts > MAX_PARTS:
            raise GoalError(f"the goal has over {MAX_PARTS} symbols and lists; a goal needs "
                            f"far fewer: write one such as {_EXAMPLE}")
        if isinstance(node, SList):
            if depth > MAX_DEPTH:
                raise GoalError(f"the answer nests parentheses over {MAX_DEPTH} deep; a goal "
                                f"needs a few levels: write one such as {_EXAMPLE}")
            stack.extend((item, depth + 1) for item in node.items)


TypeOf = Callable[[str], "str | None"]


class _FormulaParser:
    """Recursive descent over the s-expression, with a scope of typed variables."""

    def __init__(self, domain: PlanningDomain, types: frozenset[str],
                 constant_type: TypeOf) -> None:
        self.domain = domain
        self.types = types
        self.constant_type = constant_type
        self.variables = 0

    def formula(self, node: Node, scope: Mapping[str, str]) -> Formula:
        if isinstance(node, Sym):
            raise GoalError(f"expected a formula in parentheses, found `{node.text}`")
        if not node.items:
            raise GoalError("empty parentheses `()` are not a formula")
        first = node.items[0]
        if isinstance(first, SList):
            raise GoalError(
                f"`{_excerpt(node)}` starts with a list; a formula starts with a predicate or "
                f"one of {_ALLOWED}"
            )
        head = first.text.lower()
        args = node.items[1:]
        if head == "and":
            if not args:
                raise GoalError("`(and)` has no conditions; list at least one inside it")
            return And(tuple(self.formula(a, scope) for a in args))
        if head == "not":
            if len(args) != 1:
                raise GoalError(f"`not` takes exactly one formula, got {len(args)} in "
                                f"`{_excerpt(node)}`")
            return Not(self.formula(args[0], scope))
        if head == "=":
            if len(args) != 2:
                raise GoalError(f"`=` compares exactly two terms, got {len(args)} in "
                                f"`{_excerpt(node)}`")
            left, right = (self.term(a, scope, node)[0] for a in args)
            return Equals(left, right)
        if head == "exists":
            return self.exists(node, scope)
        if head in _FORBIDDEN_CONNECTIVES:
            raise GoalError(f"`{head}` is not allowed in a goal ({_FORBIDDEN_CONNECTIVES[head]}); "
                            f"use only {_ALLOWED}")
        if head.startswith(":"):
            raise GoalError(f"`({first.text} ...)` cannot appear inside a goal; answer with only "
                            f"one (:goal ...)")
        if head.startswith("?"):
            raise GoalError(f"`{_excerpt(node)}` uses the variable {first.text} as a predicate; "
                            f"start the atom with a predicate such as (holds {first.text})")
        return self.atom(first, args, node, scope)

    def exists(self, node: SList, scope: Mapping[str, str]) -> Formula:
        if len(node.items) != 3 or not isinstance(node.items[1], SList):
            raise GoalError(f"`exists` takes a list of typed variables and one formula: "
                            f"(exists (?t - mug) (holds ?t)); got `{_excerpt(node)}`")
        variables = self.typed_variables(node.items[1], scope)
        inner = dict(scope)
        inner.update(variables)
        return Exists(tuple(variables), self.formula(node.items[2], inner))

    def typed_variables(self, node: SList, scope: Mapping[str, str]) -> list[tuple[str, str]]:
        if not node.items:
            raise GoalError("`exists` declares no variables; write (exists (?t - mug) ...)")
        out: list[tuple[str, str]] = []
        pending: list[str] = []
        items = list(node.items)
        i = 0
        while i < len(items):
            item = items[i]
            if not isinstance(item, Sym):
                raise GoalError(f"variable list `{_excerpt(node)}` contains a list; write "
                                f"(?t - mug ?r - countertop)")
            if item.text == "-":
                if not pending or i + 1 >= len(items) or not isinstance(items[i + 1], Sym):
                    raise GoalError(f"misplaced `-` in `{_excerpt(node)}`; write "
                                    f"(?t - mug ?r - countertop)")
                type_ = items[i + 1].text.lower()
                if type_ not in self.types:
                    raise GoalError(
                        f"unknown type `{type_}` for {' '.join(pending)}"
                        f"{_suggest(type_, self.types)}; use {self.domain.type_examples}"
                    )
                out.extend((v, type_) for v in pending)
                pending = []
                i += 2
                continue
            name = item.text.lower()
            if not name.startswith("?") or len(name) < 2:
                raise GoalError(f"`{item.text}` in `{_excerpt(node)}` is not a variable; "
                                f"variables start with ? as in ?t")
            if name in scope or name in pending or any(v == name for v, _ in out):
                raise GoalError(f"variable {name} is declared twice; give each variable its own "
                                f"name (?t1, ?t2)")
            pending.append(name)
            i += 1
        if pending:
            raise GoalError(f"variable {' '.join(pending)} has no type; write "
                            f"({pending[0]} - mug) with the object's class")
        self.variables += len(out)
        if self.variables > MAX_VARIABLES:
            raise GoalError(f"the goal declares over {MAX_VARIABLES} variables; declare only "
                            "the objects the task names, each used by an atom")
        return out

    def term(self, node: Node, scope: Mapping[str, str], where: SList) -> tuple[str, str]:
        if isinstance(node, SList):
            raise GoalError(f"`{_excerpt(where)}` has a nested list as an argument; arguments are "
                            f"variables like ?t")
        name = node.text.lower()
        if name.startswith("?"):
            if name not in scope:
                raise GoalError(f"free variable {name} in `{_excerpt(where)}`; declare it with "
                                f"(exists ({name} - <class>) ...) around its use")
            return name, scope[name]
        type_ = self.constant_type(name)
        if type_ is None:
            raise GoalError(f"unknown object `{node.text}` in `{_excerpt(where)}`; refer to "
                            f"objects through variables bound by exists: (exists (?t - mug) ...)")
        return name, type_

    def atom(self, first: Sym, args: tuple[Node, ...], node: SList,
             scope: Mapping[str, str]) -> Atom:
        predicates = self.domain.predicates
        predicate = self.domain.canonical_predicate(first.text)
        if predicate is None or predicate not in predicates:
            raise GoalError(
                f"unknown predicate `{first.text}`{_suggest(first.text, predicates)}; "
                f"use one of: {', '.join(predicates)}"
            )
        signature = predicates[predicate]
        if len(args) != len(signature):
            names = self.domain.param_names(predicate)
            params = " ".join(f"{v} - {t}" for v, t in zip(names, signature, strict=True))
            raise GoalError(f"wrong arity: {predicate} takes {len(signature)} argument"
                            f"{'s' if len(signature) != 1 else ''} ({params}), got {len(args)} in "
                            f"`{_excerpt(node)}`")
        terms = []
        for position, (arg, expected) in enumerate(zip(args, signature, strict=True), start=1):
            name, type_ = self.term(arg, scope, node)
            if not self.domain.is_subtype(type_, expected):
                raise GoalError(self._type_message(predicate, position, expected, name, type_,
                                                      _excerpt(node)))
            terms.append(name)
        return Atom(predicate, tuple(terms))

    def _type_message(self, predicate: str, position: int, expected: str, name: str,
                      type_: str, atom: str) -> str:
        head = (f"wrong type: argument {position} of {predicate} must be {_a(expected)}, but "
                f"{name} is {_a(type_)}")
        hint = self.domain.type_hint(expected, type_, atom)
        return f"{head}; {hint or f'declare {name} with a class that is {_a(expected)}'}"


def parse_formula(node: Node, domain: PlanningDomain, *, types: frozenset[str],
                  constant_type: TypeOf, scope: Mapping[str, str] | None = None) -> Formula:
    """Validate one formula node; constants are typed by ``constant_type`` (None = unknown)."""
    return _FormulaParser(domain, types, constant_type).formula(node, dict(scope or {}))


def parse_goal(text: str, domain: PlanningDomain, *, types: Iterable[str] = ()) -> Goal:
    """Parse an LLM answer or a bare formula into a validated `Goal` (raises `GoalError`).

    ``types`` adds classes beyond the domain's; predicate names may be in any case.
    """
    known = domain.known_types(types)
    node = extract_goal_form(text, domain)
    formula = parse_formula(node, domain, types=known,
                            constant_type=lambda name: domain.constant_type(name, known))
    return Goal(formula, goal_text(formula), domain)
