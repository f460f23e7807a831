"""How looking works in ALFWorld: what it costs to see inside a receptacle, and plan rules.

A mixin of `world.WorldState`, for the selectors (`llmdp.selection`): a look is "go to R"
(free where the agent stands), plus "open R" when R is shut. The rules put back a look that a
plan skips and move an opening to a later visit where that saves a step.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from llmdp.envs.alfworld import vocabulary
from llmdp.pddl.model import Action

MOVES = frozenset({"GotoReceptacle", "OpenReceptacle", "CloseReceptacle"})


class LookRules:
    """The looking half of `WorldState` (which defines the attributes used here)."""

    location: str | None
    types: dict[str, str]
    opened: set[str]
    openable: set[str]

    if TYPE_CHECKING:  # defined by WorldState

        def here(self) -> frozenset[str]: ...

    def look_cost(self, receptacle: str, at: frozenset[str]) -> int:
        """Actions to see inside ``receptacle`` from spot ``at``: go unless there, open if shut."""
        closed = (self.types.get(receptacle) in vocabulary.openable_types()
                  and receptacle not in self.opened)
        return max(1, int(receptacle not in at) + int(closed))

    def look_step(self, receptacle: str) -> Action:
        """The step that shows a receptacle's contents: go there; if there, open it or examine
        it (a "go to" where the agent stands is sent as "examine", see `commands.to_command`)."""
        if receptacle in self.here() and receptacle in self.openable \
                and receptacle not in self.opened:
            return Action("OpenReceptacle", (receptacle,))
        return Action("GotoReceptacle", (receptacle,))

    def look_first(self, plan: tuple[Action, ...], first: int, where: str) -> tuple[Action, ...]:
        """The look a plan skips, put back in front of its first step on an unseen object.

        The game knows no ``desklamp_h1``, and the domain lets a plan "use" a lamp inside a
        closed drawer: sent as is, such a step answers "Nothing happens.", and the next replan
        may walk on to another closed drawer without ever opening one. So a shut receptacle is
        opened before that step, and one at the agent's spot is examined ("go to" becomes
        "examine").
        """
        closed = (self.types.get(where) in vocabulary.openable_types()
                  and where not in self.opened
                  and Action("OpenReceptacle", (where,)) not in plan[:first])
        if closed:
            return (*plan[:first], Action("OpenReceptacle", (where,)), *plan[first:])
        if first == 0:
            return (Action("GotoReceptacle", (where,)), *plan)
        return plan

    def defer_opening(self, plan: Sequence[Action]) -> tuple[Action, ...]:
        """``go X, open X, go Y, ..., go X`` -> ``go Y, ..., go X, open X``: one step less.

        Valid for the domain: only actions at X need X open, and the agent is not at X between
        leaving it and the next "go X", so opening X on that next visit serves them all. ``go Y``
        stays valid unless the agent was at Y already (its location, or the plan's last "go"
        before the detour); then it goes too.
        """
        return defer_opening(plan, self.location)

    def is_bare_move(self, action: Action) -> bool:
        """Going somewhere, opening or closing: steps that find nothing by themselves."""
        return action.name in MOVES

    def approaches(self, action: Action, receptacle: str) -> bool:
        """Whether ``action`` is part of looking at ``receptacle``: going there or opening it."""
        return action.name in ("GotoReceptacle", "OpenReceptacle") and action.args == (receptacle,)

    def is_walk(self, action: Action) -> bool:
        """Whether ``action`` is a "go to"."""
        return action.name == "GotoReceptacle"


def defer_opening(plan: Sequence[Action], location: str | None = None) -> tuple[Action, ...]:
    """`LookRules.defer_opening` from a given agent location (None: not yet anywhere)."""
    plan = list(plan)
    i = 0
    while i + 2 < len(plan):
        go, opening, onward = plan[i], plan[i + 1], plan[i + 2]
        back = next((j for j in range(i + 3, len(plan)) if plan[j] == go), None)
        if (go.name == "GotoReceptacle" and opening == Action("OpenReceptacle", go.args)
                and onward.name == "GotoReceptacle" and onward.args != go.args
                and back is not None):
            before = next((a.args[0] for a in reversed(plan[:i]) if a.name == "GotoReceptacle"),
                          location)
            drop = 3 if onward.args[0] == before else 2
            plan = [*plan[:i], *plan[i + drop:back + 1], opening, *plan[back + 1:]]
            continue
        i += 1
    return tuple(plan)
