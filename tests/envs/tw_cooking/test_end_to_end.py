"""`llmdp eval --env tw-cooking` end to end on real generated games: one game won per preset
offline, the LLM reading recipes through the scripted server, and ReAct playing.

Each game is a train seed (`small_games.PRESET_SEEDS`); test seeds are for measurements.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from llmdp.envs.tw_cooking import ENVIRONMENT
from tests.envs.tw_cooking.small_games import PRESET_SEEDS, data_root, preset_game
from tests.support.scripted_cooking import RecipeReader, WalkthroughCook, recipe_goal
from tests.support.scripted_eval import run

REPO = Path(__file__).parents[3]


def _seed(preset: str) -> int:
    return PRESET_SEEDS.get(preset, 1)


def _args(preset: str, out: Path) -> list[str]:
    return ["--env", "tw-cooking", "--settings", preset, "--split", f"seeds:{_seed(preset)}",
            "--data", str(data_root()), "--workers", "1", "--no-progress", "--out", str(out)]


def _results(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]


def _recipe(preset: str) -> str:
    """The cookbook's text in the game (its walkthrough played up to reading it)."""
    with ENVIRONMENT.make(preset_game(preset)) as env:
        env.reset()
        for command in env.walkthrough:
            step = env.step(command)
            if command == "examine cookbook":
                return step.observation
    raise AssertionError("the walkthrough never reads the cookbook")


def _trace(out: Path) -> list[dict]:
    (path,) = (out / "traces").iterdir()
    return [json.loads(line) for line in path.read_text().splitlines()]


@pytest.mark.parametrize("preset", ["small", "medium", "hard"])
def test_one_game_of_each_preset_is_won_offline(preset: str, tmp_path: Path) -> None:
    game = preset_game(preset)
    out = tmp_path / "run"
    env = {k: v for k, v in os.environ.items() if k not in ("OPENAI_API_KEY", "OPENAI_BASE_URL")}
    done = subprocess.run([sys.executable, "-m", "llmdp.cli", "eval", *_args(preset, out)],
                          capture_output=True, text=True, timeout=600, cwd=REPO, env=env)
    assert done.returncode == 0, done.stdout + done.stderr
    (result,) = _results(out)
    assert result["game"] == game.name and result["success"], result
    assert result["llm_tokens"] == 0 and result["error"] is None
    assert result["score"] == 100.0  # the game's points, out of its maximum
    assert 0 < result["steps"] <= 100
    trace = _trace(out)
    commands = [r["action"] for r in trace if r.get("kind") == "step" and r.get("action")]
    assert "examine cookbook" in commands and commands[-2:] == ["prepare meal", "eat meal"]
    goals = [r["goal"] for r in trace if r.get("goal")]
    assert goals[0] == "(:goal (exists (?b - book) (read ?b)))" and "meal-eaten" in goals[-1]
    assert json.loads((out / "summary.json").read_text())["score"]["overall"] == 100.0


def test_the_llm_reads_the_recipe_into_the_goal(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.chdir(REPO)
    reader = RecipeReader()
    out = tmp_path / "llm"
    stats = run([*_args("hard", out), "--language", "llm", "--no-cache"], lifetime_s=300.0,
                model=reader)
    assert stats["exit_code"] == 0, stats
    (result,) = _results(out)
    assert result["success"], result
    assert reader.asked == {"objective": 1, "recipe": 1}
    assert result["prompt_tokens"] == stats["prompt_tokens"] > 0
    assert result["completion_tokens"] == stats["completion_tokens"] > 0
    assert [r["goal"] for r in _trace(out) if r.get("goal")][-1] == recipe_goal(_recipe("hard"))


def test_react_plays_a_cooking_game(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.chdir(REPO)
    game = preset_game("hard")
    with ENVIRONMENT.make(game) as env:
        opening = ENVIRONMENT.react_opening(env.reset())
        walkthrough = env.walkthrough
    cook = WalkthroughCook({opening: walkthrough})
    out = tmp_path / "react"
    stats = run([*_args("hard", out), "--agent", "react", "--no-cache"], lifetime_s=300.0,
                model=cook)
    assert stats["exit_code"] == 0, stats
    (result,) = _results(out)
    assert result["agent"] == "react" and result["success"], result
    assert result["steps"] == len(walkthrough) and result["score"] == 100.0
    assert cook.asked == {"think": 1, "act": len(walkthrough)}
    assert result["prompt_tokens"] == stats["prompt_tokens"] > 0
    assert result["completion_tokens"] == stats["completion_tokens"] > 0
