"""`llmdp report` reads run folders and writes only its outputs: it never lists, makes or
loads an environment's games (a run folder may come from anyone)."""

from __future__ import annotations

import json
import os
import pickle
from pathlib import Path

import pytest

from llmdp.cli import main as llmdp
from llmdp.envs.tw_cooking import generate


class _Planted:
    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self):
        return (Path.touch, (self.marker,))


def _tree(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file()}


@pytest.mark.parametrize("split", ["seeds:7", "seeds:1-99999"])
def test_report_over_a_run_without_summary_makes_no_game(tmp_path: Path, split: str,
                                                         monkeypatch, capsys) -> None:
    """A killed (or someone's) tw-cooking run: config.json and results.jsonl, no summary.json,
    its data a relative folder holding a planted pickle."""
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(generate, "_run_pool", lambda *a, **k: pytest.fail("made games"))
    run = tmp_path / "run"
    run.mkdir()
    (run / "config.json").write_text(json.dumps({"env": "tw-cooking", "split": split,
                                                 "data": "evil/d", "seed": 1}))
    (run / "results.jsonl").write_text(json.dumps(
        {"game": "small/seed-7", "task_type": "kitchen", "success": True, "steps": 3}) + "\n")
    evil = tmp_path / "evil" / "d"
    evil.mkdir(parents=True)
    import textworld

    (evil / f".textworld-{textworld.__version__}-grammars.pickle").write_bytes(
        pickle.dumps(_Planted(tmp_path / "pwned")))
    before = _tree(tmp_path)
    assert llmdp(["report", str(run), "--out", "t.md", "--html", "r.html"]) == 0
    after = _tree(tmp_path)
    assert set(after) - set(before) == {"t.md", "r.html"}  # its outputs and nothing else
    assert all(after[name] == data for name, data in before.items())
    assert not (tmp_path / "pwned").exists()
    assert os.listdir(evil) == [f".textworld-{textworld.__version__}-grammars.pickle"]
