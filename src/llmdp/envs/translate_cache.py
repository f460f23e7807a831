"""Translate each game's PDDL once, not four times: the bulk of an ALFWorld reset.

TextWorld builds a `PddlState` when a game loads and again at every reset, and each build runs
Fast Downward's PDDL-to-SAS translation twice (a plain task, and an "optimised" one used only by
the expert planner's `replan`). Profiling a reset shows those translations are ~70% of it. The
translation is a pure function of the domain and problem text, so we memoise it, and serve the
plain translation where the optimised one was asked for: llmdp never requests the expert's
`policy_commands`, the only user of the optimised task, and the plain one is equally valid (only
the expert's search would be slower).
"""

from __future__ import annotations

from collections import OrderedDict

_CACHE_SIZE = 4  # a few games' worth: load + reset of the current game always hit
_installed = False
_cache: OrderedDict[tuple[str, str], tuple[object, str]] = OrderedDict()
stats = {"hits": 0, "misses": 0}


def install() -> None:
    """Route TextWorld's calls to `fast_downward.pddl2sas` through the memo (idempotent)."""
    global _installed
    if _installed:
        return
    import fast_downward

    original = fast_downward.pddl2sas

    def pddl2sas(domain: str, problem: str, verbose: bool = False, optimize: bool = False):
        key = (domain, problem)
        if key in _cache:
            stats["hits"] += 1
            _cache.move_to_end(key)
            return _cache[key]
        stats["misses"] += 1
        result = original(domain, problem, verbose=verbose, optimize=False)
        _cache[key] = result
        if len(_cache) > _CACHE_SIZE:
            _cache.popitem(last=False)
        return result

    pddl2sas.__wrapped__ = original  # type: ignore[attr-defined]
    fast_downward.pddl2sas = pddl2sas
    _installed = True
