"""docs/adding-an-environment.md, followed as written: its files make a package in a temporary
folder, its pyproject's entry points are installed as pip would write them, the game passes
the contract's check, and the guide's own commands list the environment and win its game."""

from __future__ import annotations

import json
import os
import re
import shlex
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from tests.support.plugins import make_distribution

GUIDE = Path(__file__).resolve().parents[1] / "docs" / "adding-an-environment.md"
DEADLINE_S = 300


def guide_files() -> dict[str, str]:
    """Path -> text of every block of the guide that starts with ``# file: PATH``."""
    blocks = re.findall(r"```\w+\n# file: (\S+)\n(.*?)```", GUIDE.read_text(), re.DOTALL)
    return dict(blocks)


def guide_commands() -> list[list[str]]:
    (block,) = re.findall(r"```sh\n(.*?)```", GUIDE.read_text(), re.DOTALL)
    return [shlex.split(line) for line in block.splitlines() if line.strip()]


@pytest.fixture
def installed(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """The guide's package, installed into a folder on sys.path (and PYTHONPATH)."""
    files = guide_files()
    project = tomllib.loads(files.pop("pyproject.toml"))["project"]
    site = tmp_path / "site"
    make_distribution(site, project["name"], project["entry-points"], files,
                      version=project["version"])
    monkeypatch.syspath_prepend(str(site))
    return site


def _environment_of(site: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items()
           if k not in ("OPENAI_API_KEY", "OPENAI_BASE_URL")}
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(site), env.get("PYTHONPATH")) if p)
    return env


def test_the_guide_has_every_file_it_names() -> None:
    assert set(guide_files()) == {"fetchkey/__init__.py", "fetchkey/domain.py",
                                  "fetchkey/game.py", "fetchkey/world.py", "pyproject.toml"}


def test_the_guides_game_keeps_the_contract(installed: Path) -> None:
    import importlib

    from llmdp.envs.contract import check_env

    environment = importlib.import_module("fetchkey").ENVIRONMENT
    (game,) = environment.list_games("test")
    check_env(environment.make(game))


def test_llmdp_lists_and_plays_the_guides_environment(installed: Path, tmp_path: Path) -> None:
    env = _environment_of(installed)
    listed, played = guide_commands()
    assert listed == ["llmdp", "list"] and played[:4] == ["llmdp", "eval", "--env", "fetch-key"]
    shown = subprocess.run([sys.executable, "-m", "llmdp.cli", "list", "--format", "json"],
                           capture_output=True, text=True, env=env, timeout=DEADLINE_S)
    assert shown.returncode == 0, shown.stderr
    envs = {e["name"]: e for e in json.loads(shown.stdout)["environments"]}
    assert envs["fetch-key"]["source"] == "plugin: fetchkey 0.1"
    assert envs["fetch-key"]["splits"][0] == {"name": "test", "made_on_first_use": False,
                                              "games": 1, "problem": None}
    done = subprocess.run([sys.executable, "-m", "llmdp.cli", *played[1:], "--no-progress"],
                          capture_output=True, text=True, env=env, cwd=tmp_path,
                          timeout=DEADLINE_S)
    assert done.returncode == 0, done.stdout + done.stderr
    (line,) = (tmp_path / "runs" / "fetch-key" / "results.jsonl").read_text().splitlines()
    result = json.loads(line)
    assert (result["game"], result["success"], result["steps"], result["error"]) == \
        ("test/one-room", True, 2, None)
    summary = json.loads((tmp_path / "runs" / "fetch-key" / "summary.json").read_text())
    assert summary["success"] == {"fetch": 1.0, "overall": 1.0}


def test_without_a_prior_the_default_sampler_says_what_to_use(installed: Path,
                                                              tmp_path: Path) -> None:
    done = subprocess.run([sys.executable, "-m", "llmdp.cli", "eval", "--env", "fetch-key",
                           "--language", "offline", "--workers", "1", "--no-progress",
                           "--out", str(tmp_path / "run")],
                          capture_output=True, text=True, env=_environment_of(installed),
                          timeout=DEADLINE_S)
    assert done.returncode in (1, 2)
    assert "fetch-key environment has no location prior: use --sampler random" in done.stderr
    assert "Traceback" not in done.stdout + done.stderr
