"""Planners for our domain, by name; backends are imported only when asked for.

``PLANNERS[name]()`` builds an in-process planner (fast, but the C++ search cannot be
interrupted and prints to stdout); `llmdp.planners.pool.PlannerPool` runs the same planners in
warm worker processes with hard timeouts, which is what the agent uses.
"""

from __future__ import annotations

from collections.abc import Callable

from llmdp.errors import ConfigError
from llmdp.planners.base import Planner, PlanResult, PlanStatus


def _bfsf() -> Planner:
    from llmdp.planners.lapkt_direct import BfsfPlanner

    return BfsfPlanner()


def _bfsf_pddl() -> Planner:
    from llmdp.planners.lapkt_pddl import BfsfPddlPlanner

    return BfsfPddlPlanner()


#: name -> factory of an in-process planner ("bfsf" is the default).
PLANNERS: dict[str, Callable[[], Planner]] = {
    "bfsf": _bfsf,
    "bfsf-pddl": _bfsf_pddl,
}
DEFAULT_PLANNER = "bfsf"


def get_planner(name: str = DEFAULT_PLANNER) -> Planner:
    """The in-process planner called ``name``; `ConfigError` listing the choices otherwise."""
    if name not in PLANNERS:
        raise ConfigError(f"unknown planner {name!r}; choose one of {', '.join(PLANNERS)}")
    return PLANNERS[name]()


__all__ = ["DEFAULT_PLANNER", "PLANNERS", "PlanResult", "PlanStatus", "Planner", "get_planner"]
