"""W and B: what the agent knows and believes, as the core sees it (`base.WorldModel`).

Each environment implements the world model for its game (`envs/alfworld/world.py`); the core
only relies on the protocol here and on the placeholder convention for unseen objects.
"""

from llmdp.errors import BeliefError
from llmdp.world.base import PLACEHOLDER_MARK, WorldModel, is_placeholder

__all__ = ["PLACEHOLDER_MARK", "BeliefError", "WorldModel", "is_placeholder"]
