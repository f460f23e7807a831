"""A knowing model whose chosen goal requests wait: while one waits, the process that sent it
is provably inside an episode, so a test can kill or interrupt it there and not after the end.
"""

from __future__ import annotations

import threading

from tests.support.scripted_model import KnowingModel

WAIT_S = 180  # a deadline for what must happen, so that a broken run fails instead of hanging


class HeldGoals:
    """``handler(messages)`` for the scripted server: requests ``skip``+1 to ``skip``+``held``
    wait until `release` is set (or ``WAIT_S`` passed); `all_held` is set once they all wait."""

    def __init__(self, held: int, skip: int = 0) -> None:
        self.model = KnowingModel(seed=1)
        self.held, self.skip = held, skip
        self.asked = 0
        self.all_held = threading.Event()
        self.released = threading.Event()
        self._lock = threading.Lock()

    def __call__(self, messages):
        with self._lock:
            self.asked += 1
            hold = self.skip < self.asked <= self.skip + self.held
            if self.asked == self.skip + self.held:
                self.all_held.set()
        if hold:
            self.released.wait(WAIT_S)
        return self.model(messages)
