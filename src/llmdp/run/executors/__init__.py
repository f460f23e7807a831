"""Where episodes are played (`llmdp.registry.EXECUTORS`): local processes, or a Ray cluster."""

from llmdp.run.executors.base import Executor, OnResult

__all__ = ["Executor", "OnResult"]
