"""Project-wide fixtures; kept minimal.

``openai_server``: a started ``tests.support.openai_server.ScriptedOpenAIServer`` on
127.0.0.1 (random free port), stopped after the test. Script it with
``openai_server.push(...)`` (replies in order: ``str`` or ``Reply``) and/or
``openai_server.handler = lambda messages: ...``; point a client at ``openai_server.url``;
inspect ``openai_server.chat_requests``. Loopback never goes through a proxy (NO_PROXY).
"""

from __future__ import annotations

import atexit
import os
import shutil
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pytest

from tests.support.openai_server import ScriptedOpenAIServer
from tests.support.processes import deadline

# The real ALFWorld games: $ALFWORLD_DATA, else ../shared/alfworld beside the repo (as in CI).
_SHARED_DATA = Path(__file__).resolve().parents[2] / "shared" / "alfworld"
os.environ.setdefault("ALFWORLD_DATA", str(_SHARED_DATA))
# Translated games and parsed text grammars persist for the session only (tests write nothing
# under ~/.cache); the subprocesses the tests start inherit them.
for _variable, _prefix in (("LLMDP_TRANSLATIONS", "translations"), ("LLMDP_GRAMMARS", "grammars")):
    if _variable not in os.environ:
        _folder = tempfile.mkdtemp(prefix=f"llmdp-tests-{_prefix}-")
        os.environ[_variable] = _folder
        atexit.register(shutil.rmtree, _folder, ignore_errors=True)


# No test may hang the suite: past this, a test fails with the wait it was stuck in (a
# backstop; tests that wait on a process or thread also have their own, shorter deadlines).
TEST_DEADLINE_S = 900


@pytest.fixture(autouse=True)
def _deadline(request: pytest.FixtureRequest) -> Iterator[None]:
    with deadline(TEST_DEADLINE_S, f"{request.node.nodeid} did not end"):
        yield


@pytest.fixture
def openai_server(monkeypatch: pytest.MonkeyPatch) -> Iterator[ScriptedOpenAIServer]:
    """A scripted OpenAI-compatible server for one test."""
    monkeypatch.setenv("NO_PROXY", "127.0.0.1,localhost")
    monkeypatch.setenv("no_proxy", "127.0.0.1,localhost")
    with ScriptedOpenAIServer(lifetime_s=60.0) as server:
        yield server
