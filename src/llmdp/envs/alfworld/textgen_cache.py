"""Parse TextWorld's text grammar once, not at every step: the bulk of an ALFWorld step.

Every `step` (and every reset) TextWorld re-derives the feedback text and the command text of
each applicable action from the game's context-sensitive grammar. Each derivation parses its
start string with TatSu, each conditional parses its logic query with TatSu again, and each
context copy deep-copies the variable bindings. Profiling valid_unseen episodes shows those
three at ~80% of a step (54 ms -> 4 ms here once removed). All three are safe to remove:

- a parse is a pure function of its text, so it is memoised (callers get a deep copy of the
  cached symbols, because the derivation stores its context on them);
- a parsed query (`Rule`) is immutable and only read, so it is shared;
- the grammar's own expressions only read the bound entities (`{o.name}`, `{r.name or r.id}`,
  `{o.indefinite + ' ' + o.name}`), so the bindings are copied one level deep, not cloned.

tests/envs/alfworld/test_fast_engine.py checks that every observation and admissible command
is the same with and without this module; `llmdp replay --no-fast-engine` runs TextWorld as shipped.
"""

from __future__ import annotations

import copy
import warnings
from collections import OrderedDict

_PARSE_CACHE_SIZE = 8192  # distinct strings: a grammar's rules + command templates, ~1k a game
_installed = False
stats = {"hits": 0, "misses": 0}


def install() -> bool:
    """Patch TextWorld's grammar parser, query parser and context copy (idempotent).

    Returns False, with a warning, when this TextWorld lacks the internals patched here: the
    engine then runs as shipped, only slower.
    """
    global _installed
    if _installed:
        return True
    import textworld.envs.pddl.textgen as textgen
    from textworld.logic import Rule

    needed = ("_parse_and_convert", "copy_context")
    if not all(hasattr(textgen, name) for name in needed):
        warnings.warn("this TextWorld version has no textgen._parse_and_convert/copy_context: "
                      "steps run unmemoised", RuntimeWarning, stacklevel=2)
        return False

    parse = textgen._parse_and_convert
    memo_parse = _memoised_parse(parse)
    memo_query = _memoised_query(Rule.parse_conjunctive_query.__func__)

    memo_parse.__wrapped__ = parse  # type: ignore[attr-defined]
    textgen._parse_and_convert = memo_parse
    textgen.copy_context = _copy_context
    Rule.parse_conjunctive_query = classmethod(memo_query)
    _installed = True
    return True


def _memoised_parse(parse):
    """TatSu's parse of a grammar text, memoised; each caller gets its own copy of the symbols."""
    parsed: OrderedDict[tuple, list] = OrderedDict()

    def memo_parse(text, rule_name=None, **kwargs):
        if kwargs.get("trace"):  # TW_CSG_TRACE debugging wants the real parser's trace
            return parse(text, rule_name=rule_name, **kwargs)
        key = (text, rule_name)
        symbols = parsed.get(key)
        if symbols is None:
            stats["misses"] += 1
            symbols = parse(text, rule_name=rule_name)
            parsed[key] = symbols
            if len(parsed) > _PARSE_CACHE_SIZE:
                parsed.popitem(last=False)
        else:
            stats["hits"] += 1
            parsed.move_to_end(key)
        return copy.deepcopy(symbols)

    return memo_parse


def _memoised_query(parse_query):
    """The logic-query parser, memoised: a parsed `Rule` is immutable and only read."""
    queries: dict = {}

    def memo_query(cls, expr: str):
        rule = queries.get(expr)
        if rule is None:
            rule = queries[expr] = parse_query(cls, expr)
        return rule

    return memo_query


def _copy_context(context: dict) -> dict:
    """The derivation's context, with the bindings copied one level deep (they are only read)."""
    return {
        "state": context["state"],
        "facts": context["facts"],
        "variables": dict(context["variables"]),
        "mapping": dict(context["mapping"]),
        "entity_infos": context["entity_infos"],
    }
