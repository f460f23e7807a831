"""Baselines the paper compares LLM-DP with, on the same client, runner and results: ReAct."""

from __future__ import annotations

from llmdp.baselines.react import ReactAgent, react_agent

__all__ = ["ReactAgent", "react_agent"]
