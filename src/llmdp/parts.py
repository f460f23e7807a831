"""The parts a run is built from, handed to every registry entry's ``build(parts)``.

One object instead of six factory signatures: the typed run configuration, the environment,
an optional console for the one-line "what runs" notes, and the chat model, built once on first
use (so an offline run never imports or configures an LLM client).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from rich.console import Console

    from llmdp.config import RunConfig
    from llmdp.envs.contract import Environment
    from llmdp.llm.client import ChatModel


@dataclass
class Parts:
    """What builders may use: the configuration, the environment, a console, the chat model."""

    config: RunConfig
    environment: Environment
    console: Console | None = None
    _chat: Any = field(default=None, repr=False)

    def say(self, text: str) -> None:
        """A dim one-line note on the console (nothing without one)."""
        if self.console is not None:
            self.console.print(text, style="dim", markup=False, highlight=False)

    def chat(self, role: str) -> ChatModel:
        """The run's chat model (client + cache), built on first use; the console says which
        endpoint and model serve ``role``. ConfigError naming the settings if none is set."""
        from llmdp.llm.factory import build_chat, describe

        if self._chat is None:
            self._chat = build_chat(self.config)
        self.say(f"{role}, {describe(self._chat)}")
        return self._chat
