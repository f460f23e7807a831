"""The endpoint check before a run: no server, a refused key or an unknown model stop `llmdp eval`
in seconds with exit 2 and one line naming the endpoint, the status and the fix."""

from __future__ import annotations

import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from llmdp.cli import main as llmdp
from llmdp.llm.probe import PROBE_TOKENS
from tests.support.openai_server import Reply

EVAL = ["eval", "--split", "valid_train", "--limit", "1", "--workers", "1", "--no-progress",
        "--language", "llm"]


@pytest.fixture
def no_endpoint_env(monkeypatch: pytest.MonkeyPatch) -> None:
    for name in ("OPENAI_API_KEY", "OPENAI_BASE_URL"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("NO_PROXY", "127.0.0.1,localhost")


def free_port() -> int:
    """A port nobody listens on (bound, then released)."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def test_no_server_stops_in_under_5_s_with_exit_2(no_endpoint_env, tmp_path: Path,
                                                  capsys) -> None:
    url = f"http://127.0.0.1:{free_port()}/v1"
    start = time.perf_counter()
    code = llmdp([*EVAL, "--base-url", url, "--out", str(tmp_path / "run")])
    assert code == 2 and time.perf_counter() - start < 5
    assert "no server answers" in capsys.readouterr().err


def test_no_server_is_one_line_from_the_command_in_under_5_s(tmp_path: Path) -> None:
    """The whole command, a fresh process: 1.1-1.4 s measured on the loaded 2-core machine
    (the check is plain urllib: importing the `openai` SDK alone takes ~2.5 s there)."""
    url = f"http://127.0.0.1:{free_port()}/v1"
    env = {"NO_PROXY": "127.0.0.1", "PATH": "/usr/bin:/bin", "ALFWORLD_DATA": _data()}
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "llmdp.cli", *EVAL, "--base-url", url,
                           "--out", str(tmp_path / "run")], capture_output=True, text=True,
                          env={**env, "PYTHONPATH": ":".join(sys.path)}, timeout=60)
    wall = time.perf_counter() - start
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in done.stderr
    assert lines[0].startswith(f"llmdp: error: LLM endpoint {url}: no server answers "
                               "(Connection refused)")
    assert "--base-url" in lines[0]
    assert wall < 5, f"{wall:.1f} s"
    assert not (tmp_path / "run" / "config.json").exists()  # nothing written for a dead run


def test_a_refused_key_stops_with_exit_2(openai_server, no_endpoint_env, tmp_path: Path,
                                         monkeypatch, capsys) -> None:
    monkeypatch.setenv("OPENAI_API_KEY", "sk-wrong-key-1234")
    openai_server.models_reply = Reply.error(401, "Incorrect API key provided: sk-wrong-key-1234")
    start = time.perf_counter()
    code = llmdp([*EVAL, "--base-url", openai_server.url, "--model", "scripted",
                  "--out", str(tmp_path / "run")])
    assert code == 2 and time.perf_counter() - start < 5
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert f"LLM endpoint {openai_server.url} refused the key: HTTP 401" in err
    assert "check OPENAI_API_KEY" in err and "sk-wrong-key-1234" not in err
    assert not openai_server.chat_requests


def test_an_unknown_model_is_named_with_what_the_server_lists(openai_server, no_endpoint_env,
                                                              tmp_path: Path, capsys) -> None:
    openai_server.push(Reply.error(404, "The model `gpt-nope` does not exist"))
    code = llmdp([*EVAL, "--base-url", openai_server.url, "--model", "gpt-nope",
                  "--out", str(tmp_path / "run")])
    assert code == 2
    err = capsys.readouterr().err
    assert "HTTP 404" in err and "--model gpt-nope" in err and "(it lists: scripted)" in err
    assert len(openai_server.chat_requests) == 1  # the short chat, and nothing after it
    assert openai_server.chat_requests[0].params.get("max_tokens") == PROBE_TOKENS


def test_a_served_model_costs_the_free_list_and_one_short_chat(openai_server, no_endpoint_env,
                                                               tmp_path: Path) -> None:
    from llmdp.config import RunConfig
    from llmdp.llm.probe import check_endpoint

    config = RunConfig(out=str(tmp_path), language="llm", model="scripted",
                       base_url=openai_server.url)
    openai_server.push("OK")
    assert "serves scripted" in check_endpoint(config)
    assert [r.path for r in openai_server.requests] == ["/v1/models", "/v1/chat/completions"]
    assert openai_server.chat_requests[0].params == {"max_tokens": PROBE_TOKENS,
                                                     "temperature": 0.0}
    openai_server.models_reply = Reply.error(503, "loading")  # up but failing: a note only
    assert "HTTP 503" in check_endpoint(config)
    assert len(openai_server.chat_requests) == 1  # no chat to a failing server


def test_a_served_model_whose_chat_fails_is_a_note(openai_server, no_endpoint_env,
                                                   tmp_path: Path) -> None:
    from llmdp.config import RunConfig
    from llmdp.llm.probe import learn_endpoint

    config = RunConfig(out=str(tmp_path), language="llm", model="scripted",
                       base_url=openai_server.url)
    openai_server.push(Reply.error(429, "slow down"))
    note, shape = learn_endpoint(config)
    assert "serves scripted" in note and "HTTP 429" in note and shape is None


def test_offline_runs_and_finished_runs_ask_nothing(no_endpoint_env, tmp_path: Path) -> None:
    from llmdp.config import RunConfig
    from llmdp.needs import LLM, run_needs

    assert LLM not in run_needs(RunConfig(out=str(tmp_path), language="offline"))
    assert LLM in run_needs(RunConfig(out=str(tmp_path), language="offline", sampler="llm"))


def _data() -> str:
    import os

    return os.environ["ALFWORLD_DATA"]


def test_the_models_request_drops_user_info_and_keeps_query_fields() -> None:
    from llmdp.llm.probe import models_url

    url = models_url("http://me:pw@127.0.0.1:8000/v1/?api_key=K&x=1")
    assert url == "http://127.0.0.1:8000/v1/models?api_key=K&x=1"
    assert models_url("https://api.example.com/v1") == "https://api.example.com/v1/models"


def test_no_server_with_a_key_set_names_the_offline_way(monkeypatch, tmp_path: Path,
                                                        capsys) -> None:
    # A key in the environment makes the language llm by default: with no network, the
    # message must say how to play without one.
    monkeypatch.setenv("OPENAI_API_KEY", "sk-test")
    monkeypatch.setenv("OPENAI_BASE_URL", f"http://127.0.0.1:{free_port()}/v1")
    monkeypatch.setenv("NO_PROXY", "127.0.0.1,localhost")
    args = ["eval", "--split", "valid_train", "--limit", "1", "--workers", "1", "--no-progress"]
    assert llmdp([*args, "--out", str(tmp_path / "a")]) == 2
    err = capsys.readouterr().err
    assert "no server answers" in err and err.rstrip().endswith(
        "or play without an LLM: --language offline")
    assert llmdp([*args, "--sampler", "llm", "--out", str(tmp_path / "b")]) == 2
    assert "--language offline --sampler prior" in capsys.readouterr().err
