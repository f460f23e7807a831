"""A scripted model that knows the answers, for the scripted OpenAI-compatible server.

Goal requests (the last message is ``Your task is to: ...``) get the correct goal, which the
offline translator computes: that plays a model that reads every task right. Belief requests
(``Options for ?x: a b c`` and ``the N likeliest``) get N distinct options in a random order,
seeded by the request itself, so the same question always gets the same answer. Anything else
is answered with a line that no parser accepts, so a test notices.

Reads the request text, not our prompt builders, so a change of prompt wording that a real
model would not follow either shows up here as a failure.
"""

from __future__ import annotations

import hashlib
import json
import random
import re
import threading
from collections import Counter
from typing import Any

from llmdp.envs.alfworld.goals import translate

TASK = re.compile(r"^\s*Your task is to:\s*(.+)$", re.IGNORECASE | re.DOTALL)
OPTIONS = re.compile(r"^Options for \?x:\s*(.+)$", re.MULTILINE)
HOW_MANY = re.compile(r"\b(\d+) likeliest\b")


class KnowingModel:
    """``handler(messages) -> str`` for ``ScriptedOpenAIServer``; counts what it was asked."""

    def __init__(self, seed: int = 0, hallucinate: str | None = None) -> None:
        self.seed = seed
        self.hallucinate = hallucinate  # a name put first in every ranking (not an option)
        self.asked: Counter[str] = Counter()  # "goal" / "belief" / "other"
        self._lock = threading.Lock()

    def __call__(self, messages: list[dict[str, Any]]) -> str:
        last = str(messages[-1].get("content", "")) if messages else ""
        task = TASK.match(last)
        if task:
            self._count("goal")
            return translate(task.group(1).strip())
        options, many = OPTIONS.search(last), HOW_MANY.search(last)
        if options and many:
            self._count("belief")
            names = options.group(1).split()
            digest = hashlib.sha256(
                json.dumps([self.seed, messages], sort_keys=True).encode()
            ).digest()
            ranking = random.Random(digest).sample(names, min(int(many.group(1)), len(names)))
            if self.hallucinate:
                ranking = [self.hallucinate, *ranking[:-1]]
            return json.dumps(ranking)
        self._count("other")
        return "I do not understand the question."

    def _count(self, kind: str) -> None:
        with self._lock:
            self.asked[kind] += 1
