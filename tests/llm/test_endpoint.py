"""A bad base URL or key (from --base-url, OPENAI_BASE_URL, OPENAI_API_KEY) stops the run with
exit 2 and one line naming the problem and the fix: never a traceback, never the key."""

from __future__ import annotations

from pathlib import Path

import pytest

from llmdp.cli import main as llmdp
from llmdp.errors import ConfigError
from llmdp.llm.client import from_env

EVAL = ["eval", "--split", "valid_train", "--limit", "1", "--workers", "1", "--no-progress",
        "--language", "llm"]
KEY = "sk-h2secretKEY0123456789"


@pytest.fixture(autouse=True)
def no_endpoint_env(monkeypatch: pytest.MonkeyPatch) -> None:
    for name in ("OPENAI_API_KEY", "OPENAI_BASE_URL"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setenv("NO_PROXY", "127.0.0.1,localhost")


BAD_URLS = [
    ("notaurl", "the URL needs a scheme, http:// or https://"),
    ("localhost:8000/v1", "the URL needs a scheme, http:// or https://"),
    ("ftp://host/v1", "the URL needs a scheme"),
    ("http://", "the URL names no host"),
    ("http:///v1", "the URL names no host"),
    ("http://[::1", "the URL is malformed (Invalid IPv6 URL)"),
    ("http://[::1/v1?api_key=" + KEY, "the URL is malformed"),
    ("http://localhost:99999/v1", "the URL is malformed (Port out of range"),
    ("http://localhost:80a/v1", "the URL is malformed"),
    (f"http://127.0.0.1:9/v1 foo?api_key={KEY}", "the URL has a space at character 22"),
    (f"http://127.0.0.1:9/v1?api_key={KEY}\n", "the URL has a newline"),
    ("http://h\x1b[2J/v1", "the URL has a control character (U+001B)"),
    ("http://h\u00e9/v1", "the URL has the non-ASCII character"),
]


@pytest.mark.parametrize(("url", "message"), BAD_URLS)
def test_a_bad_base_url_is_one_line_without_the_key(url: str, message: str, tmp_path: Path,
                                                    capsys) -> None:
    assert llmdp([*EVAL, "--base-url", url, "--out", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    assert message in err and "--base-url" in err, err
    assert KEY not in err and "\x1b" not in err
    assert not (tmp_path / "run").exists()


def test_the_environment_variable_is_named_when_the_url_comes_from_it(monkeypatch) -> None:
    monkeypatch.setenv("OPENAI_BASE_URL", f"http://127.0.0.1:9/v1 foo?api_key={KEY}")
    with pytest.raises(ConfigError, match="^OPENAI_BASE_URL http://127.0.0.1:9/v1 foo: the URL "
                       "has a space") as caught:
        from_env("m")
    assert KEY not in str(caught.value)


@pytest.mark.parametrize("url", ["http://localhost:8000/v1", "https://api.openai.com/v1",
                                 "HTTP://[::1]:8000/v1", f"http://u:p@h:1/v1?api_key={KEY}"])
def test_good_urls_pass(url: str) -> None:
    from llmdp.llm.endpoint import checked_base_url

    assert checked_base_url(url) == url


@pytest.mark.parametrize(("key", "message"), [
    (KEY + "\n", "OPENAI_API_KEY ends in a newline"),
    (" " + KEY, "OPENAI_API_KEY starts with a space"),
    (KEY[:5] + "\u00e9" + KEY[5:], "OPENAI_API_KEY has a non-ASCII character at character 6"),
    (KEY[:5] + "\x00" + KEY[5:], "OPENAI_API_KEY has a control character (U+0000) at"),
])
def test_a_key_no_header_can_carry_is_one_line_without_the_key(key: str, message: str,
                                                               monkeypatch, tmp_path: Path,
                                                               capsys) -> None:
    from llmdp.llm.endpoint import checked_api_key

    with pytest.raises(ConfigError) as caught:
        checked_api_key(key)
    assert message in str(caught.value) and KEY[:12] not in str(caught.value)
    if "\x00" in key:
        return  # no environment variable holds a NUL
    monkeypatch.setenv("OPENAI_API_KEY", key)
    assert llmdp([*EVAL, "--out", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err and "Traceback" not in err, err
    assert KEY[:12] not in err


def test_an_uncaught_exception_prints_its_traceback_redacted(monkeypatch, capsys) -> None:
    from llmdp.cli import print_uncaught

    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    try:
        raise RuntimeError(f"a bug holding the key {KEY} and \x1b]52;c;eA==\x07 an escape")
    except RuntimeError as exc:
        print_uncaught(type(exc), exc, exc.__traceback__)
    err = capsys.readouterr().err
    assert "Traceback" in err and "RuntimeError: a bug holding the key" in err
    assert "[redacted] and" in err
    assert KEY not in err and "\x1b" not in err


def test_the_command_installs_the_redacting_hooks(monkeypatch) -> None:
    """`llmdp ...` as a process (no argv given): uncaught exceptions, in any thread, go
    through print_uncaught; an in-process call with argv leaves the hooks alone."""
    import sys
    import threading

    from llmdp.cli import main, print_uncaught

    monkeypatch.setattr(sys, "excepthook", sys.__excepthook__)
    monkeypatch.setattr(threading, "excepthook", threading.__excepthook__)
    with pytest.raises(SystemExit):
        main(["--version"])
    assert sys.excepthook is sys.__excepthook__
    monkeypatch.setattr(sys, "argv", ["llmdp", "--version"])
    with pytest.raises(SystemExit):
        main()
    assert sys.excepthook is print_uncaught and threading.excepthook is not \
        threading.__excepthook__
