"""A limited run makes only the games it plays, with --workers processes (not a whole split)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from llmdp.cli import main as llmdp
from llmdp.envs.tw_cooking import games as games_module
from llmdp.envs.tw_cooking.settings import PRESETS
from tests.envs.tw_cooking.small_games import data_root

SLUG = PRESETS["small"].slug


@pytest.fixture
def made(monkeypatch: pytest.MonkeyPatch) -> list[tuple[list[int], int | None]]:
    """Generation replaced by a copy of the shared small seed-1 game; what was asked."""
    source = data_root() / SLUG / "seed-1"
    calls: list[tuple[list[int], int | None]] = []

    def ensure_games(settings, seeds, folder, workers=None, progress=True):
        seeds = list(seeds)
        if len(seeds) > 10:
            pytest.fail(f"asked to make {len(seeds)} games")
        calls.append((seeds, workers))
        for seed in seeds:
            if not (folder / f"seed-{seed}").exists():
                shutil.copytree(source, folder / f"seed-{seed}")
        return seeds

    monkeypatch.setattr(games_module, "ensure_games", ensure_games)
    return calls


def test_eval_with_a_limit_makes_only_the_games_it_plays(tmp_path: Path, made) -> None:
    out = tmp_path / "run"
    assert llmdp(["eval", "--env", "tw-cooking", "--settings", "small", "--split",
                  "seeds:1-99999", "--limit", "2", "--workers", "1", "--data",
                  str(tmp_path / "data"), "--out", str(out), "--no-progress"]) == 0
    ((seeds, workers),) = made
    assert len(seeds) == 2 and workers == 1
    assert sorted(p.name for p in (tmp_path / "data" / SLUG).iterdir()) == \
        sorted(f"seed-{s}" for s in seeds)
    played = [json.loads(line)["game"] for line in (out / "results.jsonl").read_text().splitlines()]
    assert sorted(played) == sorted(f"small/seed-{s}" for s in seeds)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["games"]["split"] == 99999 and summary["games"]["selected"] == 2


def test_first_makes_the_first_games_only(tmp_path: Path, made) -> None:
    from llmdp.registry import ENVIRONMENTS
    from llmdp.run.game_selection import select_games

    environment = ENVIRONMENTS.get("tw-cooking")
    split = environment.list_split("dev", str(tmp_path), "small")
    assert len(split) == 100 and made == [] and not (tmp_path / SLUG).exists()
    chosen = select_games(split, environment.task_types, None, 3)
    games = environment.make_games(chosen, str(tmp_path), "small", workers=2)
    assert made == [([int(g.name.split("-")[-1]) for g in chosen], 2)]
    assert [g.name for g in games] == [g.name for g in chosen]
    assert all(g.task_type in environment.task_types for g in games)
