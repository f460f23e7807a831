"""Plans -> the next action, the fifth stage of Algorithm 1 (`llmdp.registry.SELECTORS`).

`polish` shortens every plan first (action elimination); a selector then picks one world's plan
(`shortest`: the paper's rule; `expected`: fewest expected search steps), and `looks` holds the
rules that turn a chosen plan into a step the game can take (look where a world put an unseen
object before acting on it).
"""

from llmdp.selection.base import ActionSelector, Choice, SelectionContext

__all__ = ["ActionSelector", "Choice", "SelectionContext"]
