"""Baselines the paper compares LLM-DP with, on the same client, runner and results: ReAct."""

from __future__ import annotations

from llmdp.baselines.react import ReactAgent, build_react_agent

__all__ = ["ReactAgent", "build_react_agent"]
