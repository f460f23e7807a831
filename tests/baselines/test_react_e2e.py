"""`llmdp eval --agent react` end to end through the scripted server, then `llmdp report`.

The model is tests/support/scripted_react.py (it plays each game's expert walkthrough): it
checks the plumbing (CLI, real client over HTTP, real ALFWorld games, run folder, report), not
ReAct's quality.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from llmdp.envs.alfworld.games import list_games
from tests.support.scripted_eval import run
from tests.support.scripted_react import WalkthroughReactModel, load_intros

REPO = Path(__file__).parents[2]
LLMDP_FIXTURE = REPO / "tests" / "report" / "fixtures" / "llmdp-s1"


def test_react_eval_then_report_side_by_side(data_dir: Path, tmp_path: Path,
                                             monkeypatch) -> None:
    monkeypatch.chdir(REPO)
    games = list_games("valid_train", data_dir)[:2]
    intros = load_intros(games, tmp_path / "intros.json")
    model = WalkthroughReactModel(intros)
    out = tmp_path / "react"
    stats = run(["--agent", "react", "--split", "valid_train", "--first", "2",
                 "--data", str(data_dir), "--workers", "1", "--no-progress", "--no-cache",
                 "--out", str(out)], lifetime_s=120.0, model=model)
    assert stats["exit_code"] == 0, stats
    results = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert [r["game"] for r in results] == [g.name for g in games]
    for result in results:
        walkthrough = intros[result["game"]]["walkthrough"]
        assert result["agent"] == "react" and result["success"], result
        assert result["steps"] == len(walkthrough)  # the opening thought is not a step
        assert result["llm_tokens"] == result["prompt_tokens"] + result["completion_tokens"] > 0
    # One thought and one answer per action: every request reached the server and was counted.
    assert model.asked == {"think": 2, "act": sum(r["steps"] for r in results)}
    assert stats["prompt_tokens"] == sum(r["prompt_tokens"] for r in results)
    assert stats["completion_tokens"] == sum(r["completion_tokens"] for r in results)

    report = subprocess.run(
        [sys.executable, "-m", "llmdp.cli", "report", str(LLMDP_FIXTURE), str(out),
         "--format", "markdown"],
        capture_output=True, text=True, timeout=60, cwd=REPO)
    assert report.returncode == 0, report.stderr
    rows = [line for line in report.stdout.splitlines() if line.startswith("| ")]
    react_rows = [line for line in rows if line.startswith("| ReAct")]
    llmdp_rows = [line for line in rows if line.startswith("| LLM-DP")]
    # Both agents in the accuracy table and in the episode-length table.
    assert len(react_rows) == len(llmdp_rows) == 2, report.stdout
    assert "1.00" in react_rows[0]  # the scripted ReAct won both games
