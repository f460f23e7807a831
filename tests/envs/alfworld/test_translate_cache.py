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


class _Planted:
    """What an attacker plants: unpickling it would create a marker file."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self):
        return (Path.touch, (self.marker,))


def _plant(path: Path, marker: Path, header: bytes = b"") -> None:
    import pickle
    import zlib

    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(header + zlib.compress(pickle.dumps((_Planted(marker), "sas"))))


def test_a_planted_pickle_is_never_unpickled(tmp_path: Path) -> None:
    marker = tmp_path / "pwned"
    path = translate_cache._disk_path(tmp_path / "t", "(define (domain d))", "(define (p))")
    _plant(path, marker)  # the old format: a bare compressed pickle
    assert translate_cache._read(path) is None and not marker.exists()
    forged = translate_cache.MAGIC + b"\0" * 32  # the format, with a guessed signature
    _plant(path, marker, forged)
    assert translate_cache._read(path) is None and not marker.exists()
    translate_cache._write(path, ({"task": 1}, "sas"))  # recomputed and overwritten, signed
    assert translate_cache._read(path) == ({"task": 1}, "sas")


def test_an_entry_signed_with_another_users_key_is_refused(tmp_path: Path) -> None:
    mine, theirs = tmp_path / "mine", tmp_path / "theirs"
    path = translate_cache._disk_path(theirs, "(define (domain d))", "(define (p))")
    translate_cache._write(path, ({"task": 1}, "sas"))
    copy = translate_cache._disk_path(mine, "(define (domain d))", "(define (p))")
    copy.parent.mkdir(parents=True)
    copy.write_bytes(path.read_bytes())
    assert translate_cache._read(copy) is None  # mine has its own key


@pytest.mark.parametrize("damage", ["readable", "symlink", "short"])
def test_an_unsafe_key_keeps_the_memo_in_memory(tmp_path: Path, damage: str,
                                                caplog: pytest.LogCaptureFixture) -> None:
    folder = tmp_path / "t"
    folder.mkdir()
    key = folder / translate_cache.KEY_FILE
    if damage == "symlink":
        (tmp_path / "elsewhere").write_bytes(b"k" * 32)
        key.symlink_to(tmp_path / "elsewhere")
    else:
        key.write_bytes(b"k" * (32 if damage == "readable" else 5))
        key.chmod(0o644 if damage == "readable" else 0o600)
    path = translate_cache._disk_path(folder, "(define (domain d))", "(define (p))")
    translate_cache._write(path, ({"task": 1}, "sas"))
    assert not path.exists() and translate_cache._read(path) is None
    assert "translations stay in memory" in caplog.text
