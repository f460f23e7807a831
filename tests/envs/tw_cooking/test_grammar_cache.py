"""The parsed-grammar cache: never unpickled from a data folder, nor unless we signed it."""

from __future__ import annotations

import pickle
from pathlib import Path

import pytest
import textworld

from llmdp.envs.tw_cooking import grammar_cache
from llmdp.envs.tw_cooking.games import list_games


class _Planted:
    """What an attacker plants: unpickling it creates a marker file."""

    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self):
        return (Path.touch, (self.marker,))


def _plant(path: Path, marker: Path, header: bytes = b"") -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(header + pickle.dumps({"x": _Planted(marker)}))


def test_generation_never_unpickles_a_file_planted_in_the_data_folder(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    data, marker = tmp_path / "data", tmp_path / "pwned"
    grammars = tmp_path / "grammars"
    monkeypatch.setenv(grammar_cache.ENV_VAR, str(grammars))
    # Where TextWorld's parses were kept before, and where they are kept now (unsigned).
    _plant(data / f".textworld-{textworld.__version__}-grammars.pickle", marker)
    _plant(grammar_cache.cache_file(grammars), marker, grammar_cache.MAGIC + b"\0" * 32)
    (game,) = list_games("seeds:1", data, "small", workers=1, progress=False)
    assert game.path.is_file()
    assert not marker.exists()
    planted = f".textworld-{textworld.__version__}-grammars.pickle"
    assert {p.name for p in data.rglob("*pickle*")} == {planted}  # nothing else written there
    assert grammar_cache.cache_file(grammars).read_bytes().startswith(grammar_cache.MAGIC)


def test_a_signed_file_round_trips_and_a_foreign_one_is_ignored(tmp_path: Path) -> None:
    from textworld.generator.text_grammar import Grammar

    mine, theirs, marker = tmp_path / "mine", tmp_path / "theirs", tmp_path / "pwned"
    grammar_file = tmp_path / "g.twg"
    grammar_file.write_text("x")
    Grammar._cache[str(grammar_file)] = "parsed"
    try:
        grammar_cache.save(theirs)
        grammar_cache._loaded.clear()
        del Grammar._cache[str(grammar_file)]
        assert grammar_cache.preload(theirs) >= 1 and Grammar._cache[str(grammar_file)] == "parsed"
        del Grammar._cache[str(grammar_file)]
        grammar_cache._loaded.clear()
        mine.mkdir()
        grammar_cache.cache_file(mine).write_bytes(grammar_cache.cache_file(theirs).read_bytes())
        assert grammar_cache.preload(mine) == 0  # signed with another folder's key
        _plant(grammar_cache.cache_file(mine), marker)
        assert grammar_cache.preload(mine) == 0 and not marker.exists()
    finally:
        Grammar._cache.pop(str(grammar_file), None)
        grammar_cache._loaded.discard(str(grammar_file))


def test_the_folder_follows_the_environment(monkeypatch: pytest.MonkeyPatch,
                                            tmp_path: Path) -> None:
    monkeypatch.setenv(grammar_cache.ENV_VAR, "off")
    assert grammar_cache.cache_folder() is None
    assert grammar_cache.preload(None) == 0
    monkeypatch.delenv(grammar_cache.ENV_VAR)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert grammar_cache.cache_folder() == tmp_path / "xdg" / "llmdp" / "grammars"
