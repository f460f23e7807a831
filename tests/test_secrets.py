"""An API key never lands in anything a run writes; the cache is private to the user."""

from __future__ import annotations

import json
import os
import stat
from pathlib import Path

from llmdp.cli import main as llmdp
from tests.support.scripted_model import KnowingModel

SECRET = "sk-test-SECRET-6d1f0c9a77"


def test_key_appears_in_no_file_of_a_run_and_the_cache_is_private(openai_server, monkeypatch,
                                                                  tmp_path: Path, capsys) -> None:
    monkeypatch.setenv("OPENAI_API_KEY", SECRET)
    monkeypatch.delenv("OPENAI_BASE_URL", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    openai_server.handler = KnowingModel(seed=3)
    out = tmp_path / "run"
    code = llmdp(["eval", "--split", "valid_train", "--limit", "1", "--workers", "1",
                  "--no-progress", "--language", "llm", "--sampler", "llm", "--base-url",
                  openai_server.url, "--model", "scripted", "--out", str(out)])
    printed = capsys.readouterr()
    assert code == 0
    assert openai_server.chat_requests, "the run must have talked to the server"
    # The key went to the server (that is its job) ...
    assert any(SECRET in str(r.headers) for r in openai_server.chat_requests)
    # ... and nowhere else: not the console, the run folder, nor the cache.
    assert SECRET not in printed.out + printed.err
    written = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert any(p.name == "config.json" for p in written)
    assert any(p.suffix == ".sqlite" for p in written)
    for path in written:
        assert SECRET.encode() not in path.read_bytes(), f"{path} holds the API key"
    cache = next(p for p in written if p.suffix == ".sqlite")
    assert stat.S_IMODE(cache.stat().st_mode) & 0o077 == 0  # not readable by group or others
    umask = os.umask(0)
    os.umask(umask)
    results = out / "results.jsonl"
    assert stat.S_IMODE(results.stat().st_mode) == 0o666 & ~umask  # the user's default


def _no_secret_anywhere(root: Path, printed: str, *secrets: str) -> None:
    written = [p for p in root.rglob("*") if p.is_file()]
    for secret in secrets:
        assert secret not in printed
        for path in written:
            assert secret.encode() not in path.read_bytes(), f"{path} holds {secret}"


def test_a_key_the_server_echoes_is_stored_nowhere(openai_server, monkeypatch, tmp_path: Path,
                                                   capsys) -> None:
    from tests.support.openai_server import Reply

    monkeypatch.setenv("OPENAI_API_KEY", SECRET)
    openai_server.handler = lambda messages: Reply(
        text="(:goal (frobnicate {key})) ; Bearer {key} -- your key is {key}", echo_key=True)
    out = tmp_path / "run"
    assert llmdp(["eval", "--split", "valid_train", "--limit", "1", "--workers", "1",
                  "--no-progress", "--language", "llm", "--base-url", openai_server.url,
                  "--model", "scripted", "--cache", str(tmp_path / "c.sqlite"),
                  "--out", str(out)]) == 0
    assert "[redacted]" in (out / "results.jsonl").read_text()  # the echo, in the goal error
    assert llmdp(["report", str(out), "--html", str(tmp_path / "report.html")]) == 0
    printed = capsys.readouterr()
    _no_secret_anywhere(tmp_path, printed.out + printed.err, SECRET, SECRET[:14])


def test_credentials_in_the_base_url_are_stored_and_shown_nowhere(openai_server, monkeypatch,
                                                                  tmp_path: Path,
                                                                  capsys) -> None:
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    openai_server.handler = KnowingModel(seed=3)
    url = openai_server.url.replace("//", "//me:hunter2-PASSWORD@") + "?api_key=QUERY-KEY-99"
    out = tmp_path / "run"
    args = ["eval", "--split", "valid_train", "--limit", "1", "--workers", "1", "--no-progress",
            "--language", "llm", "--base-url", url, "--model", "scripted", "--no-cache",
            "--out", str(out)]
    assert llmdp(args) == 0
    assert all(r.route == "/v1/chat/completions" for r in openai_server.chat_requests)
    config = json.loads((out / "config.json").read_text())
    assert config["base_url"] == openai_server.url
    assert llmdp(args) == 0  # the same command resumes: the stored URL is compared redacted
    assert llmdp(["report", str(out), "--html", str(tmp_path / "report.html")]) == 0
    printed = capsys.readouterr()
    _no_secret_anywhere(tmp_path, printed.out + printed.err, "hunter2-PASSWORD", "QUERY-KEY-99")


def test_lone_surrogates_from_the_model_reach_every_file_as_replacement_characters(
        openai_server, monkeypatch, tmp_path: Path) -> None:
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    openai_server.handler = lambda messages: "(:goal (frobnicate \ud800 \udfff))"
    out = tmp_path / "run"
    assert llmdp(["eval", "--split", "valid_train", "--limit", "1", "--workers", "1",
                  "--no-progress", "--language", "llm", "--base-url", openai_server.url,
                  "--model", "scripted", "--cache", str(tmp_path / "c.sqlite"),
                  "--out", str(out)]) == 0
    assert "\\ufffd \\ufffd" in (out / "results.jsonl").read_text()
    assert llmdp(["report", str(out), "--html", str(tmp_path / "report.html")]) == 0
    assert "\ufffd" in (tmp_path / "report.html").read_text(encoding="utf-8")


def test_redaction_covers_heads_bearers_and_url_credentials(monkeypatch) -> None:
    from llmdp.redact import public_url, redact, scrub, url_credentials

    monkeypatch.setenv("OPENAI_API_KEY", SECRET)
    assert redact(f"a {SECRET} b") == "a [redacted] b"
    assert redact(f"cut: {SECRET[:15]}") == "cut: [redacted]"  # a key cut short
    assert redact("Authorization: Bearer abc.def-123") == "Authorization: Bearer [redacted]"
    assert scrub({"k": [f"x{SECRET}", 3, None]}) == {"k": ["x[redacted]", 3, None]}
    url = "https://me:p%40ss-word@[::1]:8443/v1/?api_key=QK-123456&api-version=2024"
    assert public_url(url) == "https://[::1]:8443/v1"
    assert set(url_credentials(url)) >= {"me", "p@ss-word", "QK-123456"}
    assert "2024" not in url_credentials(url)
    assert public_url("http://host:notaport/v1") == "[unreadable URL]"
