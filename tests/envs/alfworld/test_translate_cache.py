"""The translation memo's disk level: where it lives, round trips, and torn entries."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from llmdp.envs.alfworld import translate_cache


def test_the_folder_follows_the_environment(monkeypatch: pytest.MonkeyPatch, tmp_path) -> None:
    monkeypatch.setenv("LLMDP_TRANSLATIONS", str(tmp_path / "t"))
    assert translate_cache.disk_folder() == tmp_path / "t"
    monkeypatch.setenv("LLMDP_TRANSLATIONS", "off")
    assert translate_cache.disk_folder() is None
    monkeypatch.delenv("LLMDP_TRANSLATIONS")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert translate_cache.disk_folder() == tmp_path / "xdg" / "llmdp" / "translations"


def test_entries_round_trip_and_are_keyed_by_content(tmp_path: Path) -> None:
    path = translate_cache._disk_path(tmp_path, "(define (domain d))", "(define (problem p))")
    assert path != translate_cache._disk_path(tmp_path, "(define (domain d))", "(define (x))")
    translate_cache._write(path, ({"task": [1, 2]}, "begin_version\n3\nend_version"))
    assert translate_cache._read(path) == ({"task": [1, 2]}, "begin_version\n3\nend_version")
    assert oct(os.stat(path.parent).st_mode & 0o777) == "0o700"
    assert not list(path.parent.glob("*.tmp"))


def test_a_torn_entry_is_ignored(tmp_path: Path, caplog: pytest.LogCaptureFixture) -> None:
    path = tmp_path / "ab" / "abc.pickle.z"
    path.parent.mkdir()
    path.write_bytes(b"\x78\x01garbage")
    assert translate_cache._read(path) is None
    assert "unreadable translation cache entry" in caplog.text
    assert translate_cache._read(tmp_path / "missing.pickle.z") is None
