"""Every task sentence of the ALFWorld games, read from each game's grammar."""

from __future__ import annotations

import json
import re
from pathlib import Path

_TASK_RULE = re.compile(r'"task": \[\s*\{\s*"rhs": "([^"]*)"')


def task_sentences(root: Path, split: str) -> dict[str, str]:
    """Game folder (split/task/trial) -> its task sentence, read from the game's grammar."""
    out = {}
    for path in sorted((root / split).glob("*/*/game.tw-pddl")):
        rules = _TASK_RULE.findall(json.loads(path.read_text())["grammar"])
        assert len(rules) == 1, f"{path}: expected one task rule, found {len(rules)}"
        out[str(path.parent.relative_to(root))] = rules[0]
    return out
