"""The planning agent on the real simulator: find tasks end to end (train variations only)."""

from __future__ import annotations

import json
from pathlib import Path

import llmdp
from llmdp.envs.scienceworld import jvm


def test_the_agent_finds_a_non_living_thing_and_boxes_it(deadline: jvm.Simulator,
                                                        tmp_path: Path) -> None:
    summary = llmdp.evaluate(env="scienceworld", split="variations:4-2:18", sampler="random",
                             workers=1, out=str(tmp_path / "run"), quiet=True)
    result = json.loads((tmp_path / "run" / "results.jsonl").read_text().splitlines()[0])
    assert result["success"] and result["score"] == 100.0, result
    assert result["steps"] <= 9  # the gold paths of 4-2 take 3-9 commands
    assert result["llm_tokens"] == 0 and summary.tasks["4-2"].won == 1
    trace = (tmp_path / "run" / "traces").glob("*.jsonl")
    steps = [json.loads(line) for line in next(trace).read_text().splitlines()]
    actions = [s["action"] for s in steps if s.get("kind") == "step"]
    assert sum(a.startswith("focus on") for a in actions) == 1  # one focus, never a guess
