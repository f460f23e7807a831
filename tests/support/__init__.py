"""Shared test helpers (importable as ``tests.support``): the scripted OpenAI-compatible server."""
