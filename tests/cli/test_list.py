"""`llmdp list`: environments with their splits and cheap sizes, and every kind of part,
plugins included; 80 columns; JSON for scripts; nothing generated to count it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from llmdp import registry
from llmdp.cli import main
from tests.support.plugins import make_distribution

TABLES = [t for t in vars(registry).values() if isinstance(t, registry.Registry)]


@pytest.fixture
def fresh_registries(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """Every registry reads its entry points again, with a test folder on sys.path."""
    site = tmp_path / "site"
    site.mkdir()
    monkeypatch.syspath_prepend(str(site))
    monkeypatch.setenv(registry.SHOWN_ENV, "")  # restored (unset) after the test
    registry.installed_entry_points.cache_clear()
    for table in TABLES:
        monkeypatch.setattr(table, "_all", None)
        monkeypatch.setattr(table, "plugins", {})
        monkeypatch.setattr(table, "problems", [])
    yield site
    registry.installed_entry_points.cache_clear()


def _list(capsys, *options: str) -> str:
    assert main(["list", *options]) == 0
    return capsys.readouterr().out


def test_lists_splits_with_cheap_sizes_and_makes_no_game(tmp_path, monkeypatch, capsys) -> None:
    cooking = tmp_path / "cooking"
    monkeypatch.setenv("LLMDP_TW_COOKING", str(cooking))
    out = _list(capsys)
    lines = out.splitlines()
    assert all(len(line) <= 80 for line in lines)
    assert "    valid_unseen  134 games (default)" in lines
    assert "    valid_train   200 games" in lines
    assert "    test   100 games, made on first use (default)" in lines
    for heading in ("environments (--env)", "samplers (--sampler)", "selectors (--selector)",
                    "agents (--agent)", "languages (--language)", "planners (--planner)"):
        assert heading in lines
    assert "  prior-top  built-in" in lines
    assert not cooking.exists() or not any(cooking.iterdir())


def test_json_has_every_part_and_split(capsys) -> None:
    listing = json.loads(_list(capsys, "--format", "json"))
    assert listing["format"] == "llmdp-list/1"
    envs = {e["name"]: e for e in listing["environments"]}
    assert {"alfworld", "tw-cooking"} <= set(envs)
    splits = {s["name"]: s for s in envs["alfworld"]["splits"]}
    assert splits["valid_train"]["games"] == 200
    assert [p["name"] for p in listing["samplers"]] == registry.SAMPLERS.names()
    assert [p["name"] for p in listing["agents"]] == registry.AGENTS.names()


def test_plugins_are_listed_and_bad_ones_say_why(fresh_registries, capsys) -> None:
    make_distribution(fresh_registries, "good-parts", {
        "llmdp.selectors": {"longest": "good_parts:Longest"},
        "llmdp.environments": {"broken-env": "good_parts_missing:ENVIRONMENT"},
        "llmdp.samplers": {"random": "good_parts:Random"}})
    capsys.readouterr()
    out = _list(capsys)
    lines = out.splitlines()
    assert all(len(line) <= 80 for line in lines)
    assert "  longest   plugin: good-parts 0.1" in lines
    assert "  broken-env: ? (plugin: good-parts 0.1)" in lines
    assert any(line.startswith("    cannot be loaded: the environment plugin 'broken-env'")
               for line in lines)
    assert "plugins left out" in lines
    assert any("'random' from good-parts 0.1 clashes with the built-in" in line
               for line in lines)
    assert "    valid_train   200 games" in lines  # the built-ins are untouched
