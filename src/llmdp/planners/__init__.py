"""Worlds -> plans: planners for any `PlanningDomain`, by name (`llmdp.registry.PLANNERS`).

``get_planner(name, domain)`` builds an in-process planner (fast, but the C++ search cannot be
interrupted and prints to stdout); `llmdp.planners.pool.PlannerPool` runs the same planners in
warm worker processes with hard timeouts, which is what the agent uses.
"""

from __future__ import annotations

from llmdp.pddl.domain import PlanningDomain
from llmdp.planners.base import Planner, PlanResult, PlanStatus
from llmdp.registry import PLANNERS

DEFAULT_PLANNER = "bfsf"


def get_planner(name: str, domain: PlanningDomain) -> Planner:
    """The in-process planner called ``name`` for ``domain``; `ConfigError` naming the choices."""
    return PLANNERS.get(name)(domain)


__all__ = ["DEFAULT_PLANNER", "PLANNERS", "PlanResult", "PlanStatus", "Planner", "get_planner"]
