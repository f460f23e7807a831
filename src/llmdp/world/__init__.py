"""What the agent knows (W) and believes (B) about the room, and how it reads the game's text."""

from llmdp.world.observe import (
    Kind,
    Observation,
    ObservationError,
    parse_observation,
    parse_scene,
    parse_task,
)
from llmdp.world.state import BeliefError, WorldState, is_placeholder

__all__ = [
    "BeliefError",
    "Kind",
    "Observation",
    "ObservationError",
    "WorldState",
    "is_placeholder",
    "parse_observation",
    "parse_scene",
    "parse_task",
]
