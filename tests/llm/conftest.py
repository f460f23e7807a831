"""Fixtures of the LLM tests: an environment whose endpoint is only what a test names."""

from __future__ import annotations

import pytest

KEY = "sk-matrix-key-5678"


@pytest.fixture
def endpoint_env(monkeypatch: pytest.MonkeyPatch) -> None:
    """OPENAI_API_KEY is `KEY` (Azure's mode checks it), no base URL, loopback unproxied."""
    monkeypatch.delenv("OPENAI_BASE_URL", raising=False)
    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    monkeypatch.setenv("NO_PROXY", "127.0.0.1,localhost")
    monkeypatch.setenv("no_proxy", "127.0.0.1,localhost")
